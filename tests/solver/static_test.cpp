/// Statics through Model -> System -> solve_static, against closed-form beam theory.
/// Each expected value is a textbook formula (cited), never a stored result of ours.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/solver/analysis.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::all_fixed;
using testing::cantilever;
using testing::point_load;
using testing::steel;
using testing::test_section;

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// Cantilever with an end load (Timoshenko & Gere, Mechanics of Materials, table of beam
// deflections): w = P L^3 / (3 E I), slope P L^2 / (2 E I). Exact with one Euler-Bernoulli
// element. Global Z bends about local y (Iy), global Y about local z (Iz).
TEST(Static, CantileverTipDeflectionAndRotationExactWithOneElement) {
  const double L = 0.8, P = 150.0;
  Model m = cantilever(L, 1);
  const Section s = test_section();
  const double E = steel().E;
  const int tip = *m.find_node("tip");
  m.add_load_case(point_load("z", tip, Vec3(0, 0, -P)));
  m.add_load_case(point_load("y", tip, Vec3(0, P, 0)));
  System sys(m);
  StaticResult rz = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(rz.ok()) << rz.message;
  const Vec6 uz = rz.displacement(sys, DofOwner::node(tip));
  EXPECT_LT(rel(uz(2), -P * L * L * L / (3 * E * s.Iy)), 1e-10);
  EXPECT_LT(rel(uz(4), P * L * L / (2 * E * s.Iy)), 1e-10);  // -w' = ry > 0 for w < 0
  StaticResult ry = solve_static(sys, m.load_cases()[1]);
  ASSERT_TRUE(ry.ok());
  const Vec6 uy = ry.displacement(sys, DofOwner::node(tip));
  EXPECT_LT(rel(uy(1), P * L * L * L / (3 * E * s.Iz)), 1e-10);
  EXPECT_LT(rel(uy(5), P * L * L / (2 * E * s.Iz)), 1e-10);
  // Support reaction balances the load: F = -P, M = r x F about the root.
  const Vec6 R = rz.support_reactions[0];
  EXPECT_NEAR(R(2), P, 1e-9 * P);
  EXPECT_NEAR(R(4), -P * L, 1e-9 * P * L);  // moment about y balancing (L,0,0) x (0,0,-P)
  EXPECT_NEAR(rz.strain_energy, 0.5 * P * (-uz(2)), 1e-12 * P * std::abs(uz(2)));
}

// Axial P L / (E A) and torsion T L / (G J).
TEST(Static, AxialAndTorsionalStiffness) {
  const double L = 1.3;
  Model m = cantilever(L, 4);
  const int tip = *m.find_node("tip");
  m.add_load_case(point_load("ax", tip, Vec3(1000, 0, 0), Vec3(0, 0, 0)));
  m.add_load_case(point_load("tor", tip, Vec3::Zero(), Vec3(7.0, 0, 0)));
  System sys(m);
  const Section s = test_section();
  const StaticResult a = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(a.ok());
  EXPECT_LT(rel(a.displacement(sys, DofOwner::node(tip))(0), 1000 * L / (steel().E * s.A)), 1e-12);
  const StaticResult t = solve_static(sys, m.load_cases()[1]);
  ASSERT_TRUE(t.ok());
  EXPECT_LT(rel(t.displacement(sys, DofOwner::node(tip))(3), 7.0 * L / (steel().G * s.J)), 1e-12);
}

// Uniform load q on a cantilever: w(L) = q L^4 / (8 E I). Gravity is applied as M g, which
// for the consistent mass is the consistent load vector; nodal values are then exact.
TEST(Static, GravityOnACantileverGivesTheUniformLoadDeflection) {
  const double L = 0.6;
  Model m = cantilever(L, 3);
  LoadCase g;
  g.name = "g";
  g.gravity = Vec3(0, 0, -9.81);
  m.add_load_case(g);
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok());
  const Section s = test_section();
  const double q = steel().rho * s.A * 9.81;
  const double w = r.displacement(sys, DofOwner::node(*m.find_node("tip")))(2);
  EXPECT_LT(rel(w, -q * std::pow(L, 4) / (8 * steel().E * s.Iy)), 1e-10);
  // Reaction equals the weight.
  EXPECT_LT(rel(r.support_reactions[0](2), q * L), 1e-10);
}

