/// The planar 3-RRR family with the data of Ch.1 of the source book (S. Kucuk, "Inverse
/// Dynamics of RRR Fully Planar Parallel Manipulator Using DH Method", in Kucuk (ed.), Serial and
/// Parallel Robot Manipulators, InTech 2012, CC BY 3.0): Table 1, the platform of sec 3, the
/// Jacobian of eqs 8-9 and the butterfly path of eqs 57-58.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/rrr3_planar.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <random>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::forward_kinematics;
using testing::Modes;
using testing::modes_of;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnit = 0.1;  // pkmfe's reading of Table 1's length unit (m)

Pose planar(double x, double y, double phi) { return Pose::from_rotation_z(Vec3(x, y, 0), phi); }

/// Reachable poses drawn around the butterfly's centre (fixed seed).
std::vector<Pose> random_poses(const Rrr3Planar& f, int n) {
  std::mt19937 gen(2012);
  std::uniform_real_distribution<double> xy(1.2, 1.8), phi(0.2, 0.8);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = planar(xy(gen), xy(gen), phi(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

std::vector<Pose> interior_poses() {
  return {planar(1.5, 1.5, kPi / 6), planar(1.55, 1.45, 0.5), planar(1.42, 1.58, 0.6),
          planar(1.6, 1.5, 0.45)};
}

Rrr3Planar configured(int mode, double stiffness_scale = 1.0) {
  Rrr3Planar f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("youngs_modulus", stiffness_scale * f.parameter("youngs_modulus"));
  return f;
}

// Ch.1 Table 1 (l.464-472): l1..l6 = 10, O1 (0, 0), O2 (20, 0), O3 (10, 32), m = I = 10; sec 3
// (l.454): the platform is an equilateral triangle of side 10 with P = (5, 2.8868) in its
// frame at M1, the butterfly centred at (15, 15) with phi = 30 deg.
TEST(Rrr3Planar, DefaultsAreTheChaptersTable1) {
  Rrr3Planar f;
  EXPECT_EQ(f.parameter("proximal_length"), 10 * kUnit);
  EXPECT_EQ(f.parameter("distal_length"), 10 * kUnit);
  const auto O = f.base_points();
  EXPECT_LT((O[0] - Vec3(0, 0, 0)).norm(), 1e-15);
  EXPECT_LT((O[1] - Vec3(20 * kUnit, 0, 0)).norm(), 1e-15);
  EXPECT_LT((O[2] - Vec3(10 * kUnit, 32 * kUnit, 0)).norm(), 1e-15);
  const auto b = f.platform_points();
  const Vec3 P_in_M1 = -b[0];  // P relative to M1, platform axes
  EXPECT_NEAR(P_in_M1.x(), 5 * kUnit, 1e-15);
  EXPECT_NEAR(P_in_M1.y(), 2.8868 * kUnit, 1e-5);
  EXPECT_NEAR((b[1] - b[0]).norm(), 10 * kUnit, 1e-15);
  EXPECT_NEAR((b[2] - b[0]).norm(), 10 * kUnit, 1e-15);
  EXPECT_NEAR((b[2] - b[1]).x(), -5 * kUnit, 1e-15);  // M1 M2 along the platform's x axis
  EXPECT_EQ(f.parameter("platform_mass"), 10.0);
  EXPECT_EQ(f.parameter("platform_inertia_zz"), 10.0);
  const Pose h = f.home_pose();
  EXPECT_LT((h.position - Vec3(15 * kUnit, 15 * kUnit, 0)).norm(), 1e-15);
  EXPECT_NEAR(h.rotation_z(), kPi / 6, 1e-15);
  // The links' steel tubes weigh Table 1's 10 kg per link to 1.3 %.
  const double area = Section::tube(f.parameter("link_diameter"), f.parameter("link_wall")).A;
  EXPECT_NEAR(area * f.parameter("density") * f.parameter("proximal_length"), 10.0, 0.13);
}

// IK -> Newton forward kinematics on the IK -> the same pose; the model closes each leg.
TEST(Rrr3Planar, IkFkRoundTripsAtRandomPoses) {
  Rrr3Planar f;
  for (const Pose& pose : random_poses(f, 20)) {
    const IkResult ik = f.inverse_kinematics(pose);
    Pose start = f.home_pose();
    if ((pose.position - start.position).norm() > 0.2) start = pose;
    Pose back;
    ASSERT_TRUE(forward_kinematics(f, ik.q, start, back));
    EXPECT_LT((back.position - pose.position).norm(), 1e-10);
    EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-10);
  }
  for (const Pose& pose : interior_poses()) {
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    const IkResult ik = f.inverse_kinematics(pose);
    for (int i = 0; i < 3; ++i) {
      const std::string n = "leg" + std::to_string(i + 1) + ".";
      const Vec3 O = m.nodes()[*m.find_node(n + "proximal_a")].x;
      const Vec3 E = m.nodes()[*m.find_node(n + "proximal_b")].x;
      const Vec3 M = m.nodes()[*m.find_node(n + "distal_b")].x;
      EXPECT_NEAR((E - O).norm(), 1.0, 1e-12);
      EXPECT_NEAR((M - E).norm(), 1.0, 1e-12);
      EXPECT_NEAR(std::atan2((E - O).y(), (E - O).x()), ik.q(i), 1e-12);
      EXPECT_LT((M - pose.position - pose.rotation * f.platform_points()[i]).norm(), 1e-14);
    }
  }
}

// The two branches of a leg are mirror images about the line O_i M_i (eq 7a's two signs).
TEST(Rrr3Planar, BranchesMirrorTheElbowAboutTheLegLine) {
  Rrr3Planar up, down;
  down.set_parameter("branch2", -1);
  const Pose pose = interior_poses()[1];
  const auto a = up.solve_leg(1, pose), b = down.solve_leg(1, pose);
  ASSERT_TRUE(a.ok && b.ok);
  const Vec3 d = a.M - a.O;
  EXPECT_NEAR(std::remainder(a.theta + b.theta - 2 * std::atan2(d.y(), d.x()), 2 * kPi), 0.0,
              1e-12);
  EXPECT_NEAR(a.alpha, -b.alpha, 1e-12);
  EXPECT_LT(a.alpha, 0.0);  // +1: elbow to the left, the distal link turns clockwise back
  EXPECT_EQ(up.inverse_kinematics(pose).q(0), down.inverse_kinematics(pose).q(0));
  EXPECT_THROW(down.set_parameter("branch1", 0), InputError);
}

TEST(Rrr3Planar, UnreachablePosesAreReported) {
  Rrr3Planar f;
  const IkResult far = f.inverse_kinematics(planar(4.0, 4.0, 0));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("out of reach"), std::string::npos) << far.reason;
  EXPECT_FALSE(f.inverse_kinematics(Pose::from_rotation_z(Vec3(1.5, 1.5, 0.01), 0.5)).reachable);
  EXPECT_FALSE(f.inverse_kinematics(Pose::from_rpy(Vec3(1.5, 1.5, 0), 0.1, 0, 0.5)).reachable);
  EXPECT_THROW(f.build(planar(4.0, 4.0, 0)), InputError);
}

/// Ch.1 eq 8 as printed (l.163-180): B qdot = A xdot with B = diag(d_i), A rows (a_i b_i c_i).
MatX chapter_eq9(const Rrr3Planar& f, const Pose& pose) {
  const IkResult ik = f.inverse_kinematics(pose);
  const double l = f.parameter("proximal_length"), phi = pose.rotation_z();
  const double X = pose.position.x(), Y = pose.position.y(), c = std::cos(phi), s = std::sin(phi);
  MatX J(3, 3);
  for (int i = 0; i < 3; ++i) {
    const double ox = f.base_points()[i].x(), oy = f.base_points()[i].y();
    const double bx = f.platform_points()[i].x(), by = f.platform_points()[i].y();
    const double th = ik.q(i);
    const double a = -2 * (X - ox + bx * c - l * std::cos(th) - by * s);
    const double b = -2 * (Y - oy + by * c - l * std::sin(th) + bx * s);
    const double cc = -2 * (l * by * std::cos(phi - th) + l * bx * std::sin(phi - th) +
                            c * (Y * bx - X * by - bx * oy + by * ox) +
                            s * (bx * ox + by * oy - X * bx - Y * by));
    const double d = 2 * (l * std::cos(th) * (oy - Y) + l * std::sin(th) * (X - ox) -
                          l * by * std::cos(phi - th) - l * bx * std::sin(phi - th));
    J.row(i) << a / d, b / d, cc / d;
  }
  return J;
}

// The analytic J_inv equals the finite difference of the IK and the chapter's eq 9.
TEST(Rrr3Planar, AnalyticJacobianMatchesFiniteDifferencesAndTheChaptersEq9) {
  Rrr3Planar f;
  for (const Pose& pose : random_poses(f, 10)) {
    const MatX J = f.inverse_jacobian(pose);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, 1e-6)), 1e-7);
    EXPECT_LT(rel_diff(J, chapter_eq9(f, pose)), 1e-12);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(3, 3)).norm(), 1e-9);
  }
}

