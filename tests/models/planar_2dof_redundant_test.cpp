/// The 2-dof redundantly actuated planar family of Ch.12 of the source book (W. Shang and S.
/// Cong, "Nonlinear Dynamic Control and Friction Compensation of Parallel Manipulators", in
/// Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012): kinematics against the
/// chapter's data and Jacobians, a closed-form forward kinematics, finite differences, and the
/// model's mobility and Cartesian stiffness.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/planar_2dof_redundant.hpp>
#include <random>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::platform_twist;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;

Pose at(double x, double y) { return Pose::from_rotation_z(Vec3(x, y, 0), 0.0); }

/// Random reachable poses in the square [0.21, 0.37] x [0.17, 0.33] m around the home point.
std::vector<Pose> random_poses(const Planar2DofRedundant& f, int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.08, 0.08);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = at(0.29 + u(gen), 0.25 + u(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

/// Forward kinematics in closed form: O is on the circles of radius l2 about the elbows E1, E2
/// of chains 1 and 2 (from q_a1, q_a2); of the two intersections, the one whose inverse
/// kinematics also gives q_a3 (chain 3 is the redundant one).
std::optional<Vec3> forward_kinematics(const Planar2DofRedundant& f, const VecX& q) {
  const double l1 = f.parameter("proximal_length"), l2 = f.parameter("distal_length");
  const auto A = f.base_points();
  const Vec3 E1 = A[0] + l1 * Vec3(std::cos(q(0)), std::sin(q(0)), 0);
  const Vec3 E2 = A[1] + l1 * Vec3(std::cos(q(1)), std::sin(q(1)), 0);
  const Vec3 c = E2 - E1;
  const double dd = c.norm();
  const double h2 = l2 * l2 - dd * dd / 4;
  if (!(h2 >= 0.0)) return std::nullopt;
  const Vec3 mid = E1 + c / 2, n = Vec3::UnitZ().cross(c / dd);
  std::optional<Vec3> best;
  double best_err = 1e-6;
  for (double s : {1.0, -1.0}) {
    const Vec3 O = mid + s * std::sqrt(h2) * n;
    const IkResult ik = f.inverse_kinematics(at(O.x(), O.y()));
    const double err = (ik.q - q).norm();
    if (ik.reachable && err < best_err) {
      best = O;
      best_err = err;
    }
  }
  return best;
}

// Ch.12 sec 2: A1 (0, 0.25), A2 (0.433, 0), A3 (0.433, 0.5) m, l = 0.244 m. The chapter's
// trajectories lie in the default branches' workspace: the identification circle (sec 4.2,
// centre (0.29, 0.25), radius 0.07), the straight lines of sec 5 ((0.22, 0.29) -> (0.37, 0.21),
// "0.17 m"; (0.22, 0.19) -> (0.35, 0.29), "0.164 m") and the circles of radius 0.06 and 0.04.
TEST(Planar2DofRedundant, ChaptersGeometryAndTrajectoriesAreReachable) {
  Planar2DofRedundant f;
  EXPECT_EQ(f.dof(), 2);
  EXPECT_EQ(f.actuated_joint_names().size(), 3u);
  EXPECT_LT((f.base_points()[2] - Vec3(0.433, 0.5, 0)).norm(), 1e-15);
  EXPECT_EQ(f.parameter("proximal_length"), 0.244);
  EXPECT_NEAR(std::hypot(0.37 - 0.22, 0.21 - 0.29), 0.17, 5e-3);
  EXPECT_NEAR(std::hypot(0.35 - 0.22, 0.29 - 0.19), 0.164, 5e-4);
  for (int k = 0; k <= 100; ++k) {
    const double s = k / 100.0, t = 2 * kPi * s;
    for (const Pose& p :
         {at(0.22 + 0.15 * s, 0.29 - 0.08 * s), at(0.22 + 0.13 * s, 0.19 + 0.10 * s),
          at(0.29 + 0.07 * std::cos(t), 0.25 + 0.07 * std::sin(t)),
          at(0.29 + 0.06 * std::cos(t), 0.25 + 0.06 * std::sin(t))}) {
      const IkResult ik = f.inverse_kinematics(p);
      EXPECT_TRUE(ik.reachable) << p.position.transpose() << ": " << ik.reason;
    }
  }
}

// The model closes every chain at the IK angles, and the closed-form forward kinematics from
// q_a1, q_a2 (checked by q_a3) recovers O to 1e-10.
TEST(Planar2DofRedundant, IkRoundTripThroughTheModelAndForwardKinematics) {
  Planar2DofRedundant f;
  for (const Pose& pose : random_poses(f, 20, 3u)) {
    const IkResult ik = f.inverse_kinematics(pose);
    ASSERT_TRUE(ik.reachable) << ik.reason;
    const Model m = f.build(pose);
    EXPECT_NO_THROW(m.validate());
    for (int i = 0; i < 3; ++i) {
      const std::string n = "leg" + std::to_string(i + 1) + ".";
      const Vec3 a = m.nodes()[*m.find_node(n + "proximal_a")].x;
      const Vec3 e = m.nodes()[*m.find_node(n + "proximal_b")].x;
      const Vec3 o = m.nodes()[*m.find_node(n + "distal_b")].x;
      EXPECT_NEAR((e - a).norm(), 0.244, 1e-14);
      EXPECT_NEAR((o - e).norm(), 0.244, 1e-14);
      EXPECT_NEAR(std::atan2(e.y() - a.y(), e.x() - a.x()), ik.q(i), 1e-14);
      EXPECT_LT((o - pose.position).norm(), 1e-15);
    }
    const std::optional<Vec3> back = forward_kinematics(f, ik.q);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - pose.position).norm(), 1e-10);
  }
}

