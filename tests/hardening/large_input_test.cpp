// A 1 GiB file that is not what a reader expects is refused at once, from
// its first bytes, with a clear message: no minutes of reading and no
// gigabyte in memory. The files are sparse (garbage at the start, a hole
// after it), so the test costs no disk space.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <random>

#include "core/error.h"
#include "core/geometry/mesh.h"
#include "core/io/storage.h"
#include "core/io/trc.h"
#include "core/io/xml.h"
#include "core/model/osim_reader.h"
#include "support/test_paths.h"

#if HAVE_KINESIM_TOOL_ID
#include "tools/id/external_loads.h"
#include "tools/id/id_settings.h"
#endif
#if HAVE_KINESIM_TOOL_IK
#include "tools/ik/ik_settings.h"
#endif

namespace kinesim {
namespace {

constexpr off_t kFileBytes = off_t{1} << 30;
// Refusing takes milliseconds; the bound leaves room for a loaded machine
// and the sanitizer build.
constexpr double kMaxSeconds = 2.0;

// `prefix` bytes of garbage (binary, or printable text without line breaks),
// then a hole up to 1 GiB.
std::string makeSparseFile(const std::string& name, size_t prefix, bool printable) {
  const std::string path = test::makeOutputDir("large_input_" + name) + "/" + name;
  std::mt19937 random(42);
  std::string bytes(prefix, '\0');
  for (char& c : bytes) c = static_cast<char>(printable ? 'a' + random() % 26 : random() % 256);
  const int fd = ::open(path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
  EXPECT_GE(fd, 0);
  EXPECT_EQ(::write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  EXPECT_EQ(::ftruncate(fd, kFileBytes), 0);
  ::close(fd);
  return path;
}

// Runs the reader; returns its error message and the seconds it took.
std::pair<std::string, double> timeRejection(const std::function<void()>& read) {
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  try {
    read();
  } catch (const Error& e) {
    message = e.what();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {message, s};
}

struct Case {
  const char* file;
  bool printable;  // text garbage (2 MiB without a line break) or random bytes
  std::function<void(const std::string&)> read;
  const char* expected;
};

void runCases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string path = makeSparseFile(c.file, c.printable ? (2 << 20) : 65536, c.printable);
    const auto [message, seconds] = timeRejection([&] { c.read(path); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_NE(message.find(c.file), std::string::npos) << message;
    EXPECT_LT(seconds, kMaxSeconds) << message;
    ::testing::Test::RecordProperty(
        std::string(c.file) + (c.printable ? "_text" : "_binary") + "_ms",
        static_cast<int>(seconds * 1000));
    std::printf("%-22s %-6s refused in %7.1f ms: %s\n", c.file, c.printable ? "text" : "binary",
                seconds * 1000, message.c_str());
  }
}

TEST(LargeInput, GarbageGigabyteFilesAreRefusedAtOnce) {
  const auto trc = [](const std::string& p) { readTrc(p); };
  const auto sto = [](const std::string& p) { readStorage(p); };
  const auto osim = [](const std::string& p) { readOsim(p); };
  const auto xml = [](const std::string& p) { xml::loadDocument(p); };
  const auto mesh = [](const std::string& p) { loadMesh(p); };
  runCases({
      {"garbage.trc", false, trc, "binary data"},
      {"garbage.trc", true, trc, "must start with PathFileType"},
      {"garbage.sto", false, sto, "binary data"},
      {"garbage.mot", true, sto, "holds no 'endheader'"},
      {"garbage.osim", false, osim, "binary data"},
      {"garbage.osim", true, osim, "must start with <"},
      {"garbage.xml", false, xml, "binary data"},
      {"garbage.xml", true, xml, "must start with <"},
      {"garbage.vtp", true, mesh, "must start with <"},
      {"garbage.stl", false, mesh, "neither an ascii STL"},
      {"garbage.obj", false, mesh, "binary data"},
  });
}

#if HAVE_KINESIM_TOOL_ID
TEST(LargeInput, ToolInputsAreRefusedAtOnce) {
  runCases({
      {"garbage_setup.xml", false, [](const std::string& p) { readInverseDynamicsSettings(p); },
       "binary data"},
      {"garbage_loads.xml", true, [](const std::string& p) { readExternalLoads(p); },
       "must start with <"},
  });
}
#endif

#if HAVE_KINESIM_TOOL_IK
TEST(LargeInput, IKSetupIsRefusedAtOnce) {
  runCases({
      {"garbage_ik.xml", false, [](const std::string& p) { readInverseKinematicsSettings(p); },
       "binary data"},
      {"garbage_ik.xml", true, [](const std::string& p) { readInverseKinematicsSettings(p); },
       "must start with <"},
  });
}
#endif

// Devices and pipes never end: reading one must be refused, not attempted.
TEST(LargeInput, DevicesAreRefused) {
  const auto [message, seconds] = timeRejection([] { readTrc("/dev/zero"); });
  EXPECT_NE(message.find("not a regular file"), std::string::npos) << message;
  EXPECT_LT(seconds, kMaxSeconds);
}

}  // namespace
}  // namespace kinesim
