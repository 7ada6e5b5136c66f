/// The H4 family with the data of Ch.20 of the source book (M. Falahian, H.M. Daniali and S.M.
/// Varedi, "Optimization of H4 Parallel Manipulator Using Genetic Algorithm", in Kucuk (ed.),
/// Serial and Parallel Robot Manipulators, InTech 2012, CC BY 3.0): the chapter's inverse and
/// forward kinematics example (sec 3.2.1, eqs 25-27), the Jacobian of eqs 32-34, the mobility.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/h4.hpp>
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
constexpr double kCm = 0.01;

Pose at(double x, double y, double z, double theta) {
  return Pose::from_rotation_z(Vec3(x, y, z), theta);
}

std::vector<Pose> random_poses(const H4& f, int n) {
  std::mt19937 gen(20);
  std::uniform_real_distribution<double> xy(-0.1, 0.1), z(-0.5, -0.3), th(-0.6, 0.6);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = at(xy(gen), xy(gen), z(gen), th(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

std::vector<Pose> interior_poses() {
  return {at(0, 0, -0.42, 0), at(5 * kCm, -5 * kCm, -30 * kCm, kPi / 6),
          at(-0.04, 0.03, -0.45, -0.2), at(0.02, 0.05, -0.38, 0.3)};
}

H4 configured(int mode, double stiffness_scale = 1.0) {
  H4 f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("youngs_modulus", stiffness_scale * f.parameter("youngs_modulus"));
  return f;
}

TEST(H4, UpdateInPlaceEqualsBuildBitForBit) {
  // One element per rod (no internal nodes), the default two, and four; both guide modes;
  // from the home model through a chain of poses: every number equal to a fresh build's.
  for (int variant = 0; variant < 4; ++variant) {
    H4 f;
    f.set_parameter("rod_elements", variant == 0 ? 1 : variant == 2 ? 4 : 2);
    if (variant == 3) f.set_parameter("guide_mode", 1);
    std::vector<Pose> poses = interior_poses();
    for (const Pose& p : random_poses(f, 12)) poses.push_back(p);
    testing::expect_update_chain_equals_builds(f, poses, "variant " + std::to_string(variant));
  }
}

TEST(H4, UpdateRefusesAModelOfAnotherStructure) {
  H4 f, finer;
  finer.set_parameter("rod_elements", 3);
  testing::expect_update_refuses_other_structures(f, finer, interior_poses()[1],
                                                  at(0, 0, 5.0, 0.0));
}

// Ch.20 sec 3.2.1 (l.8738-8748): with eq 25 (h = d = 6 cm, Qz = 42 cm, M1 = M2 = sqrt(3) Qz,
// M3 = M4 = sqrt(2) Qz) the home ball-joint centres are B1 = (-6, -6, -42) ... B4 = (6, -6, -42)
// cm and the rods reach A_i = P_i (q = 0); at x = [5, -5, -30 cm, pi/6] eq 26 prints
// q = [13.021, -7.488, 9.679, 15.77] cm.
TEST(H4, TheChaptersInverseKinematicsExample) {
  H4 f;
  const IkResult home = f.inverse_kinematics(f.home_pose());
  ASSERT_TRUE(home.reachable) << home.reason;
  EXPECT_LT(home.q.norm(), 1e-12);
  const Vec3 B_home[4] = {{-6, -6, -42}, {-6, 6, -42}, {6, 6, -42}, {6, -6, -42}};
  for (int i = 0; i < 4; ++i)
    EXPECT_LT((f.solve_chain(i, f.home_pose()).B - kCm * B_home[i]).norm(), 1e-15);
  const IkResult ik = f.inverse_kinematics(interior_poses()[1]);
  ASSERT_TRUE(ik.reachable) << ik.reason;
  const double printed[4] = {13.021, -7.488, 9.679, 15.77};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ik.q(i) / kCm, printed[i], 5e-4) << i;
  EXPECT_NEAR(ik.q(3) / kCm, printed[3], 5e-3);
}

// Eq 27: the forward kinematics of eq 26's q has a second real solution, T8 = -2.8822, i.e.
// x = [3, -7.95, -14.58 cm, -2.47 rad] (printed to 3-4 digits). Newton's method started there
// converges to a pose whose angle is 2 atan(T8) and which reproduces eq 26's q.
TEST(H4, TheChaptersSecondForwardKinematicsSolution) {
  H4 f;
  f.set_parameter("stroke_min", -1.0);
  f.set_parameter("stroke_max", 1.0);
  f.set_parameter("ball_joint_max_angle", kPi / 2);
  f.set_parameter("rod_margin", 0.0);
  const IkResult ik = f.inverse_kinematics(interior_poses()[1]);
  Pose back;
  ASSERT_TRUE(forward_kinematics(f, ik.q, at(3 * kCm, -7.95 * kCm, -14.58 * kCm, -2.47), back));
  EXPECT_NEAR(back.rotation_z(), 2 * std::atan(-2.8822), 1e-4);
  EXPECT_NEAR(back.position.x() / kCm, 3.0, 0.05);
  EXPECT_NEAR(back.position.y() / kCm, -7.95, 0.05);
  EXPECT_NEAR(back.position.z() / kCm, -14.58, 0.05);
}

TEST(H4, IkFkRoundTripsAtRandomPoses) {
  H4 f;
  for (const Pose& pose : random_poses(f, 20)) {
    const IkResult ik = f.inverse_kinematics(pose);
    // Newton's method on the IK from a start 1 cm and 0.05 rad away.
    const Pose start = f.displaced(pose, (VecX(4) << 0.01, -0.01, 0.01, 0.05).finished());
    Pose back;
    ASSERT_TRUE(forward_kinematics(f, ik.q, start, back));
    EXPECT_LT((back.position - pose.position).norm(), 1e-10);
    EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-10);
  }
  for (const Pose& pose : interior_poses()) {
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    for (int i = 1; i <= 4; ++i) {
      const std::string n = "chain" + std::to_string(i) + ".";
      const Vec3 d1 =
          m.nodes()[*m.find_node(n + "rod1_b")].x - m.nodes()[*m.find_node(n + "rod1_a")].x;
      const Vec3 d2 =
          m.nodes()[*m.find_node(n + "rod2_b")].x - m.nodes()[*m.find_node(n + "rod2_a")].x;
      EXPECT_NEAR(d1.norm(), i <= 2 ? std::sqrt(3.0) * 0.42 : std::sqrt(2.0) * 0.42, 1e-12);
      EXPECT_LT((d1 - d2).norm(), 1e-12);
    }
  }
}

TEST(H4, UnreachablePosesAreReported) {
  H4 f;
  const IkResult far = f.inverse_kinematics(at(2.0, 0, -0.42, 0));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("out of reach"), std::string::npos) << far.reason;
  EXPECT_FALSE(f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, -0.42), 0.1, 0, 0)).reachable);
  EXPECT_THROW(f.build(at(2.0, 0, -0.42, 0)), InputError);
  EXPECT_FALSE(f.inverse_kinematics(at(0, 0, -1.5, 0)).reachable);  // beyond the stroke
}

