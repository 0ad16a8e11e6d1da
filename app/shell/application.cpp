#include "app/shell/application.h"

#include <QApplication>
#include <QTimer>
#include <cstdio>

#include "app/shell/file_controller.h"
#include "app/shell/launch_options.h"
#include "app/shell/main_window.h"
#include "app/shell/screenshot_command.h"
#include "core/log.h"

namespace kinesim {

int runApplication(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Kinesim");
  QApplication::setApplicationName("Kinesim");

  LaunchOptions options;
  QString error;
  if (!parseLaunchOptions(QApplication::arguments(), options, &error)) {
    std::fprintf(stderr, "kinesim: %s\n", qPrintable(error));
    return 2;
  }
  if (options.showHelp) {
    std::fputs(qPrintable(options.helpText), stdout);
    return 0;
  }
  // A terminal that started Kinesim sees the log as kinesim-cmd prints it.
  log::ScopedSink console(log::makeStdoutSink());
  if (!options.screenshotPath.isEmpty()) return runScreenshotCommand(options);

  MainWindow window;
  window.show();
  // Open after the first paint, so the window appears at once.
  QTimer::singleShot(0, &window,
                     [&window, &options] { window.getFiles().openFiles(options.files); });
  return app.exec();
}

}  // namespace kinesim
