// The multibody tree of a model: the order in which joints are built out from
// ground and which of them are reversed.
#pragma once

#include <vector>

#include "core/model/model_description.h"

namespace kinesim {

struct JointTreeEntry {
  int joint = -1;
  bool reversed = false;  // the joint's child is closer to ground than its parent
  int inboardBody = -1;   // the body already in the tree
  int outboardBody = -1;  // the body this joint adds
};

// Joints in tree order: repeatedly sweeps the JointSet in file order, adding
// each joint one of whose bodies is already in the tree. Throws
// kinesim::Error naming the file and line for a body with no joint, a joint
// that closes a loop, a joint whose parent and child are the same body, or
// bodies not connected to ground.
std::vector<JointTreeEntry> calcJointTree(const ModelDescription& model);

}  // namespace kinesim
