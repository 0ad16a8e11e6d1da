#include "tools/forward/control_set.h"

#include <cmath>
#include <limits>

#include <tinyxml2.h>

#include "core/error.h"
#include "core/io/file_util.h"
#include "core/io/storage.h"
#include "core/io/xml.h"
#include "core/log.h"

namespace kinesim {

namespace {

const std::string kExcitationSuffix = ".excitation";

// OpenSim's Interpolate: the straight line through (t1, v1) and (t2, v2)
// evaluated at t, computed in the same order so results are bit-identical.
// Equal node times would divide by zero, as in OpenSim: calcLinearValue
// never passes them.
double interpolate(double t1, double v1, double t2, double v2, double t) {
  const double slope = (v2 - v1) / (t2 - t1);
  return v1 + slope * (t - t1);
}

// OpenSim's ControlLinear::searchBinary: the index of the node at or before t
// (for distinct times, the last node with t_i <= t), or -1 before the first.
int searchNodes(const std::vector<ControlLinearNode>& nodes, double t) {
  const int size = static_cast<int>(nodes.size());
  if (size == 0) return -1;
  int lo = 0, hi = size - 1, mid = -1;
  while (lo <= hi) {
    mid = (lo + hi) / 2;
    if (t < nodes[mid].t)
      hi = mid - 1;
    else if (nodes[mid].t < t)
      lo = mid + 1;
    else
      break;
  }
  if (t < nodes[mid].t) --mid;
  return mid < 0 ? -1 : mid;
}

double calcLinearValue(const Control& c, double t) {
  const std::vector<ControlLinearNode>& n = c.xNodes;
  const int size = static_cast<int>(n.size());
  if (size == 0) return std::numeric_limits<double>::quiet_NaN();
  const bool extrapolate = !c.useSteps && c.extrapolate;
  int i = searchNodes(n, t);
  // Two nodes at one time are a jump (OpenSim divides by zero there and
  // gives NaN): the value before it comes from the segment ending at the
  // first of them, from that time on from the segment starting at the last;
  // a vertical end segment is not extrapolated (its end value is held).
  if (i < 0) {
    if (!extrapolate || size == 1 || n[1].t == n[0].t) return n[0].value;
    return interpolate(n[0].t, n[0].value, n[1].t, n[1].value, t);
  }
  if (!c.useSteps)
    while (i < size - 1 && n[i + 1].t == n[i].t) ++i;
  if (i >= size - 1) {
    if (!extrapolate || size == 1 || n[size - 2].t == n[size - 1].t) return n[size - 1].value;
    return interpolate(n[size - 2].t, n[size - 2].value, n[size - 1].t, n[size - 1].value, t);
  }
  if (!c.useSteps) return interpolate(n[i].t, n[i].value, n[i + 1].t, n[i + 1].value, t);
  // Piecewise constant: node i+1's value holds on (t_i, t_{i+1}].
  return t == n[i].t ? n[i].value : n[i + 1].value;
}

// ---- Reading --------------------------------------------------------------

std::vector<ControlLinearNode> readNodes(const xml::Document& d, const tinyxml2::XMLElement* parent,
                                         const char* element, const std::string& controlName) {
  std::vector<ControlLinearNode> nodes;
  const tinyxml2::XMLElement* list = xml::findChild(parent, element);
  if (!list) return nodes;
  for (const tinyxml2::XMLElement* e : xml::getChildren(list)) {
    if (std::string(e->Name()) != "ControlLinearNode")
      xml::fail(d, e,
                "is not a <ControlLinearNode>; <" + std::string(element) + "> of ControlLinear '" +
                    controlName + "' holds only those.");
    ControlLinearNode node;
    node.t = xml::readDouble(d, e, "t", 0.0);
    node.value = xml::readDouble(d, e, "value", 0.0);
    if (std::isnan(node.t)) xml::fail(d, e, "has a time <t> of NaN.");
    if (!nodes.empty() && node.t < nodes.back().t)
      xml::fail(d, e,
                "of ControlLinear '" + controlName + "' is at t = " + xml::formatNumber(node.t) +
                    ", before the node preceding it (t = " + xml::formatNumber(nodes.back().t) +
                    "); node times must not decrease.");
    if (!nodes.empty() && node.t == nodes.back().t)
      log::warn(xml::describe(d, e) + " of ControlLinear '" + controlName +
                "' is at t = " + xml::formatNumber(node.t) +
                ", the time of the node before it: the control jumps from " +
                xml::formatNumber(nodes.back().value) + " to " + xml::formatNumber(node.value) +
                " there (the later value from that time on; OpenSim's value at that instant "
                "is not a number). Give the nodes distinct times if that is not meant.");
    nodes.push_back(node);
  }
  return nodes;
}

Control readControl(const xml::Document& d, const tinyxml2::XMLElement* e) {
  const std::string type = e->Name();
  Control c;
  if (type == "ControlLinear")
    c.type = ControlType::Linear;
  else if (type == "ControlConstant")
    c.type = ControlType::Constant;
  else
    xml::fail(d, e,
              "is a control type Kinesim does not know; a ControlSet for forward dynamics holds "
              "<ControlLinear> and <ControlConstant> controls.");
  c.name = xml::getName(e);
  if (c.name.empty()) xml::fail(d, e, "has no name; give the actuator it controls.");
  c.isModelControl = xml::readBool(d, e, "is_model_control", c.isModelControl);
  c.extrapolate = xml::readBool(d, e, "extrapolate", c.extrapolate);
  c.defaultMin = xml::readDouble(d, e, "default_min", c.defaultMin);
  c.defaultMax = xml::readDouble(d, e, "default_max", c.defaultMax);
  c.filterOn = xml::readBool(d, e, "filter_on", c.filterOn);
  if (c.type == ControlType::Linear) {
    c.useSteps = xml::readBool(d, e, "use_steps", c.useSteps);
    c.xNodes = readNodes(d, e, "x_nodes", c.name);
    c.minNodes = readNodes(d, e, "min_nodes", c.name);
    c.maxNodes = readNodes(d, e, "max_nodes", c.name);
    c.kp = xml::readDouble(d, e, "kp", c.kp);
    c.kv = xml::readDouble(d, e, "kv", c.kv);
  } else {
    c.value = xml::readDouble(d, e, "value", c.value);
  }
  return c;
}

ControlSet readFromDocument(const xml::Document& d) {
  const tinyxml2::XMLElement* root = d.getRoot();
  const tinyxml2::XMLElement* setElement = root;
  if (std::string(root->Name()) == "OpenSimDocument")
    setElement = xml::findChild(root, "ControlSet");
  if (!setElement || std::string(setElement->Name()) != "ControlSet")
    xml::fail(d, root, "holds no <ControlSet>; this is not a controls file.");
  ControlSet set;
  const std::string name = xml::getName(setElement);
  if (!name.empty()) set.name = name;
  const tinyxml2::XMLElement* objects = xml::findChild(setElement, "objects");
  if (!objects) return set;
  for (const tinyxml2::XMLElement* e : xml::getChildren(objects)) {
    Control c = readControl(d, e);
    if (set.findControl(c.name) >= 0)
      log::warn(xml::describe(d, e) + ": a second control named '" + c.name +
                "'; the first one is used, as OpenSim does.");
    set.controls.push_back(std::move(c));
  }
  return set;
}

// ---- Writing --------------------------------------------------------------

class ControlWriter {
 public:
  explicit ControlWriter(tinyxml2::XMLDocument& doc) : doc_(doc) {}