TEST(Planar2DofRedundant, UnreachablePosesAreReported) {
  Planar2DofRedundant f;
  EXPECT_FALSE(f.inverse_kinematics(at(0.9, 0.25)).reachable);
  const IkResult lifted = f.inverse_kinematics(Pose::from_rotation_z(Vec3(0.29, 0.25, 0.01), 0.0));
  EXPECT_FALSE(lifted.reachable);
  EXPECT_NE(lifted.reason.find("plane"), std::string::npos) << lifted.reason;
  EXPECT_FALSE(f.inverse_kinematics(Pose::from_rotation_z(Vec3(0.29, 0.25, 0), 0.1)).reachable);
  // A1 -> O of length 0.487 m (2 l = 0.488 m): chain 1 within 10 deg of stretched.
  const IkResult stretched = f.inverse_kinematics(at(0.487, 0.25));
  EXPECT_FALSE(stretched.reachable);
  EXPECT_NE(stretched.reason.find("leg1"), std::string::npos) << stretched.reason;
  EXPECT_THROW(f.build(at(0.9, 0.25)), InputError);
  EXPECT_THROW(f.set_parameter("branch2", 0), InputError);
}

// J_inv (the chapter's S, eq 9) against central differences of the IK; the chapter's passive
// rows of W (eq 5), qdot_bi = -(cos q_ai, sin q_ai) . v / (l sin(q_bi - q_ai)), against
// central differences of the solved distal angles.
TEST(Planar2DofRedundant, JacobianMatchesFiniteDifferencesAndTheChaptersW) {
  Planar2DofRedundant f;
  const double l = 0.244, h = 1e-6;
  for (const Pose& pose : random_poses(f, 10, 9u)) {
    const MatX J = f.inverse_jacobian(pose);
    ASSERT_EQ(J.rows(), 3);
    ASSERT_EQ(J.cols(), 2);
    EXPECT_LT(rel_diff(J, f.inverse_jacobian_fd(pose, h)), 1e-7);
    for (int i = 0; i < 3; ++i) {
      const auto s = f.solve_leg(i, pose);
      const double r = 1.0 / (l * std::sin(s.qb - s.qa));
      for (int k = 0; k < 2; ++k) {
        Vec3 dx = Vec3::Zero();
        dx(k) = h;
        const double qb_p =
            f.solve_leg(i, at(pose.position.x() + dx.x(), pose.position.y() + dx.y())).qb;
        const double qb_m =
            f.solve_leg(i, at(pose.position.x() - dx.x(), pose.position.y() - dx.y())).qb;
        const double w = -r * (k == 0 ? std::cos(s.qa) : std::sin(s.qa));
        EXPECT_NEAR((qb_p - qb_m) / (2 * h), w, 1e-7 * std::abs(w) + 1e-9);
      }
    }
  }
}

Planar2DofRedundant stiff(int mode) {
  Planar2DofRedundant f;
  f.set_parameter("youngs_modulus", 69e15);  // links 1e6 x stiffer: nearly rigid
  f.set_parameter("actuator_mode", mode);
  return f;
}

