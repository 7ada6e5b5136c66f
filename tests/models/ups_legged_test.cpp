/// The 3- and 4-legged UPS families of Ch.3 of the source book (Abedinnasab, Yoon & Zohoor,
/// "Exploiting Higher Kinematic Performance - Using a 4-Legged Redundant PM Rather than
/// Gough-Stewart Platforms", in Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech
/// 2012): kinematics checked against the chapter's equations, finite differences, the model the
/// family builds and the solver's own mobility and Cartesian stiffness.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/models/ups_legged.hpp>
#include <random>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::platform_twist;
using testing::rank_of;
using testing::rel_diff;

constexpr double kPi = 3.14159265358979323846;

/// Random interior poses: within 0.2 m of the home position, rotations up to 0.15 rad.
std::vector<Pose> random_poses(const UpsLegged& f, int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> out;
  const Vec3 home = f.home_pose().position;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = Pose::from_rpy(home + 0.2 * Vec3(u(gen), u(gen), u(gen)), 0.15 * u(gen),
                                  0.15 * u(gen), 0.15 * u(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

template <class F>
F with_mode(int mode) {
  F f;
  f.set_parameter("actuator_mode", mode);
  return f;
}

/// Forward kinematics by Gauss-Newton on the task coordinates (no closed form: the chapter
/// gives none). Least squares through the pseudo-inverse of J_inv, which is exact for the
/// redundant mechanism's consistent q.
bool forward_kinematics(const Family& f, const VecX& q, const Pose& start, Pose& out) {
  Pose x = start;
  for (int it = 0; it < 50; ++it) {
    const VecX dq = q - f.inverse_kinematics(x).q;
    if (dq.norm() < 1e-13) {
      out = x;
      return true;
    }
    x = f.displaced(x, f.inverse_jacobian(x).completeOrthogonalDecomposition().solve(dq));
  }
  return false;
}

/// psi_i of Ch.3 eq 11 from the leg vector d (global) and gamma_i.
double psi_eq11(const Vec3& d, double gamma) {
  return std::asin((std::cos(gamma) * d.x() + std::sin(gamma) * d.y()) / d.norm());
}

// Ch.3 sec 3 and 6.1: g = 1 m, h = 0.5 m, a_i = g (cos gamma_i, sin gamma_i, 0) with
// gamma = -45, 45, 135, -135 deg (4 legs) or 0, 120, -120 deg (3 legs). At home (P on the axis,
// 0.75 m up, no rotation) every leg has length sqrt((g - h)^2 + 0.75^2) and theta = 0.
TEST(Ups, HomeGeometryFollowsTheChapter) {
  Ups4 f4;
  Ups3 f3;
  EXPECT_EQ(f4.name(), "ups4");
  EXPECT_EQ(f3.name(), "ups3");
  EXPECT_EQ(f4.actuated_joint_names().size(), 8u);
  EXPECT_EQ(f3.actuated_joint_names().size(), 6u);
  EXPECT_LT((f4.base_points()[0] - Vec3(std::sqrt(0.5), -std::sqrt(0.5), 0)).norm(), 1e-15);
  EXPECT_LT((f4.platform_points()[2] - 0.5 * Vec3(-std::sqrt(0.5), std::sqrt(0.5), 0)).norm(),
            1e-15);
  EXPECT_LT((f3.base_points()[1] - Vec3(-0.5, std::sqrt(0.75), 0)).norm(), 1e-15);
  for (const UpsLegged* f :
       {static_cast<const UpsLegged*>(&f4), static_cast<const UpsLegged*>(&f3)}) {
    const IkResult ik = f->inverse_kinematics(f->home_pose());
    ASSERT_TRUE(ik.reachable) << ik.reason;
    const int n = f->legs();
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(ik.q(i), 0.0, 1e-15);
      EXPECT_NEAR(ik.q(n + i), std::sqrt(0.25 + 0.5625), 1e-15);
    }
  }
}

// The actuated angles and lengths rebuild each leg through the chapter's own chain: psi_i from
// eq 11, then r_i = a_i + R_Ci d_i (sin psi, -sin theta cos psi, cos theta cos psi) (eqs 8-10)
// must be the platform point p + R b_i (eq 3); and Newton forward kinematics recovers the pose.
TEST(Ups, IkRebuildsEachLegAndForwardKinematicsRoundTrips) {
  for (int legs : {3, 4}) {
    const std::unique_ptr<UpsLegged> f =
        legs == 4 ? std::unique_ptr<UpsLegged>(new Ups4) : std::unique_ptr<UpsLegged>(new Ups3);
    const auto gam = f->leg_angles();
    for (const Pose& pose : random_poses(*f, 12, 7u + legs)) {
      const IkResult ik = f->inverse_kinematics(pose);
      ASSERT_TRUE(ik.reachable) << ik.reason;
      for (int i = 0; i < legs; ++i) {
        const Vec3 r = pose.position + pose.rotation * f->platform_points()[i];
        const Vec3 d = r - f->base_points()[i];
        const double psi = psi_eq11(d, gam[i]), th = ik.q(i), len = ik.q(legs + i);
        const Vec3 dc =
            len * Vec3(std::sin(psi), -std::sin(th) * std::cos(psi), std::cos(th) * std::cos(psi));
        const Vec3 rebuilt = f->base_points()[i] + Eigen::AngleAxisd(gam[i], Vec3::UnitZ()) * dc;
        EXPECT_LT((rebuilt - r).norm(), 1e-14);
      }
      Pose back;
      ASSERT_TRUE(forward_kinematics(*f, ik.q, f->home_pose(), back));
      EXPECT_LT((back.position - pose.position).norm(), 1e-10);
      EXPECT_LT((back.rotation - pose.rotation).norm(), 1e-10);
    }
  }
}

TEST(Ups, UnreachablePosesAreReported) {
  Ups4 f;
  const IkResult high = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 1.7), 0, 0, 0));
  EXPECT_FALSE(high.reachable);
  EXPECT_NE(high.reason.find("leg_length_max"), std::string::npos) << high.reason;
  const IkResult low = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 0.1), 0, 0, 0));
  EXPECT_FALSE(low.reachable);
  EXPECT_NE(low.reason.find("U joint"), std::string::npos) << low.reason;
  const IkResult tilt = f.inverse_kinematics(Pose::from_rpy(Vec3(0, 0, 0.75), 1.2, 0, 0));
  EXPECT_FALSE(tilt.reachable);
  EXPECT_FALSE(tilt.reason.empty());
  EXPECT_THROW(f.build(Pose::from_rpy(Vec3(0, 0, 1.7), 0, 0, 0)), InputError);
  Pose bad = f.home_pose();
  bad.rotation(0, 0) = 2.0;
  EXPECT_FALSE(f.inverse_kinematics(bad).reachable);
  bad.rotation(0, 0) = std::nan("");
  EXPECT_FALSE(f.inverse_kinematics(bad).reachable);
}