  void add(tinyxml2::XMLElement* parent, const char* element, const std::string& text) {
    tinyxml2::XMLElement* e = doc_.NewElement(element);
    if (!text.empty()) e->SetText(text.c_str());
    parent->InsertEndChild(e);
  }
  void addBool(tinyxml2::XMLElement* parent, const char* element, bool value) {
    add(parent, element, value ? "true" : "false");
  }
  void addNumber(tinyxml2::XMLElement* parent, const char* element, double value) {
    add(parent, element, xml::formatNumber(value));
  }
  void addNodes(tinyxml2::XMLElement* parent, const char* element,
                const std::vector<ControlLinearNode>& nodes) {
    tinyxml2::XMLElement* list = doc_.NewElement(element);
    for (const ControlLinearNode& n : nodes) {
      tinyxml2::XMLElement* node = doc_.NewElement("ControlLinearNode");
      addNumber(node, "t", n.t);
      addNumber(node, "value", n.value);
      list->InsertEndChild(node);
    }
    parent->InsertEndChild(list);
  }

  void addControl(tinyxml2::XMLElement* objects, const Control& c) {
    const bool linear = c.type == ControlType::Linear;
    tinyxml2::XMLElement* e = doc_.NewElement(linear ? "ControlLinear" : "ControlConstant");
    e->SetAttribute("name", c.name.c_str());
    addBool(e, "is_model_control", c.isModelControl);
    addBool(e, "extrapolate", c.extrapolate);
    addNumber(e, "default_min", c.defaultMin);
    addNumber(e, "default_max", c.defaultMax);
    addBool(e, "filter_on", c.filterOn);
    if (linear) {
      addBool(e, "use_steps", c.useSteps);
      addNodes(e, "x_nodes", c.xNodes);
      addNodes(e, "min_nodes", c.minNodes);
      addNodes(e, "max_nodes", c.maxNodes);
      addNumber(e, "kp", c.kp);
      addNumber(e, "kv", c.kv);
    } else {
      addNumber(e, "value", c.value);
    }
    objects->InsertEndChild(e);
  }

