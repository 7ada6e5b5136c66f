/// Model building: every invalid input is refused with an InputError that names the item.
#include <gtest/gtest.h>

#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/model.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::steel;
using testing::test_section;

/// Expects an InputError whose message contains `needle`.
template <class F>
void expect_error(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no error thrown, expected one mentioning '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Model, SubdividedBeamCreatesNamedInternalNodes) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(3, 0, 0));
  m.add_beam("arm", a, b, test_section(), steel(), 3);
  ASSERT_EQ(m.beams().size(), 3u);
  ASSERT_TRUE(m.find_node("arm.1"));
  EXPECT_NEAR(m.nodes()[*m.find_node("arm.2")].x.x(), 2.0, 1e-15);
  EXPECT_EQ(m.beams()[0].node_a, a);
  EXPECT_EQ(m.beams()[2].node_b, b);
  EXPECT_EQ(m.beams()[1].member, "arm");
}

// The set_* functions (a new pose of the same structure) name the item they refuse, although
// they build that message only on failure.
TEST(Model, NewPoseNumbersAreRefusedNamingTheItem) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int c = m.add_node("c", Vec3(1, 0, 0));
  m.add_beam("arm", a, b, test_section(), steel(), 2);
  m.add_rigid_body({"plate", 2.0, Vec3(1, 0, 0), Mat3::Identity(), {c}});
  Joint j;
  j.name = "hinge";
  j.type = JointType::revolute;
  j.node_a = b;
  j.node_b = c;
  j.axes = {Vec3::UnitZ()};
  m.add_joint(j);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_error([&] { m.set_node_position(b, Vec3(nan, 0, 0)); }, "position of node 'b' is not");
  expect_error([&] { m.set_joint_axes(0, {Vec3::Zero()}); }, "joint 'hinge': joint axis");
  expect_error([&] { m.set_body_inertial(0, -1.0, Vec3::Zero(), Mat3::Identity()); },
               "rigid body 'plate': mass must be");
  expect_error([&] { m.set_body_inertial(0, 1.0, Vec3(0, nan, 0), Mat3::Identity()); },
               "rigid body 'plate': com is not finite");
  BeamOrientation o;
  o.roll = nan;
  expect_error([&] { m.set_beam_orientation(1, o); },
               "beam 'arm' element 2: orientation: roll is not finite");
  o.roll = 0.0;
  o.up = Vec3(0, nan, 1);
  expect_error([&] { m.set_beam_orientation(1, o); }, "beam 'arm' element 2: orientation: up");
  // Valid numbers pass and are kept.
  m.set_joint_axes(0, {Vec3::UnitY()});
  EXPECT_TRUE(m.joints()[0].axes[0] == Vec3::UnitY());
}

TEST(Model, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int c = m.add_node("c", Vec3(1, 0, 0));
  expect_error([&] { m.add_node("a", Vec3(2, 0, 0)); }, "duplicate node name 'a'");
  expect_error([&] { m.add_node("n", Vec3(nan, 0, 0)); }, "not finite");
  expect_error([&] { m.add_beam("z", b, c, test_section(), steel()); }, "beam 'z'");
  Section bad = test_section();
  bad.Iy = -1.0;
  expect_error([&] { m.add_beam("neg", a, b, bad, steel()); }, "beam 'neg'");
  Material soft = steel();
  soft.E = 0.0;
  expect_error([&] { m.add_beam("soft", a, b, test_section(), soft); }, "beam 'soft'");
  m.add_beam("ok", a, b, test_section(), steel());
  expect_error([&] { m.add_beam("ok", a, b, test_section(), steel()); }, "duplicate beam");
  Joint j;
  j.name = "far";
  j.type = JointType::spherical;
  j.node_a = a;
  j.node_b = b;
  expect_error([&] { m.add_joint(j); }, "do not coincide");
  j.name = "axis0";
  j.type = JointType::revolute;
  j.node_a = b;
  j.node_b = c;
  j.axes = {Vec3::Zero()};
  expect_error([&] { m.add_joint(j); }, "zero length");
  j.name = "upar";
  j.type = JointType::universal;
  j.axes = {Vec3(1, 0, 0), Vec3(2, 0, 0)};
  expect_error([&] { m.add_joint(j); }, "parallel");
  j.name = "act";
  j.type = JointType::revolute;
  j.axes = {Vec3(0, 0, 1)};
  j.actuation = {Actuation::elastic};
  expect_error([&] { m.add_joint(j); }, "positive actuator stiffness");
  j.actuation = {Actuation::passive, Actuation::passive};
  expect_error([&] { m.add_joint(j); }, "2 actuation entries for 1");
  RigidBody body;
  body.name = "bad";
  body.mass = -1.0;
  expect_error([&] { m.add_rigid_body(body); }, "rigid body 'bad'");
  body.mass = 1.0;
  body.inertia << 1, 0, 0, 0, -1, 0, 0, 0, 1;
  expect_error([&] { m.add_rigid_body(body); }, "positive semi-definite");
  m.add_support(a, testing::all_fixed());
  expect_error([&] { m.add_support(a, testing::pinned()); }, "duplicate support");
}

TEST(Model, NodeCannotJoinTwoBodies) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  RigidBody b1;
  b1.name = "b1";
  b1.nodes = {a};
  m.add_rigid_body(b1);
  RigidBody b2 = b1;
  b2.name = "b2";
  expect_error([&] { m.add_rigid_body(b2); }, "already attached");
}

}  // namespace
}  // namespace pkmfe
