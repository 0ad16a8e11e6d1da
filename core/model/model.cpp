#include "core/model/model.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/model/osim_reader.h"
#include "core/model/simbody_functions.h"
#include "core/model/spatial_transform_mobilizer.h"
#include "core/muscles/geometry_path.h"

namespace kinesim {

namespace {

std::string describeJoint(const ModelDescription& m, const JointDescription& j) {
  return formatLocation(m.sourcePath, j.xmlLine) + ": <" + getJointTypeName(j.type) + "> '" +
         j.name + "'";
}

// Mass properties about the body origin from OpenSim's inertia about the
// mass center (section 1.4).
SimTK::MassProperties calcMassProperties(const ModelDescription& m, const BodyDescription& b) {
  // Moments xx yy zz and products xy xz yz about the mass center.
  double d[3] = {b.inertia[0], b.inertia[1], b.inertia[2]};
  double p[3] = {b.inertia[3], b.inertia[4], b.inertia[5]};
  double mass = b.mass;
  if (mass <= SimTK::SignificantReal) {
    if (d[0] || d[1] || d[2] || p[0] || p[1] || p[2])
      log::warn(formatLocation(m.sourcePath, b.xmlLine) + ": <Body> '" + b.name +
                "' has no mass but a non-zero inertia; the inertia is set to zero, as OpenSim "
                "does.");
    d[0] = d[1] = d[2] = p[0] = p[1] = p[2] = 0;
    mass = 0;
  }
  // Simbody (built without NDEBUG on Debian) rejects a central inertia that
  // breaks the triangle inequality, e.g. leg39's toes_r (0, 0, 0.00090462).
  // OpenSim's release builds use such an inertia as given; here the smallest
  // change that makes it physical is made instead: the deficit is split
  // between the two smaller moments (products are clamped likewise), which
  // leaves the moment about the dominant axis, the one that matters for a
  // planar leg, untouched.
  auto inertiaOf = [&]() { return SimTK::SymMat33(d[0], p[0], d[1], p[1], p[2], d[2]); };
  if (!SimTK::Inertia::isValidInertiaMatrix(inertiaOf())) {
    const double before[3] = {d[0], d[1], d[2]};
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      const double deficit = d[i] - d[j] - d[k];
      if (deficit > 0) {
        d[j] += deficit / 2;
        d[k] += deficit / 2;
      }
    }
    // |2 I_jk| <= I_ii for the product opposite each moment (yz vs xx, ...).
    const int opposite[3] = {2, 1, 0};  // p index of yz, xz, xy
    for (int i = 0; i < 3; ++i) p[opposite[i]] = std::clamp(p[opposite[i]], -d[i] / 2, d[i] / 2);
    log::warn(formatLocation(m.sourcePath, b.xmlLine) + ": <Body> '" + b.name +
              "' has an inertia that breaks the triangle inequality (Ixx Iyy Izz = " +
              xml::formatNumber(before[0]) + " " + xml::formatNumber(before[1]) + " " +
              xml::formatNumber(before[2]) + "); using " + xml::formatNumber(d[0]) + " " +
              xml::formatNumber(d[1]) + " " + xml::formatNumber(d[2]) +
              ", the nearest physical inertia.");
  }
  const SimTK::Vec3& c = b.massCenter;
  const SimTK::Inertia I = SimTK::Inertia(inertiaOf()).shiftFromMassCenter(c, mass);
  return SimTK::MassProperties(mass, c, I);
}

}  // namespace

Model::Model(ModelDescription description, const ModelBuildOptions& options)
    : description_(std::move(description)), options_(options) {
  system_ = std::make_unique<SimTK::MultibodySystem>();
  matter_ = std::make_unique<SimTK::SimbodyMatterSubsystem>(*system_);
  forces_ = std::make_unique<SimTK::GeneralForceSubsystem>(*system_);
  tree_ = calcJointTree(description_);
  buildMobilizedBodies();
  buildConstraints();
  buildActuators();
  SimTK::Force::UniformGravity gravity(*forces_, *matter_, description_.gravity);
  gravityIndex_ = gravity.getForceIndex();
  try {
    system_->realizeTopology();
  } catch (const std::exception& e) {
    throw Error(description_.sourcePath + ": the model could not be built (" + e.what() + ").");
  }
  initializeDefaultState();
}