// Links rigid, actuators passive: mobility 2. The platform (the end-effector shaft, carried by
// chain 1's distal link) translates in the plane (vz, wx, wy = 0), its translations span [vx,
// vy], it turns with chain 1's distal link (wz = qdot_b1 of eq 5's W), and the actuator rates
// are J_inv v. Those rates span 2 of the 3 actuator directions: holding all three actuators
// overconstrains the platform by 1 (the redundancy). Held (locked or elastic): mobility 0, and
// with flexible beams no constraint row is redundant.
TEST(Planar2DofRedundant, MobilityOfTheMechanismAndOfTheActuatedStructure) {
  const Planar2DofRedundant f = stiff(0);
  const Pose pose = random_poses(f, 1, 17u)[0];
  const Model m = f.build(pose);
  System sys(m);
  EXPECT_EQ(sys.constraints().redundant, 0);
  const MobilityResult mob = analyse_mobility(sys);
  ASSERT_EQ(mob.mobility, 2) << mob.summary();
  const int plat = f.platform_body(m);
  const std::vector<int> act = f.actuated_joints(m);
  const MatX Ji = f.inverse_jacobian(pose);
  const auto s1 = f.solve_leg(0, pose);
  const double r1 = 1.0 / (0.244 * std::sin(s1.qb - s1.qa));
  MatX v(2, 2), rates(3, 2);
  for (int k = 0; k < 2; ++k) {
    const Vec6 t = platform_twist(sys, m, plat, pose.position, mob.free[k].x);
    const double scale = t.norm();
    EXPECT_LT(std::abs(t(2)) + std::abs(t(3)) + std::abs(t(4)), 1e-8 * scale);
    v.col(k) = t.head<2>();
    const double wz = -r1 * (std::cos(s1.qa) * t(0) + std::sin(s1.qa) * t(1));
    EXPECT_NEAR(t(5), wz, 1e-8 * scale);
    for (int i = 0; i < 3; ++i) rates(i, k) = mob.free[k].x(sys.joint_dof(act[i], 0));
    EXPECT_LT((rates.col(k) - Ji * v.col(k)).norm(), 1e-8 * rates.col(k).norm());
  }
  EXPECT_EQ(rank_of(v, 1e-8), 2);
  EXPECT_EQ(3 - rank_of(rates, 1e-8), 1);  // the overconstraint
  for (int mode : {1, 2}) {
    const Planar2DofRedundant held = stiff(mode);
    const Model mh = held.build(pose);
    System sh(mh);
    EXPECT_EQ(analyse_mobility(sh).mobility, 0) << "actuator_mode " << mode;
    EXPECT_EQ(sh.constraints().redundant, 0);
  }
}

/// The platform's 6 x 6 compliance at O.
Mat6 compliance(const Planar2DofRedundant& f, const Pose& pose) {
  const Model m = f.build(pose);
  System sys(m);
  const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(f.platform_body(m)));
  EXPECT_TRUE(cs.ok()) << cs.message;
  return cs.C;
}

// In the plane, rigid links: the stiffness at O for in-plane forces is the three servos'
// through the 3 x 2 J_inv, J_inv' k_a J_inv (eq 9's S^T maps actuator torques to the force at
// O). Out of the plane the revolutes are rigid and the servos act about z only, so all of the
// out-of-plane compliance is the links' bending and torsion: doubling E (same Poisson's ratio)
// halves it exactly, while the in-plane compliance of rigid links does not change.
TEST(Planar2DofRedundant, InPlaneStiffnessIsTheServosAndOutOfPlaneTheLinks) {
  const Planar2DofRedundant f = stiff(2);
  for (const Pose& pose : {f.home_pose(), random_poses(f, 1, 23u)[0]}) {
    const Mat6 C = compliance(f, pose);
    const MatX Ji = f.inverse_jacobian(pose);
    const MatX K = f.parameter("actuator_stiffness") * Ji.transpose() * Ji;
    EXPECT_LT(rel_diff(MatX(C.topLeftCorner<2, 2>().inverse()), K), 1e-5);
  }
  Planar2DofRedundant a;
  Planar2DofRedundant b;
  b.set_parameter("youngs_modulus", 2 * a.parameter("youngs_modulus"));
  const Mat6 Ca = compliance(a, a.home_pose()), Cb = compliance(b, b.home_pose());
  EXPECT_GT(1.0 / Ca(2, 2), 1e4);  // a real, finite out-of-plane stiffness (N/m)
  EXPECT_NEAR(Ca(2, 2) / Cb(2, 2), 2.0, 1e-9);
  EXPECT_NEAR(Ca(3, 3) / Cb(3, 3), 2.0, 1e-9);
}

TEST(Planar2DofRedundant, RefillAcrossPosesEqualsAFreshBuild) {
  Planar2DofRedundant f;
  testing::expect_refill_matches_fresh_builds(f, random_poses(f, 4, 5u), 2);
}

TEST(Planar2DofRedundant, UpdateInPlaceEqualsBuildBitForBit) {
  for (const int elements : {1, 4}) {
    Planar2DofRedundant f;
    f.set_parameter("link_elements", elements);
    const std::vector<Pose> poses = random_poses(f, 12, 7);
    testing::expect_update_chain_equals_builds(f, poses, std::to_string(elements) + " elements,");
  }
  Planar2DofRedundant f, finer;
  finer.set_parameter("link_elements", 3);
  testing::expect_update_refuses_other_structures(f, finer, at(0.3, 0.26), at(5.0, 5.0));
}

}  // namespace
}  // namespace pkmfe