 private:
  tinyxml2::XMLDocument& doc_;
};

}  // namespace

double Control::calcValue(double t) const {
  return type == ControlType::Constant ? value : calcLinearValue(*this, t);
}

std::string Control::getActuatorName() const {
  if (name.size() > kExcitationSuffix.size() &&
      name.compare(name.size() - kExcitationSuffix.size(), kExcitationSuffix.size(),
                   kExcitationSuffix) == 0)
    return name.substr(0, name.size() - kExcitationSuffix.size());
  return name;
}

bool Control::operator==(const Control& o) const {
  // Numbers compare exactly, except that NaN equals NaN (a file may hold it).
  auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  auto sameNodes = [&](const std::vector<ControlLinearNode>& a,
                       const std::vector<ControlLinearNode>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (!same(a[i].t, b[i].t) || !same(a[i].value, b[i].value)) return false;
    return true;
  };
  return type == o.type && name == o.name && isModelControl == o.isModelControl &&
         extrapolate == o.extrapolate && same(defaultMin, o.defaultMin) &&
         same(defaultMax, o.defaultMax) && filterOn == o.filterOn && useSteps == o.useSteps &&
         sameNodes(xNodes, o.xNodes) && sameNodes(minNodes, o.minNodes) &&
         sameNodes(maxNodes, o.maxNodes) && same(kp, o.kp) && same(kv, o.kv) &&
         same(value, o.value);
}

int ControlSet::findControl(const std::string& controlName) const {
  for (size_t i = 0; i < controls.size(); ++i)
    if (controls[i].name == controlName) return static_cast<int>(i);
  return -1;
}

ControlSet readControlSet(const std::string& path) {
  return readFromDocument(xml::loadDocument(path));
}

ControlSet parseControlSet(const std::string& text, const std::string& pathForMessages) {
  return readFromDocument(xml::parseDocument(text, pathForMessages));
}

ControlSet makeControlSetFromTable(const Table& table) {
  ControlSet set;
  if (!table.getName().empty()) set.name = table.getName();
  for (int col = 0; col < table.getNumColumns(); ++col) {
    Control c;
    c.name = table.getLabels()[col];
    for (int row = 0; row < table.getNumRows(); ++row) {
      const ControlLinearNode node{table.getTime(row), table.getValue(row, col)};
      // Sorted insertion; a node at an existing time replaces it.
      auto it = c.xNodes.begin();
      while (it != c.xNodes.end() && it->t < node.t) ++it;
      if (it != c.xNodes.end() && it->t == node.t)
        *it = node;
      else
        c.xNodes.insert(it, node);
    }
    set.controls.push_back(std::move(c));
  }
  return set;
}

ControlSet readControlsFile(const std::string& path) {
  if (path.find(".sto") != std::string::npos) return makeControlSetFromTable(readStorage(path));
  return readControlSet(path);
}

std::string formatControlSet(const ControlSet& set) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* root = doc.NewElement("OpenSimDocument");
  root->SetAttribute("Version", "40000");
  doc.InsertEndChild(root);
  tinyxml2::XMLElement* setElement = doc.NewElement("ControlSet");
  setElement->SetAttribute("name", set.name.c_str());
  root->InsertEndChild(setElement);
  tinyxml2::XMLElement* objects = doc.NewElement("objects");
  setElement->InsertEndChild(objects);
  ControlWriter writer(doc);
  for (const Control& c : set.controls) writer.addControl(objects, c);
  setElement->InsertEndChild(doc.NewElement("groups"));
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeControlSet(const std::string& path, const ControlSet& set) {
  writeFileAtomically(path, formatControlSet(set));
}

}  // namespace kinesim