Model::~Model() = default;

void Model::buildMobilizedBodies() {
  const ModelDescription& m = description_;
  bodyMobod_.assign(m.bodies.size(), SimTK::MobilizedBodyIndex());
  bodyMobod_[0] = SimTK::GroundIndex;
  coordinates_.assign(m.coordinates.size(), CoordinateMap());

  for (const JointTreeEntry& entry : tree_) {
    const JointDescription& j = m.joints[entry.joint];
    const int inboard = entry.inboardBody, outboard = entry.outboardBody;
    // X_PF on the inboard body and X_BM on the outboard body; a reversed
    // joint swaps the frames and tells Simbody so, keeping the meaning of q.
    const FrameRef& inFrame = entry.reversed ? j.childFrame : j.parentFrame;
    const FrameRef& outFrame = entry.reversed ? j.parentFrame : j.childFrame;
    const SimTK::MobilizedBody::Direction dir =
        entry.reversed ? SimTK::MobilizedBody::Reverse : SimTK::MobilizedBody::Forward;
    SimTK::MobilizedBody& parent = matter_->updMobilizedBody(bodyMobod_[inboard]);
    const SimTK::Body::Rigid body(calcMassProperties(m, m.bodies[outboard]));
    const SimTK::Transform& X_PF = inFrame.X_BF;
    const SimTK::Transform& X_BM = outFrame.X_BF;
    SimTK::MobilizedBodyIndex index;
    try {
      switch (j.type) {
        case JointType::Weld:
          index = SimTK::MobilizedBody::Weld(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
          break;
        case JointType::Pin:
          index = SimTK::MobilizedBody::Pin(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Slider:
          index =
              SimTK::MobilizedBody::Slider(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Universal:
          index = SimTK::MobilizedBody::Universal(parent, X_PF, body, X_BM, dir)
                      .getMobilizedBodyIndex();
          break;
        case JointType::Gimbal:
          index =
              SimTK::MobilizedBody::Gimbal(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Ball:
          index = SimTK::MobilizedBody::Ball(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Free:
          index = SimTK::MobilizedBody::Free(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Planar:
          index =
              SimTK::MobilizedBody::Planar(parent, X_PF, body, X_BM, dir).getMobilizedBodyIndex();
          break;
        case JointType::Custom: {
          const int n = static_cast<int>(j.coordinates.size());
          if (n == 0) {
            index = SimTK::MobilizedBody::Weld(parent, X_PF, body, X_BM).getMobilizedBodyIndex();
            break;
          }
          if (!options_.useSimbodyFunctionBased) {
            std::array<SpatialTransformAxis, 6> axes;
            for (int a = 0; a < 6; ++a) {
              const TransformAxisDescription& ax = j.spatialTransform[a];
              axes[a].axis = SimTK::UnitVec3(ax.axis);
              axes[a].function = ax.function;
              for (int c : ax.coordinates)
                for (int k = 0; k < n; ++k)
                  if (j.coordinates[k] == c) axes[a].mobilities.push_back(k);
            }
            auto* impl = new SpatialTransformMobilizer(*matter_, n, axes);
            SimTK::MobilizedBody::Custom mb(parent, impl, X_PF, body, X_BM, dir);
            index = mb.getMobilizedBodyIndex();
            impl->setMobilizedBodyIndex(index);
            break;
          }
          std::vector<const SimTK::Function*> functions;
          std::vector<std::vector<int>> coordIndices;
          std::vector<SimTK::Vec3> axes;
          for (const TransformAxisDescription& ax : j.spatialTransform) {
            std::vector<int> idx;
            for (int c : ax.coordinates) {
              for (int k = 0; k < n; ++k)
                if (j.coordinates[k] == c) idx.push_back(k);
            }
            functions.push_back(makeAxisFunction(ax.function, static_cast<int>(idx.size())));
            coordIndices.push_back(idx);
            axes.push_back(ax.axis);
          }
          index = SimTK::MobilizedBody::FunctionBased(parent, X_PF, body, X_BM, n, functions,
                                                      coordIndices, axes, dir)
                      .getMobilizedBodyIndex();
          break;
        }
      }
    } catch (const std::exception& e) {
      throw Error(describeJoint(m, j) + ": Simbody cannot build this joint (" + e.what() + ").");
    }
    bodyMobod_[outboard] = index;
    for (size_t k = 0; k < j.coordinates.size(); ++k) {
      CoordinateMap& cm = coordinates_[j.coordinates[k]];
      cm.mobod = index;
      cm.mobilizerQ = SimTK::MobilizerQIndex(static_cast<int>(k));
      treeOrderCoordinates_.push_back(j.coordinates[k]);
    }
  }
}

void Model::buildConstraints() {
  const ModelDescription& m = description_;
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    const CoordinateDescription& cd = m.coordinates[c];
    CoordinateMap& cm = coordinates_[c];
    SimTK::MobilizedBody& mobod = matter_->updMobilizedBody(cm.mobod);
    // Every coordinate gets a lock so the GUI can lock and unlock any of
    // them; it is enabled only for locked ones.
    SimTK::Constraint::ConstantCoordinate lock(mobod, cm.mobilizerQ, cd.defaultValue);
    lock.setDisabledByDefault(!cd.locked);
    cm.lock = lock.getConstraintIndex();
    if (cd.prescribedFunction) {
      SimTK::Constraint::PrescribedMotion pm(*matter_, makeTimeFunction(cd.prescribedFunction),
                                             cm.mobod, cm.mobilizerQ);
      pm.setDisabledByDefault(!cd.prescribed);
      cm.prescribed = pm.getConstraintIndex();
    }
  }
  couplers_.assign(m.couplers.size(), SimTK::ConstraintIndex());
  for (size_t k = 0; k < m.couplers.size(); ++k) {
    const CouplerDescription& cp = m.couplers[k];
    if (!cp.enforced) continue;
    SimTK::Array_<SimTK::MobilizedBodyIndex> bodies;
    SimTK::Array_<SimTK::MobilizerQIndex> qs;
    for (int c : cp.independentCoordinates) {
      bodies.push_back(coordinates_[c].mobod);
      qs.push_back(coordinates_[c].mobilizerQ);
    }
    bodies.push_back(coordinates_[cp.dependentCoordinate].mobod);
    qs.push_back(coordinates_[cp.dependentCoordinate].mobilizerQ);
    SimTK::Constraint::CoordinateCoupler coupler(
        *matter_,
        makeCouplerFunction(cp.function, static_cast<int>(cp.independentCoordinates.size()),
                            cp.scaleFactor),
        bodies, qs);
    couplers_[k] = coupler.getConstraintIndex();
  }
}

void Model::buildActuators() {
  const ModelDescription& m = description_;
  muscleData_ = std::make_unique<MuscleSystemData>();
  muscleData_->model = this;
  muscleSlot_.assign(m.muscles.size(), -1);
  for (const ForceEntry& f : m.forceSet) {
    ActuatorInfo a;
    a.name = f.name;
    if (f.typeName == "Thelen2003Muscle") {
      a.kind = ActuatorKind::ThelenMuscle;
      a.descriptionIndex = m.findMuscle(f.name);
      a.muscleSlot = static_cast<int>(muscleData_->thelen.size());
      muscleData_->thelen.emplace_back(m.muscles[a.descriptionIndex]);
      muscleData_->muscleActuator.push_back(static_cast<int>(muscleData_->actuators.size()));
      muscleSlot_[a.descriptionIndex] = a.muscleSlot;
    } else if (f.typeName == "CoordinateActuator") {
      a.kind = ActuatorKind::CoordinateActuator;
      for (size_t i = 0; i < m.coordinateActuators.size(); ++i)
        if (m.coordinateActuators[i].name == f.name) a.descriptionIndex = static_cast<int>(i);
    } else if (f.typeName == "PathActuator") {
      a.kind = ActuatorKind::PathActuator;
      for (size_t i = 0; i < m.pathActuators.size(); ++i)
        if (m.pathActuators[i].name == f.name) a.descriptionIndex = static_cast<int>(i);
    } else {
      continue;
    }
    if (a.descriptionIndex < 0) continue;
    muscleData_->actuators.push_back(a);
  }
  addMuscleSystem(*system_, *forces_, *muscleData_);
  for (const ActuatorInfo& a : muscleData_->actuators)
    simulatedForces_.push_back({a.name, a.force});
}

int Model::findActuator(const std::string& name) const {
  for (size_t i = 0; i < muscleData_->actuators.size(); ++i)
    if (muscleData_->actuators[i].name == name) return static_cast<int>(i);
  return -1;
}

double Model::getActivation(const SimTK::State& s, int muscle) const {
  return s.getZ(muscleData_->subsystem)[2 * muscleSlot_[muscle]];
}

void Model::setActivation(SimTK::State& s, int muscle, double activation) const {
  s.updZ(muscleData_->subsystem)[2 * muscleSlot_[muscle]] = activation;
}

double Model::getFiberLength(const SimTK::State& s, int muscle) const {
  return s.getZ(muscleData_->subsystem)[2 * muscleSlot_[muscle] + 1];
}

void Model::setFiberLength(SimTK::State& s, int muscle, double fiberLength) const {
  s.updZ(muscleData_->subsystem)[2 * muscleSlot_[muscle] + 1] = fiberLength;
}

void Model::calcMuscleDynamics(const SimTK::State& s, int muscle,
                               Thelen2003Muscle::Dynamics& out) const {
  system_->realize(s, SimTK::Stage::Velocity);
  const GeometryPathDescription& path = description_.muscles[muscle].path;
  getThelenMuscle(muscle).calcDynamics(getActivation(s, muscle), getFiberLength(s, muscle),
                                       calcPathLength(*this, s, path),
                                       calcPathLengtheningSpeed(*this, s, path), out);
}

void Model::equilibrateMuscles(SimTK::State& s) const {
  std::string firstError;
  for (int mu = 0; mu < getNumMuscles(); ++mu) {
    if (!isMuscleSimulated(mu) || !description_.muscles[mu].appliesForce) continue;
    system_->realize(s, SimTK::Stage::Velocity);
    const GeometryPathDescription& path = description_.muscles[mu].path;
    const double length = calcPathLength(*this, s, path);
    const double speed = calcPathLengtheningSpeed(*this, s, path);
    try {
      Thelen2003Muscle::Equilibrium info;
      const double lM = getThelenMuscle(mu).calcEquilibriumFiberLength(getActivation(s, mu), length,
                                                                       speed, &info);
      if (info.atMinimumFiberLength)
        log::warn(getThelenMuscle(mu).formatMinimumFiberLengthWarning(lM));
      setFiberLength(s, mu, lM);
    } catch (const Error& e) {
      if (firstError.empty()) firstError = e.what();
    }
  }
  if (!firstError.empty()) throw Error(firstError);
}

bool Model::hasConstraints() const {
  for (const CoordinateDescription& c : description_.coordinates)
    if (c.locked || (c.prescribed && c.prescribedFunction)) return true;
  for (const CouplerDescription& k : description_.couplers)
    if (k.enforced) return true;
  return false;
}

bool Model::isForceSimulated(const std::string& name) const {
  for (const auto& f : simulatedForces_)
    if (f.first == name) return true;
  return false;
}

void Model::setForceEnabled(SimTK::State& s, const std::string& name, bool enabled) const {
  for (const auto& f : simulatedForces_) {
    if (f.first != name) continue;
    forces_->setForceIsDisabled(s, f.second, !enabled);
    return;
  }
  throw Error(description_.sourcePath + ": the force '" + name +
              "' is not part of the simulated model.");
}

int Model::findCoordinateForQIndex(int q) const {
  return q >= 0 && q < static_cast<int>(qToCoordinate_.size()) ? qToCoordinate_[q] : -1;
}

void Model::initializeDefaultState() {
  SimTK::State s = system_->getDefaultState();
  // Ball and free joints use Euler angles, as OpenSim sets them.
  matter_->setUseEulerAngles(s, true);
  system_->realizeModel(s);
  qToCoordinate_.assign(s.getNQ(), -1);
  for (size_t c = 0; c < coordinates_.size(); ++c) {
    CoordinateMap& cm = coordinates_[c];
    const SimTK::MobilizedBody& mobod = matter_->getMobilizedBody(cm.mobod);
    cm.q = SimTK::QIndex(mobod.getFirstQIndex(s) + cm.mobilizerQ);
    cm.u = SimTK::UIndex(mobod.getFirstUIndex(s) + cm.mobilizerQ);
    qToCoordinate_[cm.q] = static_cast<int>(c);
  }
  const ModelDescription& m = description_;
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    s.updQ()[coordinates_[c].q] = m.coordinates[c].defaultValue;
    s.updU()[coordinates_[c].u] = m.coordinates[c].defaultSpeed;
  }
  system_->realize(s, SimTK::Stage::Instance);
  // Prescribed coordinates at t = 0.
  for (size_t c = 0; c < m.coordinates.size(); ++c) {
    const CoordinateDescription& cd = m.coordinates[c];
    if (cd.prescribed && cd.prescribedFunction)
      s.updQ()[coordinates_[c].q] = cd.prescribedFunction->calcValue(0.0);
  }
  // Dependent coordinates from their couplers, in dependency order (a
  // coupler whose independents are themselves dependent waits for them).
  // This is the exact solution the assembly OpenSim runs converges to.
  std::vector<bool> done(m.couplers.size(), false);
  for (size_t pass = 0; pass < m.couplers.size(); ++pass) {
    for (size_t k = 0; k < m.couplers.size(); ++k) {
      const CouplerDescription& cp = m.couplers[k];
      if (done[k] || !cp.enforced) continue;
      bool ready = true;
      for (int ind : cp.independentCoordinates)
        for (size_t o = 0; o < m.couplers.size(); ++o)
          if (o != k && !done[o] && m.couplers[o].enforced &&
              m.couplers[o].dependentCoordinate == ind)
            ready = false;
      if (!ready) continue;
      std::vector<double> x, xd;
      for (int ind : cp.independentCoordinates) {
        x.push_back(s.getQ()[coordinates_[ind].q]);
        xd.push_back(s.getU()[coordinates_[ind].u]);
      }
      const int dep = cp.dependentCoordinate;
      s.updQ()[coordinates_[dep].q] = cp.scaleFactor * cp.function->calcValue(x.data());
      double udep = 0;
      for (int i = 0; i < static_cast<int>(x.size()); ++i)
        udep += cp.scaleFactor * cp.function->calcPartialDerivative(&i, 1, x.data()) * xd[i];
      s.updU()[coordinates_[dep].u] = udep;
      done[k] = true;
    }
  }
  system_->realize(s, SimTK::Stage::Position);
  defaultState_ = s;
}

std::unique_ptr<Model> loadModel(const std::string& path) { return loadModel(path, {}); }

std::unique_ptr<Model> loadModel(const std::string& path, const OsimReadOptions& options) {
  return std::make_unique<Model>(readOsim(path, options));
}

}  // namespace kinesim
