#include "app/viewer/model_scene.h"

#include <algorithm>
#include <cmath>

#include <osg/ComputeBoundsVisitor>
#include <osg/Geode>
#include <osg/LightModel>
#include <osg/Material>

#include "app/document/model_document.h"
#include "app/viewer/osg_conversions.h"
#include "app/viewer/scene_style.h"
#include "app/viewer/shape_geometry.h"
#include "core/kinematics/motion_pose.h"
#include "core/log.h"

namespace kinesim::viewer {

namespace {

osg::Vec4 toColor(const SimTK::Vec3& rgb, double alpha) {
  return osg::Vec4(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                   static_cast<float>(rgb[2]), static_cast<float>(alpha));
}

osg::ref_ptr<osg::Geode> makeMarkerGeode(osg::Geometry* sphere, const osg::Vec4& color) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(sphere);
  geode->setStateSet(makeSurfaceStateSet(color));
  return geode;
}

bool isFinite(const SimTK::Vec3& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

void setVisible(osg::Node* node, bool visible, unsigned mask) {
  if (node) node->setNodeMask(visible ? mask : 0u);
}

// The selection colour replaces the item's own material (muscles included,
// whose colour comes from their vertex colours) until it is deselected.
void setHighlighted(osg::Node& node, bool on) {
  osg::StateSet* ss = node.getOrCreateStateSet();
  if (on) {
    osg::ref_ptr<osg::Material> m = new osg::Material;
    m->setColorMode(osg::Material::OFF);
    m->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(1.0f, 0.85f, 0.3f, 1.0f));
    m->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.35f, 0.3f, 0.1f, 1.0f));
    m->setEmission(osg::Material::FRONT_AND_BACK, kSelectionEmission);
    ss->setAttributeAndModes(m, osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
  } else {
    ss->removeAttribute(osg::StateAttribute::MATERIAL);
  }
}

}  // namespace

ModelScene::ModelScene()
    : root_(new osg::Group),
      bodiesGroup_(new osg::Group),
      musclesGroup_(new osg::Group),
      experimentalGroup_(new osg::Group),
      floorGroup_(new osg::Group),
      modelMarkerSphere_(makeSphereGeometry(kMarkerRadius)),
      experimentalMarkerSphere_(makeSphereGeometry(kExperimentalMarkerRadius)) {
  root_->addChild(bodiesGroup_);
  root_->addChild(musclesGroup_);
  root_->addChild(experimentalGroup_);
  root_->addChild(floorGroup_);
  osg::StateSet* ss = root_->getOrCreateStateSet();
  // Scaled meshes and ellipsoids need their normals renormalized; meshes
  // whose winding is inconsistent still light on both sides.
  ss->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
  osg::ref_ptr<osg::LightModel> lightModel = new osg::LightModel;
  lightModel->setTwoSided(true);
  lightModel->setAmbientIntensity(osg::Vec4(0.3f, 0.3f, 0.3f, 1.0f));
  ss->setAttributeAndModes(lightModel);
  // Muscle tubes take their colour from their (per-activation) vertex colour.
  osg::ref_ptr<osg::Material> muscleMaterial = new osg::Material;
  muscleMaterial->setColorMode(osg::Material::AMBIENT_AND_DIFFUSE);
  muscleMaterial->setSpecular(osg::Material::FRONT_AND_BACK, osg::Vec4(0.2f, 0.2f, 0.2f, 1));
  muscleMaterial->setShininess(osg::Material::FRONT_AND_BACK, 32.0f);
  musclesGroup_->getOrCreateStateSet()->setAttributeAndModes(muscleMaterial);
  floorGroup_->setNodeMask(kDrawMask);
}

ModelScene::~ModelScene() = default;

void ModelScene::clearModelNodes() {
  bodiesGroup_->removeChildren(0, bodiesGroup_->getNumChildren());
  musclesGroup_->removeChildren(0, musclesGroup_->getNumChildren());
  bodyTransforms_.clear();
  bodyGeometry_.clear();
  bodyGeometryBounds_.clear();
  bodyAxes_.clear();
  modelMarkers_.clear();
  muscles_.clear();
  selected_ = nullptr;
}

