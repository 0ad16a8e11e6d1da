// The program: parses the command line, then either renders a screenshot
// and exits, or opens the main window with the files given.
#pragma once

namespace kinesim {

int runApplication(int argc, char** argv);

}  // namespace kinesim