/// Two cantilevers of length L, clamped at x = 0 and x = 2L, meeting at x = L with two
/// coincident nodes joined by `joint`. Load P along -z at the left joint node.
Model two_cantilevers(double L, const Joint& proto, const Vec3& load) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int p1 = m.add_node("p1", Vec3(L, 0, 0));
  const int p2 = m.add_node("p2", Vec3(L, 0, 0));
  const int b = m.add_node("b", Vec3(2 * L, 0, 0));
  m.add_beam("left", a, p1, test_section(), steel(), 4);
  m.add_beam("right", p2, b, test_section(), steel(), 4);
  m.add_support(a, all_fixed());
  m.add_support(b, all_fixed());
  Joint j = proto;
  j.name = "pin";
  j.node_a = p1;
  j.node_b = p2;
  m.add_joint(j);
  m.add_load_case(point_load("P", p1, load));
  return m;
}

// Spherical joint: two cantilever tips in parallel, w = P L^3 / (6 E I); each carries P/2.
TEST(Static, TwoCantileversJoinedBySphericalJoint) {
  const double L = 0.5, P = 80.0;
  Joint j;
  j.type = JointType::spherical;
  Model m = two_cantilevers(L, j, Vec3(0, 0, -P));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  const double EI = steel().E * test_section().Iy;
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(2), -P * L * L * L / (6 * EI)), 1e-10);
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(2))(2), -P * L * L * L / (6 * EI)), 1e-10);
  // The joint carries half the load: side b pushes side a up by P/2; no moment.
  EXPECT_LT(rel(r.joint_wrenches[0](2), P / 2), 1e-9);
  EXPECT_LT(r.joint_wrenches[0].tail<3>().norm(), 1e-9 * P * L);
  // The rotations on the two sides differ (the joint releases them): slopes of opposite sign.
  const VecX th = r.joint_coordinates(sys, 0);
  ASSERT_EQ(th.size(), 3);
  EXPECT_GT(std::abs(th(1)), 1e-6);
}

// Revolute normal to the bending plane (axis y for bending in x-z) releases the same moment
// as the sphere for this load: same deflection. Revolute along x (in the plane) transmits the
// bending moment: the beam is continuous, clamped-clamped of length 2L with a central load,
// w = P (2L)^3 / (192 E I).
TEST(Static, RevoluteJointNormalOrInTheBendingPlane) {
  const double L = 0.5, P = 80.0;
  const double EI = steel().E * test_section().Iy;
  Joint j;
  j.type = JointType::revolute;
  j.axes = {Vec3(0, 1, 0)};
  {
    Model m = two_cantilevers(L, j, Vec3(0, 0, -P));
    System sys(m);
    const StaticResult r = solve_static(sys, m.load_cases()[0]);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(2), -P * L * L * L / (6 * EI)), 1e-10);
  }
  j.axes = {Vec3(1, 0, 0)};
  {
    Model m = two_cantilevers(L, j, Vec3(0, 0, -P));
    System sys(m);
    const StaticResult r = solve_static(sys, m.load_cases()[0]);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(2), -P * std::pow(2 * L, 3) / (192 * EI)),
              1e-10);
  }
}

// A prismatic joint along x releases the axial force: the loaded side alone stretches,
// u = P L / (E A), and the other side carries nothing; the transverse load still sees the
// continuous clamped-clamped beam.
TEST(Static, PrismaticJointReleasesTheAxialForce) {
  const double L = 0.5, P = 2000.0;
  Joint j;
  j.type = JointType::prismatic;
  j.axes = {Vec3(1, 0, 0)};
  Model m = two_cantilevers(L, j, Vec3(P, 0, -P));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Section s = test_section();
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(0), P * L / (steel().E * s.A)), 1e-10);
  EXPECT_LT(std::abs(r.displacement(sys, DofOwner::node(2))(0)), 1e-12);
  // theta = (u_a - u_b) along the axis (u_a = u_b + H theta), side b does not move.
  EXPECT_LT(rel(r.joint_coordinates(sys, 0)(0), P * L / (steel().E * s.A)), 1e-10);
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(2),
                -P * std::pow(2 * L, 3) / (192 * steel().E * s.Iy)),
            1e-10);
  EXPECT_LT(std::abs(r.joint_wrenches[0](0)), 1e-9 * P);
}