void ModelScene::rebuild(const ModelDocument& document) {
  clearModelNodes();
  bodyVisible_.clear();
  markerVisible_.clear();
  muscleVisible_.clear();
  if (document.hasModel()) {
    const Model& model = document.getModel();
    modelMarkers_.resize(model.getNumMarkers());
    for (int b = 0; b < model.getNumBodies(); ++b) addBody(document, b);
    for (int m = 0; m < model.getNumMuscles(); ++m) addMuscle(document, m);
    for (int b = 0; b < model.getNumBodies(); ++b)
      bodyVisible_.push_back(document.isItemVisible("body", b));
    for (int m = 0; m < model.getNumMarkers(); ++m)
      markerVisible_.push_back(document.isItemVisible("marker", m));
    for (int m = 0; m < model.getNumMuscles(); ++m)
      muscleVisible_.push_back(document.isItemVisible("muscle", m));
  }
  rebuildExperimentalMarkers(document);  // also poses everything
  surveyPoses(document);
  applyVisibility();
  setSelection(selectedKind_, selectedName_);
}

void ModelScene::addBody(const ModelDocument& document, int body) {
  const ModelDescription& d = document.getModel().getDescription();
  const BodyDescription& bd = d.bodies[body];
  osg::ref_ptr<osg::MatrixTransform> transform = new osg::MatrixTransform;
  setSceneTag(*transform, "body", bd.name);
  transform->setNodeMask(kPickableMask);
  osg::ref_ptr<osg::Group> geometry = new osg::Group;
  transform->addChild(geometry);
  for (const GeometryDescription& g : bd.geometry) {
    if (g.opacity <= 0) continue;  // hidden in the model
    osg::ref_ptr<osg::Geode> geode;
    if (g.shape == GeometryShape::Mesh) {
      if (g.resolvedPath.empty()) continue;  // the reader has warned
      std::string error;
      osg::ref_ptr<osg::Geometry> mesh = meshCache_.getGeometry(g.resolvedPath, &error);
      if (!mesh) {
        log::warn("Body '" + bd.name + "': mesh " + g.meshFile + " is not drawn: " + error);
        continue;
      }
      geode = new osg::Geode;
      geode->addDrawable(mesh);
    } else {
      geode = makeAnalyticShape(g);
    }
    geode->setStateSet(makeSurfaceStateSet(toColor(g.color, g.opacity)));
    const SimTK::Vec3& s = g.scaleFactors;
    osg::ref_ptr<osg::MatrixTransform> placement =
        new osg::MatrixTransform(osg::Matrixd::scale(s[0], s[1], s[2]) * toOsg(g.frame.X_BF));
    placement->addChild(geode);
    geometry->addChild(placement);
  }
  // Markers ride on their body: fixed in it, so posing moves them for free.
  osg::ref_ptr<osg::Geode> markerGeode = makeMarkerGeode(modelMarkerSphere_, kModelMarkerColor);
  for (int m = 0; m < static_cast<int>(d.markers.size()); ++m) {
    const MarkerDescription& mk = d.markers[m];
    if (mk.frame.body != body) continue;
    osg::ref_ptr<osg::MatrixTransform> node =
        new osg::MatrixTransform(osg::Matrixd::translate(toOsg(mk.getLocationInBody())));
    setSceneTag(*node, "marker", mk.name);
    node->addChild(markerGeode);
    transform->addChild(node);
    modelMarkers_[m] = node;
  }
  osg::ref_ptr<osg::Node> axes = makeAxesGeode(kBodyFrameAxisLength);
  transform->addChild(axes);
  bodyAxes_.push_back(axes);
  bodiesGroup_->addChild(transform);
  bodyTransforms_.push_back(transform);
  bodyGeometry_.push_back(geometry);
  osg::ComputeBoundsVisitor bounds;  // from the group itself: the body's frame
  geometry->accept(bounds);
  bodyGeometryBounds_.push_back(bounds.getBoundingBox());
}

