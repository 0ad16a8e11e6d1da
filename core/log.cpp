#include "core/log.h"

#include <cstdio>
#include <mutex>
#include <vector>

namespace kinesim {

const char* getLogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "debug";
    case LogLevel::Info:
      return "info";
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Error:
      return "error";
  }
  return "info";
}

namespace log {
namespace {

struct Entry {
  int id;
  LogLevel minimum;
  LogSink sink;
};

struct Registry {
  std::recursive_mutex mutex;
  std::vector<Entry> entries;
  int nextId = 1;
};

Registry& getRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

int addSink(LogSink sink, LogLevel minimum) {
  Registry& r = getRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  const int id = r.nextId++;
  r.entries.push_back({id, minimum, std::move(sink)});
  return id;
}

void removeSink(int id) {
  Registry& r = getRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  for (auto it = r.entries.begin(); it != r.entries.end(); ++it) {
    if (it->id == id) {
      r.entries.erase(it);
      return;
    }
  }
}

void write(LogLevel level, const std::string& message) {
  Registry& r = getRegistry();
  std::lock_guard<std::recursive_mutex> lock(r.mutex);
  for (const Entry& e : r.entries)
    if (level >= e.minimum) e.sink(level, message);
}

LogSink makeStdoutSink() {
  return [](LogLevel level, const std::string& message) {
    std::printf("[%s] %s\n", getLogLevelName(level), message.c_str());
    std::fflush(stdout);
  };
}

ScopedSink::ScopedSink(LogSink sink, LogLevel minimum) : id_(addSink(std::move(sink), minimum)) {}
ScopedSink::~ScopedSink() { removeSink(id_); }

}  // namespace log
}  // namespace kinesim
