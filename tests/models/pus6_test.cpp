/// The 6-PUS family of Ch.18 of the source book (Thanh, Quoc & Glazunov, in Kucuk (ed.),
/// Serial and Parallel Robot Manipulators, InTech 2012, CC BY 3.0): closed-form IK against
/// Newton forward kinematics, the analytic Jacobian against finite differences, the model's
/// mobility from the solver, and the chapter's singular example (sec 4) and pressure angles
/// (sec 6).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/models/pus6.hpp>
#include <random>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::platform_twist;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;

Pose at(double x, double y, double z, double roll = 0, double pitch = 0, double yaw = 0) {
  return Pose::from_rpy(Vec3(x, y, z), roll, pitch, yaw);
}

std::vector<Pose> interior_poses() {
  return {at(0, 0, 0.45), at(0.03, -0.02, 0.43, 0.05, -0.04, 0.1),
          at(-0.04, 0.03, 0.47, -0.06, 0.03, -0.08), at(0.02, 0.04, 0.44, 0.02, 0.06, 0.05)};
}

/// Reachable poses drawn uniformly from a box around home (fixed seed).
std::vector<Pose> random_poses(const Pus6& f, int n) {
  std::mt19937 gen(2012);
  std::uniform_real_distribution<double> xy(-0.06, 0.06), z(0.40, 0.50), ang(-0.12, 0.12);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = at(xy(gen), xy(gen), z(gen), ang(gen), ang(gen), ang(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

Pus6 with_mode(int mode, double stiffness_scale = 1.0) {
  Pus6 f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("youngs_modulus", stiffness_scale * f.parameter("youngs_modulus"));
  return f;
}

Pus6 chapter_example() {
  Pus6 f;
  f.set_parameter("geometry", 1);
  return f;
}

// Sec 2: A_1 A_3 A_5 and A_2 A_4 A_6 are equilateral triangles on their circles, A_1 and A_2
// psi_p apart; eqs 1-4 by hand for leg 1 at home.
TEST(Pus6, UpdateInPlaceEqualsBuildBitForBit) {
  for (int variant = 0; variant < 2; ++variant) {
    Pus6 f;
    f.set_parameter("link_elements", variant == 0 ? 1 : 4);
    std::vector<Pose> poses = interior_poses();
    for (const Pose& p : random_poses(f, 10)) poses.push_back(p);
    testing::expect_update_chain_equals_builds(f, poses, "variant " + std::to_string(variant));
  }
  Pus6 f, finer;
  finer.set_parameter("link_elements", 3);
  testing::expect_update_refuses_other_structures(f, finer, interior_poses()[1], at(0, 0, 5.0));
}

TEST(Pus6, HomeGeometryAndEqs1To4ByHand) {
  Pus6 f;
  const auto a = f.platform_points();
  const auto B = f.base_points();
  for (int k : {0, 1}) {
    const double side = (a[k] - a[k + 2]).norm();
    EXPECT_NEAR((a[k + 2] - a[k + 4]).norm(), side, 1e-14);
    EXPECT_NEAR((a[k + 4] - a[k]).norm(), side, 1e-14);
    EXPECT_NEAR(side, std::sqrt(3.0) * 0.15, 1e-14);
    EXPECT_NEAR((B[k] - B[k + 2]).norm(), std::sqrt(3.0) * 0.25, 1e-14);
  }
  EXPECT_NEAR(std::acos(a[0].dot(a[1]) / (0.15 * 0.15)), kPi / 2, 1e-14);
  const IkResult ik = f.inverse_kinematics(f.home_pose());
  ASSERT_TRUE(ik.reachable) << ik.reason;
  // A_1 = 0.15 (cos -45, sin -45, 0) + (0, 0, 0.45), B_1 = 0.25 (cos -10, sin -10, 0).
  const Vec3 A1 = Vec3(0.15 * std::cos(-kPi / 4), 0.15 * std::sin(-kPi / 4), 0.45);
  const Vec3 B1 = Vec3(0.25 * std::cos(-kPi / 18), 0.25 * std::sin(-kPi / 18), 0.0);
  const double f1 = (A1 - B1).norm();                               // eq 1
  const double g1 = std::sqrt(f1 * f1 - A1.z() * A1.z());           // eq 2
  const double theta1 = A1.z() - std::sqrt(0.30 * 0.30 - g1 * g1);  // eqs 3-4
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ik.q(i), theta1, 1e-14);
}

// IK -> FK (Newton on the IK) -> the same pose; the built model closes every link (|C A| = l,
// C above its base point) and its sliders sit at the IK heights.
TEST(Pus6, IkFkRoundTripsAtRandomPoses) {
  Pus6 f;
  for (const Pose& pose : random_poses(f, 25)) {
    const IkResult ik = f.inverse_kinematics(pose);
    Pose back;
    ASSERT_TRUE(testing::forward_kinematics(f, ik.q, f.home_pose(), back));
    EXPECT_LT((back.position - pose.position).norm(), 1e-10);
    EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-10);
    EXPECT_LT((f.inverse_kinematics(back).q - ik.q).norm(), 1e-10);
  }
  const auto B = f.base_points();
  for (const Pose& pose : interior_poses()) {
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    const IkResult ik = f.inverse_kinematics(pose);
    for (int i = 0; i < 6; ++i) {
      const std::string n = "leg" + std::to_string(i + 1) + ".";
      const Vec3 C = m.nodes()[*m.find_node(n + "bottom")].x;
      const Vec3 A = m.nodes()[*m.find_node(n + "top")].x;
      EXPECT_NEAR((A - C).norm(), 0.30, 1e-12);
      EXPECT_LT((C - Vec3(B[i].x(), B[i].y(), ik.q(i))).norm(), 1e-14);
    }
  }
}

TEST(Pus6, UnreachablePosesAreReported) {
  Pus6 f;
  const IkResult far = f.inverse_kinematics(at(0.5, 0, 0.45));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("eq 3 has no root"), std::string::npos) << far.reason;
  const IkResult high = f.inverse_kinematics(at(0, 0, 0.75));
  EXPECT_FALSE(high.reachable);
  EXPECT_NE(high.reason.find("above slider_max"), std::string::npos) << high.reason;
  const IkResult tilted = f.inverse_kinematics(at(0, 0, 0.45, 1.2, 0, 0));
  EXPECT_FALSE(tilted.reachable);
  EXPECT_THROW(f.build(at(0.5, 0, 0.45)), InputError);
  Pose bad = f.home_pose();
  bad.rotation(0, 0) = 2.0;
  EXPECT_NE(f.inverse_kinematics(bad).reason.find("not a rotation"), std::string::npos);
  EXPECT_THROW(f.set_parameter("slider_max", -0.1), InputError);
}

