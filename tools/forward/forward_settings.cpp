#include "tools/forward/forward_settings.h"

#include <cctype>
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

constexpr const char* kToolElement = "ForwardTool";

// Elements of OpenSim's ForwardTool (and AbstractTool) that Kinesim reads.
const std::set<std::string>& getKnownElements() {
  static const std::set<std::string> known = {"model_file",
                                              "replace_force_set",
                                              "force_set_files",
                                              "results_directory",
                                              "output_precision",
                                              "initial_time",
                                              "final_time",
                                              "solve_for_equilibrium_for_auxiliary_states",
                                              "maximum_number_of_integrator_steps",
                                              "maximum_integrator_step_size",
                                              "minimum_integrator_step_size",
                                              "integrator_error_tolerance",
                                              "AnalysisSet",
                                              "ControllerSet",
                                              "controls_file",
                                              "external_loads_file",
                                              "states_file",
                                              "use_specified_dt",
                                              "integrator",
                                              "report_interval",
                                              "formulation"};
  return known;
}

// Elements OpenSim keeps for old setups and ignores for this tool (or that
// only matter when empty, like the external-loads helpers): no warning.
const std::set<std::string>& getIgnoredElements() {
  static const std::set<std::string> ignored = {"defaults", "external_loads_model_kinematics_file",
                                                "lowpass_cutoff_frequency_for_load_kinematics",
                                                "output_model_file"};
  return ignored;
}

ForwardIntegratorMethod parseIntegrator(const xml::Document& d, const tinyxml2::XMLElement* e) {
  const std::string text = xml::getText(e);
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "rungekuttamerson") return ForwardIntegratorMethod::RungeKuttaMerson;
  if (lower == "rungekuttafeldberg") return ForwardIntegratorMethod::RungeKuttaFeldberg;
  if (lower == "cvode") return ForwardIntegratorMethod::Cvode;
  xml::fail(d, e,
            "is '" + text + "'; use RungeKuttaMerson (OpenSim's), RungeKuttaFeldberg or CVODE.");
}

ForwardFormulation parseFormulation(const xml::Document& d, const tinyxml2::XMLElement* e) {
  const std::string text = xml::getText(e);
  if (text == "independent") return ForwardFormulation::Independent;
  if (text == "full") return ForwardFormulation::Full;
  xml::fail(d, e,
            "is '" + text +
                "'; use independent (integrate the free coordinates only) or full (every "
                "coordinate, with constraint projection).");
}

void readControllers(const xml::Document& d, const tinyxml2::XMLElement* tool, ForwardSettings& s) {
  const tinyxml2::XMLElement* set = xml::findChild(tool, "ControllerSet");
  const tinyxml2::XMLElement* objects = set ? xml::findChild(set, "objects") : nullptr;
  for (const tinyxml2::XMLElement* e :
       objects ? xml::getChildren(objects) : std::vector<const tinyxml2::XMLElement*>()) {
    const std::string type = e->Name();
    if (type != "ControlSetController") {
      s.unsupportedControllers.push_back(type + " '" + xml::getName(e) + "' (" +
                                         xml::describe(d, e) + ")");
      continue;
    }
    ControlSetControllerSettings c;
    const std::string name = xml::getName(e);
    if (!name.empty()) c.name = name;
    c.controlsFile = xml::readString(e, "controls_file");
    c.enabled = xml::readBool(d, e, "enabled", c.enabled);
    if (xml::findChild(e, "isDisabled")) c.enabled = !xml::readBool(d, e, "isDisabled", false);
    s.controllers.push_back(c);
  }
  // Setups older than 10904 name the controls at the top level.
  const std::string legacy = xml::readString(tool, "controls_file");
  if (!legacy.empty()) {
    ControlSetControllerSettings c;
    c.controlsFile = legacy;
    s.controllers.push_back(c);
  }
}

