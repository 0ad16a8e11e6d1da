// The excitation editor offscreen: node edits through its API, its table and
// the mouse change the ControlSet; saving then reading gives the same set;
// Simulate runs the forward tool on a worker while the event loop keeps
// running, and gives what the tool gives for the same controls.
#include "app/excitation/excitation_editor.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <algorithm>

#include "app/excitation/control_curve_editor.h"
#include "gui/gui_test_support.h"
#include "tools/forward/forward_dynamics.h"

namespace kinesim {
namespace {

const std::string kPsoasDir = "reference/leg39_fd_locked_psoas/";

QString psoasPath(const std::string& file) {
  return QString::fromStdString(test::getSharedPath(kPsoasDir + file));
}

class ExcitationEditorTest : public test::GuiTest {};

int findPsoas(const ExcitationEditor& e) {
  return e.getControlSet().findControl("psoas_r.excitation");
}

TEST_F(ExcitationEditorTest, ApiEditsChangeTheControlSet) {
  ExcitationEditor e;
  QString error;
  ASSERT_TRUE(e.openControlSet(psoasPath("leg39_controls_psoas.xml"), &error))
      << error.toStdString();
  const ControlSet original = readControlSet(psoasPath("leg39_controls_psoas.xml").toStdString());
  EXPECT_EQ(e.getControlSet(), original);
  EXPECT_EQ(e.getControlList()->count(), 9);
  const int psoas = findPsoas(e);
  ASSERT_GE(psoas, 0);
  e.selectControls({psoas});
  EXPECT_EQ(e.getCurrentControl(), psoas);
  EXPECT_EQ(e.getNodeTable()->rowCount(), 3);
  EXPECT_TRUE(e.findChild<QCheckBox*>("useStepsCheck")->isChecked());

  int changes = 0;
  QObject::connect(&e, &ExcitationEditor::controlSetChanged, [&] { ++changes; });
  ASSERT_TRUE(e.addNode(psoas, 0.2, 0.5));
  const auto& nodes = [&]() -> const std::vector<ControlLinearNode>& {
    return e.getControlSet().controls[psoas].xNodes;
  };
  ASSERT_EQ(nodes().size(), 4u);
  EXPECT_EQ(nodes()[2], (ControlLinearNode{0.2, 0.5}));
  EXPECT_EQ(e.getNodeTable()->rowCount(), 4);
  EXPECT_EQ(e.getNodeTable()->item(2, 1)->text(), "0.5");
  // Moving past a neighbour stops at its time: the nodes stay in order.
  ASSERT_TRUE(e.moveNode(psoas, 2, 0.01, 0.25));
  EXPECT_EQ(nodes()[2], (ControlLinearNode{0.06666667, 0.25}));
  ASSERT_TRUE(e.removeNode(psoas, 2));
  EXPECT_EQ(nodes(), original.controls[psoas].xNodes);
  EXPECT_FALSE(e.removeNode(psoas, 7));
  EXPECT_FALSE(e.addNode(99, 0, 0));
  ASSERT_TRUE(e.setUseSteps(psoas, false));
  EXPECT_FALSE(e.getControlSet().controls[psoas].useSteps);
  ASSERT_TRUE(e.setBounds(psoas, 0.02, 0.9));
  EXPECT_EQ(e.getControlSet().controls[psoas].defaultMin, 0.02);
  EXPECT_EQ(e.getControlSet().controls[psoas].defaultMax, 0.9);
  EXPECT_EQ(changes, 5);
  EXPECT_TRUE(e.isModified());

  // The table edits the current control's nodes.
  e.getNodeTable()->item(1, 1)->setText("0.75");
  EXPECT_EQ(nodes()[1].value, 0.75);
  e.getNodeTable()->item(1, 0)->setText("0.1");
  EXPECT_EQ(nodes()[1].t, 0.1);
  e.getNodeTable()->item(1, 0)->setText("abc");  // refused, the table shows the node again
  EXPECT_EQ(nodes()[1].t, 0.1);
  EXPECT_EQ(e.getNodeTable()->item(1, 0)->text(), "0.1");

  // A bad file leaves the set as it was.
  const ControlSet before = e.getControlSet();
  EXPECT_FALSE(e.openControlSet(psoasPath("leg39_FD_locked_psoas_Setup.xml"), &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_EQ(e.getControlSet(), before);
}

void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent ev(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(w, &ev);
}

TEST_F(ExcitationEditorTest, MouseEditsChangeTheControlSet) {
  ExcitationEditor e;
  e.openControlSet(psoasPath("leg39_controls_psoas.xml"));
  e.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&e));
  const int psoas = findPsoas(e);
  e.selectControls({psoas, e.getControlSet().findControl("rect_fem_r.excitation")});
  EXPECT_EQ(e.getSelectedControls().size(), 2u);
  ASSERT_EQ(e.getCurrentControl(), psoas);
  ControlCurveEditor* curve = e.getCurveEditor();
  ASSERT_GT(curve->width(), 100);
  auto nodes = [&]() { return e.getControlSet().controls[psoas].xNodes; };

  // Press on empty space: a node is added there; release.
  const QPointF add = curve->toPixel(0.25, 0.6);
  sendMouse(curve, QEvent::MouseButtonPress, add, Qt::LeftButton, Qt::LeftButton);
  sendMouse(curve, QEvent::MouseButtonRelease, add, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(nodes().size(), 4u);
  EXPECT_NEAR(nodes()[2].t, 0.25, 1e-9);
  EXPECT_NEAR(nodes()[2].value, 0.6, 1e-9);
  EXPECT_EQ(curve->getSelectedNode(), 2);

  // Drag that node to (0.3, 0.2): it follows the mouse.
  int finished = 0;
  QObject::connect(curve, &ControlCurveEditor::dragFinished, [&](int) { ++finished; });
  sendMouse(curve, QEvent::MouseButtonPress, curve->toPixel(0.25, 0.6), Qt::LeftButton,
            Qt::LeftButton);
  sendMouse(curve, QEvent::MouseMove, curve->toPixel(0.28, 0.4), Qt::NoButton, Qt::LeftButton);
  const QPointF to = curve->toPixel(0.3, 0.2);
  sendMouse(curve, QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
  sendMouse(curve, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(finished, 1);
  ASSERT_EQ(nodes().size(), 4u);
  EXPECT_NEAR(nodes()[2].t, 0.3, 1e-9);
  EXPECT_NEAR(nodes()[2].value, 0.2, 1e-9);
  // The table shows the moved node.
  EXPECT_NEAR(e.getNodeTable()->item(2, 0)->text().toDouble(), 0.3, 1e-9);

  // Right-click on it deletes it.
  sendMouse(curve, QEvent::MouseButtonPress, curve->toPixel(nodes()[2].t, nodes()[2].value),
            Qt::RightButton, Qt::RightButton);
  EXPECT_EQ(nodes().size(), 3u);
  // Select the middle node with a click, then Delete removes it.
  const ControlLinearNode middle = nodes()[1];
  sendMouse(curve, QEvent::MouseButtonPress, curve->toPixel(middle.t, middle.value), Qt::LeftButton,
            Qt::LeftButton);
  sendMouse(curve, QEvent::MouseButtonRelease, curve->toPixel(middle.t, middle.value),
            Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(curve->getSelectedNode(), 1);
  EXPECT_EQ(nodes().size(), 3u);  // a click without a move changes nothing
  EXPECT_EQ(nodes()[1], middle);
  QTest::keyClick(curve, Qt::Key_Delete);
  ASSERT_EQ(nodes().size(), 2u);
  EXPECT_EQ(nodes()[1].t, 0.41666667);
}

TEST_F(ExcitationEditorTest, SavedSetReadsBackTheSame) {
  const std::string dir = test::makeOutputDir("gui/excitation_save");
  ExcitationEditor e;
  e.newControlSet({"psoas_r", "tib_ant_r"}, -0.03333333, 0.41666667);
  ASSERT_EQ(e.getControlSet().controls.size(), 2u);
  EXPECT_EQ(e.getControlSet().controls[1].name, "tib_ant_r.excitation");
  EXPECT_EQ(e.getControlSet().controls[1].xNodes.size(), 2u);
  e.addNode(0, 0.1, 1.0 / 3.0);
  e.moveNode(1, 1, 0.41666667, 0.123456789012345678);
  e.setUseSteps(1, true);
  e.setBounds(0, 0.01, 0.95);
  const QString path = QString::fromStdString(dir + "/edited_controls.xml");
  QString error;
  ASSERT_TRUE(e.saveControlSet(path, &error)) << error.toStdString();
  EXPECT_FALSE(e.isModified());
  EXPECT_EQ(readControlSet(path.toStdString()), e.getControlSet());
  // And an opened file saved unchanged reads back equal to the original.
  ExcitationEditor f;
  ASSERT_TRUE(f.openControlSet(psoasPath("leg39_controls_psoas.xml"), &error));
  ASSERT_TRUE(f.saveControlSet(QString::fromStdString(dir + "/psoas.xml"), &error));
  EXPECT_EQ(readControlSet(dir + "/psoas.xml"),
            readControlSet(psoasPath("leg39_controls_psoas.xml").toStdString()));
  // Under a path that is a file, not a folder: refused with a message.
  error.clear();
  EXPECT_FALSE(f.saveControlSet(QString::fromStdString(dir + "/psoas.xml/x.xml"), &error));
  EXPECT_FALSE(error.isEmpty());
}

// Waits for the editor's run, counting event-loop turns meanwhile.
int waitForRun(ExcitationEditor& e, int runsBefore, int timeoutMs = 60000) {
  int ticks = 0;
  QTimer timer;
  QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
  timer.start(1);
  test::waitFor([&] { return e.getNumRunsCompleted() > runsBefore && !e.isSimulating(); },
                timeoutMs);
  return ticks;
}

// Simulate returns at once, the event loop keeps turning while the worker
// runs, and the result is exactly what the forward tool gives for the same
// setup and controls (the same numbers the command line writes).
TEST_F(ExcitationEditorTest, SimulateRunsOnAWorkerAndMatchesTheTool) {
  ExcitationEditor e;
  QString error;
  ASSERT_TRUE(e.loadForwardSetup(psoasPath("leg39_FD_locked_psoas_Setup.xml"), &error))
      << error.toStdString();
  // The setup's own controls were opened.
  ASSERT_EQ(e.getControlSet().controls.size(), 9u);
  int finished = 0;
  QObject::connect(&e, &ExcitationEditor::simulationFinished,
                   [&](const Table& states, const Table&) {
                     ++finished;
                     EXPECT_GT(states.getNumRows(), 100);
                   });
  ASSERT_TRUE(e.simulate());
  EXPECT_TRUE(e.isSimulating());  // returned before the run ended
  const int ticks = waitForRun(e, 0);
  ASSERT_EQ(e.getNumRunsCompleted(), 1) << e.getStatusText().toStdString();
  EXPECT_EQ(finished, 1);
  EXPECT_GT(ticks, 0);
  std::printf("first Simulate (model load + run): %.1f ms, %d event-loop ticks meanwhile\n",
              e.getLastLatencyMs(), ticks);

  const ForwardSettings settings =
      readForwardSettings(psoasPath("leg39_FD_locked_psoas_Setup.xml").toStdString());
  const ForwardResults tool = run(settings);
  const Table& mine = e.getLastResults().states;
  ASSERT_EQ(mine.getNumRows(), tool.states.getNumRows());
  ASSERT_EQ(mine.getLabels(), tool.states.getLabels());
  const int last = mine.getNumRows() - 1;
  for (int c = 0; c < mine.getNumColumns(); ++c)
    EXPECT_EQ(mine.getValue(last, c), tool.states.getValue(last, c)) << mine.getLabels()[c];
  const Table& deg = e.getLastResults().statesDegrees;
  const int hip = deg.findColumnIndex("/jointset/hip_r/hip_angle_r/value");
  ASSERT_GE(hip, 0);
  const std::vector<double> hipAngle = deg.getColumn(hip);
  const double peak = *std::max_element(hipAngle.begin(), hipAngle.end());
  std::printf("hip peak from the editor's run: %.2f deg (OpenSim 25.67)\n", peak);
  // OpenSim's figure, within the forward-dynamics tolerance (0.5 deg).
  EXPECT_NEAR(peak, 25.67, 0.5);
}

// The toolbar's Load Forward Setup... asks for a setup file (answered in
// place of the file dialog, see FileAnswers) and loads it; Cancel changes
// nothing.
TEST_F(ExcitationEditorTest, LoadForwardSetupFromTheToolbar) {
  ExcitationEditor e;
  e.show();
  auto* action = e.findChild<QAction*>("loadForwardSetupAction");
  ASSERT_NE(action, nullptr);
  const QString setup = psoasPath("leg39_FD_locked_psoas_Setup.xml");
  files_.choose(setup);
  action->trigger();
  ASSERT_EQ(files_.getAsked().size(), 1u);
  EXPECT_EQ(files_.getAsked()[0].kind, FileQuestion::OpenFile);
  EXPECT_EQ(files_.getAsked()[0].title, "Load Forward Setup");
  EXPECT_TRUE(files_.getAsked()[0].filter.contains("*.xml"));
  ASSERT_TRUE(e.hasForwardSettings()) << e.getStatusText().toStdString();
  EXPECT_EQ(e.getForwardSettings(), readForwardSettings(setup.toStdString()));
  EXPECT_EQ(e.getControlSet().controls.size(), 9u);  // the setup's own controls
  EXPECT_TRUE(e.getStatusText().contains("leg39_FD_locked_psoas_Setup.xml"))
      << e.getStatusText().toStdString();
  const QString statusBefore = e.getStatusText();
  files_.cancel();
  action->trigger();
  EXPECT_EQ(files_.getAsked().size(), 2u);
  EXPECT_EQ(e.getForwardSettings(), readForwardSettings(setup.toStdString()));
  EXPECT_EQ(e.getStatusText(), statusBefore);
}

// With "Update while editing", each edit re-simulates; the result follows
// the newest controls. Prints the time from edit to result.
TEST_F(ExcitationEditorTest, UpdateWhileEditingResimulatesEachEdit) {
  ExcitationEditor e;
  ASSERT_TRUE(e.loadForwardSetup(psoasPath("leg39_FD_locked_psoas_Setup.xml")));
  ASSERT_TRUE(e.simulate());  // loads the model once
  waitForRun(e, 0);
  ASSERT_EQ(e.getNumRunsCompleted(), 1);
  e.setUpdateWhileEditing(true);
  const int psoas = findPsoas(e);
  std::vector<double> latencies;
  double previousEnd = SimTK::NaN;
  for (int k = 0; k < 5; ++k) {
    const int runs = e.getNumRunsCompleted();
    // Raise the psoas plateau's end node: a longer push, a different swing.
    const ControlLinearNode n = e.getControlSet().controls[psoas].xNodes[1];
    ASSERT_TRUE(e.moveNode(psoas, 1, n.t + 0.01, 1.0));
    EXPECT_TRUE(e.isSimulating());
    waitForRun(e, runs);
    ASSERT_EQ(e.getNumRunsCompleted(), runs + 1) << e.getStatusText().toStdString();
    latencies.push_back(e.getLastLatencyMs());
    const Table& deg = e.getLastResults().statesDegrees;
    const double end = deg.getValue(deg.getNumRows() - 1,
                                    deg.findColumnIndex("/jointset/hip_r/hip_angle_r/value"));
    EXPECT_NE(end, previousEnd);
    previousEnd = end;
  }
  std::sort(latencies.begin(), latencies.end());
  std::printf("update while editing, edit to result: median %.1f ms, max %.1f ms (target 300)\n",
              latencies[latencies.size() / 2], latencies.back());

  // Three quick edits while one run goes: one result, for the last controls
  // (linear now, so the first node's value shapes every row).
  e.setUpdateWhileEditing(false);
  e.setUseSteps(psoas, false);
  e.setUpdateWhileEditing(true);
  const int runs = e.getNumRunsCompleted();
  for (double v : {0.2, 0.4, 0.6}) e.moveNode(psoas, 0, -0.03333333, v);
  waitForRun(e, runs);
  EXPECT_EQ(e.getNumRunsCompleted(), runs + 1);
  const Table& controls = e.getLastResults().controls;
  const Control& edited = e.getControlSet().controls[psoas];
  const int col = controls.findColumnIndex("psoas_r");
  for (int row = 0; row < controls.getNumRows(); ++row)
    EXPECT_EQ(controls.getValue(row, col), edited.calcValue(controls.getTime(row))) << row;
  EXPECT_EQ(controls.getValue(0, col), 0.6);
}

TEST_F(ExcitationEditorTest, CancelStopsARun) {
  ExcitationEditor e;
  ASSERT_TRUE(e.loadForwardSetup(psoasPath("leg39_FD_locked_psoas_Setup.xml")));
  ASSERT_TRUE(e.simulate());
  waitForRun(e, 0);  // the model is loaded; now cancel a run under way
  ASSERT_EQ(e.getNumRunsCompleted(), 1);
  ASSERT_TRUE(e.simulate());
  QElapsedTimer clock;
  clock.start();
  e.cancelSimulation();
  ASSERT_TRUE(test::waitFor([&] { return !e.isSimulating(); }, 60000));
  std::printf("cancel to stopped: %lld ms\n", static_cast<long long>(clock.elapsed()));
  EXPECT_EQ(e.getNumRunsCompleted(), 1);
  EXPECT_TRUE(e.getStatusText().contains("cancelled")) << e.getStatusText().toStdString();
  // No settings: Simulate says what is missing.
  ExcitationEditor f;
  EXPECT_FALSE(f.simulate());
  EXPECT_FALSE(f.getStatusText().isEmpty());
}

}  // namespace
}  // namespace kinesim
