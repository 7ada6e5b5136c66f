/// Mobility (zero-stiffness modes), redundant constraints and mechanism reporting.
#include <gtest/gtest.h>

#include <pkmfe/solver/analysis.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::all_fixed;
using testing::cantilever;
using testing::point_load;
using testing::steel;
using testing::test_section;

TEST(Mobility, CantileverHasNone) {
  Model m = cantilever(1.0, 5);
  System sys(m);
  EXPECT_EQ(analyse_mobility(sys).mobility, 0);
  EXPECT_EQ(sys.constraints().redundant, 0);
}

// A finely cut member is not a mechanism: its softest bending shape must stay well above the
// zero tolerance (sparse path; 1200 and 3000 elements on one member).
TEST(Mobility, FinelyCutMemberIsNotAMechanism) {
  for (int n : {1200, 3000}) {
    Model m = cantilever(1.0, n);
    System sys(m);
    EXPECT_EQ(analyse_mobility(sys).mobility, 0) << n << " elements";
  }
  // ... while a free one still has its six rigid-body modes.
  Model free;
  const int a = free.add_node("a", Vec3::Zero());
  const int b = free.add_node("b", Vec3(1, 0, 0));
  free.add_beam("beam", a, b, test_section(), steel(), 1500);
  System sys(free);
  EXPECT_EQ(analyse_mobility(sys).mobility, 6);
}

// A beam hanging from a cantilever tip by a spherical joint, its other end free: it can swing
// about three axes; the report names the joint.
TEST(Mobility, PendulumOnASphericalJointIsNamed) {
  Model m = testing::pendulum_on_cantilever();
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  EXPECT_EQ(mob.mobility, 3);
  EXPECT_NE(mob.summary().find("joint ball"), std::string::npos) << mob.summary();
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("mechanism"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("joint ball"), std::string::npos) << r.message;
}

/// A parallelogram in the x-z plane: fixed ground, two vertical cranks and a coupler, four
/// revolutes about y. Rigid bodies throughout (coupler_beam = false) or a flexible coupler.
Model parallelogram(bool coupler_beam, Actuation first_joint) {
  Model m;
  const double h = 0.6, w = 0.8;
  auto node = [&](const char* n, double x, double z) { return m.add_node(n, Vec3(x, 0, z)); };
  const int g1 = node("g1", 0, 0), g2 = node("g2", w, 0);
  const int c1a = node("c1a", 0, 0), c1b = node("c1b", 0, h);
  const int c2a = node("c2a", w, 0), c2b = node("c2b", w, h);
  const int k1 = node("k1", 0, h), k2 = node("k2", w, h);
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  ground.nodes = {g1, g2};
  ground.com = Vec3(w / 2, 0, 0);
  m.add_rigid_body(ground);
  auto body = [&](const char* n, std::vector<int> nodes, Vec3 com) {
    RigidBody b;
    b.name = n;
    b.mass = 1.0;
    b.com = com;
    b.inertia = Mat3::Identity() * 0.01;
    b.nodes = std::move(nodes);
    m.add_rigid_body(b);
  };
  body("crank1", {c1a, c1b}, Vec3(0, 0, h / 2));
  body("crank2", {c2a, c2b}, Vec3(w, 0, h / 2));
  if (coupler_beam)
    m.add_beam("coupler", k1, k2, test_section(), steel(), 4);
  else
    body("coupler", {k1, k2}, Vec3(w / 2, 0, h));
  auto revolute = [&](const char* n, int a, int b, Actuation act) {
    Joint j;
    j.name = n;
    j.type = JointType::revolute;
    j.axes = {Vec3(0, 1, 0)};
    j.node_a = a;
    j.node_b = b;
    j.actuation = {act};
    m.add_joint(j);
  };
  revolute("r1", g1, c1a, first_joint);
  revolute("r2", g2, c2a, Actuation::passive);
  revolute("r3", c1b, k1, Actuation::passive);
  revolute("r4", c2b, k2, Actuation::passive);
  return m;
}

// The rigid parallelogram with four revolutes in 3D is overconstrained: Gruebler gives
// 6 (4 - 1 - 4) + 4 = -2, the true mobility is 1, so three constraint rows are redundant.
TEST(Mobility, RigidParallelogramIsOverconstrainedWithMobilityOne) {
  Model m = parallelogram(false, Actuation::passive);
  System sys(m);
  EXPECT_EQ(sys.constraints().redundant, 3);
  const MobilityResult mob = analyse_mobility(sys);
  EXPECT_EQ(mob.mobility, 1);
  EXPECT_NE(mob.summary().find("joint r"), std::string::npos) << mob.summary();
  // The free direction is the swing: every revolute turns by the same angle (up to sign).
  ASSERT_EQ(mob.free.size(), 1u);
  const VecX& x = mob.free[0].x;
  const double t1 = x(sys.joint_dof(0, 0));
  EXPECT_GT(std::abs(t1), 0.1);
  for (int j = 1; j < 4; ++j) EXPECT_NEAR(std::abs(x(sys.joint_dof(j, 0))), std::abs(t1), 1e-9);
}

// With a flexible coupler the loop is no longer redundant; locking one revolute removes the
// swing, and the structure carries a load.
TEST(Mobility, LockingOneRevoluteOfTheFlexibleParallelogram) {
  {
    Model m = parallelogram(true, Actuation::passive);
    System sys(m);
    EXPECT_EQ(sys.constraints().redundant, 0);
    EXPECT_EQ(analyse_mobility(sys).mobility, 1);
  }
  Model m = parallelogram(true, Actuation::locked);
  m.add_load_case(point_load("side", *m.find_node("k2"), Vec3(100, 0, 0)));
  System sys(m);
  EXPECT_EQ(analyse_mobility(sys).mobility, 0);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GT(r.displacement(sys, DofOwner::node(*m.find_node("k2")))(0), 0.0);
}

// A free node with nothing attached is named as free in all six directions.
TEST(Mobility, UnconnectedNodeIsReported) {
  Model m = cantilever(1.0, 1);
  m.add_node("stray", Vec3(5, 5, 5));
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  EXPECT_EQ(mob.mobility, 6);
  EXPECT_NE(mob.summary().find("node stray"), std::string::npos);
}

}  // namespace
}  // namespace pkmfe