// J_inv against central differences of the IK (1e-7), and against the chapter's own product
// J = J_q^-1 J_x of eqs 17, 22-25 built here from s_i x d_i, b_i x (s_i x d_i), d_i, b_i x d_i
// and J_q = diag(d_i^2 cos^2 psi_i, d_i) with psi_i from eq 11.
TEST(Ups, AnalyticJacobianMatchesFiniteDifferencesAndTheChaptersScrewForm) {
  for (int legs : {3, 4}) {
    const std::unique_ptr<UpsLegged> f =
        legs == 4 ? std::unique_ptr<UpsLegged>(new Ups4) : std::unique_ptr<UpsLegged>(new Ups3);
    for (const Pose& pose : random_poses(*f, 8, 31u + legs)) {
      const MatX J = f->inverse_jacobian(pose);
      ASSERT_EQ(J.rows(), 2 * legs);
      EXPECT_LT(rel_diff(J, f->inverse_jacobian_fd(pose, 1e-6)), 1e-7);
      MatX Jx(2 * legs, 6), Jq = MatX::Zero(2 * legs, 2 * legs);
      for (int i = 0; i < legs; ++i) {
        const Vec3 b = pose.rotation * f->platform_points()[i];
        const Vec3 d = pose.position + b - f->base_points()[i];
        const Vec3 sd = f->shaft_axes()[i].cross(d);
        Jx.row(i) << sd.transpose(), b.cross(sd).transpose();
        Jx.row(legs + i) << d.transpose(), b.cross(d).transpose();
        const double c = std::cos(psi_eq11(d, f->leg_angles()[i]));
        Jq(i, i) = d.squaredNorm() * c * c;
        Jq(legs + i, legs + i) = d.norm();
      }
      EXPECT_LT(rel_diff(J, Jq.inverse() * Jx), 1e-13);
    }
    if (legs == 3) {  // square: the forward Jacobian is its inverse
      const Pose h = f->home_pose();
      EXPECT_LT((f->jacobian(h) * f->inverse_jacobian(h) - MatX::Identity(6, 6)).norm(), 1e-9);
    }
  }
}