TEST(Pus6, AnalyticJacobianMatchesFiniteDifferencesOfTheIk) {
  Pus6 f;
  for (const Pose& pose : random_poses(f, 10)) {
    const MatX J = f.inverse_jacobian(pose);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, 1e-6)), 1e-7);
    EXPECT_LT((f.jacobian(pose) * J - MatX::Identity(6, 6)).norm(), 1e-9);
  }
}

// The rows of J_inv are the chapter's unit wrenches E_i (eq 5, moments about the origin) moved
// to the platform centre and divided by e_iz: det(J_inv) = det(E) / prod e_iz.
TEST(Pus6, InverseJacobianIsTheWrenchMatrixOverEz) {
  Pus6 f;
  for (const Pose& pose : interior_poses()) {
    const Mat6 E = f.wrench_matrix(pose);
    double prod = 1.0;
    for (int i = 0; i < 6; ++i) prod *= E(i, 2);
    EXPECT_NEAR(f.inverse_jacobian(pose).determinant(), E.determinant() / prod,
                1e-10 * std::abs(E.determinant() / prod));
  }
}

// Links rigid (very stiff), sliders passive: the U blocks each link's spin, so the mechanism has
// exactly the platform's six dofs; each free mode's slider rates are J_inv times its twist.
TEST(Pus6, RigidLinksPassiveActuatorsGiveSixConsistentWithTheJacobian) {
  const Pus6 f = with_mode(0, 1e3);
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

TEST(Pus6, LockedOrElasticActuatorsGiveMobilityZero) {
  for (int mode : {1, 2}) {
    const Pus6 f = with_mode(mode);
    const Model m = f.build(interior_poses()[2]);
    System sys(m);
    EXPECT_EQ(analyse_mobility(sys).mobility, 0) << "actuator_mode " << mode;
    EXPECT_EQ(sys.constraints().redundant, 0);
  }
}

TEST(Pus6, RefillAcrossPosesEqualsAFreshBuild) {
  Pus6 f;
  testing::expect_refill_matches_fresh_builds(f, interior_poses(), 2);
}

// A stiffness check at home: the three-fold symmetry about z makes the horizontal compliance
// isotropic, and the compliance reproduces the static solution of the 1000 N load.
TEST(Pus6, HomePoseStaticsAndCartesianStiffness) {
  Pus6 f;
  const Model m = f.build(f.home_pose());
  System sys(m);
  const int plat = f.platform_body(m);
  const StaticResult r = solve_static(sys, m.load_cases()[*m.find_load_case("fx_1000N")]);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec6 u = r.displacement(sys, DofOwner::body(plat));
  EXPECT_GT(u(0), 0.0);
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(plat));
  ASSERT_TRUE(cs.ok()) << cs.message;
  EXPECT_NEAR(cs.C(0, 0), cs.C(1, 1), 1e-8 * cs.C(0, 0));
  Vec6 w;
  w << 1000, 0, 0, 0, 0, 0;
  EXPECT_LT((cs.C * w - u).norm(), 1e-8 * u.norm());
}

