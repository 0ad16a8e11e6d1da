#include "hardening/tool_inputs.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/io/storage.h"
#include "core/io/table.h"
#include "support/test_paths.h"

#if HAVE_KINESIM_TOOL_ID
#include "tools/id/id_settings.h"
#endif

namespace kinesim::test {

namespace {

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) lines.push_back(line);
  return lines;
}

std::string replaceField(const std::string& line, int index, const std::string& value) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
  fields[index] = value;
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) out += (i ? "\t" : "") + fields[i];
  return out;
}

std::string formatNumber(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
}

}  // namespace

size_t writeLongSwingTrc(const std::string& path, int frames) {
  const std::vector<std::string> src =
      splitLines(readFile(getSourcePath("data/leg39/leg39_swing.trc")));
  // Lines 1-5 are the header, then a blank line and the rows.
  std::vector<std::string> rows;
  for (size_t i = 5; i < src.size(); ++i)
    if (src[i].find_first_not_of(" \t\r") != std::string::npos) rows.push_back(src[i]);
  std::string out;
  out.reserve(static_cast<size_t>(frames) * (rows[0].size() + 8) + 4096);
  out += src[0] + "\n" + src[1] + "\n";
  std::string values = replaceField(src[2], 2, std::to_string(frames));
  out += replaceField(values, 7, std::to_string(frames)) + "\n";
  out += src[3] + "\n" + src[4] + "\n\n";
  const int n = static_cast<int>(rows.size());
  for (int f = 0; f < frames; ++f) {
    // 0, 1, ..., n-1, n-2, ..., 1, 0, 1, ...: forward, then back.
    const int k = f % (2 * n - 2);
    const std::string& row = rows[k < n ? k : 2 * n - 2 - k];
    const size_t second = row.find('\t', row.find('\t') + 1);
    out += std::to_string(f + 1) + "\t" + formatNumber(f / 60.0) + row.substr(second) + "\n";
  }
  writeFile(path, out);
  return out.size();
}

void writeLeg39IKSetup(const std::string& setupPath, const std::string& markerFile,
                       const std::string& name) {
  std::string text = readFile(getSourcePath("data/leg39/leg39_swing_IK_Setup.xml"));
  auto replace = [&text](const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("setup template lacks " + from);
    text.replace(at, from.size(), to);
  };
  replace("<model_file>../../models/leg39/leg39.osim</model_file>",
          "<model_file>" + getSourcePath("models/leg39/leg39.osim") + "</model_file>");
  replace("<marker_file>leg39_swing.trc</marker_file>",
          "<marker_file>" + markerFile + "</marker_file>");
  replace("<output_motion_file>leg39_swing_ik.sto</output_motion_file>",
          "<output_motion_file>" + name + "_ik.sto</output_motion_file>");
  replace("name=\"leg39_IKTool\"", "name=\"" + name + "\"");
  writeFile(setupPath, text);
}

void writePendulumIDSetup(const std::string& setupPath, const std::string& name) {
#if HAVE_KINESIM_TOOL_ID
  const std::string dir = setupPath.substr(0, setupPath.find_last_of('/'));
  Table swing({"swing"});
  swing.setName("pendulum_swing");
  swing.setInDegrees(false);
  for (int r = 0; r <= 100; ++r) {
    const double t = r / 100.0;
    swing.appendRow(t, {0.1 + 0.5 * std::sin(2 * t)});
  }
  writeStorage(dir + "/pendulum_swing.sto", swing);
  InverseDynamicsSettings s;
  s.name = name;
  s.modelFile = getSourcePath("tests/data/id/pendulum.osim");
  s.coordinatesFile = "pendulum_swing.sto";
  s.externalLoadsFile = getSourcePath("tests/data/id/pendulum_loads.xml");
  s.resultsDirectory = ".";
  s.outputGenForceFile = name + "_id.sto";
  s.lowpassCutoffFrequency = 6;
  writeInverseDynamicsSettings(setupPath, s);
#else
  (void)setupPath;
  (void)name;
#endif
}

}  // namespace kinesim::test