void ModelScene::addMuscle(const ModelDocument& document, int muscle) {
  MuscleNodes nodes;
  nodes.muscle = muscle;
  nodes.tube = std::make_unique<MuscleTube>(kMuscleRadius, 8);
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(nodes.tube->getGeometry());
  setSceneTag(*geode, "muscle", document.getModel().getDescription().muscles[muscle].name);
  geode->setNodeMask(kPickableMask);
  nodes.node = geode;
  musclesGroup_->addChild(geode);
  muscles_.push_back(std::move(nodes));
}

void ModelScene::rebuildExperimentalMarkers(const ModelDocument& document) {
  experimentalGroup_->removeChildren(0, experimentalGroup_->getNumChildren());
  experimentalMarkers_.clear();
  if (const MarkerData* data = document.getMarkers()) {
    osg::ref_ptr<osg::Geode> geode =
        makeMarkerGeode(experimentalMarkerSphere_, kExperimentalMarkerColor);
    for (const std::string& name : data->markerNames) {
      osg::ref_ptr<osg::MatrixTransform> node = new osg::MatrixTransform;
      setSceneTag(*node, "experimentalMarker", name);
      node->addChild(geode);
      experimentalGroup_->addChild(node);
      experimentalMarkers_.push_back(node);
    }
  }
  update(document);
}

void ModelScene::update(const ModelDocument& document) {
  if (document.hasModel()) {
    const Model& model = document.getModel();
    const SimTK::State& state = document.getState();
    // Free when the document has realized it; safe when it has not.
    model.getSystem().realize(state, SimTK::Stage::Position);
    for (size_t b = 0; b < bodyTransforms_.size(); ++b)
      bodyTransforms_[b]->setMatrix(
          toOsg(model.getMobilizedBody(static_cast<int>(b)).getBodyTransform(state)));
    // Hidden muscles cost nothing; showing them again asks for an update.
    if (showMuscles_) {
      const ModelDescription& d = model.getDescription();
      for (MuscleNodes& m : muscles_) {
        if (!muscleVisible_[m.muscle]) continue;
        calcActivePathPoints(model, state, d.muscles[m.muscle].path, m.workspace);
        calcPathPolylineInGround(model, state, m.workspace, polyline_);
        m.tube->setPath(polyline_);
        m.tube->setColor(getActivationColor(document.getMuscleActivation(m.muscle)));
      }
    }
  }
  const std::vector<SimTK::Vec3> positions = document.getExperimentalMarkers();
  for (size_t k = 0; k < experimentalMarkers_.size(); ++k) {
    osg::MatrixTransform& node = *experimentalMarkers_[k];
    const bool present = k < positions.size() && isFinite(positions[k]);
    // A marker missing from this frame disappears rather than sticking at
    // its last place.
    setVisible(&node, present, kPickableMask);
    if (present) node.setMatrix(osg::Matrixd::translate(toOsg(positions[k])));
  }
}

void ModelScene::expandByBones(const Model& model, const SimTK::State& state,
                               osg::BoundingBox& box) const {
  for (size_t b = 0; b < bodyGeometryBounds_.size(); ++b) {
    const osg::BoundingBox& local = bodyGeometryBounds_[b];
    if (!local.valid()) continue;
    const SimTK::Transform& X_GB =
        model.getMobilizedBody(static_cast<int>(b)).getBodyTransform(state);
    for (unsigned i = 0; i < 8; ++i) {
      const osg::Vec3 c = local.corner(i);
      box.expandBy(toOsg(X_GB * SimTK::Vec3(c.x(), c.y(), c.z())));
    }
  }
}