// The butterfly of eqs 57-58 (l.446-454: centre (15, 15), a_m = 0.5, 5 s, phi = 30 deg) is
// "safe": reachable with every one of the eight branch combinations, away from the elbow
// singularities, and the actuated rates along it are J_inv times the path's twist.
TEST(Rrr3Planar, ButterflyPathIsReachableAndTheRatesFollowTheJacobian) {
  for (int combo = 0; combo < 8; ++combo) {
    Rrr3Planar f;
    for (int i = 0; i < 3; ++i)
      f.set_parameter("branch" + std::to_string(i + 1), (combo >> i & 1) ? -1 : 1);
    const auto path = make_butterfly(f.home_pose(), 0.5 * kUnit, make_constant_speed(5.0));
    ASSERT_NEAR(path->duration(), 5.0, 1e-15);
    const double h = 1e-5;
    for (int k = 0; k <= 100; ++k) {
      const double t = 0.05 * k * (1.0 - 2 * h) + h;
      const TrajectorySample smp = path->at(t);
      ASSERT_TRUE(f.inverse_kinematics(smp.pose).reachable) << "combo " << combo << " t " << t;
      const VecX xdot = (VecX(3) << smp.twist(0), smp.twist(1), smp.twist(5)).finished();
      const VecX qdot = f.inverse_jacobian(smp.pose) * xdot;
      const VecX fd = (f.inverse_kinematics(path->at(t + h).pose).q -
                       f.inverse_kinematics(path->at(t - h).pose).q) /
                      (2 * h);
      EXPECT_LT((qdot - fd).norm(), 1e-6 * (1.0 + qdot.norm())) << "t " << t;
    }
  }
}

