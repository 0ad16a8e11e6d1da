#include "app/viewer/scene_tags.h"

#include <osg/ValueObject>

namespace kinesim::viewer {

namespace {
const char* const kKindKey = "kinesim.kind";
}

void setSceneTag(osg::Node& node, const std::string& kind, const std::string& name) {
  node.setName(name);
  node.setUserValue(kKindKey, kind);
}

std::optional<SceneTag> getSceneTag(const osg::Node& node) {
  std::string kind;
  if (!node.getUserValue(kKindKey, kind)) return std::nullopt;
  return SceneTag{kind, node.getName()};
}

std::optional<SceneTag> findSceneTag(const osg::NodePath& path) {
  for (auto it = path.rbegin(); it != path.rend(); ++it)
    if (std::optional<SceneTag> tag = getSceneTag(**it)) return tag;
  return std::nullopt;
}

}  // namespace kinesim::viewer