void ModelScene::surveyPoses(const ModelDocument& document) {
  reachBounds_.init();
  if (document.hasModel()) {
    const Model& model = document.getModel();
    const SimTK::State& current = document.getState();
    model.getSystem().realize(current, SimTK::Stage::Position);
    expandByBones(model, current, reachBounds_);
    if (const Table* motion = document.getMotion()) {
      // A few dozen poses spread over the motion find its reach in a few
      // milliseconds, however long the motion.
      const MotionColumns columns = findMotionColumns(model, *motion);
      const int rows = motion->getNumRows();
      const int samples = std::min(rows, 48);
      SimTK::State s = current;
      for (int k = 0; k < samples; ++k) {
        const int row = samples > 1 ? k * (rows - 1) / (samples - 1) : 0;
        setPoseFromMotion(model, *motion, columns, motion->getTimes()[row], s);
        expandByBones(model, s, reachBounds_);
      }
    }
  }
  // A hair under the lowest point so the soles do not flicker with the grid.
  floorHeight_ =
      reachBounds_.valid() && reachBounds_.yMin() < 0 ? reachBounds_.yMin() - 0.002 : 0.0;
  floorGroup_->removeChildren(0, floorGroup_->getNumChildren());
  floorGroup_->addChild(makeFloorGrid(floorHeight_, kFloorHalfSize, kFloorSpacing));
}

void ModelScene::applyVisibility() {
  for (size_t b = 0; b < bodyGeometry_.size(); ++b)
    setVisible(bodyGeometry_[b].get(), bodyVisible_[b], kPickableMask);
  for (size_t m = 0; m < modelMarkers_.size(); ++m)
    setVisible(modelMarkers_[m].get(), showMarkers_ && markerVisible_[m], kPickableMask);
  setVisible(experimentalGroup_.get(), showMarkers_, kPickableMask);
  setVisible(musclesGroup_.get(), showMuscles_, kPickableMask);
  for (const MuscleNodes& m : muscles_)
    setVisible(m.node.get(), muscleVisible_[m.muscle], kPickableMask);
  for (const osg::ref_ptr<osg::Node>& n : bodyAxes_)
    setVisible(n.get(), showBodyFrames_, kDrawMask);
  setVisible(floorGroup_.get(), showFloor_, kDrawMask);
}

void ModelScene::setShowMarkers(bool show) {
  showMarkers_ = show;
  applyVisibility();
}

void ModelScene::setShowMuscles(bool show) {
  showMuscles_ = show;
  applyVisibility();
}

void ModelScene::setShowBodyFrames(bool show) {
  showBodyFrames_ = show;
  applyVisibility();
}

void ModelScene::setShowFloor(bool show) {
  showFloor_ = show;
  applyVisibility();
}

std::vector<bool>* ModelScene::findItemFlags(const std::string& kind) {
  if (kind == "body") return &bodyVisible_;
  if (kind == "marker") return &markerVisible_;
  if (kind == "muscle") return &muscleVisible_;
  return nullptr;
}

void ModelScene::setItemVisible(const std::string& kind, int index, bool visible) {
  std::vector<bool>* flags = findItemFlags(kind);
  if (!flags || index < 0 || index >= static_cast<int>(flags->size())) return;
  (*flags)[index] = visible;
  applyVisibility();
}

osg::Node* ModelScene::findTagged(const std::string& kind, const std::string& name) const {
  auto matches = [&](const osg::Node& n) {
    const std::optional<SceneTag> tag = getSceneTag(n);
    return tag && tag->kind == kind && tag->name == name;
  };
  if (kind == "body") {
    for (const auto& t : bodyTransforms_)
      if (matches(*t)) return t.get();
  } else if (kind == "marker") {
    for (const auto& n : modelMarkers_)
      if (n && matches(*n)) return n.get();
  } else if (kind == "muscle") {
    for (const MuscleNodes& m : muscles_)
      if (matches(*m.node)) return m.node.get();
  } else if (kind == "experimentalMarker") {
    for (const auto& n : experimentalMarkers_)
      if (matches(*n)) return n.get();
  }
  return nullptr;
}

void ModelScene::setSelection(const std::string& kind, const std::string& name) {
  if (selected_) setHighlighted(*selected_, false);
  selected_ = findTagged(kind, name);
  selectedKind_ = selected_ ? kind : std::string();
  selectedName_ = selected_ ? name : std::string();
  if (selected_) setHighlighted(*selected_, true);
}

osg::BoundingBox ModelScene::computeModelBounds() const {
  osg::ComputeBoundsVisitor visitor;
  // Bones and markers only: frame axes and the floor do not count.
  visitor.setTraversalMask(kPickMask);
  bodiesGroup_->accept(visitor);
  return visitor.getBoundingBox();
}

}  // namespace kinesim::viewer
