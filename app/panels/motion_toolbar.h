// OpenSim's motion controls as a toolbar: go to start, step back, play/pause,
// step forward, go to end, loop, speed, a time slider and a time box. It
// drives a MotionPlayer and shows the document's time.
#pragma once

#include <QToolBar>

class QAction;
class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace kinesim {

class ModelDocument;
class MotionPlayer;

class MotionToolbar : public QToolBar {
  Q_OBJECT
 public:
  static constexpr int kSliderSteps = 10000;

  MotionToolbar(ModelDocument& document, MotionPlayer& player, QWidget* parent = nullptr);

  QAction* getGoToStartAction() const { return goToStart_; }
  QAction* getStepBackAction() const { return stepBack_; }
  QAction* getPlayAction() const { return play_; }  // checkable: checked while playing
  QAction* getStepForwardAction() const { return stepForward_; }
  QAction* getGoToEndAction() const { return goToEnd_; }
  QAction* getLoopAction() const { return loop_; }
  QDoubleSpinBox* getSpeedBox() const { return speed_; }
  QSlider* getTimeSlider() const { return timeSlider_; }
  QDoubleSpinBox* getTimeBox() const { return timeBox_; }

 private:
  void onMotionChanged();
  void showTime(double t);
  void showPlaying(bool playing);
  double fromSliderPosition(int position) const;

  ModelDocument& document_;
  MotionPlayer& player_;
  QAction* goToStart_ = nullptr;
  QAction* stepBack_ = nullptr;
  QAction* play_ = nullptr;
  QAction* stepForward_ = nullptr;
  QAction* goToEnd_ = nullptr;
  QAction* loop_ = nullptr;
  QDoubleSpinBox* speed_ = nullptr;
  QSlider* timeSlider_ = nullptr;
  QDoubleSpinBox* timeBox_ = nullptr;
  QLabel* motionName_ = nullptr;
};

}  // namespace kinesim
