#include "app/panels/motion_player.h"

#include <algorithm>
#include <cmath>

#include "app/document/model_document.h"

namespace kinesim {

namespace {
// Times closer than this are the same frame (frame times come from text
// files and sums of steps).
constexpr double kTimeTolerance = 1e-9;
}  // namespace

MotionPlayer::MotionPlayer(ModelDocument& document, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setInterval(kTickMilliseconds);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &MotionPlayer::onTick);
  connect(&document_, &ModelDocument::motionChanged, this, &MotionPlayer::pause);
  connect(&document_, &ModelDocument::modelChanged, this, &MotionPlayer::pause);
}

const std::vector<double>* MotionPlayer::getFrameTimes() const {
  if (document_.getMotion() && document_.getMotion()->getNumRows() > 0)
    return &document_.getMotion()->getTimes();
  if (document_.getMarkers() && document_.getMarkers()->getNumFrames() > 0)
    return &document_.getMarkers()->times;
  return nullptr;
}

bool MotionPlayer::hasFrames() const { return getFrameTimes() != nullptr; }

void MotionPlayer::setPlaying(bool playing) {
  playing = playing && hasFrames();
  if (playing == playing_) return;
  playing_ = playing;
  if (playing_) {
    // Play from the end starts over, as a media player does.
    if (!looping_ && document_.getTime() >= document_.getEndTime() - kTimeTolerance) goToStart();
    clock_.start();
    timer_.start();
  } else {
    timer_.stop();
  }
  emit playingChanged(playing_);
}

void MotionPlayer::setSpeed(double speed) {
  if (speed > 0) speed_ = speed;
}

void MotionPlayer::setLooping(bool looping) { looping_ = looping; }

void MotionPlayer::goToStart() { document_.setTime(document_.getStartTime()); }

void MotionPlayer::goToEnd() { document_.setTime(document_.getEndTime()); }

void MotionPlayer::stepForward() {
  const std::vector<double>* times = getFrameTimes();
  if (!times) return;
  const auto next =
      std::upper_bound(times->begin(), times->end(), document_.getTime() + kTimeTolerance);
  document_.setTime(next == times->end() ? times->back() : *next);
}

void MotionPlayer::stepBackward() {
  const std::vector<double>* times = getFrameTimes();
  if (!times) return;
  const auto at =
      std::lower_bound(times->begin(), times->end(), document_.getTime() - kTimeTolerance);
  document_.setTime(at == times->begin() ? times->front() : *(at - 1));
}

void MotionPlayer::advance(double wallSeconds) {
  if (!hasFrames()) return;
  const double start = document_.getStartTime();
  const double end = document_.getEndTime();
  double t = document_.getTime() + wallSeconds * speed_;
  if (t > end) {
    if (looping_ && end > start) {
      t = start + std::fmod(t - start, end - start);
    } else {
      t = end;
      pause();
    }
  }
  document_.setTime(t);
}

void MotionPlayer::onTick() {
  const double elapsed = clock_.nsecsElapsed() * 1e-9;
  clock_.restart();
  advance(std::min(elapsed, kMaxTickSeconds));
}

}  // namespace kinesim