// An elastic prismatic actuator of stiffness k in series with the right bar (axial stiffness
// EA/L) and in parallel with the left bar: k_total = EA/L + (k EA/L) / (k + EA/L).
TEST(Static, ElasticActuatorInSeries) {
  const double L = 0.5, P = 2000.0;
  const Section s = test_section();
  const double kb = steel().E * s.A / L;
  const double k = 0.3 * kb;
  Joint j;
  j.type = JointType::prismatic;
  j.axes = {Vec3(1, 0, 0)};
  j.actuation = {Actuation::elastic};
  j.actuator_stiffness = {k};
  Model m = two_cantilevers(L, j, Vec3(P, 0, 0));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  const double k_total = kb + k * kb / (k + kb);
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(1))(0), P / k_total), 1e-10);
}

// Rigid body carried by a cantilever: the tip node is attached to a rigid bar whose centre of
// mass is offset by d along x; a force F at the body reference equals F plus a moment F x d at
// the tip (eq 7 transposed), so w = F L^3/(3EI) + F d L^2/(2EI).
TEST(Static, RigidBodyTransmitsForceAndLeverArm) {
  const double L = 0.7, d = 0.2, F = 40.0;
  Model m = cantilever(L, 2);
  const int tip = *m.find_node("tip");
  RigidBody b;
  b.name = "bar";
  b.mass = 1.0;
  b.com = Vec3(L + d, 0, 0);
  b.inertia = Mat3::Identity() * 1e-3;
  b.nodes = {tip};
  m.add_rigid_body(b);
  LoadCase lc;
  lc.name = "F";
  lc.loads.push_back({DofOwner::body(0), Vec3(0, 0, -F), Vec3::Zero()});
  m.add_load_case(lc);
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  const double EI = steel().E * test_section().Iy;
  const double w_tip = -(F * L * L * L / (3 * EI) + F * d * L * L / (2 * EI));
  EXPECT_LT(rel(r.displacement(sys, DofOwner::node(tip))(2), w_tip), 1e-10);
  const double slope = F * L * L / (2 * EI) + F * d * L / EI;
  EXPECT_LT(rel(r.displacement(sys, DofOwner::body(0))(2), w_tip - slope * d), 1e-10);
}

// Cartesian compliance at a cantilever tip equals the analytic flexibility matrix
// (axial L/EA; bending L^3/3EI, L^2/2EI, L/EI in each plane; torsion L/GJ).
TEST(Static, CartesianStiffnessOfACantileverTip) {
  const double L = 0.9;
  Model m = cantilever(L, 3);
  System sys(m);
  const CartesianStiffnessResult c = cartesian_stiffness(sys, DofOwner::node(*m.find_node("tip")));
  ASSERT_TRUE(c.ok()) << c.message;
  const Section s = test_section();
  const double E = steel().E, G = steel().G;
  Mat6 C = Mat6::Zero();
  C(0, 0) = L / (E * s.A);
  C(1, 1) = L * L * L / (3 * E * s.Iz);
  C(1, 5) = C(5, 1) = L * L / (2 * E * s.Iz);
  C(5, 5) = L / (E * s.Iz);
  C(2, 2) = L * L * L / (3 * E * s.Iy);
  C(2, 4) = C(4, 2) = -L * L / (2 * E * s.Iy);
  C(4, 4) = L / (E * s.Iy);
  C(3, 3) = L / (G * s.J);
  EXPECT_LT((c.C - C).norm(), 1e-10 * C.norm());
  EXPECT_LT((c.K * C - Mat6::Identity()).norm(), 1e-8);
}

