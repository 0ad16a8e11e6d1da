// kinesim --screenshot out.png MODEL.osim [MOTION]: renders the model (posed
// at the motion's start, if one is given) into an image file without
// showing a window. Used for the README's picture.
#pragma once

#include "app/shell/launch_options.h"

namespace kinesim {

// Returns the process exit code (0 on success); errors go to the log.
int runScreenshotCommand(const LaunchOptions& options);

}  // namespace kinesim
