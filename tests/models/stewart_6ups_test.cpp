/// The 6-UPS Stewart family (Ch.2 of the source book): kinematics checked against the model the
/// family builds and against the solver's own mobility analysis.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/stewart_6ups.hpp>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::forward_kinematics;
using testing::platform_twist;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;

/// A few interior poses (translations of centimetres, rotations of a few degrees).
std::vector<Pose> interior_poses() {
  return {Pose::from_rpy(Vec3(0, 0, 0.25), 0, 0, 0),
          Pose::from_rpy(Vec3(0.01, -0.008, 0.255), 0.03, -0.02, 0.05),
          Pose::from_rpy(Vec3(-0.012, 0.01, 0.24), -0.04, 0.035, -0.06),
          Pose::from_rpy(Vec3(0.005, 0.015, 0.262), 0.0, 0.05, 0.02)};
}

Stewart6Ups with_mode(int mode) {
  Stewart6Ups f;
  f.set_parameter("actuator_mode", mode);
  return f;
}

// Table 1 and Table 2 radii are half of Table 3's "radii" (which are diameters); at the home pose
// the layout's three-fold symmetry gives six equal legs.
TEST(Stewart, HomeGeometryFollowsTheTables) {
  Stewart6Ups f;
  EXPECT_NEAR(2 * f.parameter("base_radius"), 0.29326616983, 2e-4);
  EXPECT_NEAR(2 * f.parameter("platform_radius"), 0.18867975191, 2e-4);
  EXPECT_NEAR(f.base_points()[0].x(), 0.1451, 2e-4);
  EXPECT_NEAR(f.platform_points()[3].y(), 0.0209, 2e-4);
  const IkResult ik = f.inverse_kinematics(f.home_pose());
  ASSERT_TRUE(ik.reachable) << ik.reason;
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(ik.q(i), ik.q(0), 1e-4);
  EXPECT_NEAR(ik.q(0), 0.2672, 1e-3);
}

// Round trip: the built model closes every leg (joint nodes coincide, |top - bottom| = q_i, the
// prismatic axis is the leg direction), and Newton forward kinematics on q recovers the pose.
TEST(Stewart, IkRoundTripThroughTheModelAndForwardKinematics) {
  Stewart6Ups f;
  for (const Pose& pose : interior_poses()) {
    const IkResult ik = f.inverse_kinematics(pose);
    ASSERT_TRUE(ik.reachable) << ik.reason;
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    for (int i = 0; i < 6; ++i) {
      const std::string n = "leg" + std::to_string(i + 1);
      const Vec3 b = m.nodes()[*m.find_node(n + ".bottom")].x;
      const Vec3 t = m.nodes()[*m.find_node(n + ".top")].x;
      EXPECT_NEAR((t - b).norm(), ik.q(i), 1e-12);
      const Vec3 axis = m.joints()[*m.find_joint(n + ".P")].axes[0];
      EXPECT_LT(axis.cross((t - b).normalized()).norm(), 1e-12);
      const Vec3 T = pose.position + pose.rotation * f.platform_points()[i];
      EXPECT_LT((m.nodes()[*m.find_node("platform.T" + std::to_string(i + 1))].x - T).norm(),
                1e-14);
    }
    Pose back;
    ASSERT_TRUE(forward_kinematics(f, ik.q, f.home_pose(), back));
    EXPECT_LT((back.position - pose.position).norm(), 1e-10);
    EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-10);
  }
}

TEST(Stewart, UnreachablePosesAreReported) {
  Stewart6Ups f;
  const IkResult high = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 0.32), 0, 0, 0));
  EXPECT_FALSE(high.reachable);
  EXPECT_NE(high.reason.find("leg_length_max"), std::string::npos) << high.reason;
  const IkResult low = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 0.2), 0, 0, 0));
  EXPECT_FALSE(low.reachable);
  EXPECT_NE(low.reason.find("leg_length_min"), std::string::npos) << low.reason;
  const IkResult tilt = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 0.25), 0.9, 0, 0));
  EXPECT_FALSE(tilt.reachable);
  EXPECT_FALSE(tilt.reason.empty());
  EXPECT_THROW(f.build(Pose::from_rpy(Vec3(0, 0, 0.32), 0, 0, 0)), InputError);
  Pose bad = f.home_pose();
  bad.rotation(0, 0) = 2.0;
  EXPECT_FALSE(f.inverse_kinematics(bad).reachable);
}

