/// Mechanism messages in model terms (solver/free_motion.hpp): rigid groups with their axis
/// and point, joint coordinates, idle spins.
#include <gtest/gtest.h>

#include <pkmfe/solver/free_motion.hpp>
#include <pkmfe/solver/mobility.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::steel;
using testing::test_section;

Joint joint(const char* name, JointType type, int a, int b, const Vec3& axis = Vec3::UnitZ()) {
  Joint j;
  j.name = name;
  j.type = type;
  if (type == JointType::revolute) j.axes = {axis};
  j.node_a = a;
  j.node_b = b;
  return j;
}

RigidBody body(const char* name, std::vector<int> nodes, const Vec3& com) {
  RigidBody b;
  b.name = name;
  b.mass = 1.0;
  b.com = com;
  b.inertia = Mat3::Identity() * 0.01;
  b.nodes = std::move(nodes);
  return b;
}

/// Distance of point q from the line through p along the unit vector a.
double distance_to_line(const Vec3& q, const Vec3& p, const Vec3& a) {
  return (q - p).cross(a).norm();
}

// The hinged arm of tests/apps/bad/mechanism.yaml: the hinge turns, the arm rotates about the
// hinge axis through the hinge.
TEST(MobilityMessage, HingedArmNamesTheJointAndTheRotation) {
  Model m;
  const int g = m.add_node("g", Vec3::Zero());
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1, 0, 0));
  m.add_beam("arm", a, b, test_section(), steel(), 2);
  m.add_support(g, testing::all_fixed());
  m.add_joint(joint("hinge", JointType::revolute, g, a));
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 1);
  const std::string s = mob.summary();
  EXPECT_NE(s.find("mobility 1: [1] joint hinge turns freely; beam arm rotates rigidly about axis "
                   "(0, 0, 1) through (0, 0, 0)\n    [1] joint hinge rot1 (1.00)"),
            std::string::npos)
      << s;
  const FreeMotion fm = analyse_free_motion(sys, mob.free[0].x);
  ASSERT_EQ(fm.groups.size(), 1u);
  EXPECT_EQ(fm.groups[0].nodes.size(), 3u);  // a, the mid node, b (g is at rest)
  EXPECT_LT(fm.groups[0].fit_residual, 1e-12);
  ASSERT_EQ(fm.joint_coordinates.size(), 1u);
  EXPECT_EQ(fm.joint_coordinates[0], sys.joint_dof(0, 0));
}

// A chain of beams with one free hinge between its members: only the members past the hinge
// move, about the hinge's axis through the hinge.
TEST(MobilityMessage, HingeChainTurnsAtTheHinge) {
  Model m;
  const int n0 = m.add_node("n0", Vec3::Zero());
  const int n1 = m.add_node("n1", Vec3(0.5, 0, 0));
  const int h = m.add_node("h", Vec3(0.5, 0, 0));
  const int n2 = m.add_node("n2", Vec3(1.0, 0, 0));
  const int n3 = m.add_node("n3", Vec3(1.0, 0.5, 0));
  m.add_support(n0, testing::all_fixed());
  m.add_beam("first", n0, n1, test_section(), steel(), 3);
  m.add_joint(joint("hinge1", JointType::revolute, n1, h, Vec3::UnitY()));
  m.add_beam("second", h, n2, test_section(), steel(), 3);
  m.add_beam("third", n2, n3, test_section(), steel(), 3);
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 1);
  EXPECT_NE(mob.summary().find("[1] joint hinge1 turns freely; beams second, third rotate "
                               "rigidly about axis (0, 1, 0) through (0.5, 0, 0)"),
            std::string::npos)
      << mob.summary();
}

