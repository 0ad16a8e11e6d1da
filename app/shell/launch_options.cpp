#include "app/shell/launch_options.h"

#include <QCommandLineParser>
#include <QObject>
#include <QRegularExpression>

#include "app/shell/file_kinds.h"

namespace kinesim {

bool parseLaunchOptions(const QStringList& arguments, LaunchOptions& out, QString* error) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QObject::tr("Kinesim: musculoskeletal modeling and simulation."));
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption screenshot(
      "screenshot", QObject::tr("Render the model to an image file and exit, without a window."),
      QObject::tr("out.png"));
  const QCommandLineOption size("size", QObject::tr("Size of the screenshot (default 1280x960)."),
                                QObject::tr("WxH"));
  parser.addOption(screenshot);
  parser.addOption(size);
  parser.addPositionalArgument(
      "files", QObject::tr("A model (.osim), a motion (.mot, .sto) and marker data (.trc)."),
      QObject::tr("[MODEL.osim] [MOTION.mot] [MARKERS.trc]"));

  const auto failWith = [error](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (!parser.parse(arguments)) return failWith(parser.errorText());
  out = LaunchOptions{};
  out.helpText = parser.helpText();
  out.showHelp = parser.isSet(help);
  for (const QString& f : parser.positionalArguments()) {
    if (!isOpenableFile(f))
      return failWith(
          QObject::tr("%1: Kinesim opens models (.osim), motions (.mot, .sto) and marker data "
                      "(.trc).")
              .arg(f));
    out.files << f;
  }
  out.screenshotPath = parser.value(screenshot);
  if (parser.isSet(size)) {
    const QRegularExpressionMatch m =
        QRegularExpression("^(\\d+)x(\\d+)$").match(parser.value(size));
    const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
    const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
      return failWith(QObject::tr("--size %1: give the size as WIDTHxHEIGHT in pixels, e.g. "
                                  "1280x960.")
                          .arg(parser.value(size)));
    out.screenshotSize = QSize(w, h);
  }
  if (!out.screenshotPath.isEmpty() && !out.showHelp) {
    bool hasModel = false;
    for (const QString& f : out.files) hasModel |= getFileKind(f) == FileKind::Model;
    if (!hasModel)
      return failWith(
          QObject::tr("--screenshot needs a model: kinesim --screenshot out.png "
                      "MODEL.osim"));
  }
  return true;
}

}  // namespace kinesim
