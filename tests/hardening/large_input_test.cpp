// A 1 GiB file that is not what a reader expects is refused at once, from
// its first bytes, with a clear message: no minutes of reading and no
// gigabyte in memory. The files are sparse (garbage at the start, a hole
// after it), so the test costs no disk space.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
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
#include "tools/external_loads.h"
#include "tools/id/id_settings.h"
#endif
#if HAVE_KINESIM_TOOL_IK
#include "tools/ik/ik_settings.h"
#endif

namespace kinesim {
namespace {

constexpr off_t kFileBytes = off_t{1} << 30;
// "At once" is shown by what the reader reads, not by wall-clock time: at
// most the first MiBs a reader looks at (the text garbage is 2 MiB), never
// the gigabyte. The time is printed for information.
constexpr long long kMaxBytesRead = 16LL << 20;

// Bytes this process has read so far (/proc/self/io's rchar: every read
// system call, whatever the file).
long long getBytesRead() {
  std::FILE* f = std::fopen("/proc/self/io", "r");
  if (!f) return -1;
  char line[128];
  long long value = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "rchar: %lld", &value) == 1) break;
  std::fclose(f);
  return value;
}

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

struct Rejection {
  std::string message;
  long long bytesRead = 0;
  double seconds = 0;
};

// Runs the reader; returns its error message, the bytes it read and the
// seconds it took.
Rejection runRejection(const std::function<void()>& read) {
  Rejection r;
  const long long before = getBytesRead();
  const auto start = std::chrono::steady_clock::now();
  try {
    read();
  } catch (const Error& e) {
    r.message = e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.bytesRead = getBytesRead() - before;
  return r;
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
    const Rejection r = runRejection([&] { c.read(path); });
    EXPECT_NE(r.message.find(c.expected), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(c.file), std::string::npos) << r.message;
    ASSERT_GE(r.bytesRead, 0) << "/proc/self/io is not readable";
    EXPECT_LT(r.bytesRead, kMaxBytesRead) << r.message;
    ::testing::Test::RecordProperty(
        std::string(c.file) + (c.printable ? "_text" : "_binary") + "_bytes_read",
        static_cast<int>(r.bytesRead));
    std::printf("%-22s %-6s refused after reading %8lld bytes (%.1f ms): %s\n", c.file,
                c.printable ? "text" : "binary", r.bytesRead, r.seconds * 1000, r.message.c_str());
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
  const Rejection r = runRejection([] { readTrc("/dev/zero"); });
  EXPECT_NE(r.message.find("not a regular file"), std::string::npos) << r.message;
  EXPECT_LT(r.bytesRead, 4096) << r.message;  // not one block of the device
}

}  // namespace
}  // namespace kinesim
