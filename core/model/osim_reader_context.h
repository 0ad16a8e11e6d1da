// Private to the .osim reader: the state shared by its parts (document,
// version, frames by path, the description being filled).
#pragma once

#include <map>
#include <string>

#include "core/io/xml.h"
#include "core/model/model_description.h"
#include "core/model/osim_reader.h"

namespace kinesim::osim {

using Element = tinyxml2::XMLElement;

// An offset frame as written, resolved lazily (frames may chain).
struct FrameDefinition {
  std::string parentPath;  // absolute
  SimTK::Transform X_PF;
  const Element* element = nullptr;
  bool resolving = false;
  bool resolved = false;
  FrameRef ref;
};

class Context {
 public:
  Context(const xml::Document& doc, const OsimReadOptions& options, ModelDescription& model)
      : d(doc), options(options), model(model) {}

  const xml::Document& d;
  const OsimReadOptions& options;
  ModelDescription& model;
  int version = 40000;

  // Joins a socket path with the path of the component that owns it and
  // normalizes "." and "..". Absolute paths are returned as they are.
  static std::string resolvePath(const std::string& ownerPath, const std::string& path);

  void addBodyFrame(int body);
  void addOffsetFrame(const std::string& path, FrameDefinition def);
  // Resolves an absolute frame path to its base body; falls back to a body
  // whose name is the last path element. Throws naming `where` if unknown.
  FrameRef resolveFrame(const std::string& absolutePath, const Element* where);
  FrameRef resolveSocket(const Element* owner, const std::string& ownerPath,
                         const char* socketName);

  // Model coordinate index by name; throws naming `where` if unknown.
  int findCoordinate(const std::string& nameOrPath, const Element* where) const;
  int findBodyByNameOrPath(const std::string& nameOrPath) const;

  void addUnsupported(const Element* e, bool affectsDynamics, const std::string& why = "");
  void warn(const Element* e, const std::string& what) const;

  // Reads numbers that pre-4.0 files carried as separate values and 4.x
  // conversion rounded to 6 significant digits (section 1.13): apply the same
  // rounding so converted files give the numbers OpenSim's 4.0 files hold.
  static double roundLikeConversion(double v);

 private:
  std::map<std::string, FrameDefinition> frames_;
};

// Parts of the reader, in the order they run.
void readBodies(Context& c, const Element* modelElement);
void readJoints(Context& c, const Element* modelElement);
void readConstraints(Context& c, const Element* modelElement);
void readMarkers(Context& c, const Element* modelElement);
void readWrapObjects(Context& c, const Element* modelElement);
void readForces(Context& c, const Element* modelElement);
void readOtherSets(Context& c, const Element* modelElement);
void readGeometry(Context& c, const Element* modelElement);

// Translation and body-fixed XYZ orientation children of `e` as a transform;
// `round` applies the 6-significant-digit rounding of OpenSim's conversion.
SimTK::Transform readOffsetTransform(Context& c, const Element* e, const char* translation,
                                     const char* orientation, bool round);

// Finds the objects list of a set: <XSet><objects>...</objects></XSet>.
const Element* findSetObjects(const Element* modelElement, const char* setName);
// <Joint><CustomJoint/></Joint> inside a pre-4.0 body, or null.
const Element* findOldJointElement(const Element* body);

}  // namespace kinesim::osim