TEST(Stewart, AnalyticJacobianMatchesFiniteDifferencesOfTheIk) {
  Stewart6Ups f;
  for (const Pose& pose : interior_poses()) {
    const MatX J = f.inverse_jacobian(pose);
    const MatX Jfd = f.inverse_jacobian_fd(pose, 1e-6);
    EXPECT_LT(rel_diff(J, Jfd), 1e-8);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(6, 6)).norm(), 1e-9);
  }
}

// U-P-S legs have no idle spin (the U blocks it), so with passive actuators the mechanism has
// exactly the platform's six dofs; each free mode's leg extensions are J_inv times its twist.
TEST(Stewart, PassiveActuatorsGiveMobilitySixConsistentWithTheJacobian) {
  const Stewart6Ups f = with_mode(0);
  const Pose pose = interior_poses()[1];
  const Model m = f.build(pose);
  System sys(m);
  EXPECT_EQ(sys.constraints().redundant, 0);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 6) << mob.summary();
  const int plat = f.platform_body(m);
  const std::vector<int> act = f.actuated_joints(m);
  const MatX Ji = f.inverse_jacobian(pose);
  MatX twists(6, 6);
  for (int k = 0; k < 6; ++k) {
    const Vec6 t = platform_twist(sys, m, plat, pose.position, mob.free[k].x);
    twists.col(k) = t;
    VecX qdot(6);
    for (int i = 0; i < 6; ++i) qdot(i) = mob.free[k].x(sys.joint_dof(act[i], 0));
    EXPECT_LT((qdot - Ji * t).norm(), 1e-8 * (qdot.norm() + (Ji * t).norm()));
  }
  EXPECT_EQ(rank_of(twists, 1e-8), 6);
}

TEST(Stewart, LockedOrElasticActuatorsGiveMobilityZero) {
  for (int mode : {1, 2}) {
    const Stewart6Ups f = with_mode(mode);
    const Model m = f.build(f.home_pose());
    System sys(m);
    EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "actuator_mode " << mode;
    EXPECT_EQ(sys.constraints().redundant, 0);
  }
}

// Same structure at every pose: refill() at pose B equals a fresh System at pose B, without a
// symbolic rebuild; update() moves a model to the pose build() gives.
TEST(Stewart, RefillAcrossPosesEqualsAFreshBuild) {
  Stewart6Ups f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 2);
}

TEST(Stewart, UpdateInPlaceEqualsBuildBitForBit) {
  for (int variant = 0; variant < 2; ++variant) {
    Stewart6Ups f;
    if (variant == 1) {
      f.set_parameter("lower_elements", 1);
      f.set_parameter("upper_elements", 3);
    }
    std::vector<Pose> poses = interior_poses();
    for (int k = 0; k < 8; ++k)
      poses.push_back(Pose::from_rpy(Vec3(0.002 * k - 0.008, 0.01 - 0.0025 * k, 0.245 + 0.002 * k),
                                     0.01 * k - 0.04, 0.03 - 0.008 * k, 0.012 * k - 0.05));
    testing::expect_update_chain_equals_builds(f, poses, "variant " + std::to_string(variant));
  }
  Stewart6Ups f, finer;
  finer.set_parameter("lower_elements", 4);
  Model m = finer.build(finer.home_pose());
  EXPECT_THROW(f.update(m, f.home_pose()), InputError);
}

TEST(Stewart, HomePoseStaticsModesAndCartesianStiffness) {
  Stewart6Ups f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  const int plat = f.platform_body(m);
  const LoadCase& lc = m.load_cases()[*m.find_load_case("fx_1000N")];
  const StaticResult r = solve_static(sys, lc);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_TRUE(u.allFinite());
  EXPECT_GT(u.head<3>().dot(Vec3(1000, 0, 0)), 0.0);
  EXPECT_GT(u(0), 10 * std::abs(u(1)));  // the layout is symmetric about the x-z plane
  EigenOptions eo;
  eo.modes = 10;
  const ModalResult modal = solve_modal(sys, eo);
  ASSERT_TRUE(modal.ok()) << modal.message;
  EXPECT_GT(modal.frequencies_hz(0), 1.0);
  for (int k = 1; k < 10; ++k) EXPECT_GE(modal.frequencies_hz(k), modal.frequencies_hz(k - 1));
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (cs.K + cs.K.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // Compliance from the Cartesian result reproduces the static displacement.
  Vec6 w;
  w << 1000, 0, 0, 0, 0, 0;
  EXPECT_LT((cs.C * w - u).norm(), 1e-8 * u.norm());
}

}  // namespace
}  // namespace pkmfe
