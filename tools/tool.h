// What every tool shares: a progress/cancel callback and the cancellation
// error. A tool is a settings struct (read/written as OpenSim's setup XML) and
// a run(settings, progress) that returns result tables.
#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace kinesim {

// Called by a running tool with the fraction done (0..1) and a short status
// ("frame 7 of 28", "t = 0.12 s"). Return false to ask the tool to stop; it
// then throws Cancelled after keeping what the tool documents it keeps.
using ProgressCallback = std::function<bool(double fraction, const std::string& status)>;

class Cancelled : public Error {
 public:
  explicit Cancelled(const std::string& message) : Error(message) {}
};

// Calls progress (if any) and throws Cancelled when it asks to stop.
inline void reportProgress(const ProgressCallback& progress, double fraction,
                           const std::string& status, const std::string& toolName) {
  if (progress && !progress(fraction, status))
    throw Cancelled(toolName + " was cancelled (" + status + ").");
}

}  // namespace kinesim
