#include "tools/setup_file.h"

#include "core/io/xml.h"

namespace kinesim {

std::string findToolElementName(const std::string& setupPath) {
  const xml::Document d = xml::loadDocument(setupPath);
  const tinyxml2::XMLElement* root = d.getRoot();
  if (std::string(root->Name()) != "OpenSimDocument") return root->Name();
  const tinyxml2::XMLElement* tool = root->FirstChildElement();
  if (!tool) xml::fail(d, root, "holds no tool element; expected e.g. <InverseKinematicsTool>.");
  return tool->Name();
}

}  // namespace kinesim
