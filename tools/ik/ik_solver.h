// The inverse kinematics solver: holds the model, the loaded marker and
// coordinate data and the tasks, and solves every frame of the time range,
// the first from the model's initial pose and each later one warm-started
// from the previous (section 3.5 of the OpenSim reference).
//
// It is the fast re-solve entry point for the GUI: change task weights,
// enable or disable tasks, or change the constraint weight, then call solve()
// again; nothing is re-read from files (leg39's 28 frames take about a
// millisecond). Each solve starts again from the model's initial pose, so
// the result depends only on the settings, never on earlier solves.
//
// Each frame is solved by BoundedLeastSquares on InverseKinematicsObjective
// to rounding level (steps below 1e-11, or a predicted decrease below 1e-18
// of the objective), well past OpenSim's accuracy, so its objective is never
// above OpenSim's for the same frame. With setMethod(SimbodyAssembler) the
// frames are solved instead by Simbody's Assembler as OpenSim sets it up
// (SimbodyAssemblerIK, to `accuracy`), for reproducing OpenSim's answers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/model/model.h"
#include "tools/ik/ik_least_squares.h"
#include "tools/ik/ik_objective.h"
#include "tools/ik/ik_problem.h"
#include "tools/ik/ik_settings.h"
#include "tools/tool.h"

namespace kinesim {

// One solved frame.
struct IKFrame {
  int row = 0;  // 0-based row of the marker file (OpenSim's frame number)
  double time = 0;
  std::vector<double> coordinates;  // model order, rad or m
  // Unweighted marker errors of the markers in use (section 3.6): the total
  // of squared distances (0 for unobserved markers), RMS over all markers in
  // use, the largest distance and its marker (-1 if none was observed).
  double totalSquaredError = 0;
  double rmsError = 0;
  double maxError = 0;
  int worstMarker = -1;
  std::vector<SimTK::Vec3> markerLocations;  // in ground, markers in use
  double objective = 0;                      // J at the solution
  LeastSquaresReport report;
};

struct IKSolution {
  std::vector<std::string> markerNames;  // markers in use
  std::vector<IKFrame> frames;
};

class InverseKinematicsSolver {
 public:
  // The model must outlive the solver. `coordinates` is the coordinate file
  // for from_file tasks (an empty table if none). `where` (the setup file)
  // prefixes messages. Builds the problem: see buildInverseKinematicsProblem
  // for warnings and errors.
  InverseKinematicsSolver(const Model& model, MarkerData markers, Table coordinates,
                          const std::vector<IKTask>& tasks, double constraintWeight,
                          std::string where = "");
  // With the settings' tasks, constraint weight and time range.
  InverseKinematicsSolver(const Model& model, MarkerData markers, Table coordinates,
                          const InverseKinematicsSettings& settings);
  ~InverseKinematicsSolver();

  // Changing the tasks or the constraint weight rebuilds the problem (cheap;
  // no file is read). Throws as the constructor does.
  void setTasks(const std::vector<IKTask>& tasks);
  const std::vector<IKTask>& getTasks() const { return tasks_; }
  // Sets the weight of an existing task, or adds the task (applied). Throws
  // kinesim::Error for a weight that is negative or not finite.
  void setTaskWeight(IKTaskType type, const std::string& name, double weight);
  void setTaskApplied(IKTaskType type, const std::string& name, bool apply);
  void setConstraintWeight(double weight);
  double getConstraintWeight() const { return constraintWeight_; }
  // The method solve() uses (Fast by default), and the SimbodyAssembler
  // method's accuracy (OpenSim's; default 1e-5). setAccuracy throws
  // kinesim::Error unless accuracy is a finite number > 0.
  void setMethod(IKSolverMethod method) { method_ = method; }
  IKSolverMethod getMethod() const { return method_; }
  void setAccuracy(double accuracy);
  double getAccuracy() const { return accuracy_; }
  // OpenSim's rule: start = max(first marker time, range[0]), end = min(last,
  // range[1]), then the nearest rows (ties to the later row). Throws
  // kinesim::Error when the range ends before it starts or misses the data.
  void setTimeRange(double start, double end);

  // Rows of the marker file solved, first and last (inclusive).
  int getFirstRow() const { return firstRow_; }
  int getLastRow() const { return lastRow_; }
  int getNumFrames() const { return lastRow_ - firstRow_ + 1; }
  const InverseKinematicsProblem& getProblem() const;
  const MarkerData& getMarkerData() const { return markers_; }
  const Model& getModel() const { return model_; }

  // Solves every frame. progress is called after each frame (and may cancel:
  // solve then throws Cancelled). With logFrames, each frame's errors are
  // logged in OpenSim's form (formatIKFrameLine).
  IKSolution solve(const ProgressCallback& progress = {}, bool logFrames = false);

  // Solves one marker-file row starting from the pose `start` (model order,
  // rad or m) with the Fast method: for re-solving a single frame, or
  // polishing another solver's answer. Prescribed coordinates take the row's time (or the first
  // frame's, for negative times).
  IKFrame solveFrame(int row, const std::vector<double>& start);

  // OpenSim's objective J for a marker-file row at a full pose q (model
  // order), and the constraint errors there: for comparing solutions.
  double calcObjective(int row, const std::vector<double>& q);
  std::vector<double> calcConstraintErrors(int row, const std::vector<double>& q);

 private:
  void rebuild();
  // Sets the objective's frame for a marker-file row.
  void setFrame(int row, double prescribedTime);
  // Solves the frame set last from x (variables) and fills f.
  void solveCurrentFrame(int row, std::vector<double>& x, IKFrame& f);
  // Fills f's errors and marker locations from f.coordinates (frame set).
  void finishFrame(int row, IKFrame& f);
  IKSolution solveWithAssembler(const ProgressCallback& progress, bool logFrames);
  void warnIfUnobserved(int row) const;
  double getPrescribedTime(int row) const;

  const Model& model_;
  MarkerData markers_;
  Table coordinates_;
  std::vector<IKTask> tasks_;
  double constraintWeight_;
  IKSolverMethod method_ = IKSolverMethod::Fast;
  double accuracy_ = 1e-5;
  std::string where_;
  int firstRow_ = 0;
  int lastRow_ = -1;
  std::unique_ptr<InverseKinematicsProblem> problem_;
  std::unique_ptr<InverseKinematicsObjective> objective_;
  BoundedLeastSquares leastSquares_;
  std::vector<SimTK::Vec3> observed_;
  std::vector<double> squared_;
};

}  // namespace kinesim
