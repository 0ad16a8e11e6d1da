// What a node of the scene stands for, so that a click can name it: each
// pickable node carries a kind ("body", "marker", "muscle",
// "experimentalMarker") and the item's name.
#pragma once

#include <optional>
#include <string>

#include <osg/Node>

namespace kinesim::viewer {

struct SceneTag {
  std::string kind;
  std::string name;
};

void setSceneTag(osg::Node& node, const std::string& kind, const std::string& name);
// The tag of the node itself, if it has one.
std::optional<SceneTag> getSceneTag(const osg::Node& node);
// The innermost tagged node on a path (leaf first): a click on a bone's
// geometry names the body that holds it.
std::optional<SceneTag> findSceneTag(const osg::NodePath& path);

}  // namespace kinesim::viewer
