#include "app/panels/motion_toolbar.h"

#include <QAction>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <algorithm>
#include <cmath>

#include "app/document/model_document.h"
#include "app/panels/motion_player.h"

namespace kinesim {

MotionToolbar::MotionToolbar(ModelDocument& document, MotionPlayer& player, QWidget* parent)
    : QToolBar(tr("Motion"), parent), document_(document), player_(player) {
  setObjectName("motionToolbar");
  QStyle* s = style();
  auto add = [this](const QIcon& icon, const QString& text, const char* name,
                    const QKeySequence& key) {
    QAction* a = addAction(icon, text);
    a->setObjectName(QLatin1String(name));
    a->setShortcut(key);
    a->setToolTip(QString("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText)));
    return a;
  };
  goToStart_ = add(s->standardIcon(QStyle::SP_MediaSkipBackward), tr("Go to Start"),
                   "actionGoToStart", QKeySequence(Qt::CTRL | Qt::Key_Home));
  stepBack_ = add(s->standardIcon(QStyle::SP_MediaSeekBackward), tr("Step Back"), "actionStepBack",
                  QKeySequence(Qt::CTRL | Qt::Key_Left));
  play_ = add(s->standardIcon(QStyle::SP_MediaPlay), tr("Play"), "actionPlay",
              QKeySequence(Qt::Key_Space));
  play_->setCheckable(true);
  stepForward_ = add(s->standardIcon(QStyle::SP_MediaSeekForward), tr("Step Forward"),
                     "actionStepForward", QKeySequence(Qt::CTRL | Qt::Key_Right));
  goToEnd_ = add(s->standardIcon(QStyle::SP_MediaSkipForward), tr("Go to End"), "actionGoToEnd",
                 QKeySequence(Qt::CTRL | Qt::Key_End));
  loop_ = add(s->standardIcon(QStyle::SP_BrowserReload), tr("Loop"), "actionLoop",
              QKeySequence(Qt::CTRL | Qt::Key_L));
  loop_->setCheckable(true);
  addSeparator();

  addWidget(new QLabel(tr(" Speed ")));
  speed_ = new QDoubleSpinBox;
  speed_->setObjectName("motionSpeed");
  speed_->setRange(0.01, 100);
  speed_->setDecimals(2);
  speed_->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  speed_->setSuffix(QStringLiteral("\u00d7"));
  speed_->setValue(player_.getSpeed());
  speed_->setToolTip(tr("Playback speed (1 is real time)"));
  addWidget(speed_);
  addSeparator();

  timeSlider_ = new QSlider(Qt::Horizontal);
  timeSlider_->setObjectName("motionTimeSlider");
  timeSlider_->setRange(0, kSliderSteps);
  timeSlider_->setMinimumWidth(200);
  addWidget(timeSlider_);
  timeBox_ = new QDoubleSpinBox;
  timeBox_->setObjectName("motionTimeBox");
  timeBox_->setDecimals(4);
  timeBox_->setSingleStep(0.01);
  timeBox_->setSuffix(" s");
  timeBox_->setKeyboardTracking(false);
  addWidget(timeBox_);
  motionName_ = new QLabel;
  motionName_->setObjectName("motionName");
  addWidget(motionName_);

  connect(goToStart_, &QAction::triggered, &player_, &MotionPlayer::goToStart);
  connect(stepBack_, &QAction::triggered, &player_, &MotionPlayer::stepBackward);
  connect(play_, &QAction::toggled, &player_, &MotionPlayer::setPlaying);
  connect(stepForward_, &QAction::triggered, &player_, &MotionPlayer::stepForward);
  connect(goToEnd_, &QAction::triggered, &player_, &MotionPlayer::goToEnd);
  connect(loop_, &QAction::toggled, &player_, &MotionPlayer::setLooping);
  connect(speed_, qOverload<double>(&QDoubleSpinBox::valueChanged), &player_,
          &MotionPlayer::setSpeed);
  connect(timeSlider_, &QSlider::valueChanged, this,
          [this](int position) { document_.setTime(fromSliderPosition(position)); });
  connect(timeBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), &document_,
          &ModelDocument::setTime);
  connect(&player_, &MotionPlayer::playingChanged, this, &MotionToolbar::showPlaying);
  connect(&document_, &ModelDocument::motionChanged, this, &MotionToolbar::onMotionChanged);
  connect(&document_, &ModelDocument::timeChanged, this, &MotionToolbar::showTime);
  onMotionChanged();
}

double MotionToolbar::fromSliderPosition(int position) const {
  const double start = document_.getStartTime();
  return start + (document_.getEndTime() - start) * position / kSliderSteps;
}

void MotionToolbar::onMotionChanged() {
  const bool has = player_.hasFrames();
  for (QAction* a : {goToStart_, stepBack_, play_, stepForward_, goToEnd_}) a->setEnabled(has);
  timeSlider_->setEnabled(has);
  timeBox_->setEnabled(has);
  {
    const QSignalBlocker block(timeBox_);
    timeBox_->setRange(document_.getStartTime(), document_.getEndTime());
  }
  QStringList names;
  if (document_.hasMotion()) names << QFileInfo(document_.getMotionName()).fileName();
  if (document_.getMarkers())
    names << QFileInfo(QString::fromStdString(document_.getMarkers()->sourcePath)).fileName();
  motionName_->setText(names.isEmpty() ? QString() : "  " + names.join(" + "));
  showTime(document_.getTime());
}

void MotionToolbar::showTime(double t) {
  const double start = document_.getStartTime();
  const double span = document_.getEndTime() - start;
  const int position =
      span > 0
          ? static_cast<int>(std::lround(std::clamp((t - start) / span, 0.0, 1.0) * kSliderSteps))
          : 0;
  const QSignalBlocker blockSlider(timeSlider_);
  const QSignalBlocker blockBox(timeBox_);
  timeSlider_->setValue(position);
  timeBox_->setValue(t);
}

void MotionToolbar::showPlaying(bool playing) {
  const QSignalBlocker block(play_);
  play_->setChecked(playing);
  play_->setText(playing ? tr("Pause") : tr("Play"));
  play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
}

}  // namespace kinesim