// ---- the chapter's singular example (Ch.18 sec 4) --------------------------------------------

// The example's points (r_i, s_i) are reproduced at its pose, and there det(E) = 0: the six
// wrenches of the stalled legs are dependent (Ch.18 sec 4: "det(E) = 0"), a direct (type 2)
// singularity: a platform twist that no slider motion controls.
TEST(Pus6, ChapterExampleIsADirectSingularity) {
  const Pus6 f = chapter_example();
  const Pose pose = f.home_pose();
  const IkResult ik = f.inverse_kinematics(pose);
  ASSERT_TRUE(ik.reachable) << ik.reason;
  const double s[6][3] = {{-1.5, 0, 0.866}, {-1, 1.5, 0.707}, {1, 1.5, 0.707},
                          {1.5, 0, 0.866},  {1, -1.5, 0.707}, {-1, -1.5, 0.707}};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ik.q(i), 0.1 * s[i][2], 1e-12);  // z_Ci
  EXPECT_NEAR((f.platform_points()[0] + pose.position - Vec3(-0.1, 0, 0.4)).norm(), 0, 1e-15);
  const Mat6 E = f.wrench_matrix(pose);
  EXPECT_LT(std::abs(E.determinant()), 1e-15);
  EXPECT_EQ(rank_of(E, 1e-12), 5);
  const KinematicReference ref =
      kinematic_reference(f, pose, std::vector<ActuatorKind>(6, ActuatorKind::linear));
  ASSERT_TRUE(ref.ok()) << ref.message;
  const KinematicIndices k = kinematic_indices(f, pose, ref);
  ASSERT_TRUE(k.ok()) << k.message;
  EXPECT_LT(k.measures.direct_distance, 1e-12);
  EXPECT_TRUE(k.measures.direct_singular);
  EXPECT_FALSE(k.measures.inverse_singular);
}

