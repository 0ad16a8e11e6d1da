#include "core/cvode/ode_system.h"

#include "core/cvode/integrator.h"

namespace kinesim::cvode {

// Defined here, not inline, so the vtables and type information of these
// exported classes live in this library only.
OdeSystem::~OdeSystem() = default;

StepAction OdeSystem::handleStep(double, double*) { return StepAction::Continue; }

bool OdeSystem::providesJacobian() const { return false; }

bool OdeSystem::calcJacobian(double, const double*, const double*, double*) {
  throw CvodeError("OdeSystem::calcJacobian called but not implemented (providesJacobian())");
}

CvodeError::CvodeError(const std::string& message) : std::runtime_error(message) {}
CvodeError::~CvodeError() = default;

}  // namespace kinesim::cvode