// Links rigid (very stiff), actuators passive: exactly the planar motion (vz = wx = wy = 0),
// spanning {vx, vy, wz}, with arm rates J_inv times the task rates. The out-of-plane
// constraints that would be redundant between rigid bodies are taken by the beams' bending.
TEST(Rrr3Planar, RigidLinksPassiveActuatorsGiveThePlanarMotion) {
  const Rrr3Planar f = configured(0, 1e3);
  for (const Pose& pose : {interior_poses()[0], interior_poses()[2]}) {
    const Modes md = modes_of(f, pose);
    ASSERT_EQ(md.mobility, 3);
    EXPECT_EQ(md.redundant, 0);
    const double scale = md.twists.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (int row : {2, 3, 4}) EXPECT_LT(md.twists.row(row).cwiseAbs().maxCoeff(), 1e-9 * scale);
    MatX task(3, md.twists.cols());
    task << md.twists.row(0), md.twists.row(1), md.twists.row(5);
    EXPECT_EQ(rank_of(task, 1e-8), 3);
    EXPECT_LT((md.qdot - f.inverse_jacobian(pose) * task).norm(), 1e-7 * md.qdot.norm());
  }
}

TEST(Rrr3Planar, LockedOrElasticActuatorsGiveMobilityZero) {
  for (double scale : {1.0, 1e3})
    for (int mode : {1, 2}) {
      const Rrr3Planar f = configured(mode, scale);
      const Model m = f.build(interior_poses()[1]);
      System sys(m);
      EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "mode " << mode << " scale " << scale;
    }
}

TEST(Rrr3Planar, RefillAcrossPosesEqualsAFreshBuild) {
  Rrr3Planar f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 3);
}

// The plane z = 0 is a mirror plane of the model: an in-plane force moves the platform in the
// plane only (u_z = r_x = r_y = 0), and the in-plane compliance is positive definite.
TEST(Rrr3Planar, UpdateInPlaceEqualsBuildBitForBit) {
  for (const int elements : {1, 4}) {
    Rrr3Planar f;
    f.set_parameter("link_elements", elements);
    std::vector<Pose> poses = interior_poses();
    for (const Pose& p : random_poses(f, 10)) poses.push_back(p);
    testing::expect_update_chain_equals_builds(f, poses, std::to_string(elements) + " elements,");
  }
  Rrr3Planar f, finer;
  finer.set_parameter("link_elements", 3);
  testing::expect_update_refuses_other_structures(f, finer, interior_poses()[1],
                                                  planar(9.0, 9.0, 0.0));
}

TEST(Rrr3Planar, InPlaneLoadGivesInPlaneDisplacement) {
  Rrr3Planar f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  const int plat = f.platform_body(m);
  const StaticResult r = solve_static(sys, m.load_cases()[*m.find_load_case("fx_1000N")]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_GT(u(0), 0.0);
  const double s = u.head<2>().norm();
  for (int d : {2, 3, 4}) EXPECT_LT(std::abs(u(d)), 1e-9 * s) << d;
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (cs.K + cs.K.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace pkmfe
