// Each joint type moves its child as OpenSim defines it (section 1.6.3 of the
// reference): X_GB = X_GP X_PF X_FM(q) X_BM^-1, with X_FM per type.
#include <gtest/gtest.h>

#include "core/kinematics/kinematics.h"
#include "core/model/model.h"
#include "core/model/osim_reader.h"

namespace kinesim {
namespace {

// ground -> block through one joint with offset frames (translation and
// body-fixed XYZ orientation on both sides).
std::unique_ptr<Model> makeModel(const std::string& type, int ncoords) {
  std::string coords;
  for (int i = 0; i < ncoords; ++i)
    coords += "<Coordinate name=\"q" + std::to_string(i) + "\"><range>-9 9</range></Coordinate>";
  const std::string text =
      R"(<OpenSimDocument Version="40000"><Model name="m"><Ground name="ground"/>
<BodySet><objects><Body name="b"><mass>1</mass><inertia>1 1 1 0 0 0</inertia></Body></objects></BodySet>
<JointSet><objects><)" +
      type + R"( name="j">
<socket_parent_frame>p_off</socket_parent_frame><socket_child_frame>c_off</socket_child_frame>
<coordinates>)" +
      coords + R"(</coordinates>
<frames>
<PhysicalOffsetFrame name="p_off"><socket_parent>/ground</socket_parent><translation>0.1 0.2 0.3</translation><orientation>0.3 -0.2 0.1</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="c_off"><socket_parent>/bodyset/b</socket_parent><translation>-0.05 0.04 0.02</translation><orientation>-0.1 0.25 0.4</orientation></PhysicalOffsetFrame>
</frames></)" +
      type + R"(></objects></JointSet></Model></OpenSimDocument>)";
  OsimReadOptions o;
  o.logWarnings = false;
  return std::make_unique<Model>(parseOsim(text, "joint.osim", o));
}

SimTK::Transform offset(SimTK::Vec3 t, SimTK::Vec3 o) {
  SimTK::Rotation R;
  R.setRotationToBodyFixedXYZ(o);
  return SimTK::Transform(R, t);
}

SimTK::Rotation rot(int axis, double angle) {
  return SimTK::Rotation(angle, SimTK::CoordinateAxis(axis));
}

void expectPose(const std::string& type, const std::vector<double>& q,
                const SimTK::Transform& X_FM) {
  const auto model = makeModel(type, static_cast<int>(q.size()));
  ASSERT_EQ(model->getNumCoordinates(), static_cast<int>(q.size())) << type;
  SimTK::State s = model->getDefaultState();
  for (size_t i = 0; i < q.size(); ++i) setCoordinateValueRaw(*model, s, static_cast<int>(i), q[i]);
  const SimTK::Transform X_PF = offset({0.1, 0.2, 0.3}, {0.3, -0.2, 0.1});
  const SimTK::Transform X_BM = offset({-0.05, 0.04, 0.02}, {-0.1, 0.25, 0.4});
  const SimTK::Transform expected = X_PF * X_FM * ~X_BM;
  const SimTK::Transform& got = getBodyTransformInGround(*model, s, 1);
  EXPECT_LT((got.p() - expected.p()).norm(), 1e-12) << type;
  EXPECT_LT((got.R().asMat33() - expected.R().asMat33()).norm(), 1e-12) << type;
}

TEST(JointTypes, EachMovesItsChildAsOpenSimDefines) {
  const double a = 0.7, b = -0.4, c = 1.1;
  expectPose("WeldJoint", {}, SimTK::Transform());
  expectPose("PinJoint", {a}, SimTK::Transform(rot(2, a), SimTK::Vec3(0)));
  expectPose("SliderJoint", {a}, SimTK::Transform(SimTK::Vec3(a, 0, 0)));
  expectPose("UniversalJoint", {a, b}, SimTK::Transform(rot(0, a) * rot(1, b), SimTK::Vec3(0)));
  expectPose("GimbalJoint", {a, b, c},
             SimTK::Transform(rot(0, a) * rot(1, b) * rot(2, c), SimTK::Vec3(0)));
  expectPose("BallJoint", {a, b, c},
             SimTK::Transform(rot(0, a) * rot(1, b) * rot(2, c), SimTK::Vec3(0)));
  expectPose("FreeJoint", {a, b, c, 0.3, -0.2, 0.5},
             SimTK::Transform(rot(0, a) * rot(1, b) * rot(2, c), SimTK::Vec3(0.3, -0.2, 0.5)));
  expectPose("PlanarJoint", {a, 0.3, -0.2}, SimTK::Transform(rot(2, a), SimTK::Vec3(0.3, -0.2, 0)));
}

TEST(JointTypes, MotionTypesFollowTheJoint) {
  const auto free = makeModel("FreeJoint", 6);
  const auto& c = free->getDescription().coordinates;
  EXPECT_EQ(c[0].motionType, MotionType::Rotational);
  EXPECT_EQ(c[5].motionType, MotionType::Translational);
  const auto slider = makeModel("SliderJoint", 1);
  EXPECT_EQ(slider->getDescription().coordinates[0].motionType, MotionType::Translational);
  // A joint listing fewer coordinates than it has gets OpenSim's default names.
  const auto pin = makeModel("GimbalJoint", 1);
  ASSERT_EQ(pin->getNumCoordinates(), 3);
  EXPECT_EQ(pin->getDescription().coordinates[1].name, "j_coord_1");
}

}  // namespace
}  // namespace kinesim
