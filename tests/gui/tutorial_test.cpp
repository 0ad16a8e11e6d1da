// The leg39 tutorial's practices done in the application as a person does
// them: open the model, Tools > (dialog), Load Settings, edit, Run, then read
// the answers from the result tables and the Messages window. Each test
// prints what it read and checks it equals what kinesim-cmd gives for the
// same settings (the dialog's Save Settings file, outputs sent elsewhere).
//
// Tolerances: the dialogs' numbers come from memory, the command line's from
// the .sto/.mot files it writes with 8 decimals, so they agree to 5e-9; the
// files both write must be identical; Messages lines must be the same text.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QTableWidget>
#include <cmath>
#include <cstdio>

#include "app/dialogs/fd_dialog.h"
#include "app/dialogs/id_dialog.h"
#include "app/dialogs/ik_dialog.h"
#include "app/document/model_document.h"
#include "app/excitation/excitation_editor.h"
#include "app/plotter/plotter_window.h"
#include "core/io/storage.h"
#include "gui/tool_dialog_support.h"

namespace kinesim::test {
namespace {

constexpr double kFileRounding = 5e-9;  // 8 decimals in the written files

std::string getTestName() {
  return ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// The most flexed row of the knee (its most negative angle: leg39's knee
// flexes to negative angles).
struct Peak {
  int row = -1;
  double time = 0;
  double knee = 0;
};
Peak findPeakKneeFlexion(const Table& motion) {
  const int c = motion.findColumnIndex("knee_angle_r");
  Peak p;
  for (int r = 0; r < motion.getNumRows(); ++r)
    if (p.row < 0 || motion.getValue(r, c) < p.knee)
      p = {r, motion.getTime(r), motion.getValue(r, c)};
  return p;
}

class TutorialTest : public GuiTest {
 protected:
  void openModel(const std::string& path) {
    window_ = makeWindow("tutorial_" + getTestName());
    dir_ = makeOutputDir("gui/tutorial_out_" + getTestName());
    ASSERT_TRUE(window_->getFiles().openModel(QString::fromStdString(path)));
  }

  // IK practice 1: Tools > Inverse Kinematics, load the setup, Run. Returns
  // the dialog with its results.
  InverseKinematicsDialog* runTutorialIK() {
    window_->getActions().inverseKinematics->trigger();
    InverseKinematicsDialog* ik = window_->getInverseKinematicsDialog();
    EXPECT_TRUE(ik->loadSettingsFrom(
        QString::fromStdString(getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"))));
    ik->getOutputFileEdit()->setText(QString::fromStdString(dir_ + "/leg39_swing_ik.mot"));
    EXPECT_TRUE(clickRunAndWait(*ik));
    EXPECT_EQ(ik->getLastOutcome(), ToolOutcome::Succeeded) << ik->getLastError().toStdString();
    return ik;
  }

  // Reads the peak knee flexion from the IK result table and the RMS error
  // of that frame from Messages, runs kinesim-cmd on the dialog's settings
  // and checks the two agree.
  void readAndCompareIK(InverseKinematicsDialog& ik, const char* what) {
    ASSERT_NE(ik.getResults(), nullptr);
    const Peak p = findPeakKneeFlexion(ik.getResults()->coordinates);
    const int frame = ik.getResults()->solution.frames[p.row].row;
    const QString prefix = QString("Frame %1 (t = ").arg(frame);
    waitFor([&] { return !findLastMessage(*window_->getMessages(), prefix).isEmpty(); });
    const QString line = findLastMessage(*window_->getMessages(), prefix);
    ASSERT_FALSE(line.isEmpty()) << prefix.toStdString();
    const double rms = readNumberAfter(line, "RMS");
    std::printf(
        "[ tutorial ] IK %s: peak knee flexion %.4f deg at t = %.4f s (frame %d); "
        "marker RMS there %.6g m\n",
        what, p.knee, p.time, frame, rms);

    // The same settings through kinesim-cmd, results elsewhere.
    InverseKinematicsSettings s = ik.getSettings();
    const std::string cliDir = makeOutputDir("gui/tutorial_out_" + getTestName() + "_cli_" + what);
    s.outputMotionFile = cliDir + "/ik.mot";
    s.resultsDirectory = cliDir;
    const std::string setup = cliDir + "/setup.xml";
    writeInverseKinematicsSettings(setup, s);
    const QString out = runCommandLineTool(QString::fromStdString(setup));
    const Table cli = readStorage(cliDir + "/ik.mot");
    const Peak q = findPeakKneeFlexion(cli);
    EXPECT_EQ(q.row, p.row);
    EXPECT_NEAR(q.time, p.time, kFileRounding);
    EXPECT_NEAR(q.knee, p.knee, kFileRounding);
    EXPECT_EQ(findOutputLine(out, prefix), line);  // the same frame line, RMS and all
    EXPECT_EQ(readFile(cliDir + "/ik.mot"), readFile(ik.getSettings().getOutputMotionPath()));
  }

  std::unique_ptr<MainWindow> window_;
  std::string dir_;
};

class tutorial_ik : public TutorialTest {};
class tutorial_id : public TutorialTest {};
class tutorial_fd : public TutorialTest {};

TEST_F(tutorial_ik, PeakKneeFlexionAndItsRmsError) {
  openModel(getSourcePath("models/leg39/leg39.osim"));
  InverseKinematicsDialog* ik = runTutorialIK();
  readAndCompareIK(*ik, "tutorial weights");
}

TEST_F(tutorial_ik, ChangedMarkerWeightsRerun) {
  openModel(getSourcePath("models/leg39/leg39.osim"));
  InverseKinematicsDialog* ik = runTutorialIK();
  const Peak before = findPeakKneeFlexion(ik->getResults()->coordinates);
  // The practice: trust the heel and the shank markers more.
  QTableWidget* tasks = ik->getTaskTable();
  for (const char* marker : {"R.Heel", "R.Shank.Upper", "R.Shank.Front", "R.Shank.Rear"}) {
    const int row = ik->findTaskRow(marker);
    ASSERT_GE(row, 0) << marker;
    tasks->item(row, InverseKinematicsDialog::WeightColumn)->setText("10");
  }
  ASSERT_TRUE(clickRunAndWait(*ik));
  ASSERT_EQ(ik->getLastOutcome(), ToolOutcome::Succeeded);
  const Peak after = findPeakKneeFlexion(ik->getResults()->coordinates);
  std::printf("[ tutorial ] IK weights 10: peak knee flexion moved %.4f deg\n",
              after.knee - before.knee);
  EXPECT_NE(after.knee, before.knee);
  readAndCompareIK(*ik, "weights 10");
}

TEST_F(tutorial_id, KneeTorqueAtPeakFlexionWith6And12HzAndNoFilter) {
  openModel(getSourcePath("models/leg39/leg39.osim"));
  InverseKinematicsDialog* ik = runTutorialIK();
  const Peak peak = findPeakKneeFlexion(ik->getResults()->coordinates);

  window_->getActions().inverseDynamics->trigger();
  InverseDynamicsDialog* id = window_->getInverseDynamicsDialog();
  ASSERT_NE(id, nullptr);
  // The motion the IK dialog loaded is the default input.
  EXPECT_EQ(id->getMotionFileEdit()->text().toStdString(), ik->getSettings().getOutputMotionPath());
  EXPECT_EQ(id->getCutoffBox()->value(), 6.0);
  // As in OpenSim's dialog, the muscles are left out by default.
  EXPECT_TRUE(id->getExcludeMusclesBox()->isChecked());
  id->getOutputFolderEdit()->setText(QString::fromStdString(dir_));

  std::vector<double> torques;  // 6 Hz, 12 Hz, no filter
  for (double cutoff : {6.0, 12.0, -1.0}) {
    id->getFilterBox()->setChecked(cutoff > 0);
    if (cutoff > 0) id->getCutoffBox()->setValue(cutoff);
    const std::string file = cutoff > 0 ? "id_" + std::to_string(int(cutoff)) + "Hz.sto"
                                        : std::string("id_nofilter.sto");
    id->getOutputFileEdit()->setText(QString::fromStdString(file));
    ASSERT_TRUE(clickRunAndWait(*id));
    ASSERT_EQ(id->getLastOutcome(), ToolOutcome::Succeeded) << id->getLastError().toStdString();
    ASSERT_EQ(id->getResults().size(), 1u);
    const Table& forces = id->getResults()[0].results.generalizedForces;
    const int row = forces.findNearestRow(peak.time);
    // The same frame (frames are 1/60 s apart; the motion file keeps times to 1e-6 s).
    ASSERT_NEAR(forces.getTime(row), peak.time, 1e-6);
    const double torque = forces.getValue(row, forces.findColumnIndex("knee_angle_r_moment"));
    std::printf("[ tutorial ] ID %s: knee moment at peak knee flexion (t = %.4f s) = %.6f N m\n",
                cutoff > 0 ? (std::to_string(int(cutoff)) + " Hz").c_str() : "no filter", peak.time,
                torque);
    // Filtered, the swing leg's knee needs a few N m at peak flexion
    // (OpenSim on its own IK: 3.59 and 6.63 N m); hundreds would mean the
    // muscles' forces were applied as well. Unfiltered, the frame-to-frame
    // noise of the IK solution dominates (OpenSim: -10.64 N m; ours differs,
    // see docs/tutorial.md), so only the filtered values are bounded.
    if (cutoff > 0) {
      EXPECT_LT(std::abs(torque), 25.0);
    }
    torques.push_back(torque);

    InverseDynamicsSettings s = id->getSettings();
    ASSERT_FALSE(s.forcesToExclude.empty());
    EXPECT_EQ(s.forcesToExclude[0], "Muscles");
    const std::string cliDir = makeOutputDir("gui/tutorial_out_id_cli_" + file);
    s.resultsDirectory = cliDir;
    writeInverseDynamicsSettings(cliDir + "/setup.xml", s);
    runCommandLineTool(QString::fromStdString(cliDir + "/setup.xml"));
    const Table cli = readStorage(s.getGenForceOutputPath());
    EXPECT_NEAR(cli.getValue(row, cli.findColumnIndex("knee_angle_r_moment")), torque,
                kFileRounding * std::max(1.0, std::abs(torque)));
    EXPECT_EQ(readFile(s.getGenForceOutputPath()), readFile(dir_ + "/" + file));
  }

  // Compare cutoffs: one Run, the three knee moments overlaid in the
  // plotter; at the peak frame each curve holds the value read above. The
  // figure of docs/tutorial.md.
  id->getCompareBox()->setChecked(true);
  id->getCompareCutoffsEdit()->setText("6, 12, none");
  id->getOutputFileEdit()->setText("id_compare.sto");
  ASSERT_TRUE(clickRunAndWait(*id));
  ASSERT_EQ(id->getLastOutcome(), ToolOutcome::Succeeded) << id->getLastError().toStdString();
  PlotterWindow* plotter = window_->getPlotter();
  ASSERT_NE(plotter, nullptr);
  ASSERT_EQ(plotter->getNumCurves(), 3);
  for (int i = 0; i < 3; ++i) {
    const PlotCurve& c = plotter->getCurves()[i];
    ASSERT_FALSE(c.x.empty());
    size_t row = 0;
    for (size_t k = 0; k < c.x.size(); ++k)
      if (std::abs(c.x[k] - peak.time) < std::abs(c.x[row] - peak.time)) row = k;
    std::printf("[ tutorial ] ID compare cutoffs: %s at t = %.4f s = %.6f N m\n", c.name.c_str(),
                c.x[row], c.y[row]);
    EXPECT_EQ(c.y[row], torques[i]) << c.name;
  }
  const QString png = QString::fromStdString(dir_ + "/tutorial_id_compare_cutoffs.png");
  QString exportError;
  EXPECT_TRUE(plotter->exportPng(png, &exportError)) << exportError.toStdString();
  std::printf("[ tutorial ] ID figure: %s\n", png.toStdString().c_str());
}

TEST_F(tutorial_fd, EndOfSwingAnglesWithoutExcitation) {
  openModel(getSourcePath("data/leg39/leg39_locked_pelvis.osim"));
  window_->getActions().forwardDynamics->trigger();
  ForwardDynamicsDialog* fd = window_->getForwardDynamicsDialog();
  ASSERT_NE(fd, nullptr);
  ASSERT_TRUE(fd->loadSettingsFrom(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml"))))
      << fd->getLastError().toStdString();
  EXPECT_TRUE(fd->getControlsFileEdit()->text().endsWith("leg39_swing_FD_controls_zero.xml"));
  fd->getOutputFolderEdit()->setText(QString::fromStdString(dir_));
  ASSERT_TRUE(clickRunAndWait(*fd, 300000));
  ASSERT_EQ(fd->getLastOutcome(), ToolOutcome::Succeeded) << fd->getLastError().toStdString();
  ASSERT_NE(fd->getResults(), nullptr);
  EXPECT_TRUE(window_->getDocument().hasMotion());  // it plays

  const Table& degrees = fd->getResults()->statesDegrees;
  const int last = degrees.getNumRows() - 1;
  ForwardSettings s = fd->getSettings();
  const std::string cliDir = makeOutputDir("gui/tutorial_out_fd_cli");
  s.resultsDirectory = cliDir;
  writeForwardSettings(cliDir + "/setup.xml", s);
  runCommandLineTool(QString::fromStdString(cliDir + "/setup.xml"));
  const Table cli = readStorage(s.getStatesDegreesOutputPath());
  ASSERT_EQ(cli.getNumRows(), degrees.getNumRows());
  for (const char* c : {"hip_angle_r", "knee_angle_r", "ankle_angle_r"}) {
    const std::string label = std::string("/jointset/") +
                              (c[0] == 'h'   ? "hip_r/"
                               : c[0] == 'k' ? "knee_r/"
                                             : "ankle_r/") +
                              c + "/value";
    const int col = degrees.findColumnIndex(label);
    ASSERT_GE(col, 0) << label;
    const double angle = degrees.getValue(last, col);
    std::printf("[ tutorial ] FD no excitation: %s at the end of swing (t = %.4f s) = %.4f deg\n",
                c, degrees.getTime(last), angle);
    // 16 decimals in this setup's files: the numbers agree to rounding.
    EXPECT_NEAR(cli.getValue(last, cli.findColumnIndex(label)), angle,
                1e-12 * std::max(1.0, std::abs(angle)));
  }
  EXPECT_EQ(readFile(s.getStatesDegreesOutputPath()),
            readFile(fd->getSettings().getStatesDegreesOutputPath()));
}

// The swing's hip, knee and ankle angles (degrees) of a forward result.
struct SwingAngles {
  double hipPeak = 0;  // the most flexed hip (flexion is positive)
  double hipPeakTime = 0;
  double hipEnd = 0, kneeEnd = 0, ankleEnd = 0;  // at the end of swing
  double endTime = 0;
};
SwingAngles readSwingAngles(const Table& degrees) {
  const int hip = degrees.findColumnIndex("/jointset/hip_r/hip_angle_r/value");
  const int knee = degrees.findColumnIndex("/jointset/knee_r/knee_angle_r/value");
  const int ankle = degrees.findColumnIndex("/jointset/ankle_r/ankle_angle_r/value");
  EXPECT_TRUE(hip >= 0 && knee >= 0 && ankle >= 0);
  SwingAngles a;
  if (hip < 0 || knee < 0 || ankle < 0 || degrees.getNumRows() == 0) return a;
  a.hipPeak = degrees.getValue(0, hip);
  a.hipPeakTime = degrees.getTime(0);
  for (int r = 0; r < degrees.getNumRows(); ++r)
    if (degrees.getValue(r, hip) > a.hipPeak) {
      a.hipPeak = degrees.getValue(r, hip);
      a.hipPeakTime = degrees.getTime(r);
    }
  const int last = degrees.getNumRows() - 1;
  a.endTime = degrees.getTime(last);
  a.hipEnd = degrees.getValue(last, hip);
  a.kneeEnd = degrees.getValue(last, knee);
  a.ankleEnd = degrees.getValue(last, ankle);
  return a;
}

void printSwing(const char* what, const SwingAngles& a) {
  std::printf(
      "[ tutorial ] FD %s: peak hip flexion %.4f deg at t = %.4f s; at the end of swing "
      "(t = %.4f s) hip %.4f, knee %.4f, ankle %.4f deg\n",
      what, a.hipPeak, a.hipPeakTime, a.endTime, a.hipEnd, a.kneeEnd, a.ankleEnd);
}

int findControl(const ExcitationEditor& editor, const std::string& name) {
  const std::vector<Control>& controls = editor.getControlSet().controls;
  for (size_t i = 0; i < controls.size(); ++i)
    if (controls[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no control " << name;
  return -1;
}

// Simulate, as the button does, and wait for the result.
SwingAngles simulateAndRead(ExcitationEditor& editor) {
  EXPECT_TRUE(editor.simulate()) << editor.getStatusText().toStdString();
  EXPECT_TRUE(waitFor([&] { return !editor.isSimulating(); }, 300000));
  EXPECT_TRUE(editor.hasResults()) << editor.getStatusText().toStdString();
  return readSwingAngles(editor.getLastResults().statesDegrees);
}

// The editor's controls saved, and kinesim-cmd run on the editor's setup
// with them: its states in degrees.
Table runCommandLineWithEditorsControls(ExcitationEditor& editor, const std::string& what) {
  const std::string cliDir = makeOutputDir("gui/tutorial_out_fd_editor_cli_" + what);
  const std::string controls = cliDir + "/controls.xml";
  QString error;
  EXPECT_TRUE(editor.saveControlSet(QString::fromStdString(controls), &error))
      << error.toStdString();
  ForwardSettings s = editor.getForwardSettings();
  s.modelFile = s.resolvePath(s.modelFile);
  s.statesFile = s.resolvePath(s.statesFile);
  s.controllers = {ControlSetControllerSettings{"ControlSetController", controls, true}};
  s.resultsDirectory = cliDir;
  s.setupPath = cliDir + "/setup.xml";
  writeForwardSettings(s.setupPath, s);
  runCommandLineTool(QString::fromStdString(s.setupPath));
  return readStorage(s.getStatesDegreesOutputPath());
}

// The command line's numbers equal the editor's: the setup writes 16
// decimals, so they agree to rounding.
void expectSameAsCommandLine(const SwingAngles& editor, const Table& cli) {
  const SwingAngles c = readSwingAngles(cli);
  const auto near = [](double a, double b) {
    EXPECT_NEAR(a, b, 1e-12 * std::max(1.0, std::abs(a)));
  };
  near(c.hipPeak, editor.hipPeak);
  near(c.hipPeakTime, editor.hipPeakTime);
  near(c.hipEnd, editor.hipEnd);
  near(c.kneeEnd, editor.kneeEnd);
  near(c.ankleEnd, editor.ankleEnd);
}

// OpenSim 4.6 on the same controls (/work/shared/reference): its last row.
// Within 0.25 deg, the bound the forward tool's own OpenSim comparisons use
// for a whole swing (step sizes differ between the two integrations).
void expectNearOpenSim(const SwingAngles& ours, const std::string& statesDegreesFile) {
  const std::string path = std::string(KINESIM_SHARED_DIR) + "/reference/" + statesDegreesFile;
  const SwingAngles o = readSwingAngles(readStorage(path));
  std::printf(
      "[ tutorial ]   OpenSim: peak hip %.4f deg; end hip %.4f, knee %.4f, ankle %.4f deg\n",
      o.hipPeak, o.hipEnd, o.kneeEnd, o.ankleEnd);
  EXPECT_NEAR(ours.hipPeak, o.hipPeak, 0.25);
  EXPECT_NEAR(ours.hipEnd, o.hipEnd, 0.25);
  EXPECT_NEAR(ours.kneeEnd, o.kneeEnd, 0.25);
  EXPECT_NEAR(ours.ankleEnd, o.ankleEnd, 0.25);
}

TEST_F(tutorial_fd, ExcitingMusclesChangesTheSwing) {
  openModel(getSourcePath("data/leg39/leg39_locked_pelvis.osim"));
  // Edit > Excitation Editor..., on the tutorial's forward setup (its
  // controls, all nine excitations zero, open with it).
  window_->getActions().excitationEditor->trigger();
  ExcitationEditor* editor = window_->getExcitationEditor();
  ASSERT_NE(editor, nullptr);
  QString error;
  ASSERT_TRUE(editor->loadForwardSetup(
      QString::fromStdString(getSourcePath("data/leg39/leg39_swing_FD_Setup.xml")), &error))
      << error.toStdString();
  ForwardSettings settings = editor->getForwardSettings();
  settings.resultsDirectory = dir_;
  editor->setForwardSettings(settings);
  ASSERT_EQ(editor->getControlSet().controls.size(), 9u);

  const SwingAngles none = simulateAndRead(*editor);
  printSwing("no excitation", none);
  // Kept for the tutorial's figure (the editor's result table is replaced by
  // every run).
  std::vector<std::pair<QString, Table>> runs;
  runs.emplace_back("no excitation", editor->getLastResults().statesDegrees);
  EXPECT_TRUE(window_->getDocument().hasMotion());  // the result plays

  // 1. A hip flexor early: psoas_r fully excited until t = 0.0667 s (steps:
  // the value holds up to its node, then drops to the next node's 0).
  const int psoas = findControl(*editor, "psoas_r.excitation");
  ASSERT_GE(psoas, 0);
  const double t0 = editor->getControlSet().controls[psoas].xNodes.front().t;
  const double t1 = editor->getControlSet().controls[psoas].xNodes.back().t;
  ASSERT_TRUE(editor->setUseSteps(psoas, true));
  ASSERT_TRUE(editor->moveNode(psoas, 0, t0, 1.0));
  ASSERT_TRUE(editor->addNode(psoas, 0.06666667, 1.0));
  ASSERT_EQ(editor->getControlSet().controls[psoas].xNodes.size(), 3u);
  const SwingAngles withPsoas = simulateAndRead(*editor);
  printSwing("psoas_r early", withPsoas);
  runs.emplace_back("psoas early", editor->getLastResults().statesDegrees);
  EXPECT_GT(withPsoas.hipPeak, none.hipPeak + 1.0);  // the hip flexes more
  expectSameAsCommandLine(withPsoas, runCommandLineWithEditorsControls(*editor, "psoas"));
  expectNearOpenSim(withPsoas,
                    "leg39_fd_locked_psoas/opensim_results/"
                    "leg39_FD_locked_psoas_states_degrees.mot");

  // 2. A knee flexor late (bifemsh_r from t = 0.25 s) and tibialis anterior
  // throughout (0.3): the knee no longer ends extended, the foot no longer
  // ends plantarflexed.
  const int bifemsh = findControl(*editor, "bifemsh_r.excitation");
  const int tibAnt = findControl(*editor, "tib_ant_r.excitation");
  ASSERT_GE(bifemsh, 0);
  ASSERT_GE(tibAnt, 0);
  ASSERT_TRUE(editor->setUseSteps(bifemsh, true));
  ASSERT_TRUE(editor->addNode(bifemsh, 0.25, 0.0));
  ASSERT_TRUE(editor->moveNode(bifemsh, 2, t1, 1.0));
  ASSERT_TRUE(editor->moveNode(tibAnt, 0, t0, 0.3));
  ASSERT_TRUE(editor->moveNode(tibAnt, 1, t1, 0.3));
  const SwingAngles three = simulateAndRead(*editor);
  printSwing("psoas_r early, bifemsh_r late, tib_ant_r 0.3", three);
  runs.emplace_back("three muscles", editor->getLastResults().statesDegrees);
  EXPECT_LT(three.kneeEnd, none.kneeEnd - 10.0);    // less knee extension at the end
  EXPECT_GT(three.ankleEnd, none.ankleEnd + 10.0);  // less plantarflexion
  expectSameAsCommandLine(three, runCommandLineWithEditorsControls(*editor, "three"));
  expectNearOpenSim(three,
                    "leg39_fd_locked_three/opensim_results/"
                    "leg39_FD_locked_three_states_degrees.mot");
  // And the viewer plays the last result.
  ASSERT_TRUE(window_->getDocument().hasMotion());
  EXPECT_EQ(window_->getDocument().getMotion()->getNumRows(),
            editor->getLastResults().statesDegrees.getNumRows());

  // The figure of docs/tutorial.md: the three runs' knee and ankle angles
  // in the plotter (Tools > Plot...), exported as PNG.
  window_->getActions().plot->trigger();
  PlotterWindow* plotter = window_->getPlotter();
  ASSERT_NE(plotter, nullptr);
  plotter->clearCurves();
  for (const auto& [name, table] : runs) {
    plotter->addTable(name, table);
    std::vector<PlotCurve> curves = makeTableCurves(
        table, kTimeColumn,
        {"/jointset/knee_r/knee_angle_r/value", "/jointset/ankle_r/ankle_angle_r/value"});
    ASSERT_EQ(curves.size(), 2u);
    curves[0].name = "knee, " + name.toStdString();
    curves[1].name = "ankle, " + name.toStdString();
    for (const PlotCurve& c : curves) plotter->addCurve(c);
  }
  EXPECT_EQ(plotter->getNumCurves(), 6);
  const QString png = QString::fromStdString(dir_ + "/tutorial_fd_knee_ankle.png");
  QString exportError;
  EXPECT_TRUE(plotter->exportPng(png, &exportError)) << exportError.toStdString();
  std::printf("[ tutorial ] FD figure: %s\n", png.toStdString().c_str());
}

}  // namespace
}  // namespace kinesim::test
