/// The four-leg Schoenflies family (Ch.5 sec 7 architecture): the solver itself proves the
/// kinematics (four zero modes spanning vx vy vz wz with passive actuators, none when locked).
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/schonflies_4leg.hpp>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::forward_kinematics;
using testing::Modes;
using testing::modes_of;
using testing::rank_of;
using testing::rel_diff;

std::vector<Pose> interior_poses() {
  return {Pose::from_rotation_z(Vec3(0, 0, -0.70), 0.0),
          Pose::from_rotation_z(Vec3(0.05, -0.03, -0.72), 0.10),
          Pose::from_rotation_z(Vec3(-0.06, 0.08, -0.66), -0.15),
          Pose::from_rotation_z(Vec3(0.10, 0.04, -0.75), 0.05)};
}

Schonflies4Leg configured(int mode, bool rigid) {
  Schonflies4Leg f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("rigid_links", rigid ? 1 : 0);
  return f;
}

// Closed-form IK checked by forward evaluation of each leg chain, by the model's joint closure,
// and by Newton forward kinematics on the actuated angles.
TEST(Schonflies, IkRoundTripThroughTheLegChainsAndTheModel) {
  Schonflies4Leg f;
  const double l1 = f.parameter("arm_length"), l2 = f.parameter("coupler_length");
  for (const Pose& pose : interior_poses()) {
    const IkResult ik = f.inverse_kinematics(pose);
    ASSERT_TRUE(ik.reachable) << ik.reason;
    for (int i = 0; i < 4; ++i) {
      const auto s = f.solve_leg(i, pose);
      ASSERT_TRUE(s.ok) << s.reason;
      EXPECT_EQ(s.q, ik.q(i));
      // Forward evaluation of the chain A -> B -> C -> D from the joint angles alone.
      const Vec3 z = Vec3::UnitZ();
      const Vec3 B = s.A + l1 * (std::cos(s.q) * s.r - std::sin(s.q) * z);
      const Vec3 g = std::cos(s.phi) * z + std::sin(s.phi) * s.r;  // R_e(phi) z
      const Vec3 C = B + l2 * (-std::cos(s.alpha) * g + std::sin(s.alpha) * s.e);
      const Vec3 D = C - f.parameter("link2_length") * s.r;
      const double side = (i % 2 == 0 ? 1.0 : -1.0) * f.parameter("leg_offset");
      const Vec3 target =
          pose.position + pose.rotation * (f.parameter("platform_radius") * s.r + side * s.e);
      EXPECT_LT((D - target).norm(), 1e-12);
    }
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());  // every joint's nodes coincide: the legs close
    for (int i = 0; i < 4; ++i) {
      const std::string n = "leg" + std::to_string(i + 1) + ".";
      const Vec3 a = m.nodes()[*m.find_node(n + "arm_a")].x;
      const Vec3 b = m.nodes()[*m.find_node(n + "arm_b")].x;
      EXPECT_NEAR((b - a).norm(), l1, 1e-12);
      // Parallelogram: both couplers have the same length and direction.
      const Vec3 c1 =
          m.nodes()[*m.find_node(n + "cpl1_b")].x - m.nodes()[*m.find_node(n + "cpl1_a")].x;
      const Vec3 c2 =
          m.nodes()[*m.find_node(n + "cpl2_b")].x - m.nodes()[*m.find_node(n + "cpl2_a")].x;
      EXPECT_LT((c1 - c2).norm(), 1e-12);
      EXPECT_NEAR(c1.norm(), l2, 1e-12);
      // Pa revolute axes are normal to the parallelogram plane.
      const Vec3 fa = m.joints()[*m.find_joint(n + "Pa1")].axes[0];
      EXPECT_LT(std::abs(fa.dot(c1)), 1e-12);
      EXPECT_LT(std::abs(fa.dot(m.joints()[*m.find_joint(n + "R1")].axes[0])), 1e-12);
    }
    Pose back;
    ASSERT_TRUE(forward_kinematics(f, ik.q, f.home_pose(), back));
    EXPECT_LT((back.position - pose.position).norm(), 1e-10);
    EXPECT_NEAR(back.rotation_z(), pose.rotation_z(), 1e-10);
  }
}

TEST(Schonflies, UnreachablePosesAreReported) {
  Schonflies4Leg f;
  const IkResult far = f.inverse_kinematics(Pose::from_rotation_z(Vec3(0, 0, -1.3), 0));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("reach"), std::string::npos) << far.reason;
  const IkResult side = f.inverse_kinematics(Pose::from_rotation_z(Vec3(0, 0.65, -0.7), 0));
  EXPECT_FALSE(side.reachable);
  EXPECT_FALSE(side.reason.empty());
  const IkResult tilt = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, -0.7), 0.01, 0, 0));
  EXPECT_FALSE(tilt.reachable);
  EXPECT_NE(tilt.reason.find("tilted"), std::string::npos) << tilt.reason;
  EXPECT_THROW(f.build(Pose::from_rotation_z(Vec3(0, 0, -1.3), 0)), InputError);
}

