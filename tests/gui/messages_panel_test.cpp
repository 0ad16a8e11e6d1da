// The Messages window shows the log with levels and times, takes messages
// from worker threads on the GUI thread, and clears, copies and saves.
#include <QClipboard>
#include <QGuiApplication>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QThread>
#include <thread>

#include "app/panels/messages_panel.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class MessagesPanelTest : public GuiTest {};

TEST_F(MessagesPanelTest, ShowsLevelAndTimestamp) {
  MessagesPanel panel;
  log::warn("mesh not found: femur.vtp");
  ASSERT_TRUE(waitFor([&] { return panel.getNumMessages() == 1; }));
  const QString line = panel.getText().trimmed();
  EXPECT_TRUE(QRegularExpression("^\\d\\d:\\d\\d:\\d\\d\\.\\d\\d\\d \\[warn\\] mesh not found: "
                                 "femur\\.vtp$")
                  .match(line)
                  .hasMatch())
      << line.toStdString();
  EXPECT_TRUE(panel.getTextView()->toPlainText().contains("[warn] mesh not found"));
  EXPECT_EQ(panel.getEntries().front().level, LogLevel::Warn);
}

TEST_F(MessagesPanelTest, ShowsInfoAndAboveByDefault) {
  MessagesPanel panel;
  log::debug("hidden");
  log::info("one");
  log::error("two");
  ASSERT_TRUE(waitFor([&] { return panel.getNumMessages() == 2; }));
  EXPECT_FALSE(panel.getText().contains("hidden"));
  EXPECT_TRUE(panel.getText().contains("[error] two"));
}

TEST_F(MessagesPanelTest, MessagesFromWorkerThreadsArriveOnTheGuiThread) {
  MessagesPanel panel;
  std::vector<QThread*> appendedOn;
  QObject::connect(&panel, &MessagesPanel::messagesAppended,
                   [&](int) { appendedOn.push_back(QThread::currentThread()); });
  constexpr int kThreads = 4;
  constexpr int kEach = 250;
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t)
    workers.emplace_back([t] {
      for (int i = 0; i < kEach; ++i)
        log::info("worker " + std::to_string(t) + " message " + std::to_string(i));
    });
  for (std::thread& w : workers) w.join();
  // Nothing is shown until the GUI thread runs its event loop.
  EXPECT_EQ(panel.getNumMessages(), 0);
  ASSERT_TRUE(waitFor([&] { return panel.getNumMessages() == kThreads * kEach; }));
  ASSERT_FALSE(appendedOn.empty());
  for (QThread* t : appendedOn) EXPECT_EQ(t, panel.thread());
  // Each thread's messages keep their order.
  const QString text = panel.getText();
  for (int t = 0; t < kThreads; ++t) {
    const QString worker = QString("worker %1 message ").arg(t);
    EXPECT_LT(text.indexOf(worker + "10\n"), text.indexOf(worker + "11\n"));
  }
}

TEST_F(MessagesPanelTest, ClearCopyAndSave) {
  MessagesPanel panel;
  log::info("first line");
  log::error("second line");
  ASSERT_TRUE(waitFor([&] { return panel.getNumMessages() == 2; }));

  panel.copyToClipboard();
  EXPECT_EQ(QGuiApplication::clipboard()->text(), panel.getText());
  EXPECT_TRUE(QGuiApplication::clipboard()->text().contains("[error] second line"));

  const std::string path = makeOutputDir("gui/messages_save") + "/messages.log";
  QString error;
  ASSERT_TRUE(panel.saveToFile(QString::fromStdString(path), &error)) << error.toStdString();
  EXPECT_EQ(QString::fromStdString(readFile(path)), panel.getText());

  panel.clear();
  EXPECT_EQ(panel.getNumMessages(), 0);
  EXPECT_TRUE(panel.getTextView()->toPlainText().isEmpty());
}

TEST_F(MessagesPanelTest, SaveWhereNoFileCanBeFails) {
  MessagesPanel panel;
  const std::string dir = makeOutputDir("gui/messages_save_fails");
  writeFile(dir + "/plain_file", "x");  // a file cannot hold files
  QString error;
  EXPECT_FALSE(panel.saveToFile(QString::fromStdString(dir + "/plain_file/messages.log"), &error));
  EXPECT_FALSE(error.isEmpty());
}

TEST_F(MessagesPanelTest, DestroyedPanelReceivesNothing) {
  {
    MessagesPanel panel;
    log::info("queued but never shown");
  }  // destroyed with a flush pending
  log::info("after");
  QCoreApplication::processEvents();  // must not touch the dead panel
  SUCCEED();
}

TEST_F(MessagesPanelTest, WindowShowsWhatCoreLogsWhenAModelOpens) {
  auto w = makeWindow("messages_model");
  ASSERT_TRUE(w->getFiles().openModel(getLeg39ModelPath()));
  ASSERT_TRUE(waitFor([&] { return w->getMessages()->getText().contains("Loaded model leg39"); }));
  // The toes_r inertia warning of the reader.
  EXPECT_TRUE(w->getMessages()->getText().contains("[warn]"));
  w->getActions().clearMessages->trigger();
  EXPECT_EQ(w->getMessages()->getNumMessages(), 0);
}

}  // namespace
}  // namespace kinesim::test
