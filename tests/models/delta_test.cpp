/// The Delta family (Clavel's 3-R(SS)2 translational robot): closed-form IK against the
/// three-sphere forward kinematics, the analytic Jacobian against finite differences, and the
/// model's mobility from the solver.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/delta.hpp>
#include <random>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::Modes;
using testing::modes_of;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;

Pose at(double x, double y, double z) { return Pose::from_rotation_z(Vec3(x, y, z), 0.0); }

/// Reachable poses drawn uniformly from a box around home (fixed seed).
std::vector<Pose> random_poses(const Delta& f, int n) {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> xy(-0.3, 0.3), z(-1.0, -0.6);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = at(xy(gen), xy(gen), z(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

std::vector<Pose> interior_poses() {
  return {at(0, 0, -0.80), at(0.08, -0.05, -0.75), at(-0.1, 0.12, -0.9), at(0.15, 0.1, -0.85)};
}

Delta configured(int mode, double stiffness_scale = 1.0) {
  Delta f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("arm_youngs_modulus", stiffness_scale * f.parameter("arm_youngs_modulus"));
  f.set_parameter("rod_youngs_modulus", stiffness_scale * f.parameter("rod_youngs_modulus"));
  return f;
}

// Closed form by hand at the home pose (on the axis): in each leg X = r - R, Z = z, and
// (L cos q - X)^2 + (L sin q + Z)^2 = l^2 (the three legs equal by symmetry).
TEST(Delta, HomePoseArmAnglesSatisfyTheForearmSphere) {
  Delta f;
  const IkResult ik = f.inverse_kinematics(f.home_pose());
  ASSERT_TRUE(ik.reachable) << ik.reason;
  const double R = 0.20, r = 0.05, L = 0.35, l = 0.80, z = -0.80;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ik.q(i), ik.q(0), 1e-14);
    const double q = ik.q(i);
    EXPECT_NEAR(std::hypot(L * std::cos(q) - (r - R), L * std::sin(q) + z), l, 1e-12);
  }
  // Elbow out: the elbow lies outside the base circle (R + L cos q > R for |q| < 90 deg).
  EXPECT_GT(std::cos(ik.q(0)), 0.0);
  EXPECT_NEAR(ik.q(0), 25.363241336 * kPi / 180.0, 1e-9);
}

// IK -> FK (three-sphere intersection) -> the same pose, and FK -> IK -> the same angles; the
// built model closes every rod (|rod| = forearm_length, rods parallel, joint nodes coincide).
TEST(Delta, IkFkRoundTripsAtRandomPoses) {
  Delta f;
  for (const Pose& pose : random_poses(f, 25)) {
    const IkResult ik = f.inverse_kinematics(pose);
    const auto back = f.forward_kinematics(ik.q);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((back->position - pose.position).norm(), 1e-10);
    const IkResult again = f.inverse_kinematics(*back);
    EXPECT_LT((again.q - ik.q).norm(), 1e-10);
  }
  for (const Pose& pose : interior_poses()) {
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    for (int i = 1; i <= 3; ++i) {
      const std::string n = "leg" + std::to_string(i) + ".";
      const Vec3 d1 =
          m.nodes()[*m.find_node(n + "rod1_b")].x - m.nodes()[*m.find_node(n + "rod1_a")].x;
      const Vec3 d2 =
          m.nodes()[*m.find_node(n + "rod2_b")].x - m.nodes()[*m.find_node(n + "rod2_a")].x;
      EXPECT_NEAR(d1.norm(), 0.80, 1e-12);
      EXPECT_LT((d1 - d2).norm(), 1e-12);
    }
  }
}

TEST(Delta, UnreachablePosesAreReported) {
  Delta f;
  const IkResult far = f.inverse_kinematics(at(0, 0, -1.5));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("out of reach"), std::string::npos) << far.reason;
  const IkResult side = f.inverse_kinematics(at(0.7, 0.0, -0.6));
  EXPECT_FALSE(side.reachable);
  EXPECT_FALSE(side.reason.empty());
  EXPECT_FALSE(f.inverse_kinematics(Pose::from_rotation_z(Vec3(0, 0, -0.8), 0.1)).reachable);
  EXPECT_THROW(f.build(at(0, 0, -1.5)), InputError);
  // Forward kinematics: the spheres about the elbows (0.5 m off the axis at q = 0) miss each
  // other when the forearms are 0.3 m long.
  Delta short_rods;
  short_rods.set_parameter("forearm_length", 0.3);
  EXPECT_FALSE(short_rods.forward_kinematics(VecX::Zero(3)).has_value());
  EXPECT_FALSE(f.forward_kinematics(VecX::Zero(2)).has_value());
}