void readAnalyses(const xml::Document& d, const tinyxml2::XMLElement* tool, ForwardSettings& s) {
  const tinyxml2::XMLElement* set = xml::findChild(tool, "AnalysisSet");
  const tinyxml2::XMLElement* objects = set ? xml::findChild(set, "objects") : nullptr;
  if (!objects) return;
  for (const tinyxml2::XMLElement* e : xml::getChildren(objects))
    s.analyses.push_back(std::string(e->Name()) + " '" + xml::getName(e) + "' (" +
                         xml::describe(d, e) + ")");
}

double readFinite(const xml::Document& d, const tinyxml2::XMLElement* tool, const char* name,
                  double fallback) {
  const double v = xml::readDouble(d, tool, name, fallback);
  if (!std::isfinite(v)) xml::fail(d, xml::findChild(tool, name), "must be a finite number.");
  return v;
}

ForwardSettings readFromDocument(const xml::Document& d) {
  const tinyxml2::XMLElement* root = d.getRoot();
  const tinyxml2::XMLElement* tool = root;
  if (std::string(root->Name()) == "OpenSimDocument") tool = xml::findChild(root, kToolElement);
  if (!tool || std::string(tool->Name()) != kToolElement)
    xml::fail(
        d, root,
        std::string("holds no <") + kToolElement + ">; this is not a forward dynamics setup file.");

  ForwardSettings s;
  const std::string name = xml::getName(tool);
  if (!name.empty()) s.name = name;
  s.modelFile = xml::readString(tool, "model_file", s.modelFile);
  s.replaceForceSet = xml::readBool(d, tool, "replace_force_set", s.replaceForceSet);
  s.forceSetFiles = xml::splitWords(xml::readString(tool, "force_set_files"));
  s.resultsDirectory = xml::readString(tool, "results_directory", s.resultsDirectory);
  s.outputPrecision = xml::readInt(d, tool, "output_precision", s.outputPrecision);
  if (s.outputPrecision < 0 || s.outputPrecision > 20)
    xml::fail(d, xml::findChild(tool, "output_precision"),
              "must be between 0 and 20 digits after the decimal point.");
  s.initialTime = readFinite(d, tool, "initial_time", s.initialTime);
  s.finalTime = readFinite(d, tool, "final_time", s.finalTime);
  if (s.finalTime < s.initialTime)
    xml::fail(d, xml::findChild(tool, "final_time"),
              "(" + xml::formatNumber(s.finalTime) + " s) is before <initial_time> (" +
                  xml::formatNumber(s.initialTime) +
                  " s); forward dynamics runs forward in time. Swap the two times.");
  s.solveForEquilibriumForAuxiliaryStates =
      xml::readBool(d, tool, "solve_for_equilibrium_for_auxiliary_states",
                    s.solveForEquilibriumForAuxiliaryStates);
  s.maximumNumberOfIntegratorSteps =
      xml::readInt(d, tool, "maximum_number_of_integrator_steps", s.maximumNumberOfIntegratorSteps);
  if (s.maximumNumberOfIntegratorSteps <= 0)
    xml::fail(d, xml::findChild(tool, "maximum_number_of_integrator_steps"), "must be positive.");
  s.maximumIntegratorStepSize =
      readFinite(d, tool, "maximum_integrator_step_size", s.maximumIntegratorStepSize);
  s.minimumIntegratorStepSize =
      readFinite(d, tool, "minimum_integrator_step_size", s.minimumIntegratorStepSize);
  if (!(s.minimumIntegratorStepSize > 0) ||
      s.minimumIntegratorStepSize > s.maximumIntegratorStepSize)
    xml::fail(d, tool,
              "needs 0 < <minimum_integrator_step_size> <= <maximum_integrator_step_size> (" +
                  xml::formatNumber(s.minimumIntegratorStepSize) + ", " +
                  xml::formatNumber(s.maximumIntegratorStepSize) + ").");
  s.integratorErrorTolerance =
      readFinite(d, tool, "integrator_error_tolerance", s.integratorErrorTolerance);
  if (!(s.integratorErrorTolerance > 0))
    xml::fail(d, xml::findChild(tool, "integrator_error_tolerance"), "must be positive.");
  readAnalyses(d, tool, s);
  readControllers(d, tool, s);
  s.externalLoadsFile = xml::readString(tool, "external_loads_file", s.externalLoadsFile);
  s.statesFile = xml::readString(tool, "states_file", s.statesFile);
  s.useSpecifiedDt = xml::readBool(d, tool, "use_specified_dt", s.useSpecifiedDt);
  if (const tinyxml2::XMLElement* e = xml::findChild(tool, "integrator"))
    s.integrator = parseIntegrator(d, e);
  s.reportInterval = readFinite(d, tool, "report_interval", s.reportInterval);
  if (s.reportInterval < 0)
    xml::fail(d, xml::findChild(tool, "report_interval"),
              "must be 0 (a row per integrator step) or a positive interval in seconds.");
  if (const tinyxml2::XMLElement* e = xml::findChild(tool, "formulation"))
    s.formulation = parseFormulation(d, e);

  std::string unused;
  for (const tinyxml2::XMLElement* c : xml::getChildren(tool)) {
    const std::string n = c->Name();
    if (getKnownElements().count(n) || getIgnoredElements().count(n)) continue;
    unused += (unused.empty() ? "" : ", ") + ("<" + n + ">");
  }
  if (!unused.empty())
    log::warn(xml::describe(d, tool) + ": Kinesim does not use " + unused + "; ignored.");
  if (!s.analyses.empty())
    log::warn(xml::describe(d, tool) + ": the AnalysisSet holds " +
              std::to_string(s.analyses.size()) +
              " analyses; Kinesim's forward tool does not run analyses (they are ignored and "
              "not written back).");
  return s;
}