/// Ch.20 eq 33 as printed (l.8788-8796): J_q = diag(A_iB_i . z), J_x rows
/// [(A_iB_i)^T, (A_iB_i x BC_j) . k]; eq 34: J_inv = J_q^-1 J_x.
MatX chapter_eq34(const H4& f, const Pose& pose) {
  MatX J(4, 4);
  for (int i = 0; i < 4; ++i) {
    const H4::ChainState s = f.solve_chain(i, pose);
    const Vec3 AB = s.B - s.A, BC = s.C - pose.position;
    J.block<1, 3>(i, 0) = AB.transpose() / AB.z();
    J(i, 3) = AB.cross(BC).z() / AB.z();
  }
  return J;
}

// J_inv equals the finite difference of the IK; it equals eq 34 in the translation columns and
// the negative of eq 33's printed column 4: AB . (k x BC) = -(AB x BC) . k (a misprint).
TEST(H4, AnalyticJacobianMatchesFiniteDifferencesAndEq34UpToColumn4Sign) {
  H4 f;
  for (const Pose& pose : random_poses(f, 10)) {
    const MatX J = f.inverse_jacobian(pose);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, 1e-6)), 1e-7);
    MatX printed = chapter_eq34(f, pose);
    EXPECT_LT(rel_diff(J.leftCols(3), printed.leftCols(3)), 1e-14);
    EXPECT_LT(rel_diff(J.col(3), -printed.col(3)), 1e-12);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(4, 4)).norm(), 1e-9);
  }
}

// Links rigid (very stiff), actuators passive: mobility 4, the central bar's free twists have
// wx = wy = 0 and span {vx, vy, vz, wz} (Ch.20 eq 5: three translations and one rotation), the
// actuator rates are J_inv times them; nothing is redundant.
TEST(H4, RigidLinksPassiveActuatorsHaveSchonfliesMotion) {
  const H4 f = configured(0, 1e3);
  for (const Pose& pose : {interior_poses()[0], interior_poses()[1]}) {
    const Modes md = modes_of(f, pose);
    ASSERT_EQ(md.mobility, 4);
    EXPECT_EQ(md.redundant, 0);
    const double scale = md.twists.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(md.twists.row(3).cwiseAbs().maxCoeff(), 1e-9 * scale);
    EXPECT_LT(md.twists.row(4).cwiseAbs().maxCoeff(), 1e-9 * scale);
    MatX task(4, md.twists.cols());
    task << md.twists.row(0), md.twists.row(1), md.twists.row(2), md.twists.row(5);
    EXPECT_EQ(rank_of(task, 1e-8), 4);
    EXPECT_LT((md.qdot - f.inverse_jacobian(pose) * task).norm(), 1e-7 * md.qdot.norm());
  }
}

TEST(H4, LockedOrElasticActuatorsGiveMobilityZero) {
  for (double scale : {1.0, 1e3})
    for (int mode : {1, 2}) {
      const H4 f = configured(mode, scale);
      const Model m = f.build(interior_poses()[2]);
      System sys(m);
      EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "mode " << mode << " scale " << scale;
      EXPECT_EQ(sys.constraints().redundant, 0);
    }
}

TEST(H4, RefillAcrossPosesEqualsAFreshBuild) {
  H4 f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 2);
}

TEST(H4, HomePoseStaticsAndCartesianStiffness) {
  H4 f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  const int plat = f.platform_body(m);
  const StaticResult r = solve_static(sys, m.load_cases()[*m.find_load_case("fx_1000N")]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_GT(u(0), 0.0);
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  Vec6 w;
  w << 1000, 0, 0, 0, 0, 0;
  EXPECT_LT((cs.C * w - u).norm(), 1e-8 * u.norm());
}

}  // namespace
}  // namespace pkmfe
