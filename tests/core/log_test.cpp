// Tests of the logging interface (core/log.cpp): levels, sink order and
// removal, the stdout format the command line uses, and thread safety.
#include "core/log.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "support/test_paths.h"

namespace kinesim {
namespace {

struct Recorded {
  LogLevel level;
  std::string message;
};

TEST(LogTest, LevelNames) {
  EXPECT_STREQ(getLogLevelName(LogLevel::Debug), "debug");
  EXPECT_STREQ(getLogLevelName(LogLevel::Info), "info");
  EXPECT_STREQ(getLogLevelName(LogLevel::Warn), "warn");
  EXPECT_STREQ(getLogLevelName(LogLevel::Error), "error");
}

TEST(LogTest, SinksGetMessagesAtOrAboveTheirLevel) {
  std::vector<Recorded> warnings, everything;
  const int a = log::addSink(
      [&](LogLevel l, const std::string& m) {
        warnings.push_back({l, m});
      },
      LogLevel::Warn);
  const int b = log::addSink(
      [&](LogLevel l, const std::string& m) {
        everything.push_back({l, m});
      },
      LogLevel::Debug);
  EXPECT_NE(a, b);
  log::debug("d");
  log::info("i");
  log::warn("w");
  log::error("e");
  log::write(LogLevel::Info, "written");
  log::removeSink(a);
  log::removeSink(b);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].level, LogLevel::Warn);
  EXPECT_EQ(warnings[0].message, "w");
  EXPECT_EQ(warnings[1].level, LogLevel::Error);
  ASSERT_EQ(everything.size(), 5u);
  EXPECT_EQ(everything[0].level, LogLevel::Debug);
  EXPECT_EQ(everything[4].message, "written");
}

TEST(LogTest, DefaultLevelIsInfo) {
  std::vector<std::string> got;
  const int id = log::addSink([&](LogLevel, const std::string& m) { got.push_back(m); });
  log::debug("hidden");
  log::info("shown");
  log::removeSink(id);
  EXPECT_EQ(got, std::vector<std::string>{"shown"});
}

TEST(LogTest, SinksRunInTheOrderAddedAndStopWhenRemoved) {
  std::vector<std::string> calls;
  const int first = log::addSink([&](LogLevel, const std::string& m) { calls.push_back("1" + m); });
  const int second =
      log::addSink([&](LogLevel, const std::string& m) { calls.push_back("2" + m); });
  log::info("a");
  log::removeSink(first);
  log::info("b");
  log::removeSink(second);
  log::info("c");
  log::removeSink(second);  // removing twice, or an unknown id, does nothing
  log::removeSink(-42);
  EXPECT_EQ(calls, (std::vector<std::string>{"1a", "2a", "2b"}));
}

TEST(LogTest, ScopedSinkUnsubscribesWhenDestroyed) {
  std::vector<std::string> got;
  {
    log::ScopedSink sink([&](LogLevel, const std::string& m) { got.push_back(m); }, LogLevel::Warn);
    log::info("too low");
    log::warn("inside");
  }
  log::warn("outside");
  EXPECT_EQ(got, std::vector<std::string>{"inside"});
}

TEST(LogTest, StdoutSinkPrintsOpenSimsFormat) {
  testing::internal::CaptureStdout();
  {
    log::ScopedSink sink(log::makeStdoutSink(), LogLevel::Debug);
    log::info("Loaded model leg39.");
    log::warn("Coordinate 'x' has no range.");
    log::debug("details");
  }
  log::info("not printed");
  EXPECT_EQ(testing::internal::GetCapturedStdout(),
            "[info] Loaded model leg39.\n[warn] Coordinate 'x' has no range.\n[debug] details\n");
}

TEST(LogTest, TestLogCaptureSeesMessages) {
  test::LogCapture capture;
  log::error("Something failed.");
  EXPECT_TRUE(capture.contains("[error] Something failed."));
  EXPECT_EQ(capture.getMessages().size(), 1u);
}

TEST(LogTest, ManyThreadsCanLogAtOnce) {
  // Sinks run under the log's lock, so a plain counter in a sink is safe.
  int count = 0;
  std::vector<std::string> order;
  log::ScopedSink sink([&](LogLevel, const std::string& m) {
    ++count;
    if (m == "t0 0") order.push_back(m);
  });
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&, t] {
      ++ready;
      while (ready < 8) std::this_thread::yield();
      for (int i = 0; i < 2000; ++i) log::info("t" + std::to_string(t) + " " + std::to_string(i));
    });
  // Meanwhile, sinks come and go on this thread.
  for (int i = 0; i < 200; ++i) {
    const int id = log::addSink([](LogLevel, const std::string&) {});
    log::removeSink(id);
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(count, 8 * 2000);
  EXPECT_EQ(order.size(), 1u);
}

}  // namespace
}  // namespace kinesim
