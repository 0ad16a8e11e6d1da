// Tests of the file helpers (core/io/file_util.cpp): exact reads, atomic
// writes that never leave partial files, and relative-path resolution.
#include "core/io/file_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

#include "core/error.h"
#include "support/test_paths.h"

namespace kinesim {
namespace {

namespace fs = std::filesystem;

std::string getErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no kinesim::Error thrown";
  return "";
}

#define EXPECT_CONTAINS(text, needle) \
  EXPECT_NE(std::string(text).find(needle), std::string::npos) << "in: " << (text)

std::vector<std::string> listFolder(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FileUtilTest, ReadTextFileReturnsTheExactBytes) {
  const std::string dir = test::makeOutputDir("file_util_read");
  const std::string bytes = std::string("a\r\nb\0c\xff\n", 8) + std::string(100000, 'x');
  test::writeFile(dir + "/f.bin", bytes);
  EXPECT_EQ(readTextFile(dir + "/f.bin"), bytes);
  test::writeFile(dir + "/empty.txt", "");
  EXPECT_EQ(readTextFile(dir + "/empty.txt"), "");
}

TEST(FileUtilTest, ReadTextFileNamesMissingFilesAndFolders) {
  const std::string dir = test::makeOutputDir("file_util_read_errors");
  EXPECT_EQ(getErrorMessage([&] { readTextFile(dir + "/none.trc"); }),
            dir + "/none.trc: cannot open the file (missing or not readable).");
  EXPECT_EQ(getErrorMessage([&] { readTextFile(dir); }), dir + ": is a folder, not a file.");
}

TEST(FileUtilTest, WriteFileAtomicallyCreatesFoldersAndReplacesFiles) {
  const std::string dir = test::makeOutputDir("file_util_write");
  const std::string path = dir + "/sub/deeper/out.sto";
  writeFileAtomically(path, "first");
  EXPECT_EQ(test::readFile(path), "first");
  const std::string binary("x\0y\r\n", 5);
  writeFileAtomically(path, binary);
  EXPECT_EQ(test::readFile(path), binary);
  writeFileAtomically(path, "");
  EXPECT_EQ(test::readFile(path), "");
  EXPECT_EQ(listFolder(dir + "/sub/deeper"), std::vector<std::string>{"out.sto"});
}

TEST(FileUtilTest, FailedWriteLeavesNoTemporaryFileAndTheTargetUntouched) {
  const std::string dir = test::makeOutputDir("file_util_write_fail");
  // The target is a folder (with a file in it): the rename must fail.
  fs::create_directories(dir + "/target");
  test::writeFile(dir + "/target/keep.txt", "keep");
  const std::string msg = getErrorMessage([&] { writeFileAtomically(dir + "/target", "data"); });
  EXPECT_CONTAINS(msg, dir + "/target: cannot replace the file");
  EXPECT_EQ(listFolder(dir), std::vector<std::string>{"target"});
  EXPECT_EQ(test::readFile(dir + "/target/keep.txt"), "keep");
  // The folder cannot be created because a file has its name.
  test::writeFile(dir + "/plain", "x");
  EXPECT_CONTAINS(getErrorMessage([&] { writeFileAtomically(dir + "/plain/out.sto", "d"); }),
                  "cannot create the folder");
}

TEST(FileUtilTest, ConcurrentWritersNeverProduceAMixedFile) {
  // Tools run on worker threads; whichever write lands last, the file is one
  // complete content, never an interleaving, and no temporary file remains.
  const std::string dir = test::makeOutputDir("file_util_concurrent");
  const std::string path = dir + "/shared.sto";
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&, i] {
      const std::string content(200000, static_cast<char>('a' + i));
      for (int k = 0; k < 5; ++k) writeFileAtomically(path, content);
    });
  for (auto& t : threads) t.join();
  const std::string result = test::readFile(path);
  ASSERT_EQ(result.size(), 200000u);
  EXPECT_EQ(result, std::string(200000, result[0]));
  EXPECT_EQ(listFolder(dir), std::vector<std::string>{"shared.sto"});
}

TEST(FileUtilTest, ResolveRelativeTo) {
  EXPECT_EQ(resolveRelativeTo("/data/setup/ik.xml", "leg.osim"), "/data/setup/leg.osim");
  EXPECT_EQ(resolveRelativeTo("/data/setup/ik.xml", "../models/leg.osim"), "/data/models/leg.osim");
  EXPECT_EQ(resolveRelativeTo("/data/setup/ik.xml", "./out/./a.sto"), "/data/setup/out/a.sto");
  EXPECT_EQ(resolveRelativeTo("rel/ik.xml", "leg.osim"), "rel/leg.osim");
  EXPECT_EQ(resolveRelativeTo("ik.xml", "leg.osim"), "leg.osim");  // no folder to add
  EXPECT_EQ(resolveRelativeTo("/data/setup/ik.xml", "/abs/leg.osim"), "/abs/leg.osim");
  EXPECT_EQ(resolveRelativeTo("/data/setup/ik.xml", ""), "");
  EXPECT_EQ(resolveRelativeTo("", "leg.osim"), "leg.osim");
}

}  // namespace
}  // namespace kinesim
