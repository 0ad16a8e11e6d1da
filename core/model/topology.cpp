#include "core/model/topology.h"

#include "core/error.h"

namespace kinesim {

namespace {
std::string where(const ModelDescription& m, int line) {
  return formatLocation(m.sourcePath, line);
}
}  // namespace

std::vector<JointTreeEntry> calcJointTree(const ModelDescription& model) {
  const int nb = static_cast<int>(model.bodies.size());
  const int nj = static_cast<int>(model.joints.size());
  std::vector<bool> inTree(nb, false), used(nj, false);
  inTree[0] = true;
  for (int j = 0; j < nj; ++j) {
    const JointDescription& jd = model.joints[j];
    if (jd.getParentBody() == jd.getChildBody())
      throw Error(where(model, jd.xmlLine) + ": <" + getJointTypeName(jd.type) + "> '" + jd.name +
                  "' connects the body '" + model.bodies[jd.getChildBody()].name +
                  "' to itself; a joint needs two different bodies.");
  }
  std::vector<JointTreeEntry> order;
  bool progress = true;
  while (progress) {
    progress = false;
    for (int j = 0; j < nj; ++j) {
      if (used[j]) continue;
      const JointDescription& jd = model.joints[j];
      const int p = jd.getParentBody(), c = jd.getChildBody();
      if (!inTree[p] && !inTree[c]) continue;
      if (inTree[p] && inTree[c])
        throw Error(where(model, jd.xmlLine) + ": <" + getJointTypeName(jd.type) + "> '" + jd.name +
                    "' closes a loop: both '" + model.bodies[p].name + "' and '" +
                    model.bodies[c].name +
                    "' are already connected to ground through other joints. Kinesim needs the "
                    "joints to form a tree; replace one joint of the loop with a constraint.");
      JointTreeEntry e;
      e.joint = j;
      e.reversed = !inTree[p];
      e.inboardBody = e.reversed ? c : p;
      e.outboardBody = e.reversed ? p : c;
      inTree[e.outboardBody] = true;
      used[j] = true;
      order.push_back(e);
      progress = true;
    }
  }
  for (int j = 0; j < nj; ++j) {
    if (used[j]) continue;
    const JointDescription& jd = model.joints[j];
    throw Error(where(model, jd.xmlLine) + ": <" + getJointTypeName(jd.type) + "> '" + jd.name +
                "' joins '" + model.bodies[jd.getParentBody()].name + "' and '" +
                model.bodies[jd.getChildBody()].name +
                "', which are not connected to ground by any chain of joints.");
  }
  for (int b = 1; b < nb; ++b)
    if (!inTree[b])
      throw Error(where(model, model.bodies[b].xmlLine) + ": <Body> '" + model.bodies[b].name +
                  "' has no joint connecting it to the rest of the model; add a joint (for a "
                  "free-floating body, a FreeJoint to ground).");
  return order;
}

}  // namespace kinesim
