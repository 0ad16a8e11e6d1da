// One logging interface for the whole program. core/ and tools/ write to it;
// the command line prints it, the GUI's Messages window subscribes to it and
// tests capture it. Thread-safe: tools run on worker threads.
#pragma once

#include <functional>
#include <string>

namespace kinesim {

enum class LogLevel { Debug = 0, Info = 1, Warn = 2, Error = 3 };

const char* getLogLevelName(LogLevel level);  // "debug", "info", "warn", "error"

using LogSink = std::function<void(LogLevel, const std::string&)>;

namespace log {

// Adds a sink; returns an id for removeSink. Sinks are called under a lock,
// in the order they were added, for every message at or above their level.
int addSink(LogSink sink, LogLevel minimum = LogLevel::Info);
void removeSink(int id);

void write(LogLevel level, const std::string& message);
inline void debug(const std::string& m) { write(LogLevel::Debug, m); }
inline void info(const std::string& m) { write(LogLevel::Info, m); }
inline void warn(const std::string& m) { write(LogLevel::Warn, m); }
inline void error(const std::string& m) { write(LogLevel::Error, m); }

// A sink that prints "[level] message" lines to stdout (the CLI's format,
// which is OpenSim's).
LogSink makeStdoutSink();

// RAII subscription: adds a sink now and removes it when destroyed.
class ScopedSink {
 public:
  explicit ScopedSink(LogSink sink, LogLevel minimum = LogLevel::Info);
  ~ScopedSink();
  ScopedSink(const ScopedSink&) = delete;
  ScopedSink& operator=(const ScopedSink&) = delete;

 private:
  int id_;
};

}  // namespace log
}  // namespace kinesim
