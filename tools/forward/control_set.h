// OpenSim's ControlSet (section 6.4 of the OpenSim reference): ControlLinear
// curves (nodes of t and value, linear or piecewise constant, extrapolated or
// held) and ControlConstant values, read from and written to OpenSim's XML,
// or made from the columns of a .sto file. Values follow OpenSim's
// ControlLinear rules exactly (section 5.2); nothing is clamped. One
// exception: two linear nodes at one time are a jump (the later value from
// that time on; an end segment of two such nodes is held, not
// extrapolated), where OpenSim divides by zero; reading warns about them.
#pragma once

#include <string>
#include <vector>

#include "core/io/table.h"

namespace kinesim {

struct ControlLinearNode {
  double t = 0;
  double value = 0;
  bool operator==(const ControlLinearNode& o) const { return t == o.t && value == o.value; }
};

enum class ControlType { Linear, Constant };

struct Control {
  ControlType type = ControlType::Linear;
  std::string name;  // an actuator, or "<actuator>.excitation"
  // Control properties (OpenSim's defaults).
  bool isModelControl = true;
  bool extrapolate = true;
  double defaultMin = 0.02;  // optimizer bounds only: not applied in forward dynamics
  double defaultMax = 1.0;
  bool filterOn = false;
  // ControlLinear.
  bool useSteps = false;
  std::vector<ControlLinearNode> xNodes;  // times non-decreasing
  std::vector<ControlLinearNode> minNodes;
  std::vector<ControlLinearNode> maxNodes;
  double kp = 100;
  double kv = 20;
  // ControlConstant.
  double value = 0;

  // The control at time t (OpenSim's getControlValue). A ControlLinear
  // without nodes gives NaN.
  double calcValue(double t) const;
  // The actuator name the control is for: the name without a trailing
  // ".excitation".
  std::string getActuatorName() const;

  bool operator==(const Control& o) const;
  bool operator!=(const Control& o) const { return !(*this == o); }
};

struct ControlSet {
  std::string name = "Control Set";
  std::vector<Control> controls;

  // Index of the control with exactly this name, or -1.
  int findControl(const std::string& controlName) const;
  bool operator==(const ControlSet& o) const { return name == o.name && controls == o.controls; }
  bool operator!=(const ControlSet& o) const { return !(*this == o); }
};

// Reads <OpenSimDocument><ControlSet> (or a bare <ControlSet> root): every
// ControlLinear and ControlConstant in <objects>, with all their
// properties; a <defaults> block is skipped. Throws kinesim::Error naming the
// file, line and element for malformed values, unknown control types and
// node times that decrease.
ControlSet readControlSet(const std::string& path);
ControlSet parseControlSet(const std::string& text, const std::string& pathForMessages);

// One ControlLinear per column of a storage table (linear, extrapolated, the
// defaults otherwise), one node per row, as OpenSim builds a ControlSet from
// a .sto. Rows with equal times keep the last value, as OpenSim's
// setControlValue does.
ControlSet makeControlSetFromTable(const Table& table);

// A controls file as ControlSetController loads it: a .sto storage when the
// name contains ".sto", an XML ControlSet otherwise.
ControlSet readControlsFile(const std::string& path);

// Writes every control with every property, numbers in their shortest exact
// form, so that reading the file back gives an equal ControlSet (and writing
// that again gives the same bytes). Written atomically.
std::string formatControlSet(const ControlSet& set);
void writeControlSet(const std::string& path, const ControlSet& set);

}  // namespace kinesim