TEST(Delta, UpdateInPlaceEqualsBuildBitForBit) {
  // The default mesh and a finer one (internal nodes on every link), from the home model
  // through a chain of poses: every number equal to a fresh build's.
  for (int variant = 0; variant < 2; ++variant) {
    Delta f;
    if (variant == 1) {
      f.set_parameter("arm_elements", 4);
      f.set_parameter("rod_elements", 3);
    }
    std::vector<Pose> poses = interior_poses();
    for (const Pose& p : random_poses(f, 12)) poses.push_back(p);
    testing::expect_update_chain_equals_builds(f, poses, "variant " + std::to_string(variant));
  }
}

TEST(Delta, UpdateRefusesAModelOfAnotherStructure) {
  Delta f, finer;
  finer.set_parameter("rod_elements", 3);
  testing::expect_update_refuses_other_structures(f, finer, interior_poses()[1], at(0, 0, 5.0));
}

TEST(Delta, AnalyticJacobianMatchesFiniteDifferencesOfTheIk) {
  Delta f;
  for (const Pose& pose : random_poses(f, 10)) {
    const MatX J = f.inverse_jacobian(pose);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, 1e-6)), 1e-7);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(3, 3)).norm(), 1e-9);
  }
}

// Links rigid (very stiff), actuators passive: the universal + spherical rods leave no idle
// spin, so the mobility is exactly 3, the platform only translates (w = 0) along all three
// axes, and each free mode's arm rates are J_inv times its velocity. Nothing is redundant.
TEST(Delta, RigidLinksPassiveActuatorsGiveThreeTranslations) {
  const Delta f = configured(0, 1e3);
  for (const Pose& pose : {interior_poses()[0], interior_poses()[3]}) {
    const Modes md = modes_of(f, pose);
    ASSERT_EQ(md.mobility, 3);
    EXPECT_EQ(md.redundant, 0);
    const double scale = md.twists.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT(md.twists.bottomRows(3).cwiseAbs().maxCoeff(), 1e-9 * scale);
    const MatX v = md.twists.topRows(3);
    EXPECT_EQ(rank_of(v, 1e-8), 3);
    EXPECT_LT((md.qdot - f.inverse_jacobian(pose) * v).norm(), 1e-7 * md.qdot.norm());
  }
}

TEST(Delta, LockedOrElasticActuatorsGiveMobilityZero) {
  for (double scale : {1.0, 1e3})
    for (int mode : {1, 2}) {
      const Delta f = configured(mode, scale);
      const Model m = f.build(interior_poses()[1]);
      System sys(m);
      EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "mode " << mode << " scale " << scale;
      EXPECT_EQ(sys.constraints().redundant, 0);
    }
}

TEST(Delta, RefillAcrossPosesEqualsAFreshBuild) {
  Delta f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 2);
}

// At home the three-fold symmetry about z makes the translational compliance isotropic in the
// base plane (C_xx = C_yy, C_xy = 0) and the horizontal translation modes a degenerate pair; the
// x-z plane (leg 1's plane) is a mirror plane, so a force along x gives no displacement along y.
TEST(Delta, HomePoseStaticsModesAndCartesianStiffness) {
  Delta f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  const int plat = f.platform_body(m);
  const StaticResult r = solve_static(sys, m.load_cases()[*m.find_load_case("fx_1000N")]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_GT(u(0), 0.0);
  EXPECT_LT(std::abs(u(1)), 1e-9 * u(0));  // leg 1 lies in the x-z plane: a mirror plane
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  const Mat3 Ct = cs.C.topLeftCorner<3, 3>();
  EXPECT_NEAR(Ct(0, 0), Ct(1, 1), 1e-8 * Ct(0, 0));
  EXPECT_LT(std::abs(Ct(0, 1)), 1e-8 * Ct(0, 0));
  Vec6 w;
  w << 1000, 0, 0, 0, 0, 0;
  EXPECT_LT((cs.C * w - u).norm(), 1e-8 * u.norm());
  EigenOptions eo;
  eo.modes = 6;
  const ModalResult modal = solve_modal(sys, eo);
  ASSERT_TRUE(modal.ok()) << modal.message;
  EXPECT_GT(modal.frequencies_hz(0), 1.0);
  // The two horizontal translation modes are a symmetric pair: equal frequencies.
  EXPECT_NEAR(modal.frequencies_hz(0), modal.frequencies_hz(1), 1e-6 * modal.frequencies_hz(1));
}

}  // namespace
}  // namespace pkmfe
