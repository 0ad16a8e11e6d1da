// Shared by the offscreen widget tests: one QApplication for the whole test
// program (made on first use, held in static storage), the files the tests
// open, and a main window with settings of its own.
#pragma once

#include <gtest/gtest.h>

#include <QApplication>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QString>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "app/common/file_chooser.h"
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

// Answers the application's file questions (app/common/file_chooser.h) in
// place of Qt's modal dialogs, as a person would: each question takes the
// next queued answer (paths; none = Cancel) and is recorded. A question with
// no answer queued is a test failure, answered with Cancel.
class FileAnswers {
 public:
  FileAnswers() {
    previous_ = setFileAnswerer([this](const FileRequest& r) {
      asked_.push_back(r);
      if (answers_.empty()) {
        ADD_FAILURE() << "unexpected file question: " << r.title.toStdString();
        return QStringList();
      }
      QStringList a = answers_.front();
      answers_.pop_front();
      return a;
    });
  }
  ~FileAnswers() { setFileAnswerer(previous_); }
  FileAnswers(const FileAnswers&) = delete;
  FileAnswers& operator=(const FileAnswers&) = delete;

  void choose(const QString& path) { answers_.push_back({path}); }
  void cancel() { answers_.push_back({}); }
  const std::vector<FileRequest>& getAsked() const { return asked_; }
  bool allAnswered() const { return answers_.empty(); }

 private:
  FileAnswerer previous_;
  std::deque<QStringList> answers_;
  std::vector<FileRequest> asked_;
};

// Every widget test runs with a FileAnswers, so a file question a test did
// not expect fails it instead of waiting on a dialog nobody answers.
class GuiTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { getApplication(); }
  FileAnswers files_;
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
