// The scene graph of a document's model, independent of any window: one
// transform per body holding its display geometry, frame axes and model
// markers; a tube per muscle; the experimental markers; the floor grid.
// rebuild() makes the nodes when the model changes; update() only moves
// transforms, reroutes the muscle tubes and recolours them, so a new pose
// costs microseconds, not a rebuild.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <osg/BoundingBox>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include "app/viewer/mesh_geometry.h"
#include "app/viewer/muscle_tube.h"
#include "app/viewer/scene_tags.h"
#include "core/muscles/geometry_path.h"

namespace kinesim {
class ModelDocument;
}

namespace kinesim::viewer {

class ModelScene {
 public:
  ModelScene();
  ~ModelScene();
  ModelScene(const ModelScene&) = delete;
  ModelScene& operator=(const ModelScene&) = delete;

  osg::Group* getRoot() const { return root_.get(); }

  // Makes the nodes of the document's model (none without a model) and poses
  // them. Meshes come from the cache: reopening or rebuilding a model reads
  // no file twice. Missing or unreadable meshes are logged and skipped.
  void rebuild(const ModelDocument& document);
  // Makes one node per marker of the document's marker data (after a .trc
  // is loaded or cleared) and places them.
  void rebuildExperimentalMarkers(const ModelDocument& document);
  // Poses bodies, muscles and experimental markers from the document.
  void update(const ModelDocument& document);
  // Finds where the bones reach, in the current pose and anywhere in the
  // loaded motion, and puts the floor under that: at ground's y = 0, or
  // under the lowest point when the bones go below it (leg39's pelvis is at
  // the origin and its IK motion lowers it by 1.1 m). rebuild() calls it;
  // call it again when a motion is loaded.
  void surveyPoses(const ModelDocument& document);
  // The bones' box over the poses of the last survey.
  const osg::BoundingBox& getReachBounds() const { return reachBounds_; }

  void setShowMarkers(bool show);
  void setShowMuscles(bool show);
  void setShowBodyFrames(bool show);
  void setShowFloor(bool show);
  // One item shown or hidden (ModelDocument::setItemVisible's kinds and
  // indices); rebuild() takes the document's flags.
  void setItemVisible(const std::string& kind, int index, bool visible);
  // Highlights one tagged item (kind and name as picked); an unknown or
  // empty name clears the highlight.
  void setSelection(const std::string& kind, const std::string& name);

  // Bones and model markers in ground at the last update (invalid when the
  // model draws nothing): what the camera fits.
  osg::BoundingBox computeModelBounds() const;
  double getFloorHeight() const { return floorHeight_; }

 private:
  struct MuscleNodes {
    int muscle = -1;
    std::unique_ptr<MuscleTube> tube;
    osg::ref_ptr<osg::Node> node;
    PathWorkspace workspace;
  };

  void clearModelNodes();
  void addBody(const ModelDocument& document, int body);
  void addMuscle(const ModelDocument& document, int muscle);
  void expandByBones(const Model& model, const SimTK::State& state, osg::BoundingBox& box) const;
  void applyVisibility();
  std::vector<bool>* findItemFlags(const std::string& kind);
  osg::Node* findTagged(const std::string& kind, const std::string& name) const;

  osg::ref_ptr<osg::Group> root_;
  osg::ref_ptr<osg::Group> bodiesGroup_;
  osg::ref_ptr<osg::Group> musclesGroup_;
  osg::ref_ptr<osg::Group> experimentalGroup_;
  osg::ref_ptr<osg::Group> floorGroup_;
  // Per body: its transform, holding its geometry, its markers and axes.
  std::vector<osg::ref_ptr<osg::MatrixTransform>> bodyTransforms_;
  std::vector<osg::ref_ptr<osg::Group>> bodyGeometry_;
  std::vector<osg::BoundingBox> bodyGeometryBounds_;  // in the body's frame
  std::vector<osg::ref_ptr<osg::Node>> bodyAxes_;
  std::vector<osg::ref_ptr<osg::Node>> modelMarkers_;  // by marker index
  // The user's per-item choices (ModelDocument::isItemVisible).
  std::vector<bool> bodyVisible_;
  std::vector<bool> markerVisible_;
  std::vector<bool> muscleVisible_;
  std::vector<osg::ref_ptr<osg::MatrixTransform>> experimentalMarkers_;
  std::vector<MuscleNodes> muscles_;
  osg::ref_ptr<osg::Geometry> modelMarkerSphere_;
  osg::ref_ptr<osg::Geometry> experimentalMarkerSphere_;
  MeshCache meshCache_;
  std::vector<SimTK::Vec3> polyline_;  // reused by update()
  double floorHeight_ = 0;
  osg::BoundingBox reachBounds_;
  bool showMarkers_ = true;
  bool showMuscles_ = true;
  bool showBodyFrames_ = false;
  bool showFloor_ = true;
  // Kept by name so the highlight survives a rebuild of the model.
  std::string selectedKind_;
  std::string selectedName_;
  osg::ref_ptr<osg::Node> selected_;
};

}  // namespace kinesim::viewer