// Equilibrium of a random frame with joints, a body and several supports: the reactions,
// the loads (including gravity) sum to zero force and zero moment about the origin.
TEST(Static, ReactionsBalanceTheLoads) {
  Model m;
  const int a = m.add_node("a", Vec3(0, 0, 0));
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int c = m.add_node("c", Vec3(1, 1, 0.2));
  const int c2 = m.add_node("c2", Vec3(1, 1, 0.2));
  const int d = m.add_node("d", Vec3(0, 1, 0.5));
  const int e = m.add_node("e", Vec3(0.5, 0.5, 1.0));
  m.add_beam("ab", a, b, test_section(), steel(), 2);
  m.add_beam("bc", b, c, test_section(), steel(), 2);
  m.add_beam("c2d", c2, d, test_section(), steel(), 2);
  m.add_beam("be", b, e, test_section(), steel(), 1);
  RigidBody body;
  body.name = "plate";
  body.mass = 3.0;
  body.com = Vec3(0.3, 0.7, 0.6);
  body.inertia = Mat3::Identity() * 0.02;
  body.nodes = {e};
  m.add_rigid_body(body);
  Joint j;
  j.name = "u";
  j.type = JointType::universal;
  j.axes = {Vec3(1, 0, 0), Vec3(0, 1, 1)};
  j.node_a = c;
  j.node_b = c2;
  m.add_joint(j);
  m.add_support(a, all_fixed());
  m.add_support(d, all_fixed());
  LoadCase lc;
  lc.name = "mix";
  lc.gravity = Vec3(0, 0, -9.81);
  lc.loads.push_back({DofOwner::node(c), Vec3(10, -20, 30), Vec3(1, 2, 3)});
  lc.loads.push_back({DofOwner::body(0), Vec3(0, 5, 0), Vec3(0, 0, 4)});
  m.add_load_case(lc);
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_TRUE(r.ok()) << r.message;
  // Total external wrench about the origin: f (full load vector incl. gravity) + reactions.
  const VecX f = sys.load_vector(m.load_cases()[0]);
  Vec3 F = Vec3::Zero(), Mo = Vec3::Zero();
  auto add = [&](const Vec3& x, const Vec3& force, const Vec3& moment) {
    F += force;
    Mo += moment + x.cross(force);
  };
  for (std::size_t i = 0; i < m.nodes().size(); ++i)
    add(m.nodes()[i].x, f.segment<3>(6 * i), f.segment<3>(6 * i + 3));
  add(body.com, f.segment<3>(sys.dof(DofOwner::body(0), 0)),
      f.segment<3>(sys.dof(DofOwner::body(0), 3)));
  for (std::size_t s = 0; s < m.supports().size(); ++s)
    add(m.nodes()[m.supports()[s].node].x, r.support_reactions[s].head<3>(),
        r.support_reactions[s].tail<3>());
  const double scale = f.norm();
  EXPECT_LT(F.norm(), 1e-9 * scale);
  EXPECT_LT(Mo.norm(), 1e-9 * scale);
  // The weight is in the load vector: total vertical load = -(mass) g.
  double mass = body.mass;
  for (const auto& be : m.beams())
    mass +=
        be.material.rho * be.section.A * (m.nodes()[be.node_b].x - m.nodes()[be.node_a].x).norm();
  double fz = 0.0;
  for (int i = 0; i < sys.full_dofs(); ++i)
    if (sys.dof_info(i).kind != DofInfo::Kind::joint && sys.dof_info(i).local == 2) fz += f(i);
  EXPECT_LT(rel(fz, 30.0 - mass * 9.81), 1e-10);
}

