// Malformed leg39 setups through the command path: each fails with a message
// naming the file (and the line, for XML problems) and saying what is wrong,
// or, for tasks the model or data lack, runs with a warning.
//
// Unknown markers: a task naming a marker the model (or the file) lacks is a
// warning and the task is ignored, as the issue asks; it becomes an error
// only when no marker at all is left to fit.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/error.h"
#include "support/test_paths.h"
#include "tools/ik/ik_command.h"
#include "tools/ik/ik_test_support.h"

namespace kinesim {
namespace {

class Leg39IKErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::copyReferenceCase(
        "leg39_ik",
        "leg39_ik_errors_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    setup_ = test::readFile(dir_ + "/leg39_swing_IK_Setup.xml");
  }
  // Writes the tutorial setup with `from` replaced by `to`, runs it and
  // returns the error message ("" if it ran).
  std::string runEdited(const std::string& from, const std::string& to) {
    std::string text = setup_;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = dir_ + "/edited_Setup.xml";
    test::writeFile(path, text);
    try {
      runInverseKinematicsFromSetup(path);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  std::string dir_, setup_;
};

TEST_F(Leg39IKErrors, UnknownMarkerWarnsAndRuns) {
  test::LogCapture log;
  const std::string e =
      runEdited("<IKMarkerTask name=\"R.Heel\">", "<IKMarkerTask name=\"R.Heal\">");
  EXPECT_EQ(e, "");
  EXPECT_TRUE(
      log.contains("the IKMarkerTask 'R.Heal' names a marker the model does not have; "
                   "the task is ignored."))
      << log.getText();
  EXPECT_TRUE(log.contains("Frame 27"));
}

TEST_F(Leg39IKErrors, NoUsableMarkerFails) {
  std::string text = setup_;
  for (const char* name :
       {"R.Thigh.Upper", "R.Thigh.Front", "R.Thigh.Rear", "R.Shank.Upper", "R.Shank.Front",
        "R.Shank.Rear", "R.Heel", "R.Midfoot.Lat", "R.Toe.Tip"}) {
    const std::string from = std::string("name=\"") + name + "\"";
    text.replace(text.find(from), from.size(), std::string("name=\"X.") + name + "\"");
  }
  test::writeFile(dir_ + "/none_Setup.xml", text);
  try {
    runInverseKinematicsFromSetup(dir_ + "/none_Setup.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none_Setup.xml: no marker can be used"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(Leg39IKErrors, MissingFiles) {
  const std::string model = runEdited("<model_file>leg39.osim", "<model_file>leg40.osim");
  EXPECT_NE(model.find("edited_Setup.xml: the model_file 'leg40.osim'"), std::string::npos)
      << model;
  const std::string markers =
      runEdited("<marker_file>leg39_swing.trc", "<marker_file>missing/leg39_swing.trc");
  EXPECT_NE(markers.find("the marker_file 'missing/leg39_swing.trc'"), std::string::npos)
      << markers;
  EXPECT_NE(markers.find("does not exist"), std::string::npos) << markers;
  try {
    runInverseKinematicsFromSetup(dir_ + "/no_such_Setup.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_Setup.xml"), std::string::npos);
  }
}

TEST_F(Leg39IKErrors, BadTimeRanges) {
  const std::string one = runEdited("<time_range />", "<time_range>0.1</time_range>");
  EXPECT_NE(one.find("edited_Setup.xml:79"), std::string::npos) << one;
  EXPECT_NE(one.find("needs two numbers"), std::string::npos) << one;
  const std::string reversed = runEdited("<time_range />", "<time_range>0.3 0.1</time_range>");
  EXPECT_NE(reversed.find("not a time range"), std::string::npos) << reversed;
  const std::string outside = runEdited("<time_range />", "<time_range>2 3</time_range>");
  EXPECT_NE(outside.find("does not overlap the marker data (-0.033333333 to 0.416666667 s)"),
            std::string::npos)
      << outside;
  const std::string words = runEdited("<time_range />", "<time_range>start end</time_range>");
  EXPECT_NE(words.find("'start' is not a number"), std::string::npos) << words;
  // A range inside the data runs, on the nearest rows.
  EXPECT_EQ(runEdited("<time_range />", "<time_range>0.05 0.1</time_range>"), "");
}

TEST_F(Leg39IKErrors, BadWeights) {
  const std::string negative = runEdited("<weight>100</weight>", "<weight>-100</weight>");
  EXPECT_NE(negative.find("edited_Setup.xml:"), std::string::npos) << negative;
  EXPECT_NE(negative.find("<weight>"), std::string::npos) << negative;
  EXPECT_NE(negative.find("has the weight -100"), std::string::npos) << negative;
  const std::string word = runEdited("<weight>100</weight>", "<weight>a lot</weight>");
  EXPECT_NE(word.find("'a lot' is not a number"), std::string::npos) << word;
  const std::string nan = runEdited("<weight>100</weight>", "<weight>nan</weight>");
  EXPECT_NE(nan.find("has the weight NaN"), std::string::npos) << nan;
  const std::string constraint = runEdited("<constraint_weight>20", "<constraint_weight>-20");
  EXPECT_NE(constraint.find("<constraint_weight>"), std::string::npos) << constraint;
}

}  // namespace
}  // namespace kinesim
