// The document the window shows: the current model and its state, the loaded
// motion and marker data, and the playback time. Panels and the 3D view read
// it and change it only through these methods; every change emits a signal.
// No numerics here: posing, couplers and file reading are core/'s.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "core/io/table.h"
#include "core/io/trc.h"
#include "core/kinematics/motion_pose.h"
#include "core/model/model.h"

namespace kinesim {

class ModelDocument : public QObject {
  Q_OBJECT
 public:
  explicit ModelDocument(QObject* parent = nullptr);
  ~ModelDocument() override;

  // Opens a model. On failure the previous model stays open and `error`
  // holds the message (file, line, what is wrong).
  bool openModel(const QString& path, QString* error);
  void closeModel();
  bool hasModel() const { return model_ != nullptr; }
  const Model& getModel() const { return *model_; }
  const SimTK::State& getState() const { return state_; }
  QString getModelPath() const { return modelPath_; }

  // A coordinate moved by the user: locked ones stay, clamped ones stay in
  // range, coupled ones follow. Returns false if it could not move.
  bool setCoordinateValue(int coordinate, double value);
  // Whether the user may move it now: not locked in the current state, not
  // dependent on a coupler, not prescribed.
  bool isCoordinateEditable(int coordinate) const;
  // Back to the model's default pose (defaults, its own locks, couplers).
  void resetPose();
  double getCoordinateValue(int coordinate) const;
  // Locking from the GUI holds the coordinate at its current value.
  void setCoordinateLocked(int coordinate, bool locked);
  bool isCoordinateLocked(int coordinate) const;
  // Activation shown by muscle colours (0..1), per muscle.
  double getMuscleActivation(int muscle) const;
  void setMuscleActivation(int muscle, double activation);

  // Motions and experimental markers, played on the current model.
  bool loadMotion(const QString& path, QString* error);
  // E.g. a tool's result. Fails (and says why in `error`) without a model or
  // when no column matches a coordinate.
  bool setMotion(const Table& motion, const QString& name, QString* error = nullptr);
  bool loadMarkers(const QString& path, QString* error);
  void clearMotion();
  bool hasMotion() const { return motion_ != nullptr; }
  const Table* getMotion() const { return motion_.get(); }
  QString getMotionName() const { return motionName_; }
  const MarkerData* getMarkers() const { return markers_.get(); }
  double getStartTime() const;
  double getEndTime() const;
  double getTime() const { return time_; }
  // Poses the model from the motion at t (clamped to its range); the
  // experimental markers show the frame nearest t.
  void setTime(double t);
  // Experimental marker positions at the current time (metres; NaN if
  // missing), or empty without marker data.
  std::vector<SimTK::Vec3> getExperimentalMarkers() const;

  // What the user chose to show, per item of a kind ("body", "marker",
  // "muscle": the kinds of ModelView::picked), by index in the model's
  // description (bodies include ground at 0). Everything is visible when a
  // model opens; the view reads this and follows visibilityChanged.
  void setItemVisible(const QString& kind, int index, bool visible);
  bool isItemVisible(const QString& kind, int index) const;

 signals:
  void modelChanged();   // opened, closed or rebuilt
  void stateChanged();   // pose or activations changed
  void motionChanged();  // a motion or marker file loaded or cleared
  void timeChanged(double t);
  void visibilityChanged(const QString& kind, int index, bool visible);

 private:
  std::unique_ptr<Model> model_;
  SimTK::State state_;
  QString modelPath_;
  std::vector<double> activations_;
  std::unique_ptr<Table> motion_;
  MotionColumns motionColumns_;
  QString motionName_;
  std::unique_ptr<MarkerData> markers_;
  double time_ = 0;
  std::vector<bool> bodyVisible_, markerVisible_, muscleVisible_;

  const std::vector<bool>* findVisibility(const QString& kind) const;
};

}  // namespace kinesim