// The five "twists inside singularity" of the example (Ch.18 sec 4, ordered (dr, dphi)): along
// dr_x, dr_z, dphi_y, dphi_z the derivative of det(E) vanishes, along dr_y and dphi_x it does
// not (so the fifth twist combines those two). Central differences of det(E) along each twist.
// The chapter's numbers of the fifth twist (4.433) and of the gradient are not reproduced: its
// printed gradient is nonzero along its own first twist (dr_x), so its labels are garbled.
TEST(Pus6, ChapterExampleTwistsInsideTheSingularity) {
  const Pus6 f = chapter_example();
  const Pose pose = f.home_pose();
  const double h = 1e-6;
  VecX grad(6);
  for (int k = 0; k < 6; ++k) {
    VecX dx = VecX::Zero(6);
    dx(k) = h;
    grad(k) = (f.wrench_matrix(f.displaced(pose, dx)).determinant() -
               f.wrench_matrix(f.displaced(pose, -dx)).determinant()) /
              (2 * h);
  }
  const double scale = grad.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 1e-6);
  for (int k : {0, 2, 4, 5}) EXPECT_LT(std::abs(grad(k)), 1e-6 * scale) << k;
  for (int k : {1, 3}) EXPECT_GT(std::abs(grad(k)), 0.1 * scale) << k;
}

// Sec 6: at the singularity every stalled leg's pressure angle is pi/2 (eq 20 with the twist of
// eq 18); at a regular pose the angles are below pi/2 and equal those from the forward
// Jacobian's columns (the twist of actuator i alone: J e_i).
TEST(Pus6, PressureAnglesAreRightAtTheSingularityAndMatchTheJacobian) {
  const Pus6 ex = chapter_example();
  const VecX singular = ex.pressure_angles(ex.home_pose());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(singular(i), kPi / 2, 1e-9) << i;
  Pus6 f;
  for (const Pose& pose : interior_poses()) {
    const VecX alpha = f.pressure_angles(pose);
    const MatX J = f.jacobian(pose);
    const Mat6 E = f.wrench_matrix(pose);
    for (int i = 0; i < 6; ++i) {
      const Vec6 t = J.col(i);  // [v at the platform centre; w]
      const Vec3 A = pose.position + pose.rotation * f.platform_points()[i];
      const Vec3 vA = t.head<3>() + t.tail<3>().cross(A - pose.position);
      const Vec3 e = E.row(i).head<3>().transpose();
      EXPECT_NEAR(alpha(i), std::acos(std::abs(vA.dot(e)) / vA.norm()), 1e-9);
      EXPECT_LT(alpha(i), kPi / 2 - 0.1);
    }
  }
}

// Actuation (type 1) singularity: a link horizontal, e_iz = 0 in eq 8's denominator. Close to
// it (g_1 = l (1 - 1e-8)) leg 1's row of J_inv grows without bound and the inverse distance
// goes to 0.
TEST(Pus6, HorizontalLinkIsAnInverseSingularity) {
  Pus6 f;
  const auto B = f.base_points();
  const Vec3 a1 = f.platform_points()[0];
  // Move the platform along the horizontal line from B_1 through A_1 until g_1 = l (1 - 1e-8).
  const Vec3 dir = Vec3(a1.x() - B[0].x(), a1.y() - B[0].y(), 0).normalized();
  const double g = 0.30 * (1 - 1e-8);
  const Vec3 target = Vec3(B[0].x(), B[0].y(), 0.45) + g * dir;
  const Pose pose = at(target.x() - a1.x(), target.y() - a1.y(), 0.45);
  const MatX J = f.inverse_jacobian(pose);
  EXPECT_GT(J.row(0).norm(), 1e3 * f.inverse_jacobian(f.home_pose()).row(0).norm());
  const KinematicReference ref =
      kinematic_reference(f, f.home_pose(), std::vector<ActuatorKind>(6, ActuatorKind::linear));
  const KinematicMeasures m = kinematic_measures(J, f.task_basis(), ref);
  EXPECT_LT(m.inverse_distance, 1e-3);
  EXPECT_TRUE(m.inverse_singular);
}

}  // namespace
}  // namespace pkmfe
