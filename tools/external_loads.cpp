#include "tools/external_loads.h"

#include <cmath>

#include "core/error.h"
#include "core/functions/function_types.h"
#include "core/io/file_util.h"
#include "core/io/storage.h"
#include "core/io/xml.h"
#include "core/log.h"
#include "core/signal/interpolating_spline.h"

namespace kinesim {

namespace {

// OpenSim treats an empty, blank or "Unassigned" identifier as not given.
bool isGiven(const std::string& identifier) {
  return !identifier.empty() && identifier != "Unassigned";
}

ExternalLoadsDescription readFromDocument(const xml::Document& d) {
  const tinyxml2::XMLElement* root = d.getRoot();
  const tinyxml2::XMLElement* loads = root;
  if (std::string(root->Name()) == "OpenSimDocument") loads = xml::findChild(root, "ExternalLoads");
  if (!loads || std::string(loads->Name()) != "ExternalLoads")
    xml::fail(d, root, "holds no <ExternalLoads>; this is not an external loads file.");
  ExternalLoadsDescription out;
  out.name = xml::getName(loads);
  out.sourcePath = d.path;
  out.dataFile = xml::readString(loads, "datafile");
  if (out.dataFile.empty() || out.dataFile == "Unassigned")
    xml::fail(d, loads, "has no <datafile>; name the .mot file that holds the load data.");
  if (const tinyxml2::XMLElement* objects = xml::findChild(loads, "objects")) {
    for (const tinyxml2::XMLElement* e : xml::getChildren(objects)) {
      if (std::string(e->Name()) != "ExternalForce") {
        log::warn(xml::describe(d, e) + ": only <ExternalForce> entries are supported; ignored.");
        continue;
      }
      ExternalForceDescription f;
      f.name = xml::getName(e);
      f.xmlLine = e->GetLineNum();
      f.appliesForce = xml::readBool(d, e, "appliesForce", true);
      // OpenSim 3.x called the enable flag isDisabled.
      if (xml::findChild(e, "isDisabled"))
        f.appliesForce = !xml::readBool(d, e, "isDisabled", false);
      f.appliedToBody = xml::readString(e, "applied_to_body");
      f.forceExpressedInBody = xml::readString(e, "force_expressed_in_body", "ground");
      f.pointExpressedInBody = xml::readString(e, "point_expressed_in_body", "ground");
      if (f.forceExpressedInBody.empty()) f.forceExpressedInBody = "ground";
      if (f.pointExpressedInBody.empty()) f.pointExpressedInBody = "ground";
      f.forceIdentifier = xml::readString(e, "force_identifier");
      f.pointIdentifier = xml::readString(e, "point_identifier");
      f.torqueIdentifier = xml::readString(e, "torque_identifier");
      f.dataSourceName = xml::readString(e, "data_source_name");
      if (!isGiven(f.forceIdentifier) && !isGiven(f.torqueIdentifier))
        xml::fail(d, e,
                  "'" + f.name +
                      "' names neither a force nor a torque; give <force_identifier> and/or "
                      "<torque_identifier>.");
      if (!isGiven(f.forceIdentifier) && isGiven(f.pointIdentifier))
        xml::fail(d, e,
                  "'" + f.name +
                      "' gives a point but no force; a point of application needs a "
                      "<force_identifier>.");
      if (f.appliedToBody.empty()) xml::fail(d, e, "'" + f.name + "' has no <applied_to_body>.");
      out.forces.push_back(std::move(f));
    }
  }
  return out;
}

std::string describeForce(const ExternalLoadsDescription& d, const ExternalForceDescription& f) {
  return formatLocation(d.sourcePath, f.xmlLine) + ": <ExternalForce> '" + f.name + "'";
}

// The model body index (ModelDescription::bodies) of a named body.
int findBody(const Model& model, const ExternalLoadsDescription& d,
             const ExternalForceDescription& f, const std::string& name, const char* role) {
  std::string bare = name;
  if (bare == "/ground") bare = "ground";
  if (bare.rfind("/bodyset/", 0) == 0) bare = bare.substr(9);
  const int body = model.getDescription().findBody(bare);
  if (body < 0) {
    std::string names;
    for (const BodyDescription& b : model.getDescription().bodies) names += " " + b.name;
    throw Error(describeForce(d, f) + ": " + role + " '" + name + "' is not a body of model '" +
                model.getName() + "'. Bodies:" + names + ".");
  }
  return body;
}

// The three data columns whose labels start with the identifier.
std::array<int, 3> findColumns(const ExternalLoadsDescription& d, const ExternalForceDescription& f,
                               const Table& data, const std::string& identifier, const char* what) {
  std::vector<int> found;
  std::string labels;
  for (int c = 0; c < data.getNumColumns(); ++c) {
    if (data.getLabels()[c].compare(0, identifier.size(), identifier) != 0) continue;
    found.push_back(c);
    labels += " " + data.getLabels()[c];
  }
  if (found.size() != 3)
    throw Error(describeForce(d, f) + ": the " + what + " identifier '" + identifier +
                "' must start the labels of exactly 3 columns of " + d.getDataFilePath() +
                "; it matches " + std::to_string(found.size()) +
                (found.empty() ? "." : ":" + labels + "."));
  return {found[0], found[1], found[2]};
}

FunctionPtr makeTimeFunction(const Table& data, int column) {
  const int n = data.getNumRows();
  const std::vector<double> values = data.getColumn(column);
  if (n == 1) return makeConstant(values[0]);
  if (n <= 3) return makePiecewiseLinearFunction(data.getTimes(), values);
  return signal::fitInterpolatingSpline(2, n, data.getTimes().data(), values.data());
}

void checkData(const ExternalLoadsDescription& d, const Table& data,
               const std::vector<int>& usedColumns) {
  const std::string file = d.getDataFilePath();
  if (data.getNumRows() < 1) throw Error(file + ": the external load data has no rows.");
  for (int r = 1; r < data.getNumRows(); ++r)
    if (!(data.getTime(r) > data.getTime(r - 1)))
      throw Error(file + ": time is not strictly increasing at data row " + std::to_string(r + 1) +
                  " (t = " + xml::formatNumber(data.getTime(r)) + ").");
  for (int c : usedColumns)
    for (int r = 0; r < data.getNumRows(); ++r)
      if (!std::isfinite(data.getValue(r, c)))
        throw Error(file + ": column '" + data.getLabels()[c] + "' has the value " +
                    xml::formatNumber(data.getValue(r, c)) + " at data row " +
                    std::to_string(r + 1) + ".");
}

SimTK::Vec3 evaluate(const std::array<FunctionPtr, 3>& f, double t) {
  return SimTK::Vec3(f[0]->calcValue(t), f[1]->calcValue(t), f[2]->calcValue(t));
}

}  // namespace

std::string ExternalLoadsDescription::getDataFilePath() const {
  return resolveRelativeTo(sourcePath, dataFile);
}

ExternalLoadsDescription readExternalLoads(const std::string& path) {
  return readFromDocument(xml::loadDocument(path));
}

ExternalLoadsDescription parseExternalLoads(const std::string& text,
                                            const std::string& pathForMessages) {
  return readFromDocument(xml::parseDocument(text, pathForMessages));
}

ExternalLoads::ExternalLoads(const Model& model, const ExternalLoadsDescription& d,
                             const Table& data)
    : model_(model) {
  for (const ExternalForceDescription& f : d.forces) {
    if (!f.appliesForce) {
      log::info(describeForce(d, f) + " is switched off (appliesForce false); not applied.");
      continue;
    }
    BoundForce b;
    b.name = f.name;
    ExternalLoadApplication& w = b.where;
    w.body = findBody(model, d, f, f.appliedToBody, "applied_to_body");
    w.forceFrame = findBody(model, d, f, f.forceExpressedInBody, "force_expressed_in_body");
    w.hasForce = isGiven(f.forceIdentifier);
    w.hasPoint = w.hasForce && isGiven(f.pointIdentifier);
    w.hasTorque = isGiven(f.torqueIdentifier);
    if (w.hasPoint)
      w.pointFrame = findBody(model, d, f, f.pointExpressedInBody, "point_expressed_in_body");
    std::vector<int> used;
    std::array<int, 3> forceCols{}, pointCols{}, torqueCols{};
    if (w.hasForce) forceCols = findColumns(d, f, data, f.forceIdentifier, "force");
    if (w.hasPoint) pointCols = findColumns(d, f, data, f.pointIdentifier, "point");
    if (w.hasTorque) torqueCols = findColumns(d, f, data, f.torqueIdentifier, "torque");
    for (int k = 0; k < 3; ++k) {
      if (w.hasForce) used.push_back(forceCols[k]);
      if (w.hasPoint) used.push_back(pointCols[k]);
      if (w.hasTorque) used.push_back(torqueCols[k]);
    }
    checkData(d, data, used);
    for (int k = 0; k < 3; ++k) {
      if (w.hasForce) b.force[k] = makeTimeFunction(data, forceCols[k]);
      if (w.hasPoint) b.point[k] = makeTimeFunction(data, pointCols[k]);
      if (w.hasTorque) b.torque[k] = makeTimeFunction(data, torqueCols[k]);
    }
    forces_.push_back(std::move(b));
  }
}

void ExternalLoads::addInBodyForces(const SimTK::State& s,
                                    SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const {
  const double t = s.getTime();
  for (const BoundForce& b : forces_) {
    const ExternalLoadApplication& w = b.where;
    const SimTK::MobilizedBody& body = model_.getMobilizedBody(w.body);
    const SimTK::Rotation& R_GF = model_.getMobilizedBody(w.forceFrame).getBodyRotation(s);
    if (w.hasForce) {
      const SimTK::Vec3 force_G = R_GF * evaluate(b.force, t);
      SimTK::Vec3 station_B(0);
      if (w.hasPoint)
        station_B = model_.getMobilizedBody(w.pointFrame)
                        .findStationLocationInAnotherBody(s, evaluate(b.point, t), body);
      body.applyForceToBodyPoint(s, station_B, force_G, bodyForces);
    }
    if (w.hasTorque) body.applyBodyTorque(s, R_GF * evaluate(b.torque, t), bodyForces);
  }
}

SimTK::Vec3 ExternalLoads::getForceAtTime(int k, double t) const {
  return forces_[k].where.hasForce ? evaluate(forces_[k].force, t) : SimTK::Vec3(0);
}
SimTK::Vec3 ExternalLoads::getPointAtTime(int k, double t) const {
  return forces_[k].where.hasPoint ? evaluate(forces_[k].point, t) : SimTK::Vec3(0);
}
SimTK::Vec3 ExternalLoads::getTorqueAtTime(int k, double t) const {
  return forces_[k].where.hasTorque ? evaluate(forces_[k].torque, t) : SimTK::Vec3(0);
}

ExternalLoads loadExternalLoads(const Model& model, const std::string& path) {
  const ExternalLoadsDescription d = readExternalLoads(path);
  return ExternalLoads(model, d, readStorage(d.getDataFilePath()));
}

}  // namespace kinesim
