// A Simbody custom mobilizer for OpenSim's CustomJoint SpatialTransform:
// six functions of the joint's coordinates drive three rotations (applied
// body-fixed, in order) and three translations along axes of the parent
// frame F:
//   R_FM = Rot(a1, s1) Rot(a2, s2) Rot(a3, s3),  p_FM = s4 a4 + s5 a5 + s6 a6,
//   s_k = f_k(q...).
// It computes the same kinematics as Simbody's MobilizedBody::FunctionBased
// (what OpenSim uses), but caches the functions' derivatives per state and
// never allocates, which makes realizations several times faster.
#pragma once

#include <array>
#include <vector>

#include <Simbody.h>

#include "core/functions/function.h"

namespace kinesim {

struct SpatialTransformAxis {
  SimTK::UnitVec3 axis;         // in F
  FunctionPtr function;         // null: the constant 0
  std::vector<int> mobilities;  // the function's arguments, as mobilizer q indices
};

class SpatialTransformMobilizer : public SimTK::MobilizedBody::Custom::Implementation {
 public:
  SpatialTransformMobilizer(SimTK::SimbodyMatterSubsystem& matter, int numMobilities,
                            const std::array<SpatialTransformAxis, 6>& axes);

  Implementation* clone() const override { return new SpatialTransformMobilizer(*this); }

  // Must be called once the MobilizedBody exists, so the mobilizer can find
  // its q and u in a state.
  void setMobilizedBodyIndex(SimTK::MobilizedBodyIndex index) { mobod_ = index; }

  SimTK::Transform calcMobilizerTransformFromQ(const SimTK::State& s, int nq,
                                               const SimTK::Real* q) const override;
  SimTK::SpatialVec multiplyByHMatrix(const SimTK::State& s, int nu,
                                      const SimTK::Real* u) const override;
  void multiplyByHTranspose(const SimTK::State& s, const SimTK::SpatialVec& F, int nu,
                            SimTK::Real* f) const override;
  SimTK::SpatialVec multiplyByHDotMatrix(const SimTK::State& s, int nu,
                                         const SimTK::Real* u) const override;
  void multiplyByHDotTranspose(const SimTK::State& s, const SimTK::SpatialVec& F, int nu,
                               SimTK::Real* f) const override;
  void setQToFitTransform(const SimTK::State& s, const SimTK::Transform& X_FM, int nq,
                          SimTK::Real* q) const override;
  void setUToFitVelocity(const SimTK::State& s, const SimTK::SpatialVec& V_FM, int nu,
                         SimTK::Real* u) const override;
  void realizeTopology(SimTK::State& s) const override;

  // What the state cache holds for one configuration q.
  struct Kinematics {
    std::array<double, 6> q{};
    bool valid = false;
    std::array<double, 6> s{};                 // axis values
    std::array<std::array<double, 6>, 6> d{};  // d[k][j] = ds_k / dq_j
    std::array<SimTK::Vec3, 3> b;              // rotation axes carried by earlier rotations, in F
    std::array<SimTK::Vec3, 6> Hw, Hv;         // H columns (angular, linear), in F
    // Second derivatives, only when HDot is asked for: dd[k][j][i].
    bool secondValid = false;
    std::array<std::array<std::array<double, 6>, 6>, 6> dd{};
  };

 private:
  const Kinematics& getKinematics(const SimTK::State& s, bool withSecond) const;
  void calcKinematics(const double* q, Kinematics& k, bool withSecond) const;
  double evaluate(int k, const double* q, double* x) const;

  const SimTK::SimbodyMatterSubsystem* matter_;
  int n_;
  std::array<SpatialTransformAxis, 6> axes_;
  SimTK::MobilizedBodyIndex mobod_;
  mutable SimTK::CacheEntryIndex cacheIndex_;
};

}  // namespace kinesim
