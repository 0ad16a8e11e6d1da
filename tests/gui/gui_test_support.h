// Shared by the offscreen widget tests: one QApplication for the whole test
// program (made on first use, held in static storage), the files the tests
// open, and a main window with settings of its own.
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QString>
#include <memory>
#include <string>

#include "app/panels/messages_panel.h"
#include "app/shell/file_controller.h"
#include "app/shell/main_window.h"
#include "support/test_paths.h"

namespace kinesim::test {

inline QApplication& getApplication() {
  static int argc = 1;
  static char name[] = "gui_tests";
  static char* argv[] = {name, nullptr};
  // Never destroyed: at exit it would outlive Qt's own globals (its input
  // devices) and crash in its destructor.
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

class GuiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { getApplication(); }
};

inline QString getLeg39ModelPath() {
  return QString::fromStdString(getSourcePath("models/leg39/leg39.osim"));
}
inline QString getLeg39MotionPath() {
  return QString::fromStdString(
      getSharedPath("reference/leg39_ik/opensim_results/leg39_swing_ik.sto"));
}
inline QString getLeg39MarkersPath() {
  return QString::fromStdString(getSourcePath("data/leg39/leg39_swing.trc"));
}

// A shown window (panels refresh only while visible) whose settings live in
// an .ini file in the test's own output folder, never the user's.
inline std::unique_ptr<MainWindow> makeWindow(const std::string& testName) {
  const std::string dir = makeOutputDir("gui/" + testName);
  auto w = std::make_unique<MainWindow>(QString::fromStdString(dir + "/settings.ini"));
  w->show();
  return w;
}

// Runs the event loop until `done` or the timeout; returns done().
template <class Predicate>
bool waitFor(Predicate done, int timeoutMs = 5000) {
  QElapsedTimer clock;
  clock.start();
  while (!done() && clock.elapsed() < timeoutMs)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  return done();
}

}  // namespace kinesim::test