// A free rigid body: three translations along the axes and three rotations about axes through
// its centre of mass.
TEST(MobilityMessage, FreeRigidBodyTranslatesAndRotatesAboutItsCentre) {
  Model m = testing::cantilever(1.0, 2);
  const Vec3 com(0.1, 0.2, 0.3);
  m.add_rigid_body(body("block", {}, com));
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 6) << mob.summary();
  int translations = 0, rotations = 0;
  for (const FreeDirection& fd : mob.free) {
    const FreeMotion fm = analyse_free_motion(sys, fd.x);
    ASSERT_EQ(fm.groups.size(), 1u) << fd.motion;
    const RigidGroupMotion& g = fm.groups[0];
    ASSERT_EQ(g.bodies, std::vector<int>{0});
    EXPECT_NEAR(g.axis.cwiseAbs().maxCoeff(), 1.0, 1e-12);  // along a global axis
    if (g.rotation) {
      ++rotations;
      EXPECT_LT(distance_to_line(com, g.point, g.axis), 1e-9) << fd.motion;
      EXPECT_EQ(g.pitch, 0.0);
      EXPECT_NE(fd.motion.find("body block rotates rigidly about axis"), std::string::npos);
      EXPECT_NE(fd.motion.find("through (0.1, 0.2, 0.3)"), std::string::npos) << fd.motion;
    } else {
      ++translations;
      EXPECT_NE(fd.motion.find("body block translates rigidly along"), std::string::npos)
          << fd.motion;
    }
  }
  EXPECT_EQ(translations, 3);
  EXPECT_EQ(rotations, 3);
  EXPECT_NE(mob.summary().find("body block translates rigidly along (1, 0, 0)"), std::string::npos)
      << mob.summary();
}

// Two rigid links joined by a beam, pinned to the ground by a revolute about a skew axis: the
// whole group rotates about the pin's axis, through the pin.
TEST(MobilityMessage, TwoLinkGroupRotatesAboutThePin) {
  Model m;
  const Vec3 pin(0.3, 0.2, 0.1);
  const Vec3 axis = Vec3(1, 1, 1).normalized();
  const int g = m.add_node("g", pin);
  const int a = m.add_node("a", pin);
  const int k1 = m.add_node("k1", pin + Vec3(0.4, 0, 0));
  const int k2 = m.add_node("k2", pin + Vec3(0.4, 0.3, 0));
  const int tip = m.add_node("tip", pin + Vec3(0.4, 0.3, 0.5));
  m.add_support(g, testing::all_fixed());
  m.add_rigid_body(body("link1", {a, k1}, pin + Vec3(0.2, 0, 0)));
  m.add_beam("web", k1, k2, test_section(), steel(), 2);
  m.add_rigid_body(body("link2", {k2, tip}, pin + Vec3(0.4, 0.3, 0.25)));
  m.add_joint(joint("pin", JointType::revolute, g, a, axis));
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 1) << mob.summary();
  const FreeMotion fm = analyse_free_motion(sys, mob.free[0].x);
  ASSERT_EQ(fm.groups.size(), 1u) << mob.summary();
  const RigidGroupMotion& grp = fm.groups[0];
  EXPECT_EQ(grp.bodies.size(), 2u);
  EXPECT_TRUE(grp.rotation);
  EXPECT_LT(grp.fit_residual, 1e-9);
  EXPECT_NEAR(std::abs(grp.axis.dot(axis)), 1.0, 1e-12);
  EXPECT_LT(distance_to_line(pin, grp.point, grp.axis), 1e-9);
  EXPECT_EQ(grp.pitch, 0.0);
  EXPECT_NE(mob.summary().find("joint pin turns freely; beam web and bodies link1, link2 rotate "
                               "rigidly about axis (0.5774, 0.5774, 0.5774) through (0.3, 0.2, "
                               "0.1)"),
            std::string::npos)
      << mob.summary();
}

// A rod between two spherical joints: it can spin about its own line (a leg's idle spin).
TEST(MobilityMessage, RodBetweenTwoBallsHasAnIdleSpin) {
  Model m;
  const int g1 = m.add_node("g1", Vec3::Zero());
  const int g2 = m.add_node("g2", Vec3(0, 0, 1));
  const int r1 = m.add_node("r1", Vec3::Zero());
  const int r2 = m.add_node("r2", Vec3(0, 0, 1));
  m.add_support(g1, testing::all_fixed());
  m.add_support(g2, testing::all_fixed());
  m.add_beam("rod", r1, r2, test_section(), steel(), 2);
  m.add_joint(joint("ball1", JointType::spherical, g1, r1));
  m.add_joint(joint("ball2", JointType::spherical, g2, r2));
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 1) << mob.summary();
  EXPECT_NE(mob.summary().find("beam rod spins (idle spin) about axis (0, 0, 1) through "
                               "(0, 0, 0)"),
            std::string::npos)
      << mob.summary();
  EXPECT_NE(mob.summary().find("joints ball1 rot3 and ball2 rot3 move together"), std::string::npos)
      << mob.summary();
}

}  // namespace
}  // namespace pkmfe
