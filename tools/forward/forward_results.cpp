#include "tools/forward/forward_results.h"

#include <filesystem>

#include "core/io/storage.h"

namespace kinesim {

namespace {

// <dir>/<name><suffix><ext> that does not exist yet: ".partial", then
// ".partial.1", ".partial.2", ...
std::string findFreePartialPath(const std::string& dir, const std::string& base,
                                const std::string& ext) {
  namespace fs = std::filesystem;
  for (int k = 0;; ++k) {
    const std::string name = base + ".partial" + (k ? "." + std::to_string(k) : "") + ext;
    const fs::path p = fs::path(dir) / name;
    if (!fs::exists(p)) return p.string();
  }
}

}  // namespace

Table makeStatesTable(const std::string& name, const StateLayout& layout) {
  Table t(layout.getPaths());
  t.setName(name);
  t.setInDegrees(false);
  return t;
}

Table makeControlsTable(const Model& model) {
  std::vector<std::string> labels;
  for (int a = 0; a < model.getNumActuators(); ++a) labels.push_back(model.getActuator(a).name);
  Table t(labels);
  t.setName("controls");
  t.setInDegrees(false);
  return t;
}

Table makeStatesDegreesTable(const StateLayout& layout, const Table& states) {
  Table t(states.getLabels());
  t.setName(states.getName());
  t.setInDegrees(true);
  t.reserveRows(states.getNumRows());
  const int n = states.getNumColumns();
  std::vector<double> row(n);
  for (int r = 0; r < states.getNumRows(); ++r) {
    for (int c = 0; c < n; ++c) {
      const double v = states.getValue(r, c);
      row[c] = layout.getVariable(c).isRotational ? v * (180.0 / SimTK::Pi) : v;
    }
    t.appendRow(states.getTime(r), row);
  }
  return t;
}

std::vector<std::string> writeForwardResults(const ForwardSettings& settings,
                                             const ForwardResults& results) {
  std::filesystem::create_directories(settings.getResultsDirectory());
  StorageWriteOptions o;
  o.precision = settings.outputPrecision;
  const std::vector<std::string> paths = {settings.getStatesOutputPath(),
                                          settings.getControlsOutputPath(),
                                          settings.getStatesDegreesOutputPath()};
  writeStorage(paths[0], results.states, o);
  writeStorage(paths[1], results.controls, o);
  o.simmHeader = true;
  writeStorage(paths[2], results.statesDegrees, o);
  return paths;
}

std::vector<std::string> writeForwardPartialResults(const ForwardSettings& settings,
                                                    const ForwardResults& results) {
  const std::string dir = settings.getResultsDirectory();
  std::filesystem::create_directories(dir);
  StorageWriteOptions o;
  o.precision = settings.outputPrecision;
  const std::vector<std::string> paths = {
      findFreePartialPath(dir, settings.name + "_states", ".sto"),
      findFreePartialPath(dir, settings.name + "_controls", ".sto")};
  writeStorage(paths[0], results.states, o);
  writeStorage(paths[1], results.controls, o);
  return paths;
}

}  // namespace kinesim
