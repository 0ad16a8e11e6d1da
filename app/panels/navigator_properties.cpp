#include "app/panels/navigator_properties.h"

#include <QStringList>

#include "app/document/model_document.h"
#include "app/panels/coordinate_units.h"

namespace kinesim {

namespace {

QString str(const std::string& s) { return QString::fromStdString(s); }
QString num(double v) { return QString::number(v, 'g', 6); }
QString yesNo(bool b) { return b ? QObject::tr("yes") : QObject::tr("no"); }
QString vec(const SimTK::Vec3& v) {
  return QString("%1, %2, %3").arg(num(v[0]), num(v[1]), num(v[2]));
}

QString bodyName(const ModelDescription& d, int body) {
  return body >= 0 && body < static_cast<int>(d.bodies.size()) ? str(d.bodies[body].name) : "?";
}

QString coordinateNames(const ModelDescription& d, const std::vector<int>& coordinates) {
  QStringList names;
  for (int c : coordinates) names << str(d.coordinates[c].name);
  return names.join(", ");
}

QString withUnit(MotionType type, double value) {
  const QString unit = getDisplayUnitName(type);
  return num(toDisplayUnits(type, value)) + (unit.isEmpty() ? QString() : " " + unit);
}

PropertyList describeModel(const ModelDocument& doc) {
  const Model& m = doc.getModel();
  const ModelDescription& d = m.getDescription();
  PropertyList p{{QObject::tr("Name"), str(d.name)},
                 {QObject::tr("File"), doc.getModelPath()},
                 {QObject::tr("Format"), QString("OpenSimDocument %1").arg(d.fileVersion)},
                 {QObject::tr("Bodies"), QString::number(m.getNumBodies() - 1)},
                 {QObject::tr("Joints"), QString::number(d.joints.size())},
                 {QObject::tr("Coordinates"), QString::number(m.getNumCoordinates())},
                 {QObject::tr("Free coordinates"), QString::number(d.getNumFreeCoordinates())},
                 {QObject::tr("Markers"), QString::number(m.getNumMarkers())},
                 {QObject::tr("Muscles"), QString::number(m.getNumMuscles())},
                 {QObject::tr("Meshes found"),
                  QString("%1 of %2").arg(d.getNumMeshesFound()).arg(d.getNumMeshes())}};
  if (!d.unsupported.empty()) {
    QStringList names;
    for (const UnsupportedComponent& u : d.unsupported) names << str(u.typeName + " " + u.name);
    p.emplace_back(QObject::tr("Not modelled"), names.join("; "));
  }
  if (!d.credits.empty()) p.emplace_back(QObject::tr("Credits"), str(d.credits));
  return p;
}

PropertyList describeBody(const ModelDescription& d, int b) {
  const BodyDescription& body = d.bodies[b];
  const auto& I = body.inertia;
  PropertyList p{{QObject::tr("Name"), str(body.name)},
                 {QObject::tr("Path"), str(body.getPath())},
                 {QObject::tr("Mass"), num(body.mass) + " kg"},
                 {QObject::tr("Mass center"), vec(body.massCenter) + " m"},
                 {QObject::tr("Inertia (xx yy zz xy xz yz)"),
                  QString("%1 %2 %3 %4 %5 %6")
                      .arg(num(I[0]), num(I[1]), num(I[2]), num(I[3]), num(I[4]), num(I[5]))}};
  for (const JointDescription& j : d.joints)
    if (j.getChildBody() == b)
      p.emplace_back(QObject::tr("Joint"),
                     str(j.name) + QObject::tr(" (parent %1)").arg(bodyName(d, j.getParentBody())));
  QStringList meshes;
  for (const GeometryDescription& g : body.geometry)
    if (g.shape == GeometryShape::Mesh)
      meshes << str(g.meshFile) + (g.resolvedPath.empty() ? QObject::tr(" (not found)") : "");
  if (!meshes.isEmpty()) p.emplace_back(QObject::tr("Meshes"), meshes.join(", "));
  return p;
}

PropertyList describeJoint(const ModelDescription& d, int j) {
  const JointDescription& joint = d.joints[j];
  return {{QObject::tr("Name"), str(joint.name)},
          {QObject::tr("Type"), QLatin1String(getJointTypeName(joint.type))},
          {QObject::tr("Parent"), bodyName(d, joint.getParentBody())},
          {QObject::tr("Child"), bodyName(d, joint.getChildBody())},
          {QObject::tr("Coordinates"), coordinateNames(d, joint.coordinates)}};
}

PropertyList describeCoordinate(const ModelDocument& doc, int c) {
  const ModelDescription& d = doc.getModel().getDescription();
  const CoordinateDescription& cd = d.coordinates[c];
  const MotionType t = cd.motionType;
  PropertyList p{{QObject::tr("Name"), str(cd.name)},
                 {QObject::tr("Path"), str(d.getCoordinatePath(c))},
                 {QObject::tr("Joint"), cd.joint >= 0 ? str(d.joints[cd.joint].name) : "?"},
                 {QObject::tr("Motion type"), QLatin1String(getMotionTypeName(t))},
                 {QObject::tr("Value"), withUnit(t, doc.getCoordinateValue(c))},
                 {QObject::tr("Default value"), withUnit(t, cd.defaultValue)},
                 {QObject::tr("Range"),
                  withUnit(t, cd.rangeMin) + QObject::tr(" to ") + withUnit(t, cd.rangeMax)},
                 {QObject::tr("Clamped"), yesNo(cd.clamped)},
                 {QObject::tr("Locked"), yesNo(doc.isCoordinateLocked(c))},
                 {QObject::tr("Locked in the file"), yesNo(cd.locked)},
                 {QObject::tr("Prescribed"), yesNo(cd.prescribed && cd.prescribedFunction)},
                 {QObject::tr("Dependent"), yesNo(d.isDependent(c))}};
  return p;
}

PropertyList describeMarker(const ModelDocument& doc, int k) {
  const ModelDescription& d = doc.getModel().getDescription();
  const MarkerDescription& m = d.markers[k];
  return {{QObject::tr("Name"), str(m.name)},
          {QObject::tr("Frame"), str(m.frame.path)},
          {QObject::tr("Body"), bodyName(d, m.frame.body)},
          {QObject::tr("Location"), vec(m.location) + " m"},
          {QObject::tr("Fixed"), yesNo(m.fixed)}};
}

PropertyList describeMuscle(const ModelDocument& doc, int k) {
  const ModelDescription& d = doc.getModel().getDescription();
  const MuscleDescription& m = d.muscles[k];
  return {{QObject::tr("Name"), str(m.name)},
          {QObject::tr("Type"), QLatin1String(getMuscleModelName(m.model))},
          {QObject::tr("Applies force"), yesNo(m.appliesForce)},
          {QObject::tr("Max isometric force"), num(m.maxIsometricForce) + " N"},
          {QObject::tr("Optimal fiber length"), num(m.optimalFiberLength) + " m"},
          {QObject::tr("Tendon slack length"), num(m.tendonSlackLength) + " m"},
          {QObject::tr("Pennation at optimal"),
           withUnit(MotionType::Rotational, m.pennationAngleAtOptimal)},
          {QObject::tr("Path points"), QString::number(m.path.points.size())},
          {QObject::tr("Wraps"), QString::number(m.path.wraps.size())},
          {QObject::tr("Activation shown"), num(doc.getMuscleActivation(k))}};
}

PropertyList describeConstraint(const ModelDescription& d, int k) {
  const CouplerDescription& cp = d.couplers[k];
  return {{QObject::tr("Name"), str(cp.name)},
          {QObject::tr("Type"), QObject::tr("CoordinateCouplerConstraint")},
          {QObject::tr("Dependent"),
           cp.dependentCoordinate >= 0 ? str(d.coordinates[cp.dependentCoordinate].name) : "?"},
          {QObject::tr("Independent"), coordinateNames(d, cp.independentCoordinates)},
          {QObject::tr("Scale factor"), num(cp.scaleFactor)},
          {QObject::tr("Enforced"), yesNo(cp.enforced)}};
}

bool inRange(int index, size_t size) { return index >= 0 && index < static_cast<int>(size); }

}  // namespace

PropertyList describeItem(const ModelDocument& doc, const QString& kind, int index) {
  if (!doc.hasModel()) return {};
  const ModelDescription& d = doc.getModel().getDescription();
  if (kind == "model") return describeModel(doc);
  if (kind == "body" && inRange(index, d.bodies.size())) return describeBody(d, index);
  if (kind == "joint" && inRange(index, d.joints.size())) return describeJoint(d, index);
  if (kind == "coordinate" && inRange(index, d.coordinates.size()))
    return describeCoordinate(doc, index);
  if (kind == "marker" && inRange(index, d.markers.size())) return describeMarker(doc, index);
  if (kind == "muscle" && inRange(index, d.muscles.size())) return describeMuscle(doc, index);
  if (kind == "constraint" && inRange(index, d.couplers.size()))
    return describeConstraint(d, index);
  return {};
}

}  // namespace kinesim
