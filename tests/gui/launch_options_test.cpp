// The command line and the file kinds it accepts.
#include "app/shell/launch_options.h"
#include "app/shell/file_kinds.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {
namespace {

class LaunchOptionsTest : public GuiTest {};

TEST_F(LaunchOptionsTest, FileKindsBySuffix) {
  EXPECT_EQ(getFileKind("a/leg39.osim"), FileKind::Model);
  EXPECT_EQ(getFileKind("A.OSIM"), FileKind::Model);
  EXPECT_EQ(getFileKind("ik.mot"), FileKind::Motion);
  EXPECT_EQ(getFileKind("ik.sto"), FileKind::Motion);
  EXPECT_EQ(getFileKind("walk.trc"), FileKind::Markers);
  EXPECT_EQ(getFileKind("setup.xml"), FileKind::Unknown);
  EXPECT_EQ(sortForOpening({"m.trc", "x.png", "a.mot", "b.osim"}),
            QStringList({"b.osim", "a.mot", "m.trc"}));
}

TEST_F(LaunchOptionsTest, ModelAndMotion) {
  LaunchOptions o;
  QString error;
  ASSERT_TRUE(parseLaunchOptions({"kinesim", "leg39.osim", "ik.mot"}, o, &error))
      << error.toStdString();
  EXPECT_EQ(o.files, QStringList({"leg39.osim", "ik.mot"}));
  EXPECT_TRUE(o.screenshotPath.isEmpty());
  EXPECT_FALSE(o.showHelp);
}

TEST_F(LaunchOptionsTest, NoArguments) {
  LaunchOptions o;
  ASSERT_TRUE(parseLaunchOptions({"kinesim"}, o, nullptr));
  EXPECT_TRUE(o.files.isEmpty());
}

TEST_F(LaunchOptionsTest, Screenshot) {
  LaunchOptions o;
  QString error;
  ASSERT_TRUE(parseLaunchOptions({"kinesim", "--screenshot", "out.png", "leg39.osim"}, o, &error))
      << error.toStdString();
  EXPECT_EQ(o.screenshotPath, "out.png");
  EXPECT_EQ(o.files, QStringList({"leg39.osim"}));
  EXPECT_EQ(o.screenshotSize, QSize(1280, 960));
  ASSERT_TRUE(parseLaunchOptions(
      {"kinesim", "leg39.osim", "--screenshot", "o.png", "--size", "640x480"}, o, &error));
  EXPECT_EQ(o.screenshotSize, QSize(640, 480));
}

TEST_F(LaunchOptionsTest, Errors) {
  LaunchOptions o;
  QString error;
  EXPECT_FALSE(parseLaunchOptions({"kinesim", "--frobnicate"}, o, &error));
  EXPECT_TRUE(error.contains("frobnicate"));
  EXPECT_FALSE(parseLaunchOptions({"kinesim", "setup.xml"}, o, &error));
  EXPECT_TRUE(error.contains("setup.xml"));
  EXPECT_FALSE(parseLaunchOptions({"kinesim", "--screenshot", "out.png"}, o, &error));
  EXPECT_TRUE(error.contains("needs a model"));
  EXPECT_FALSE(parseLaunchOptions({"kinesim", "m.osim", "--screenshot", "o.png", "--size", "big"},
                                  o, &error));
  EXPECT_TRUE(error.contains("WIDTHxHEIGHT"));
}

TEST_F(LaunchOptionsTest, Help) {
  LaunchOptions o;
  ASSERT_TRUE(parseLaunchOptions({"kinesim", "--help"}, o, nullptr));
  EXPECT_TRUE(o.showHelp);
  EXPECT_TRUE(o.helpText.contains("--screenshot"));
}

}  // namespace
}  // namespace kinesim::test
