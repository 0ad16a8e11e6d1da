// Restores, in inverse dynamics, the effect of a body inertia that the
// Simbody build had to change.
//
// Debian's Simbody rejects a central inertia that breaks the triangle
// inequality (leg39's toes_r: 0 0 0.00090462), so core/model/model.cpp builds
// such a body with the nearest physical inertia instead. OpenSim's release
// build uses the file's numbers as they are. The difference matters for ID:
// a body's inertial moment about its mass center is I a + w x (I w), linear
// in I, so with dI = I_file - I_built (about the mass center) the file's
// inertia needs the extra moment
//     M = dI_G a + w x (dI_G w),   dI_G = R_GB dI R_BG,
// and, as a pure moment needs no point, exactly J_b^T M more generalized
// force. Subtracting M from the body's applied forces before Simbody's
// residual adds precisely that: the result is what the file's inertia
// gives, to rounding.
#pragma once

#include <string>
#include <vector>

#include <Simbody.h>

#include "core/model/model.h"

namespace kinesim {

class InertiaCorrection {
 public:
  // Finds bodies with mass whose file inertia is not a valid inertia, and
  // their difference from the inertia built.
  explicit InertiaCorrection(const Model& model);

  bool isEmpty() const { return bodies_.empty(); }
  std::vector<std::string> getBodyNames() const;

  // Subtracts the extra inertial moments from bodyForces, given the body
  // accelerations A_GB of the known udot (calcBodyAccelerationFromUDot). The
  // state must be realized to Velocity. Does not allocate.
  void apply(const SimTK::State& s, const SimTK::Vector_<SimTK::SpatialVec>& A_GB,
             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;

 private:
  struct Entry {
    std::string name;
    SimTK::MobilizedBodyIndex mobod;
    SimTK::Mat33 dI_B;  // file minus built, about the mass center, body axes
  };
  const Model& model_;
  std::vector<Entry> bodies_;
};

}  // namespace kinesim
