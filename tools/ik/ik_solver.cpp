#include "tools/ik/ik_solver.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "tools/ik/ik_assembler.h"
#include "tools/ik/ik_report.h"

namespace kinesim {

namespace {

// The row nearest to t (ties to the later row), as OpenSim's
// getNearestRowIndexForTime. Times are increasing.
int findNearestRow(const std::vector<double>& times, double t) {
  const auto it = std::lower_bound(times.begin(), times.end(), t);
  if (it == times.begin()) return 0;
  if (it == times.end()) return static_cast<int>(times.size()) - 1;
  const int after = static_cast<int>(it - times.begin());
  return t - times[after - 1] < times[after] - t ? after - 1 : after;
}

// A frame far from the previous solution (the first one, from the model's
// initial pose) may need more iterations than a warm-started one.
constexpr int kMaxIterationsPerFrame = 500;

}  // namespace

InverseKinematicsSolver::InverseKinematicsSolver(const Model& model, MarkerData markers,
                                                 Table coordinates,
                                                 const std::vector<IKTask>& tasks,
                                                 double constraintWeight, std::string where)
    : model_(model),
      markers_(std::move(markers)),
      coordinates_(std::move(coordinates)),
      tasks_(tasks),
      constraintWeight_(constraintWeight),
      where_(where.empty() ? markers_.sourcePath : std::move(where)) {
  if (markers_.getNumFrames() == 0)
    throw Error(markers_.sourcePath + ": the marker file has no frames.");
  LeastSquaresOptions o;
  o.maxIterations = kMaxIterationsPerFrame;
  leastSquares_.setOptions(o);
  setTimeRange(-SimTK::Infinity, SimTK::Infinity);
  rebuild();
}

InverseKinematicsSolver::InverseKinematicsSolver(const Model& model, MarkerData markers,
                                                 Table coordinates,
                                                 const InverseKinematicsSettings& settings)
    : InverseKinematicsSolver(model, std::move(markers), std::move(coordinates), settings.tasks,
                              settings.constraintWeight,
                              settings.setupFile.empty() ? settings.name : settings.setupFile) {
  setTimeRange(settings.timeRange[0], settings.timeRange[1]);
  setAccuracy(settings.accuracy);
  setMethod(settings.solver);
}

InverseKinematicsSolver::~InverseKinematicsSolver() = default;

void InverseKinematicsSolver::rebuild() {
  const Table* coords = coordinates_.getNumColumns() > 0 ? &coordinates_ : nullptr;
  auto problem = std::make_unique<InverseKinematicsProblem>(
      buildInverseKinematicsProblem(model_, markers_, coords, tasks_, constraintWeight_, where_));
  objective_ = std::make_unique<InverseKinematicsObjective>(model_, *problem);
  problem_ = std::move(problem);
  observed_.assign(problem_->markers.size(), SimTK::Vec3(SimTK::NaN));
}

const InverseKinematicsProblem& InverseKinematicsSolver::getProblem() const { return *problem_; }

void InverseKinematicsSolver::setTasks(const std::vector<IKTask>& tasks) {
  std::vector<IKTask> previous = std::move(tasks_);
  tasks_ = tasks;
  try {
    rebuild();
  } catch (...) {
    tasks_ = std::move(previous);
    throw;
  }
}

void InverseKinematicsSolver::setTaskWeight(IKTaskType type, const std::string& name,
                                            double weight) {
  if (!std::isfinite(weight) || weight < 0)
    throw Error("the weight " + xml::formatNumber(weight) + " of the task '" + name +
                "' must be a finite number >= 0.");
  std::vector<IKTask> tasks = tasks_;
  auto it = std::find_if(tasks.begin(), tasks.end(),
                         [&](const IKTask& t) { return t.type == type && t.name == name; });
  if (it == tasks.end()) {
    IKTask t;
    t.type = type;
    t.name = name;
    tasks.push_back(t);
    it = tasks.end() - 1;
  }
  it->weight = weight;
  setTasks(tasks);
}

void InverseKinematicsSolver::setTaskApplied(IKTaskType type, const std::string& name, bool apply) {
  std::vector<IKTask> tasks = tasks_;
  for (IKTask& t : tasks)
    if (t.type == type && t.name == name) t.apply = apply;
  setTasks(tasks);
}

void InverseKinematicsSolver::setConstraintWeight(double weight) {
  if (std::isnan(weight) || weight < 0)
    throw Error("the constraint weight " + xml::formatNumber(weight) +
                " must be >= 0, or Infinity to hold the constraints exactly.");
  const double previous = constraintWeight_;
  constraintWeight_ = weight;
  try {
    rebuild();
  } catch (...) {
    constraintWeight_ = previous;
    throw;
  }
}

void InverseKinematicsSolver::setAccuracy(double accuracy) {
  if (!(accuracy > 0) || !std::isfinite(accuracy))
    throw Error(where_ + ": the accuracy " + xml::formatNumber(accuracy) +
                " must be a finite number > 0 (e.g. 1e-5).");
  accuracy_ = accuracy;
}

void InverseKinematicsSolver::setTimeRange(double start, double end) {
  const std::vector<double>& t = markers_.times;
  if (std::isnan(start) || std::isnan(end) || start > end)
    throw Error(where_ + ": the time range " + xml::formatNumber(start) + " " +
                xml::formatNumber(end) + " is not in order; give the start time first.");
  const double first = std::max(t.front(), start);
  const double last = std::min(t.back(), end);
  if (last < first)
    throw Error(where_ + ": the time range " + xml::formatNumber(start) + " " +
                xml::formatNumber(end) + " does not overlap the marker data (" +
                xml::formatNumber(t.front()) + " to " + xml::formatNumber(t.back()) + " s).");
  firstRow_ = findNearestRow(t, first);
  lastRow_ = findNearestRow(t, last);
}

void InverseKinematicsSolver::setFrame(int row, double prescribedTime) {
  const std::vector<Vec3d>& positions = markers_.positions[row];
  for (size_t k = 0; k < problem_->markers.size(); ++k) {
    const Vec3d& p = positions[problem_->markers[k].fileColumn];
    // Lab volumes are metres across: a marker a kilometre away is a damaged
    // value or wrong units, and fitting it would give a meaningless pose
    // with a finite-looking error.
    // Compared squared: no square root on this per-frame path.
    constexpr double kFarthestPlausibleMarker = 1000;  // m
    const double squared = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    if (squared > kFarthestPlausibleMarker * kFarthestPlausibleMarker) {
      const double distance = std::sqrt(squared);
      throw Error(markers_.sourcePath + ": frame " +
                  std::to_string(row < static_cast<int>(markers_.frameNumbers.size())
                                     ? markers_.frameNumbers[row]
                                     : row + 1) +
                  " (t = " + xml::formatNumber(markers_.times[row]) + "): marker '" +
                  problem_->markers[k].name + "' is " + xml::formatNumber(distance) +
                  " m from the origin; a value this large is damaged data or wrong Units. "
                  "Fix the value, or blank it to mark the marker missing in this frame.");
    }
    observed_[k] = SimTK::Vec3(p[0], p[1], p[2]);
  }
  objective_->setFrame(markers_.times[row], prescribedTime, observed_.data());
}

void InverseKinematicsSolver::warnIfUnobserved(int row) const {
  if (objective_->getNumObservedMarkers() == 0)
    log::warn(where_ + ": no marker in use is observed in frame " + std::to_string(row) +
              " (t = " + xml::formatNumber(markers_.times[row]) +
              "); only the coordinate tasks and constraints "
              "set its pose.");
}

IKSolution InverseKinematicsSolver::solve(const ProgressCallback& progress, bool logFrames) {
  if (method_ == IKSolverMethod::SimbodyAssembler) return solveWithAssembler(progress, logFrames);
  IKSolution solution;
  for (const IKMarkerGoal& g : problem_->markers) solution.markerNames.push_back(g.name);
  const int nc = model_.getNumCoordinates();
  const int nv = objective_->getNumVariables();

  // The model's initial pose (OpenSim's default state, couplers assembled).
  std::vector<double> q(nc), x(nv);
  const SimTK::State& s0 = model_.getDefaultState();
  for (int c = 0; c < nc; ++c) q[c] = s0.getQ()[model_.getCoordinateQIndex(c)];
  objective_->extractVariables(q.data(), x.data());

  // Simbody's Assembler takes the state's time when it starts, then only
  // non-negative times (its track() ignores t < 0); only prescribed
  // coordinates see this.
  double prescribedTime = markers_.times[firstRow_];
  const int n = getNumFrames();
  solution.frames.reserve(n);
  for (int row = firstRow_; row <= lastRow_; ++row) {
    const double t = markers_.times[row];
    if (t >= 0) prescribedTime = t;
    setFrame(row, prescribedTime);
    warnIfUnobserved(row);
    IKFrame f;
    solveCurrentFrame(row, x, f);
    if (logFrames) log::info(formatIKFrameLine(f, solution.markerNames));
    solution.frames.push_back(std::move(f));
    const int done = row - firstRow_ + 1;
    reportProgress(progress, static_cast<double>(done) / n,
                   "frame " + std::to_string(done) + " of " + std::to_string(n),
                   "InverseKinematicsTool");
  }
  return solution;
}

void InverseKinematicsSolver::solveCurrentFrame(int row, std::vector<double>& x, IKFrame& f) {
  const int nc = model_.getNumCoordinates();
  f.row = row;
  f.time = markers_.times[row];
  f.report = leastSquares_.solve(*objective_, x.data(), objective_->getLowerBounds().data(),
                                 objective_->getUpperBounds().data());
  f.objective = f.report.objective;
  f.coordinates.resize(nc);
  objective_->expandVariables(x.data(), f.coordinates.data());
  finishFrame(row, f);
}

IKSolution InverseKinematicsSolver::solveWithAssembler(const ProgressCallback& progress,
                                                       bool logFrames) {
  IKSolution solution;
  for (const IKMarkerGoal& g : problem_->markers) solution.markerNames.push_back(g.name);
  const int nc = model_.getNumCoordinates();
  // As OpenSim: the Assembler's state takes the first frame's time, the
  // first frame is assembled from the model's initial pose, then every
  // frame (the first again) is tracked from the previous solution.
  SimbodyAssemblerIK assembler(model_, *problem_, accuracy_, markers_.times[firstRow_]);
  double prescribedTime = markers_.times[firstRow_];
  const int n = getNumFrames();
  solution.frames.reserve(n);
  for (int row = firstRow_; row <= lastRow_; ++row) {
    const double t = markers_.times[row];
    if (t >= 0) prescribedTime = t;
    setFrame(row, prescribedTime);
    warnIfUnobserved(row);
    assembler.setGoals(t, observed_.data());
    const int evaluationsBefore = assembler.getNumGoalEvaluations();
    try {
      if (row == firstRow_) assembler.assemble();
      assembler.track(t);
    } catch (const Error& e) {
      throw Error(where_ + ": frame " + std::to_string(row) + " (t = " + xml::formatNumber(t) +
                  "): " + e.what());
    }
    IKFrame f;
    f.row = row;
    f.time = t;
    f.coordinates.resize(nc);
    assembler.getCoordinates(f.coordinates.data());
    f.objective = objective_->calcObjectiveAtCoordinates(f.coordinates.data());
    f.report.objective = f.objective;
    f.report.evaluations = assembler.getNumGoalEvaluations() - evaluationsBefore;
    f.report.converged = true;  // the Assembler throws when it fails
    finishFrame(row, f);
    if (logFrames) log::info(formatIKFrameLine(f, solution.markerNames));
    solution.frames.push_back(std::move(f));
    const int done = row - firstRow_ + 1;
    reportProgress(progress, static_cast<double>(done) / n,
                   "frame " + std::to_string(done) + " of " + std::to_string(n),
                   "InverseKinematicsTool");
  }
  return solution;
}

void InverseKinematicsSolver::finishFrame(int row, IKFrame& f) {
  const int nm = static_cast<int>(problem_->markers.size());
  f.row = row;
  f.time = markers_.times[row];
  f.markerLocations.resize(nm);
  squared_.resize(nm);
  objective_->calcMarkerErrors(f.coordinates.data(), squared_.data(), f.markerLocations.data());
  double worstSquared = 0;
  f.totalSquaredError = 0;
  f.worstMarker = -1;
  for (int k = 0; k < nm; ++k) {
    f.totalSquaredError += squared_[k];
    if (squared_[k] > worstSquared) {
      worstSquared = squared_[k];
      f.worstMarker = k;
    }
  }
  f.rmsError = nm > 0 ? std::sqrt(f.totalSquaredError / nm) : 0.0;
  f.maxError = std::sqrt(worstSquared);
}

double InverseKinematicsSolver::getPrescribedTime(int row) const {
  const double t = markers_.times.at(row);
  return t >= 0 ? t : markers_.times[firstRow_];
}

IKFrame InverseKinematicsSolver::solveFrame(int row, const std::vector<double>& start) {
  if (static_cast<int>(start.size()) != model_.getNumCoordinates())
    throw Error("solveFrame: the start pose has " + std::to_string(start.size()) +
                " values; the model has " + std::to_string(model_.getNumCoordinates()) +
                " coordinates.");
  setFrame(row, getPrescribedTime(row));
  std::vector<double> x(objective_->getNumVariables());
  objective_->extractVariables(start.data(), x.data());
  IKFrame f;
  solveCurrentFrame(row, x, f);
  return f;
}

double InverseKinematicsSolver::calcObjective(int row, const std::vector<double>& q) {
  setFrame(row, getPrescribedTime(row));
  return objective_->calcObjectiveAtCoordinates(q.data());
}

std::vector<double> InverseKinematicsSolver::calcConstraintErrors(int row,
                                                                  const std::vector<double>& q) {
  setFrame(row, getPrescribedTime(row));
  return objective_->calcConstraintErrors(q.data());
}

}  // namespace kinesim
