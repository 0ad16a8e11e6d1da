// The command line: kinesim [MODEL.osim] [MOTION.mot|.sto] [MARKERS.trc]
// [--screenshot out.png [--size WxH]]. Parsed without side effects (no
// exit, no printing) so it can be tested.
#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

namespace kinesim {

struct LaunchOptions {
  QStringList files;       // in the order given; opened models first
  QString screenshotPath;  // render the model to this image and exit
  QSize screenshotSize{1280, 960};
  bool showHelp = false;
  QString helpText;
};

// `arguments` includes the program name first (QCoreApplication::arguments).
// Returns false with `error` set for unknown options, files Kinesim cannot
// open, a bad size, or --screenshot without a model.
bool parseLaunchOptions(const QStringList& arguments, LaunchOptions& out, QString* error);

}  // namespace kinesim
