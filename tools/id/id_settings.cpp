#include "tools/id/id_settings.h"

#include <cmath>
#include <filesystem>
#include <set>

#include <tinyxml2.h>

#include "core/error.h"
#include "core/io/file_util.h"
#include "core/io/xml.h"
#include "core/log.h"

namespace kinesim {

namespace {

constexpr const char* kToolElement = "InverseDynamicsTool";

// Elements of OpenSim's InverseDynamicsTool (and its DynamicsTool base) that
// Kinesim reads.
const std::set<std::string>& getKnownElements() {
  static const std::set<std::string> known = {"results_directory",
                                              "model_file",
                                              "time_range",
                                              "forces_to_exclude",
                                              "external_loads_file",
                                              "coordinates_file",
                                              "lowpass_cutoff_frequency_for_coordinates",
                                              "output_gen_force_file",
                                              "joints_to_report_body_forces",
                                              "output_body_forces_file"};
  return known;
}

// Old or unused elements OpenSim itself ignores for this tool: no warning.
const std::set<std::string>& getIgnoredElements() {
  static const std::set<std::string> ignored = {"coordinates_in_degrees", "defaults",
                                                "replace_force_set", "force_set_files"};
  return ignored;
}

std::string addStoExtensionIfNone(const std::string& name) {
  return std::filesystem::path(name).has_extension() ? name : name + ".sto";
}

InverseDynamicsSettings readFromDocument(const xml::Document& d) {
  const tinyxml2::XMLElement* root = d.getRoot();
  const tinyxml2::XMLElement* tool = root;
  if (std::string(root->Name()) == "OpenSimDocument") tool = xml::findChild(root, kToolElement);
  if (!tool || std::string(tool->Name()) != kToolElement)
    xml::fail(d, root,
              std::string("holds no <") + kToolElement +
                  ">; this is not an inverse dynamics setup file.");

  InverseDynamicsSettings s;
  const std::string name = xml::getName(tool);
  if (!name.empty()) s.name = name;
  s.modelFile = xml::readString(tool, "model_file", s.modelFile);
  s.coordinatesFile = xml::readString(tool, "coordinates_file", s.coordinatesFile);
  s.externalLoadsFile = xml::readString(tool, "external_loads_file", s.externalLoadsFile);
  s.resultsDirectory = xml::readString(tool, "results_directory", s.resultsDirectory);
  s.outputGenForceFile = xml::readString(tool, "output_gen_force_file", s.outputGenForceFile);
  s.outputBodyForcesFile = xml::readString(tool, "output_body_forces_file", s.outputBodyForcesFile);
  s.lowpassCutoffFrequency = xml::readDouble(d, tool, "lowpass_cutoff_frequency_for_coordinates",
                                             s.lowpassCutoffFrequency);
  if (std::isnan(s.lowpassCutoffFrequency))
    xml::fail(d, xml::findChild(tool, "lowpass_cutoff_frequency_for_coordinates"),
              "is NaN; give a frequency in Hz, or -1 for no filtering.");
  const std::vector<double> range =
      xml::readVector(d, tool, "time_range", {s.timeRange[0], s.timeRange[1]});
  const tinyxml2::XMLElement* rangeElement = xml::findChild(tool, "time_range");
  if (range.size() != 2)
    xml::fail(d, rangeElement,
              "must hold two times (start and end), found " + std::to_string(range.size()) + ".");
  if (std::isnan(range[0]) || std::isnan(range[1]) || range[0] > range[1])
    xml::fail(d, rangeElement, "must hold a start time no later than its end time.");
  s.timeRange = {range[0], range[1]};
  s.forcesToExclude = xml::splitWords(xml::readString(tool, "forces_to_exclude"));
  s.jointsToReportBodyForces =
      xml::splitWords(xml::readString(tool, "joints_to_report_body_forces"));

  std::string unused;
  for (const tinyxml2::XMLElement* c : xml::getChildren(tool)) {
    const std::string n = c->Name();
    if (getKnownElements().count(n) || getIgnoredElements().count(n)) continue;
    unused += (unused.empty() ? "" : ", ") + ("<" + n + ">");
  }
  if (!unused.empty())
    log::warn(xml::describe(d, tool) + ": Kinesim does not use " + unused + "; ignored.");
  return s;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::string InverseDynamicsSettings::resolvePath(const std::string& path) const {
  if (setupPath.empty() || path.empty()) return path;
  return resolveRelativeTo(setupPath, path);
}

std::string InverseDynamicsSettings::getGenForceOutputPath() const {
  const std::filesystem::path dir(resolvePath(resultsDirectory.empty() ? "." : resultsDirectory));
  return (dir / addStoExtensionIfNone(outputGenForceFile)).lexically_normal().string();
}

std::string InverseDynamicsSettings::getBodyForcesOutputPath() const {
  const std::filesystem::path dir(resolvePath(resultsDirectory.empty() ? "." : resultsDirectory));
  return (dir / addStoExtensionIfNone(outputBodyForcesFile)).lexically_normal().string();
}

bool InverseDynamicsSettings::operator==(const InverseDynamicsSettings& o) const {
  return name == o.name && modelFile == o.modelFile && coordinatesFile == o.coordinatesFile &&
         externalLoadsFile == o.externalLoadsFile && resultsDirectory == o.resultsDirectory &&
         outputGenForceFile == o.outputGenForceFile &&
         outputBodyForcesFile == o.outputBodyForcesFile &&
         lowpassCutoffFrequency == o.lowpassCutoffFrequency && timeRange == o.timeRange &&
         forcesToExclude == o.forcesToExclude &&
         jointsToReportBodyForces == o.jointsToReportBodyForces;
}

InverseDynamicsSettings readInverseDynamicsSettings(const std::string& path) {
  InverseDynamicsSettings s = readFromDocument(xml::loadDocument(path));
  s.setupPath = path;
  return s;
}

InverseDynamicsSettings parseInverseDynamicsSettings(const std::string& text,
                                                     const std::string& pathForMessages) {
  InverseDynamicsSettings s = readFromDocument(xml::parseDocument(text, pathForMessages));
  s.setupPath = pathForMessages;
  return s;
}

std::string formatInverseDynamicsSettings(const InverseDynamicsSettings& s) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("OpenSimDocument");
  root->SetAttribute("Version", "40000");
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* tool = doc.NewElement(kToolElement);
  tool->SetAttribute("name", s.name.c_str());
  root->InsertEndChild(tool);
  auto add = [&](const char* element, const std::string& text) {
    tinyxml2::XMLElement* e = doc.NewElement(element);
    if (!text.empty()) e->SetText(text.c_str());
    tool->InsertEndChild(e);
  };
  // OpenSim's property order.
  add("results_directory", s.resultsDirectory);
  add("model_file", s.modelFile);
  add("time_range", xml::formatNumber(s.timeRange[0]) + " " + xml::formatNumber(s.timeRange[1]));
  add("forces_to_exclude", joinWords(s.forcesToExclude));
  add("external_loads_file", s.externalLoadsFile);
  add("coordinates_file", s.coordinatesFile);
  add("lowpass_cutoff_frequency_for_coordinates", xml::formatNumber(s.lowpassCutoffFrequency));
  add("output_gen_force_file", s.outputGenForceFile);
  add("joints_to_report_body_forces", joinWords(s.jointsToReportBodyForces));
  add("output_body_forces_file", s.outputBodyForcesFile);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeInverseDynamicsSettings(const std::string& path, const InverseDynamicsSettings& s) {
  writeFileAtomically(path, formatInverseDynamicsSettings(s));
}

}  // namespace kinesim