std::string joinWords(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

const char* getForwardIntegratorName(ForwardIntegratorMethod method) {
  switch (method) {
    case ForwardIntegratorMethod::RungeKuttaMerson:
      return "RungeKuttaMerson";
    case ForwardIntegratorMethod::RungeKuttaFeldberg:
      return "RungeKuttaFeldberg";
    case ForwardIntegratorMethod::Cvode:
      return "CVODE";
  }
  return "?";
}

const char* getForwardFormulationName(ForwardFormulation formulation) {
  return formulation == ForwardFormulation::Independent ? "independent" : "full";
}

std::string ForwardSettings::resolvePath(const std::string& path) const {
  if (setupPath.empty() || path.empty()) return path;
  return resolveRelativeTo(setupPath, path);
}

std::string ForwardSettings::getResultsDirectory() const {
  return std::filesystem::path(resolvePath(resultsDirectory.empty() ? "." : resultsDirectory))
      .lexically_normal()
      .string();
}

std::string ForwardSettings::getStatesOutputPath() const {
  return (std::filesystem::path(getResultsDirectory()) / (name + "_states.sto")).string();
}

std::string ForwardSettings::getControlsOutputPath() const {
  return (std::filesystem::path(getResultsDirectory()) / (name + "_controls.sto")).string();
}

std::string ForwardSettings::getStatesDegreesOutputPath() const {
  return (std::filesystem::path(getResultsDirectory()) / (name + "_states_degrees.mot")).string();
}

bool ForwardSettings::operator==(const ForwardSettings& o) const {
  return name == o.name && modelFile == o.modelFile && replaceForceSet == o.replaceForceSet &&
         forceSetFiles == o.forceSetFiles && resultsDirectory == o.resultsDirectory &&
         outputPrecision == o.outputPrecision && initialTime == o.initialTime &&
         finalTime == o.finalTime &&
         solveForEquilibriumForAuxiliaryStates == o.solveForEquilibriumForAuxiliaryStates &&
         maximumNumberOfIntegratorSteps == o.maximumNumberOfIntegratorSteps &&
         maximumIntegratorStepSize == o.maximumIntegratorStepSize &&
         minimumIntegratorStepSize == o.minimumIntegratorStepSize &&
         integratorErrorTolerance == o.integratorErrorTolerance && controllers == o.controllers &&
         externalLoadsFile == o.externalLoadsFile && statesFile == o.statesFile &&
         useSpecifiedDt == o.useSpecifiedDt && integrator == o.integrator &&
         reportInterval == o.reportInterval && formulation == o.formulation;
}

ForwardSettings readForwardSettings(const std::string& path) {
  ForwardSettings s = readFromDocument(xml::loadDocument(path));
  s.setupPath = path;
  return s;
}

ForwardSettings parseForwardSettings(const std::string& text, const std::string& pathForMessages) {
  ForwardSettings s = readFromDocument(xml::parseDocument(text, pathForMessages));
  s.setupPath = pathForMessages;
  return s;
}

std::string formatForwardSettings(const ForwardSettings& s) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("OpenSimDocument");
  root->SetAttribute("Version", "40000");
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* tool = doc.NewElement(kToolElement);
  tool->SetAttribute("name", s.name.c_str());
  root->InsertEndChild(tool);
  auto add = [&](tinyxml2::XMLElement* parent, const char* element, const std::string& text) {
    tinyxml2::XMLElement* e = doc.NewElement(element);
    if (!text.empty()) e->SetText(text.c_str());
    parent->InsertEndChild(e);
    return e;
  };
  auto number = [](double v) { return xml::formatNumber(v); };
  auto boolean = [](bool v) { return std::string(v ? "true" : "false"); };
  // OpenSim's property order.
  add(tool, "model_file", s.modelFile);
  add(tool, "replace_force_set", boolean(s.replaceForceSet));
  add(tool, "force_set_files", joinWords(s.forceSetFiles));
  add(tool, "results_directory", s.resultsDirectory);
  add(tool, "output_precision", std::to_string(s.outputPrecision));
  add(tool, "initial_time", number(s.initialTime));
  add(tool, "final_time", number(s.finalTime));
  add(tool, "solve_for_equilibrium_for_auxiliary_states",
      boolean(s.solveForEquilibriumForAuxiliaryStates));
  add(tool, "maximum_number_of_integrator_steps", std::to_string(s.maximumNumberOfIntegratorSteps));
  add(tool, "maximum_integrator_step_size", number(s.maximumIntegratorStepSize));
  add(tool, "minimum_integrator_step_size", number(s.minimumIntegratorStepSize));
  add(tool, "integrator_error_tolerance", number(s.integratorErrorTolerance));
  tinyxml2::XMLElement* analyses = add(tool, "AnalysisSet", "");
  analyses->SetAttribute("name", "Analyses");
  add(analyses, "objects", "");
  add(analyses, "groups", "");
  tinyxml2::XMLElement* controllers = add(tool, "ControllerSet", "");
  controllers->SetAttribute("name", "Controllers");
  tinyxml2::XMLElement* objects = add(controllers, "objects", "");
  for (const ControlSetControllerSettings& c : s.controllers) {
    tinyxml2::XMLElement* e = add(objects, "ControlSetController", "");
    e->SetAttribute("name", c.name.c_str());
    add(e, "enabled", boolean(c.enabled));
    add(e, "controls_file", c.controlsFile);
  }
  add(controllers, "groups", "");
  add(tool, "external_loads_file", s.externalLoadsFile);
  add(tool, "states_file", s.statesFile);
  add(tool, "use_specified_dt", boolean(s.useSpecifiedDt));
  // Kinesim's own elements, only when not at their defaults.
  const ForwardSettings defaults;
  if (s.integrator != defaults.integrator)
    add(tool, "integrator", getForwardIntegratorName(s.integrator));
  if (s.reportInterval != defaults.reportInterval)
    add(tool, "report_interval", number(s.reportInterval));
  if (s.formulation != defaults.formulation)
    add(tool, "formulation", getForwardFormulationName(s.formulation));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeForwardSettings(const std::string& path, const ForwardSettings& s) {
  writeFileAtomically(path, formatForwardSettings(s));
}

}  // namespace kinesim