// Links rigid (tubes 1e4 x stiffer), actuators passive: mobility 6, the platform's free twists
// span the 6 task directions and each mode's actuator rates (U's first coordinate theta_i, P's
// extension d_i) are J_inv times its twist. Those rates span only 6 of the 2n actuator
// directions: the 4-legged mechanism's 8 actuators are overconstrained by 2 (holding them all
// fixes the platform twice over: the redundancy of its actuation), the 3-legged one's 6 not at
// all. Actuators locked or elastic: mobility 0; the legs are flexible beams, so the solver's
// constraint elimination finds no redundant constraint row either way.
TEST(Ups, MobilityOfTheMechanismAndOfTheActuatedStructure) {
  for (int legs : {3, 4}) {
    std::unique_ptr<UpsLegged> f =
        legs == 4 ? std::unique_ptr<UpsLegged>(new Ups4) : std::unique_ptr<UpsLegged>(new Ups3);
    f->set_parameter("youngs_modulus", 210e13);
    f->set_parameter("actuator_mode", 0);
    const Pose pose = random_poses(*f, 1, 5u)[0];
    const Model m = f->build(pose);
    System sys(m);
    EXPECT_EQ(sys.constraints().redundant, 0);
    const MobilityResult mob = analyse_mobility(sys);
    ASSERT_EQ(mob.mobility, 6) << mob.summary();
    const int plat = f->platform_body(m);
    const std::vector<int> act = f->actuated_joints(m);
    const MatX Ji = f->inverse_jacobian(pose);
    MatX twists(6, 6), rates(2 * legs, 6);
    for (int k = 0; k < 6; ++k) {
      const Vec6 t = platform_twist(sys, m, plat, pose.position, mob.free[k].x);
      twists.col(k) = t;
      VecX qdot(2 * legs);
      for (int i = 0; i < 2 * legs; ++i) qdot(i) = mob.free[k].x(sys.joint_dof(act[i], 0));
      rates.col(k) = qdot;
      EXPECT_LT((qdot - Ji * t).norm(), 1e-8 * (qdot.norm() + (Ji * t).norm()));
    }
    EXPECT_EQ(rank_of(twists, 1e-8), 6);
    EXPECT_EQ(2 * legs - rank_of(rates, 1e-8), legs == 4 ? 2 : 0);  // the overconstraint
    for (int mode : {1, 2}) {
      f->set_parameter("actuator_mode", mode);
      const Model mh = f->build(pose);
      System held(mh);
      EXPECT_EQ(analyse_mobility(held).mobility, 0) << legs << " legs, mode " << mode;
      EXPECT_EQ(held.constraints().redundant, 0) << legs << " legs, mode " << mode;
    }
  }
}

// With nearly rigid tubes (E 1e6 x steel's) the Cartesian stiffness at P is the actuators' alone:
// K = J_inv' diag(k_rot, ..., k_lin, ...) J_inv (6 x 6 from the 8 x 6 J_inv of the redundant
// mechanism), which the FE model (elastic U and P coordinates, beams, joints) must reproduce.
TEST(Ups, CartesianStiffnessOfRigidLinksIsTheActuatorsThroughTheJacobian) {
  for (int legs : {3, 4}) {
    std::unique_ptr<UpsLegged> f =
        legs == 4 ? std::unique_ptr<UpsLegged>(new Ups4) : std::unique_ptr<UpsLegged>(new Ups3);
    f->set_parameter("youngs_modulus", 210e15);
    for (const Pose& pose : {f->home_pose(), random_poses(*f, 1, 11u)[0]}) {
      const Model m = f->build(pose);
      System sys(m);
      const CartesianStiffnessResult cs = cartesian_stiffness(sys, DofOwner::body(1));
      ASSERT_TRUE(cs.ok()) << cs.message;
      const MatX Ji = f->inverse_jacobian(pose);
      VecX ka(2 * legs);
      ka.head(legs).setConstant(f->parameter("rotary_actuator_stiffness"));
      ka.tail(legs).setConstant(f->parameter("linear_actuator_stiffness"));
      const MatX K = Ji.transpose() * ka.asDiagonal() * Ji;
      EXPECT_LT(rel_diff(MatX(cs.K), K), 1e-5) << legs << " legs";
    }
  }
}

