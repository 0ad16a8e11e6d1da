#include "app/document/model_document.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/io/storage.h"
#include "core/kinematics/kinematics.h"
#include "core/log.h"
#include "core/model/osim_reader.h"

namespace kinesim {

ModelDocument::ModelDocument(QObject* parent) : QObject(parent) {}
ModelDocument::~ModelDocument() = default;

bool ModelDocument::openModel(const QString& path, QString* error) {
  try {
    auto model = loadModel(path.toStdString());
    model_ = std::move(model);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    log::error(e.what());
    return false;
  }
  // A copied State keeps its values but not its realized cache: realize it
  // again so readers (the 3D view, panels) can ask for positions at once.
  state_ = model_->getDefaultState();
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  modelPath_ = path;
  activations_.assign(model_->getNumMuscles(), 0.0);
  for (int m = 0; m < model_->getNumMuscles(); ++m)
    activations_[m] = model_->getDescription().muscles[m].defaultActivation;
  motion_.reset();
  markers_.reset();
  motionName_.clear();
  time_ = 0;
  bodyVisible_.assign(model_->getNumBodies(), true);
  markerVisible_.assign(model_->getNumMarkers(), true);
  muscleVisible_.assign(model_->getNumMuscles(), true);
  log::info("Loaded model " + model_->getName() + " from " + path.toStdString());
  emit modelChanged();
  emit motionChanged();
  emit stateChanged();
  return true;
}

void ModelDocument::closeModel() {
  model_.reset();
  motion_.reset();
  markers_.reset();
  motionName_.clear();
  modelPath_.clear();
  activations_.clear();
  bodyVisible_.clear();
  markerVisible_.clear();
  muscleVisible_.clear();
  time_ = 0;
  emit modelChanged();
  emit motionChanged();
}

bool ModelDocument::setCoordinateValue(int coordinate, double value) {
  if (!isCoordinateEditable(coordinate)) return false;
  // The lock that counts is the state's (the user may lock or unlock any
  // coordinate), while core's setCoordinateValue checks the lock written in
  // the model file; so this does its steps itself: clamp, set, couplers.
  const CoordinateDescription& cd = model_->getDescription().coordinates[coordinate];
  if (cd.clamped) value = std::clamp(value, cd.rangeMin, cd.rangeMax);
  setCoordinateValueRaw(*model_, state_, coordinate, value);
  enforceCouplers(*model_, state_);
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  emit stateChanged();
  return true;
}

bool ModelDocument::isCoordinateEditable(int coordinate) const {
  if (!model_ || coordinate < 0 || coordinate >= model_->getNumCoordinates()) return false;
  const ModelDescription& d = model_->getDescription();
  const CoordinateDescription& cd = d.coordinates[coordinate];
  return !isCoordinateLocked(coordinate) && !d.isDependent(coordinate) &&
         !(cd.prescribed && cd.prescribedFunction);
}

void ModelDocument::resetPose() {
  if (!model_) return;
  state_ = model_->getDefaultState();
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  emit stateChanged();
}

double ModelDocument::getCoordinateValue(int coordinate) const {
  return model_ ? kinesim::getCoordinateValue(*model_, state_, coordinate) : 0.0;
}

void ModelDocument::setCoordinateLocked(int coordinate, bool locked) {
  if (!model_) return;
  SimTK::Constraint::ConstantCoordinate lock = SimTK::Constraint::ConstantCoordinate::updDowncast(
      model_->updMatter().updConstraint(model_->getLockConstraintIndex(coordinate)));
  lock.setPosition(state_, getCoordinateValue(coordinate));
  model_->updMatter().setConstraintIsDisabled(state_, model_->getLockConstraintIndex(coordinate),
                                              !locked);
  model_->getSystem().realize(state_, SimTK::Stage::Position);
  emit stateChanged();
}

bool ModelDocument::isCoordinateLocked(int coordinate) const {
  if (!model_) return false;
  return !model_->getMatter().isConstraintDisabled(state_,
                                                   model_->getLockConstraintIndex(coordinate));
}

double ModelDocument::getMuscleActivation(int muscle) const {
  return muscle >= 0 && muscle < static_cast<int>(activations_.size()) ? activations_[muscle] : 0;
}

void ModelDocument::setMuscleActivation(int muscle, double activation) {
  if (muscle < 0 || muscle >= static_cast<int>(activations_.size())) return;
  activations_[muscle] = std::clamp(activation, 0.0, 1.0);
  emit stateChanged();
}

bool ModelDocument::loadMotion(const QString& path, QString* error) {
  try {
    Table t = readStorage(path.toStdString());
    return setMotion(t, path, error);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    log::error(e.what());
    return false;
  }
}

bool ModelDocument::setMotion(const Table& motion, const QString& name, QString* error) {
  if (!model_) {
    const std::string message = name.toStdString() + ": open a model before loading a motion.";
    if (error) *error = QString::fromStdString(message);
    log::error(message);
    return false;
  }
  const MotionColumns cols = findMotionColumns(*model_, motion);
  if (cols.getNumMatched() == 0) {
    const std::string message = name.toStdString() +
                                ": no column matches a coordinate of the model '" +
                                model_->getName() + "'.";
    if (error) *error = QString::fromStdString(message);
    log::error(message);
    return false;
  }
  motion_ = std::make_unique<Table>(motion);
  motionColumns_ = cols;
  motionName_ = name;
  log::info("Loaded motion " + name.toStdString() + " (" + std::to_string(motion.getNumRows()) +
            " frames, " + std::to_string(cols.getNumMatched()) + " coordinates)");
  emit motionChanged();
  setTime(getStartTime());
  return true;
}

bool ModelDocument::loadMarkers(const QString& path, QString* error) {
  try {
    markers_ = std::make_unique<MarkerData>(readTrc(path.toStdString()));
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    log::error(e.what());
    return false;
  }
  log::info("Loaded markers " + path.toStdString() + " (" +
            std::to_string(markers_->getNumFrames()) + " frames, " +
            std::to_string(markers_->getNumMarkers()) + " markers)");
  emit motionChanged();
  setTime(std::clamp(time_, getStartTime(), getEndTime()));
  return true;
}

void ModelDocument::clearMotion() {
  motion_.reset();
  markers_.reset();
  motionName_.clear();
  emit motionChanged();
}

double ModelDocument::getStartTime() const {
  if (motion_ && motion_->getNumRows() > 0) return motion_->getTimes().front();
  if (markers_ && markers_->getNumFrames() > 0) return markers_->times.front();
  return 0;
}

double ModelDocument::getEndTime() const {
  if (motion_ && motion_->getNumRows() > 0) return motion_->getTimes().back();
  if (markers_ && markers_->getNumFrames() > 0) return markers_->times.back();
  return 0;
}

void ModelDocument::setTime(double t) {
  time_ = std::clamp(t, getStartTime(), getEndTime());
  if (model_ && motion_) setPoseFromMotion(*model_, *motion_, motionColumns_, time_, state_);
  emit timeChanged(time_);
  emit stateChanged();
}

std::vector<SimTK::Vec3> ModelDocument::getExperimentalMarkers() const {
  std::vector<SimTK::Vec3> out;
  if (!markers_ || markers_->getNumFrames() == 0) return out;
  const std::vector<double>& times = markers_->times;
  const auto it = std::lower_bound(times.begin(), times.end(), time_);
  int row = static_cast<int>(it - times.begin());
  if (row >= static_cast<int>(times.size())) row = static_cast<int>(times.size()) - 1;
  if (row > 0 && std::fabs(times[row - 1] - time_) <= std::fabs(times[row] - time_)) --row;
  for (const Vec3d& p : markers_->positions[row]) out.emplace_back(p[0], p[1], p[2]);
  return out;
}

const std::vector<bool>* ModelDocument::findVisibility(const QString& kind) const {
  if (kind == QLatin1String("body")) return &bodyVisible_;
  if (kind == QLatin1String("marker")) return &markerVisible_;
  if (kind == QLatin1String("muscle")) return &muscleVisible_;
  return nullptr;
}

void ModelDocument::setItemVisible(const QString& kind, int index, bool visible) {
  auto* flags = const_cast<std::vector<bool>*>(findVisibility(kind));
  if (!flags || index < 0 || index >= static_cast<int>(flags->size())) return;
  if ((*flags)[index] == visible) return;
  (*flags)[index] = visible;
  emit visibilityChanged(kind, index, visible);
}

bool ModelDocument::isItemVisible(const QString& kind, int index) const {
  const std::vector<bool>* flags = findVisibility(kind);
  return flags && index >= 0 && index < static_cast<int>(flags->size()) && (*flags)[index];
}

}  // namespace kinesim
