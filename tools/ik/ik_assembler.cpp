#include "tools/ik/ik_assembler.h"

#include <string>

#include "core/error.h"

namespace kinesim {

SimbodyAssemblerIK::SimbodyAssemblerIK(const Model& model, const InverseKinematicsProblem& problem,
                                       double accuracy, double startTime)
    : model_(model), problem_(problem), assembler_(model.getSystem()) {
  const ModelDescription& m = model.getDescription();
  const int nc = static_cast<int>(m.coordinates.size());
  SimTK::State s = model.getDefaultState();
  s.setTime(startTime);

  assembler_.setAccuracy(accuracy);
  assembler_.setSystemConstraintsWeight(problem.constraintWeight);
  for (int c = 0; c < nc; ++c) {
    const CoordinateDescription& cd = m.coordinates[c];
    const SimTK::MobilizedBodyIndex mobod = model.getCoordinateMobilizedBodyIndex(c);
    const SimTK::MobilizerQIndex q = model.getCoordinateMobilizerQIndex(c);
    if (cd.clamped) assembler_.restrictQ(mobod, q, cd.rangeMin, cd.rangeMax);
    if (problem.lockedWithTask[c]) {
      // Held where it is; its own lock constraint would only duplicate that.
      assembler_.lockQ(mobod, q);
      const SimTK::ConstraintIndex lock = model.getLockConstraintIndex(c);
      if (lock.isValid()) model.getMatter().getConstraint(lock).disable(s);
    }
  }
  for (size_t j = 0; j < problem.coordinateGoals.size(); ++j) {
    const IKCoordinateGoal& g = problem.coordinateGoals[j];
    if (problem.lockedWithTask[g.coordinate] || !(g.weight > 0)) continue;
    auto* goal = new SimTK::QValue(model.getCoordinateMobilizedBodyIndex(g.coordinate),
                                   model.getCoordinateMobilizerQIndex(g.coordinate),
                                   g.reference->calcValue(startTime));
    assembler_.adoptAssemblyGoal(goal, g.weight);
    coordinateGoals_.push_back(goal);
    coordinateGoalIndex_.push_back(static_cast<int>(j));
  }
  markers_ = new SimTK::Markers();
  SimTK::Array_<SimTK::String> names;
  for (const IKMarkerGoal& g : problem.markers) {
    markers_->addMarker(g.name, model.getMobilizedBodyIndex(g.body), g.stationInBody, g.weight);
    names.push_back(g.name);
  }
  assembler_.adoptAssemblyGoal(markers_);
  markers_->defineObservationOrder(names);
  observations_.assign(static_cast<unsigned>(problem.markers.size()), SimTK::Vec3(SimTK::NaN));
  markers_->moveAllObservations(observations_);
  try {
    assembler_.initialize(s);
  } catch (const std::exception& e) {
    throw Error(m.sourcePath + ": Simbody's Assembler could not be set up for this model (" +
                e.what() + ").");
  }
}

SimbodyAssemblerIK::~SimbodyAssemblerIK() = default;

void SimbodyAssemblerIK::setGoals(double time, const SimTK::Vec3* observed) {
  for (size_t k = 0; k < observations_.size(); ++k)
    observations_[static_cast<unsigned>(k)] = observed[k];
  markers_->moveAllObservations(observations_);
  for (size_t i = 0; i < coordinateGoals_.size(); ++i)
    coordinateGoals_[i]->setValue(
        problem_.coordinateGoals[coordinateGoalIndex_[i]].reference->calcValue(time));
}

double SimbodyAssemblerIK::assemble() {
  try {
    return assembler_.assemble();
  } catch (const std::exception& e) {
    throw Error(std::string("Simbody's Assembler failed: ") + e.what());
  }
}

double SimbodyAssemblerIK::track(double time) {
  try {
    return assembler_.track(time);
  } catch (const std::exception& e) {
    throw Error(std::string("Simbody's Assembler failed: ") + e.what());
  }
}

void SimbodyAssemblerIK::getCoordinates(double* q) const {
  const SimTK::Vector& internal = assembler_.getInternalState().getQ();
  for (int c = 0; c < model_.getNumCoordinates(); ++c)
    q[c] = internal[model_.getCoordinateQIndex(c)];
}

int SimbodyAssemblerIK::getNumFreeQs() const { return assembler_.getNumFreeQs(); }

int SimbodyAssemblerIK::getNumGoalEvaluations() const { return assembler_.getNumGoalEvals(); }

}  // namespace kinesim