TEST(Schonflies, AnalyticJacobianMatchesFiniteDifferencesOfTheIk) {
  Schonflies4Leg f;
  for (const Pose& pose : interior_poses()) {
    const MatX J = f.inverse_jacobian(pose);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, 1e-6)), 1e-8);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(4, 4)).norm(), 1e-9);
  }
}

void expect_schonflies_modes(const Schonflies4Leg& f, const Pose& pose, const Modes& md) {
  ASSERT_EQ(md.mobility, 4);
  const double scale = md.twists.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  // No tilt: wx, wy vanish in every free mode.
  EXPECT_LT(md.twists.row(3).cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_LT(md.twists.row(4).cwiseAbs().maxCoeff(), 1e-9 * scale);
  EXPECT_EQ(rank_of(md.twists, 1e-8), 4);
  MatX task(4, 4);
  task << md.twists.row(0), md.twists.row(1), md.twists.row(2), md.twists.row(5);
  EXPECT_EQ(rank_of(task, 1e-8), 4);  // span {vx, vy, vz, wz}
  // The solver's free modes obey the family's Jacobian: qdot = J_inv [vx vy vz wz].
  const MatX Ji = f.inverse_jacobian(pose);
  EXPECT_LT((md.qdot - Ji * task).norm(), 1e-7 * md.qdot.norm());
}

// All links rigid: the parallelograms (3 each) and the four horizontal constraint couples on
// the platform (4 in a 2-dimensional space) are redundant; the motion is exactly 3T1R.
TEST(Schonflies, RigidLinksPassiveActuatorsHaveExactlySchonfliesMotion) {
  const Schonflies4Leg f = configured(0, true);
  for (const Pose& pose : {interior_poses()[0], interior_poses()[1]}) {
    const Modes md = modes_of(f, pose);
    EXPECT_EQ(md.redundant, 4 * 3 + 2);
    expect_schonflies_modes(f, pose, md);
  }
}

// With flexible links the zero modes are the same mechanism (zero strain energy means every
// beam moves rigidly), and nothing is redundant.
TEST(Schonflies, FlexibleLinksPassiveActuatorsHaveTheSameFourModes) {
  const Schonflies4Leg f = configured(0, false);
  const Pose pose = interior_poses()[2];
  const Modes md = modes_of(f, pose);
  EXPECT_EQ(md.redundant, 0);
  expect_schonflies_modes(f, pose, md);
}

TEST(Schonflies, LockedOrElasticActuatorsGiveMobilityZero) {
  for (bool rigid : {true, false})
    for (int mode : {1, 2}) {
      const Schonflies4Leg f = configured(mode, rigid);
      const Model m = f.build(f.home_pose());
      System sys(m);
      EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "mode " << mode << " rigid " << rigid;
    }
}

TEST(Schonflies, RefillAcrossPosesEqualsAFreshBuild) {
  Schonflies4Leg f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 3);
}

TEST(Schonflies, UpdateInPlaceEqualsBuildBitForBit) {
  // Flexible links at the default mesh and a finer one, and rigid links; from the home model
  // through a chain of poses (each update starts from the previous pose's numbers).
  for (int variant = 0; variant < 3; ++variant) {
    Schonflies4Leg f;
    if (variant == 1) {
      f.set_parameter("arm_elements", 5);
      f.set_parameter("link2_elements", 2);
    }
    if (variant == 2) f.set_parameter("rigid_links", 1);
    std::vector<Pose> poses = interior_poses();
    for (int k = 0; k < 12; ++k)
      poses.push_back(Pose::from_rotation_z(
          Vec3(0.012 * k - 0.07, 0.09 - 0.015 * k, -0.66 - 0.008 * k), 0.02 * k - 0.12));
    testing::expect_update_chain_equals_builds(f, poses, "variant " + std::to_string(variant));
  }
}

TEST(Schonflies, UpdateRefusesAModelOfAnotherStructure) {
  Schonflies4Leg f, finer;
  finer.set_parameter("arm_elements", 4);
  testing::expect_update_refuses_other_structures(f, finer, interior_poses()[1],
                                                  Pose::from_rotation_z(Vec3(0, 0, 5.0), 0.0));
}

TEST(Schonflies, HomePoseStaticsModesAndCartesianStiffness) {
  Schonflies4Leg f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  EXPECT_EQ(sys.constraints().redundant, 0);
  const int plat = f.platform_body(m);
  const StaticResult r = solve_static(sys, m.load_cases()[*m.find_load_case("fx_1000N")]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_TRUE(u.allFinite());
  EXPECT_GT(u(0) * 1000.0, 0.0);
  // The layout is symmetric about both base diagonals: a force along either diagonal (and so
  // along x) gives no vertical displacement (as in Ch.5 Table 1, u_z = 0).
  EXPECT_LT(std::abs(u(2)), 1e-9 * u(0));
  EigenOptions eo;
  eo.modes = 10;
  const ModalResult modal = solve_modal(sys, eo);
  ASSERT_TRUE(modal.ok()) << modal.message;
  EXPECT_GT(modal.frequencies_hz(0), 0.5);
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (cs.K + cs.K.transpose()));
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace pkmfe