// A mechanism is a status, not a crash: the result says mechanism, names the free directions,
// and its accessors throw ResultError instead of reading displacements never computed.
TEST(Static, MechanismHasStatusMechanismAndItsAccessorsThrow) {
  Model m = testing::pendulum_on_cantilever();
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, Status::mechanism);
  EXPECT_NE(r.message.find("joint ball"), std::string::npos) << r.message;
  const DofOwner q = DofOwner::node(*m.find_node("q"));
  EXPECT_THROW(r.displacement(sys, q), ResultError);
  EXPECT_THROW(r.joint_coordinates(sys, 0), ResultError);
  try {
    r.displacement(sys, q);
  } catch (const ResultError& e) {
    EXPECT_EQ(e.status(), Status::mechanism);
    EXPECT_NE(std::string(e.what()).find("StaticResult::displacement: mechanism"),
              std::string::npos)
        << e.what();
  }
  const CartesianStiffnessResult c = cartesian_stiffness(sys, q);
  EXPECT_EQ(c.status, Status::mechanism);
  EXPECT_FALSE(c.ok());
}

TEST(Static, ResultsThatWereNotRunThrowOnAccess) {
  Model m = cantilever(1.0, 1);
  System sys(m);
  const StaticResult r;
  EXPECT_EQ(r.status, Status::not_run);
  EXPECT_FALSE(r.ok());
  EXPECT_THROW(r.displacement(sys, DofOwner::node(*m.find_node("tip"))), ResultError);
  EXPECT_EQ(CartesianStiffnessResult().status, Status::not_run);
}

// Everything fixed: no unknowns to solve for is an invalid input, for statics and the
// Cartesian stiffness alike.
TEST(Static, NoFreeUnknownIsInvalidInput) {
  Model m = cantilever(1.0, 1);
  const int tip = *m.find_node("tip");
  m.add_support(tip, all_fixed());
  m.add_load_case(point_load("z", tip, Vec3(0, 0, -1)));
  System sys(m);
  ASSERT_EQ(sys.reduced_dofs(), 0);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_EQ(r.status, Status::invalid_input);
  EXPECT_NE(r.message.find("no free unknowns"), std::string::npos) << r.message;
  EXPECT_EQ(cartesian_stiffness(sys, DofOwner::node(tip)).status, Status::invalid_input);
}

// The compliance at a supported node is zero: a target that cannot be asked.
TEST(Static, CartesianStiffnessAtARestrainedNodeIsInvalidInput) {
  Model m = cantilever(1.0, 2);
  System sys(m);
  const CartesianStiffnessResult c = cartesian_stiffness(sys, DofOwner::node(0));
  EXPECT_EQ(c.status, Status::invalid_input);
  EXPECT_NE(c.message.find("singular"), std::string::npos) << c.message;
}

TEST(Static, SuccessfulSolveIsOk) {
  Model m = cantilever(1.0, 2);
  const int tip = *m.find_node("tip");
  m.add_load_case(point_load("z", tip, Vec3(0, 0, -1)));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_NO_THROW(r.displacement(sys, DofOwner::node(tip)));
}

// A real failed factorisation: a spring to ground of -10 times the tip's bending stiffness
// 3 E I / L^3 along z makes K indefinite (the library accepts any symmetric spring; the model
// reader refuses negative ones). The solve must refuse with not_positive_definite (not call it
// a mechanism, as it did), name the column where the factorisation failed, and its accessors must
// throw, never crash.
TEST(Static, AnIndefiniteStiffnessIsRefusedNamingTheUnknown) {
  const double L = 1.0;
  Model m = cantilever(L, 4);
  const int tip = *m.find_node("tip");
  Spring sp;
  sp.name = "negative";
  sp.node_a = tip;
  sp.k(2, 2) = -10.0 * 3.0 * steel().E * test_section().Iy / (L * L * L);
  m.add_spring(sp);
  m.add_load_case(point_load("z", tip, Vec3(0, 0, -1.0)));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status, Status::not_positive_definite) << r.message;
  EXPECT_NE(r.message.find("not positive definite"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("failed at reduced column"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("node beam."), std::string::npos) << r.message;  // a node named
  EXPECT_THROW(r.displacement(sys, DofOwner::node(tip)), ResultError);
}

}  // namespace
}  // namespace pkmfe
