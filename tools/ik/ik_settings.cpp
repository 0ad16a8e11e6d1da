#include "tools/ik/ik_settings.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/io/file_util.h"
#include "core/io/xml.h"
#include "core/log.h"

namespace kinesim {

namespace {

using Element = tinyxml2::XMLElement;

const char* const kToolElement = "InverseKinematicsTool";

// OpenSim writes "Unassigned" for a file property that was never set.
std::string readPath(const Element* tool, const char* name) {
  const std::string s = xml::readString(tool, name);
  return s == "Unassigned" ? std::string() : s;
}

double readWeight(const xml::Document& d, const Element* task, const char* name) {
  const Element* e = xml::findChild(task, name);
  const double w = xml::readDouble(d, task, name, 0.0);
  if (!std::isfinite(w) || w < 0)
    xml::fail(d, e ? e : task,
              "has the weight " + xml::formatNumber(w) +
                  "; a task weight must be a finite number >= 0 (0 turns the task off).");
  return w;
}

IKCoordinateValueType parseValueType(const xml::Document& d, const Element* e,
                                     const std::string& text) {
  for (IKCoordinateValueType t :
       {IKCoordinateValueType::DefaultValue, IKCoordinateValueType::ManualValue,
        IKCoordinateValueType::FromFile})
    if (text == getIKCoordinateValueTypeName(t)) return t;
  xml::fail(d, e,
            "'" + text + "' is not a value_type; use default_value, manual_value or from_file.");
}

void readTasks(const xml::Document& d, const Element* taskSet, InverseKinematicsSettings& s) {
  s.taskSetName = xml::getName(taskSet);
  for (const Element* e : xml::getChildren(xml::findChild(taskSet, "objects"))) {
    const std::string type = e->Name();
    IKTask t;
    if (type == "IKMarkerTask") {
      t.type = IKTaskType::Marker;
    } else if (type == "IKCoordinateTask") {
      t.type = IKTaskType::Coordinate;
    } else {
      log::warn(xml::describe(d, e) + ": not an IKMarkerTask or IKCoordinateTask; ignored.");
      continue;
    }
    t.name = xml::getName(e);
    if (t.name.empty()) xml::fail(d, e, "has no name attribute; name the marker or coordinate.");
    t.apply = xml::readBool(d, e, "apply", true);
    t.weight = readWeight(d, e, "weight");
    if (t.type == IKTaskType::Coordinate) {
      if (const Element* v = xml::findChild(e, "value_type"))
        if (!xml::getText(v).empty()) t.valueType = parseValueType(d, v, xml::getText(v));
      t.value = xml::readDouble(d, e, "value", 0.0);
      if (!std::isfinite(t.value))
        xml::fail(d, xml::findChild(e, "value"), "must be a finite number.");
    }
    if (s.findTask(t.type, t.name))
      xml::fail(d, e, "is listed twice; keep one task per marker or coordinate.");
    s.tasks.push_back(t);
  }
}

// An IKTaskSet inline, or in the file its file="..." attribute names.
void readTaskSet(const xml::Document& d, const Element* taskSet, InverseKinematicsSettings& s) {
  const char* file = taskSet->Attribute("file");
  if (!file || std::string(file).empty() || std::string(file) == "Unassigned") {
    readTasks(d, taskSet, s);
    return;
  }
  const std::string path = resolveRelativeTo(d.path, file);
  xml::Document td;
  try {
    td = xml::loadDocument(path);
  } catch (const Error& error) {
    xml::fail(d, taskSet,
              std::string("names the task-set file '") + file +
                  "', which cannot be read: " + error.what());
  }
  const Element* root = td.getRoot();
  const Element* set =
      std::string(root->Name()) == "IKTaskSet" ? root : root->FirstChildElement("IKTaskSet");
  if (!set) xml::fail(td, root, "holds no <IKTaskSet>.");
  readTasks(td, set, s);
}

void readTimeRange(const xml::Document& d, const Element* tool, InverseKinematicsSettings& s) {
  const Element* e = xml::findChild(tool, "time_range");
  if (!e) return;
  const std::string text = xml::getText(e);
  if (text.empty()) {
    // OpenSim ignores an empty list property with this warning and keeps
    // the default (the whole marker file).
    log::warn(xml::describe(d, e) + " is empty; the whole time range of the marker file is used.");
    return;
  }
  const std::vector<double> v = xml::parseNumbers(d, e, text);
  if (v.size() != 2)
    xml::fail(d, e,
              "needs two numbers, start and end time, found " + std::to_string(v.size()) + ".");
  if (std::isnan(v[0]) || std::isnan(v[1]) || v[0] > v[1])
    xml::fail(d, e,
              "'" + text +
                  "' is not a time range: give the start time, then an end time "
                  "that is not before it.");
  s.timeRange = {v[0], v[1]};
}

std::string formatBool(bool b) { return b ? "true" : "false"; }

// Numbers as OpenSim writes them: shortest round-trip text, Inf for infinity.
std::string formatValue(double v) {
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  return xml::formatNumber(v);
}

}  // namespace

const char* getIKCoordinateValueTypeName(IKCoordinateValueType type) {
  switch (type) {
    case IKCoordinateValueType::DefaultValue:
      return "default_value";
    case IKCoordinateValueType::ManualValue:
      return "manual_value";
    case IKCoordinateValueType::FromFile:
      return "from_file";
  }
  return "default_value";
}

const char* getIKSolverMethodName(IKSolverMethod method) {
  return method == IKSolverMethod::SimbodyAssembler ? "simbody_assembler" : "fast";
}

bool IKTask::operator==(const IKTask& o) const {
  const bool coordinate = type == IKTaskType::Coordinate;
  return type == o.type && name == o.name && apply == o.apply && weight == o.weight &&
         (!coordinate || (valueType == o.valueType && value == o.value));
}

std::string InverseKinematicsSettings::resolvePath(const std::string& path) const {
  return resolveRelativeTo(setupFile, path);
}

std::string InverseKinematicsSettings::getMarkerErrorsPath() const {
  const std::string dir = resultsDirectory.empty() ? "." : resultsDirectory;
  return resolvePath((std::filesystem::path(dir) / (name + "_ik_marker_errors.sto")).string());
}

std::string InverseKinematicsSettings::getMarkerLocationsPath() const {
  const std::string dir = resultsDirectory.empty() ? "." : resultsDirectory;
  return resolvePath(
      (std::filesystem::path(dir) / (name + "_ik_model_marker_locations.sto")).string());
}

const IKTask* InverseKinematicsSettings::findTask(IKTaskType type, const std::string& n) const {
  for (const IKTask& t : tasks)
    if (t.type == type && t.name == n) return &t;
  return nullptr;
}

IKTask* InverseKinematicsSettings::updTask(IKTaskType type, const std::string& n) {
  for (IKTask& t : tasks)
    if (t.type == type && t.name == n) return &t;
  return nullptr;
}

bool InverseKinematicsSettings::operator==(const InverseKinematicsSettings& o) const {
  return name == o.name && modelFile == o.modelFile && markerFile == o.markerFile &&
         coordinateFile == o.coordinateFile && outputMotionFile == o.outputMotionFile &&
         resultsDirectory == o.resultsDirectory && constraintWeight == o.constraintWeight &&
         accuracy == o.accuracy && solver == o.solver && taskSetName == o.taskSetName &&
         tasks == o.tasks && timeRange == o.timeRange && reportErrors == o.reportErrors &&
         reportMarkerLocations == o.reportMarkerLocations;
}

InverseKinematicsSettings readInverseKinematicsSettings(const std::string& path) {
  return parseInverseKinematicsSettings(xml::readXmlText(path), path);
}

InverseKinematicsSettings parseInverseKinematicsSettings(const std::string& text,
                                                         const std::string& pathForMessages) {
  const xml::Document d = xml::parseDocument(text, pathForMessages);
  const Element* root = d.getRoot();
  const Element* tool = root;
  if (std::string(root->Name()) == "OpenSimDocument") tool = root->FirstChildElement();
  if (!tool || std::string(tool->Name()) != kToolElement)
    xml::fail(d, tool ? tool : root,
              std::string("is not an inverse kinematics setup; expected <") + kToolElement +
                  "> inside <OpenSimDocument>.");
  InverseKinematicsSettings s;
  s.setupFile = pathForMessages;
  const std::string name = xml::getName(tool);
  if (!name.empty()) s.name = name;
  s.resultsDirectory = readPath(tool, "results_directory");
  s.modelFile = readPath(tool, "model_file");
  s.markerFile = readPath(tool, "marker_file");
  s.coordinateFile = readPath(tool, "coordinate_file");
  s.outputMotionFile = readPath(tool, "output_motion_file");
  s.constraintWeight = xml::readDouble(d, tool, "constraint_weight", s.constraintWeight);
  if (std::isnan(s.constraintWeight) || s.constraintWeight < 0)
    xml::fail(d, xml::findChild(tool, "constraint_weight"),
              "must be a number >= 0, or Infinity to hold the constraints exactly.");
  s.accuracy = xml::readDouble(d, tool, "accuracy", s.accuracy);
  if (!(s.accuracy > 0) || !std::isfinite(s.accuracy))
    xml::fail(d, xml::findChild(tool, "accuracy"), "must be a finite number > 0 (e.g. 1e-5).");
  if (const Element* e = xml::findChild(tool, "solver")) {
    const std::string text = xml::getText(e);
    if (text == getIKSolverMethodName(IKSolverMethod::SimbodyAssembler))
      s.solver = IKSolverMethod::SimbodyAssembler;
    else if (!text.empty() && text != getIKSolverMethodName(IKSolverMethod::Fast))
      xml::fail(d, e,
                "'" + text +
                    "' is not a solver; use fast (Kinesim's default) or simbody_assembler "
                    "(Simbody's Assembler, as OpenSim solves).");
  }
  if (const Element* ts = xml::findChild(tool, "IKTaskSet")) readTaskSet(d, ts, s);
  readTimeRange(d, tool, s);
  s.reportErrors = xml::readBool(d, tool, "report_errors", s.reportErrors);
  s.reportMarkerLocations =
      xml::readBool(d, tool, "report_marker_locations", s.reportMarkerLocations);
  return s;
}

void validateInverseKinematicsSettings(const InverseKinematicsSettings& s) {
  const std::string where = s.setupFile.empty() ? s.name : s.setupFile;
  if (std::isnan(s.constraintWeight) || s.constraintWeight < 0)
    throw Error(where + ": the constraint weight " + formatValue(s.constraintWeight) +
                " must be >= 0, or Infinity to hold the constraints exactly.");
  if (!(s.accuracy > 0) || !std::isfinite(s.accuracy))
    throw Error(where + ": the accuracy " + formatValue(s.accuracy) + " must be a number > 0.");
  if (std::isnan(s.timeRange[0]) || std::isnan(s.timeRange[1]) || s.timeRange[0] > s.timeRange[1])
    throw Error(where + ": the time range " + formatValue(s.timeRange[0]) + " " +
                formatValue(s.timeRange[1]) + " is not in order; give the start time first.");
  std::set<std::pair<int, std::string>> seen;
  for (const IKTask& t : s.tasks) {
    const char* kind = t.type == IKTaskType::Marker ? "marker" : "coordinate";
    if (t.name.empty()) throw Error(where + ": a " + std::string(kind) + " task has no name.");
    if (!std::isfinite(t.weight) || t.weight < 0)
      throw Error(where + ": the " + kind + " task '" + t.name + "' has the weight " +
                  formatValue(t.weight) + "; a weight must be a finite number >= 0.");
    if (t.type == IKTaskType::Coordinate && !std::isfinite(t.value))
      throw Error(where + ": the coordinate task '" + t.name + "' has a value that is not finite.");
    if (!seen.insert({static_cast<int>(t.type), t.name}).second)
      throw Error(where + ": the " + std::string(kind) + " task '" + t.name + "' is listed twice.");
  }
}

std::string formatInverseKinematicsSettings(const InverseKinematicsSettings& s) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\" "));
  tinyxml2::XMLElement* root = doc.NewElement("OpenSimDocument");
  root->SetAttribute("Version", "40000");
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* tool = doc.NewElement(kToolElement);
  tool->SetAttribute("name", s.name.c_str());
  root->InsertEndChild(tool);
  auto add = [&](tinyxml2::XMLElement* parent, const char* name, const std::string& text) {
    tinyxml2::XMLElement* e = doc.NewElement(name);
    if (!text.empty()) e->SetText(text.c_str());
    parent->InsertEndChild(e);
    return e;
  };
  add(tool, "results_directory", s.resultsDirectory);
  add(tool, "model_file", s.modelFile);
  add(tool, "constraint_weight", formatValue(s.constraintWeight));
  add(tool, "accuracy", formatValue(s.accuracy));
  if (s.solver != IKSolverMethod::Fast) add(tool, "solver", getIKSolverMethodName(s.solver));
  tinyxml2::XMLElement* taskSet = add(tool, "IKTaskSet", "");
  if (!s.taskSetName.empty()) taskSet->SetAttribute("name", s.taskSetName.c_str());
  tinyxml2::XMLElement* objects = add(taskSet, "objects", "");
  for (const IKTask& t : s.tasks) {
    const bool marker = t.type == IKTaskType::Marker;
    tinyxml2::XMLElement* e = add(objects, marker ? "IKMarkerTask" : "IKCoordinateTask", "");
    e->SetAttribute("name", t.name.c_str());
    add(e, "apply", formatBool(t.apply));
    add(e, "weight", formatValue(t.weight));
    if (!marker) {
      add(e, "value_type", getIKCoordinateValueTypeName(t.valueType));
      add(e, "value", formatValue(t.value));
    }
  }
  add(taskSet, "groups", "");
  add(tool, "marker_file", s.markerFile);
  add(tool, "coordinate_file", s.coordinateFile);
  add(tool, "time_range", formatValue(s.timeRange[0]) + " " + formatValue(s.timeRange[1]));
  add(tool, "report_errors", formatBool(s.reportErrors));
  add(tool, "output_motion_file", s.outputMotionFile);
  add(tool, "report_marker_locations", formatBool(s.reportMarkerLocations));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeInverseKinematicsSettings(const std::string& path, const InverseKinematicsSettings& s) {
  validateInverseKinematicsSettings(s);
  writeFileAtomically(path, formatInverseKinematicsSettings(s));
}

}  // namespace kinesim
