// Plays the document's motion: a 60 Hz timer advances the document's time by
// the wall-clock time since the last tick times the speed, so playback keeps
// real time even when a frame is slow, and the GUI thread is never blocked.
// Steps go from one frame of the motion (or of the marker data) to the next.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <vector>

namespace kinesim {

class ModelDocument;

class MotionPlayer : public QObject {
  Q_OBJECT
 public:
  static constexpr int kTickMilliseconds = 16;  // ~60 Hz
  // A tick never advances more than this much wall time, so a stall (a
  // dialog, a breakpoint) does not jump through the motion.
  static constexpr double kMaxTickSeconds = 0.25;

  explicit MotionPlayer(ModelDocument& document, QObject* parent = nullptr);

  bool hasFrames() const;  // a motion or marker data is loaded
  bool isPlaying() const { return playing_; }
  double getSpeed() const { return speed_; }
  bool isLooping() const { return looping_; }

  void setPlaying(bool playing);
  void play() { setPlaying(true); }
  void pause() { setPlaying(false); }
  void setSpeed(double speed);  // > 0; 1 is real time
  void setLooping(bool looping);

  void goToStart();
  void goToEnd();
  void stepForward();   // to the next frame's time
  void stepBackward();  // to the previous frame's time

  // Moves time on by `wallSeconds` of playback (what one timer tick does).
  void advance(double wallSeconds);

 signals:
  void playingChanged(bool playing);

 private:
  void onTick();
  const std::vector<double>* getFrameTimes() const;

  ModelDocument& document_;
  QTimer timer_;
  QElapsedTimer clock_;
  bool playing_ = false;
  bool looping_ = false;
  double speed_ = 1;
};

}  // namespace kinesim