TEST(Ups, RefillAcrossPosesEqualsAFreshBuild) {
  Ups4 f4;
  testing::expect_refill_matches_fresh_builds(f4, random_poses(f4, 4, 3u), 2);
  Ups3 f3;
  testing::expect_refill_matches_fresh_builds(f3, random_poses(f3, 4, 4u), 3);
}

TEST(Ups, UpdateInPlaceEqualsBuildBitForBit) {
  // Both families, the default tubes and finer ones, from the home model through a chain of
  // poses: every number equal to a fresh build's.
  for (int variant = 0; variant < 4; ++variant) {
    std::unique_ptr<UpsLegged> f;
    if (variant % 2 == 0)
      f = std::make_unique<Ups4>();
    else
      f = std::make_unique<Ups3>();
    if (variant >= 2) {
      f->set_parameter("lower_elements", 3);
      f->set_parameter("upper_elements", 2);
    }
    const std::vector<Pose> poses = random_poses(*f, 10, 7u + static_cast<unsigned>(variant));
    testing::expect_update_chain_equals_builds(*f, poses,
                                               f->name() + " variant " + std::to_string(variant));
  }
  Ups4 f4, finer;
  finer.set_parameter("upper_elements", 3);
  Model m = finer.build(finer.home_pose());
  EXPECT_THROW(f4.update(m, f4.home_pose()), InputError);
  Ups3 f3;
  Model three = f3.build(f3.home_pose());
  EXPECT_THROW(f4.update(three, f4.home_pose()), InputError);
}

/// Means of (isotropy of manipulability, dexterity, displacement sensitivity, rotation
/// sensitivity) over the poses of the plane z = 0.75 m (x, y in [-0.5, 0.5] m, step 0.1 m, no
/// rotation) that the family reaches: the chapter's GPI (eq 40) on the plane of its Figs 7-10.
Eigen::Vector4d plane_means(const UpsLegged& f) {
  const Model m = f.build(f.home_pose());
  const KinematicReference ref = kinematic_reference(f, f.home_pose(), actuator_kinds(f, m));
  EXPECT_TRUE(ref.ok()) << ref.message;
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  int n = 0;
  for (int ix = -5; ix <= 5; ++ix)
    for (int iy = -5; iy <= 5; ++iy) {
      const Pose p = Pose::from_rpy(Vec3(0.1 * ix, 0.1 * iy, 0.75), 0, 0, 0);
      if (!f.inverse_kinematics(p).reachable) continue;
      const KinematicIndices k = kinematic_indices(f, p, ref);
      EXPECT_TRUE(k.ok()) << k.message;
      const KinematicMeasures& q = k.measures;
      sum += Eigen::Vector4d(q.inverse_condition, q.dexterity, q.displacement_sensitivity,
                             q.rotation_sensitivity);
      ++n;
    }
  EXPECT_GT(n, 100);
  return sum / n;
}

// Ch.3 Table 2 "in form": the 4-legged mechanism has the higher isotropy of manipulability
// (IIM 0.2140 against 0.1136) and dexterity (DX 0.4982 against 0.3423) and the lower
// displacement (DS 0.7279 against 0.8538) and rotation sensitivities (RS 1.8441 against
// 2.3861). Our indices homogenise J (docs/indices.md) where the chapter does not say how it
// mixed units, so only the ordering is compared, not the values.
TEST(Ups, Table2OrderingBetweenTheFourAndThreeLeggedMechanisms) {
  const Eigen::Vector4d m4 = plane_means(Ups4());
  const Eigen::Vector4d m3 = plane_means(Ups3());
  EXPECT_GT(m4(0), m3(0)) << "IIM";
  EXPECT_GT(m4(1), m3(1)) << "DX";
  EXPECT_LT(m4(2), m3(2)) << "DS";
  EXPECT_LT(m4(3), m3(3)) << "RS";
  std::printf("ups4 IIM %.4f DX %.4f DS %.4f RS %.4f\nups3 IIM %.4f DX %.4f DS %.4f RS %.4f\n",
              m4(0), m4(1), m4(2), m4(3), m3(0), m3(1), m3(2), m3(3));
}

TEST(Ups, ParameterConsistencyIsChecked) {
  Ups4 f;
  EXPECT_THROW(f.set_parameter("leg_length_min", 2.0), InputError);
  EXPECT_THROW(f.set_parameter("lower_tube_length", 0.4), InputError);
  EXPECT_EQ(f.parameter("leg_length_min"), 0.30);
  EXPECT_NEAR(f.parameter("u_joint_max_angle"), kPi / 3, 1e-15);
}

}  // namespace
}  // namespace pkmfe
