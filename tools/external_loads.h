// External loads for inverse and forward dynamics: OpenSim's ExternalLoads XML with its
// ExternalForce entries, and the data file (typically a ground-reaction .mot)
// they read (section 6.5 of the OpenSim reference).
//
// Each ExternalForce names up to three column prefixes (force, point,
// torque); each prefix must match exactly three data columns, in file order.
// Every component becomes a function of time: a constant for one row,
// straight segments for two or three rows, a cubic GCV spline (error
// variance 0) for four or more; outside the data's times the functions
// extrapolate. At time t the force (expressed in force_expressed_in_body) is
// applied at the point (expressed in point_expressed_in_body; the body
// origin if there is no point) of applied_to_body, and the torque (also
// expressed in force_expressed_in_body) to that body.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Simbody.h>

#include "core/functions/function.h"
#include "core/io/table.h"
#include "core/model/model.h"

namespace kinesim {

struct ExternalForceDescription {
  std::string name;
  bool appliesForce = true;  // <appliesForce>; false leaves the force out
  std::string appliedToBody;
  std::string forceExpressedInBody = "ground";
  std::string pointExpressedInBody = "ground";
  std::string forceIdentifier;   // "" = no force
  std::string pointIdentifier;   // "" = the body origin
  std::string torqueIdentifier;  // "" = no torque
  std::string dataSourceName;    // kept for writing back; not checked
  int xmlLine = 0;
};

struct ExternalLoadsDescription {
  std::string name;
  std::string sourcePath;  // the XML file
  std::string dataFile;    // as written; relative to the XML file
  std::vector<ExternalForceDescription> forces;
  std::string getDataFilePath() const;
};

// Reads <OpenSimDocument><ExternalLoads>. Throws kinesim::Error naming file,
// line and element for a missing file, a missing <datafile>, or a force with
// neither force nor torque, or a point without a force.
ExternalLoadsDescription readExternalLoads(const std::string& path);
ExternalLoadsDescription parseExternalLoads(const std::string& text,
                                            const std::string& pathForMessages);

// Where one external force acts, as model body indices
// (ModelDescription::bodies; 0 is ground), for code with body poses of its
// own (the forward tool's tree dynamics).
struct ExternalLoadApplication {
  int body = 0;        // applied_to_body
  int forceFrame = 0;  // force_expressed_in_body (the torque's too)
  int pointFrame = 0;  // point_expressed_in_body; with hasPoint only
  bool hasForce = false, hasPoint = false, hasTorque = false;
};

// The loads bound to a model and their data, ready to apply at any time.
class ExternalLoads {
 public:
  // Finds the bodies and data columns and fits the functions. Throws
  // kinesim::Error naming the force, the identifier and the columns found
  // when a body is unknown or an identifier does not match exactly three
  // columns, and for data whose times are not increasing or whose used
  // values are not finite.
  ExternalLoads(const Model& model, const ExternalLoadsDescription& description, const Table& data);

  // Forces that apply (appliesForce true).
  int getNumForces() const { return static_cast<int>(forces_.size()); }

  // Adds every force at the state's time to bodyForces (one spatial force
  // per mobilized body, in ground, torque first, as Simbody stores them).
  // The state must be realized to Position. Does not allocate.
  void addInBodyForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;

  // The force, point (in the applied body) and torque of force k at time t,
  // as given in the data (before re-expression), for reports and tests.
  SimTK::Vec3 getForceAtTime(int k, double t) const;
  SimTK::Vec3 getPointAtTime(int k, double t) const;
  SimTK::Vec3 getTorqueAtTime(int k, double t) const;
  const ExternalLoadApplication& getApplication(int k) const { return forces_[k].where; }

 private:
  struct BoundForce {
    std::string name;
    ExternalLoadApplication where;
    std::array<FunctionPtr, 3> force, point, torque;
  };
  const Model& model_;
  std::vector<BoundForce> forces_;
};

// Convenience: reads the description and its data file and binds them.
ExternalLoads loadExternalLoads(const Model& model, const std::string& path);

}  // namespace kinesim
