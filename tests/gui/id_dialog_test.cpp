// Tools > Inverse Dynamics...: the loaded motion is the default input, the
// cutoff defaults to 6 Hz, Compare cutoffs runs one per cutoff, bad entries
// are reported, and settings round-trip through Save and Load.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLineEdit>

#include "app/dialogs/id_dialog.h"
#include "app/document/model_document.h"
#include "core/io/storage.h"
#include "gui/tool_dialog_support.h"

namespace kinesim::test {
namespace {

class IDDialogTest : public GuiTest {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    window_ = makeWindow("id_dialog_" + name);
    outputDir_ = makeOutputDir("gui/id_dialog_out_" + name);
    ASSERT_TRUE(window_->getFiles().openModel(getLeg39ModelPath()));
    ASSERT_TRUE(window_->getFiles().openMotion(getLeg39MotionPath()));
    window_->getActions().inverseDynamics->trigger();
    dialog_ = window_->getInverseDynamicsDialog();
    ASSERT_NE(dialog_, nullptr);
    dialog_->getOutputFolderEdit()->setText(QString::fromStdString(outputDir_));
  }

  std::unique_ptr<MainWindow> window_;
  InverseDynamicsDialog* dialog_ = nullptr;
  std::string outputDir_;
};

TEST_F(IDDialogTest, StartsFromTheLoadedMotionWithA6HzFilter) {
  EXPECT_EQ(dialog_->getMotionFileEdit()->text(),
            QFileInfo(getLeg39MotionPath()).absoluteFilePath());
  EXPECT_TRUE(dialog_->getFilterBox()->isChecked());
  EXPECT_EQ(dialog_->getCutoffBox()->value(), 6.0);
  const Table motion = readStorage(getLeg39MotionPath().toStdString());
  EXPECT_NEAR(dialog_->getStartTimeBox()->value(), motion.getTime(0), 1e-6);
  EXPECT_NEAR(dialog_->getEndTimeBox()->value(), motion.getTime(motion.getNumRows() - 1), 1e-6);
  const InverseDynamicsSettings s = dialog_->getSettings();
  EXPECT_EQ(s.lowpassCutoffFrequency, 6.0);
  dialog_->getFilterBox()->setChecked(false);
  EXPECT_LT(dialog_->getSettings().lowpassCutoffFrequency, 0);
}

TEST_F(IDDialogTest, RunWritesTheForcesAndSaveLoadRoundTrips) {
  ASSERT_TRUE(clickRunAndWait(*dialog_));
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  ASSERT_EQ(dialog_->getResults().size(), 1u);
  const Table& forces = dialog_->getResults()[0].results.generalizedForces;
  EXPECT_TRUE(forces.hasColumn("knee_angle_r_moment"));
  const Table written = readStorage(dialog_->getResults()[0].outputPath.toStdString());
  EXPECT_EQ(written.getNumRows(), forces.getNumRows());

  const QString path = QString::fromStdString(outputDir_ + "/setup.xml");
  dialog_->getCutoffBox()->setValue(12);
  ASSERT_TRUE(dialog_->saveSettingsTo(path));
  EXPECT_EQ(readInverseDynamicsSettings(path.toStdString()), dialog_->getSettings());
  dialog_->getCutoffBox()->setValue(3);
  ASSERT_TRUE(dialog_->loadSettingsFrom(path));
  EXPECT_EQ(dialog_->getCutoffBox()->value(), 12.0);
}

TEST_F(IDDialogTest, CompareCutoffsRunsOncePerCutoff) {
  dialog_->getCompareBox()->setChecked(true);
  dialog_->getCompareCutoffsEdit()->setText("6, 12, none");
  ASSERT_TRUE(clickRunAndWait(*dialog_));
  ASSERT_EQ(dialog_->getLastOutcome(), ToolOutcome::Succeeded)
      << dialog_->getLastError().toStdString();
  const auto& results = dialog_->getResults();
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].cutoff, 6.0);
  EXPECT_EQ(results[1].cutoff, 12.0);
  EXPECT_LT(results[2].cutoff, 0);
  EXPECT_TRUE(results[2].outputPath.endsWith("_nofilter.sto"));
  // Different filters give different torques.
  const auto knee = [&](int i) {
    const Table& t = results[i].results.generalizedForces;
    return t.getValue(t.getNumRows() / 2, t.findColumnIndex("knee_angle_r_moment"));
  };
  EXPECT_NE(knee(0), knee(1));
  EXPECT_NE(knee(1), knee(2));

  dialog_->getCompareCutoffsEdit()->setText("6, fast");
  EXPECT_FALSE(dialog_->run());
  EXPECT_TRUE(dialog_->getLastError().contains("'fast'")) << dialog_->getLastError().toStdString();
}

TEST_F(IDDialogTest, NoMotionIsReported) {
  dialog_->getMotionFileEdit()->clear();
  EXPECT_FALSE(dialog_->run());
  EXPECT_TRUE(dialog_->getLastError().contains("no motion"))
      << dialog_->getLastError().toStdString();
}

}  // namespace
}  // namespace kinesim::test
