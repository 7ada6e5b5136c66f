/// The generic position analysis against closed forms: the built-in families' inverse
/// kinematics (Stewart: leg lengths; Schoenflies: the actuated angles), the four-bar's
/// Freudenstein relation, finite differences of the joint equations and of the inverse
/// kinematics, forward o inverse round trips, unreachable poses and limits.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <pkmfe/models/schonflies_4leg.hpp>
#include <pkmfe/models/stewart_6ups.hpp>
#include <random>

#include "test_mechanisms.hpp"

namespace pkmfe {
namespace {

using testing::family_as_mechanism;
using testing::FourBar;

/// Deterministic poses around `home`: position within +-dx (m), rotations within +-da (rad).
std::vector<Pose> poses_around(const Pose& home, double dx, double da, bool full_rotation, int n) {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = home.position + dx * Vec3(u(gen), u(gen), u(gen));
    const double r = u(gen) * da, q = u(gen) * da, y = u(gen) * da;
    out.push_back(full_rotation ? Pose::from_rpy(p, r, q, y) : Pose::from_rotation_z(p, y));
  }
  return out;
}

TEST(Mechanism, StewartInverseKinematicsMatchesLegLengths) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  const VecX q_home = fam->inverse_kinematics(fam->home_pose()).q;
  for (const Pose& p : poses_around(fam->home_pose(), 0.01, 0.05, true, 20)) {
    const IkResult closed = fam->inverse_kinematics(p);
    ASSERT_TRUE(closed.reachable) << closed.reason;
    const PositionResult r = mech->solve(p);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE((r.actuators - (closed.q - q_home)).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((r.pose.position - p.position).norm(), 1e-11);
    EXPECT_LE((r.pose.rotation - p.rotation).norm(), 1e-11);
  }
}

TEST(Mechanism, SchonfliesInverseKinematicsMatchesActuatedAngles) {
  const auto fam = make_family("schonflies_4leg");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rz"});
  const VecX q_home = fam->inverse_kinematics(fam->home_pose()).q;
  for (const Pose& p : poses_around(fam->home_pose(), 0.05, 0.2, false, 12)) {
    const IkResult closed = fam->inverse_kinematics(p);
    if (!closed.reachable) continue;
    const PositionResult r = mech->solve(p);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE((r.actuators - (closed.q - q_home)).cwiseAbs().maxCoeff(), 1e-10)
        << r.actuators.transpose() << "\n"
        << (closed.q - q_home).transpose();
    EXPECT_LE((r.pose.rotation - p.rotation).norm(), 1e-11);  // rx = ry = 0 kept by the legs
  }
}

TEST(Mechanism, ForwardOfInverseIsIdentity) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  for (const Pose& p : poses_around(fam->home_pose(), 0.01, 0.05, true, 5)) {
    const PositionResult ik = mech->solve(p);
    ASSERT_TRUE(ik.ok()) << ik.message;
    const PositionResult fk = mech->forward_kinematics(ik.actuators);
    ASSERT_TRUE(fk.ok()) << fk.message;
    EXPECT_LE((fk.pose.position - p.position).norm(), 1e-10);
    EXPECT_LE((fk.pose.rotation - p.rotation).norm(), 1e-10);
    EXPECT_GT(fk.iterations, 0);
  }
}

TEST(Mechanism, JointEquationJacobianMatchesFiniteDifferences) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  const Mechanism& m = mech->mechanism();
  // A configuration that is not assembled (every link moved at random), so that every term of
  // the gradients is exercised.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  VecX dz(6 * (m.links() - 1));
  for (Eigen::Index i = 0; i < dz.size(); ++i) dz(i) = u(gen);
  const LinkPoses s = m.moved(m.written(), dz);
  VecX r0, rp, rm;
  MatX J, Jp, Jm;
  m.constraint_equations(s, r0, J);
  const double h = 1e-6;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < dz.size(); ++k) {
    VecX e = VecX::Zero(dz.size());
    e(k) = h;
    m.constraint_equations(m.moved(s, e), rp, Jp);
    m.constraint_equations(m.moved(s, -e), rm, Jm);
    worst = std::max(worst, ((rp - rm) / (2 * h) - J.col(k)).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LE(worst, 1e-7);
}

TEST(Mechanism, InverseJacobianMatchesFiniteDifferencesAndClosedForm) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  const Pose p = Pose::from_rpy(Vec3(0.004, -0.006, 0.255), 0.03, -0.02, 0.05);
  const MatX J = mech->inverse_jacobian(p);
  const MatX Jfd = mech->inverse_jacobian_fd(p, 1e-5);
  EXPECT_LE((J - Jfd).cwiseAbs().maxCoeff(), 1e-7 * J.cwiseAbs().maxCoeff());
  EXPECT_LE((J - fam->inverse_jacobian(p)).cwiseAbs().maxCoeff(), 1e-10);  // unit leg vectors

  const auto sch = make_family("schonflies_4leg");
  const auto ms = family_as_mechanism(*sch, {"x", "y", "z", "rz"});
  const Pose q = Pose::from_rotation_z(sch->home_pose().position + Vec3(0.02, -0.01, 0.01), 0.1);
  const MatX Js = ms->inverse_jacobian(q);
  EXPECT_LE((Js - ms->inverse_jacobian_fd(q, 1e-5)).cwiseAbs().maxCoeff(),
            1e-7 * Js.cwiseAbs().maxCoeff());
}

TEST(Mechanism, FourBarFollowsFreudenstein) {
  const FourBar fb;
  const MechanismFamily mech(fb.model(), fb.spec());
  const double t2_0 = std::atan2(fb.a, 0.0), t4_0 = std::atan2(fb.c, 0.0);
  for (double dq : {-0.6, -0.3, -0.1, 0.05, 0.2, 0.5, 1.0}) {
    const PositionResult fk = mech.forward_kinematics(VecX::Constant(1, dq));
    ASSERT_TRUE(fk.ok()) << fk.message;
    const double t2 = t2_0 + dq, t4 = t4_0 + fk.pose.rotation_z();
    EXPECT_NEAR(fb.freudenstein(t2, t4), 0.0, 1e-10);
    EXPECT_NEAR(t4, fb.rocker_angle(t2), 1e-10);
    // Inverse: the rocker angle back to the crank angle.
    const IkResult ik = mech.inverse_kinematics(fk.pose);
    ASSERT_TRUE(ik.reachable) << ik.reason;
    EXPECT_NEAR(ik.q(0), dq, 1e-10);
  }
}

TEST(Mechanism, UnreachablePoseAndLimitAreReported) {
  const FourBar fb;
  const MechanismFamily mech(fb.model(), fb.spec());
  // The rocker of this crank-rocker swings through about 1 rad: 2 rad is outside.
  const IkResult far = mech.inverse_kinematics(Pose::from_rotation_z(Vec3(0.3, 0.1, 0), 2.0));
  EXPECT_FALSE(far.reachable);
  EXPECT_NE(far.reason.find("no convergence"), std::string::npos) << far.reason;
  EXPECT_THROW(mech.build(Pose::from_rotation_z(Vec3(0.3, 0.1, 0), 2.0)), InputError);

  MechanismSpec spec = fb.spec();
  spec.limits["drive"] = {-0.1, 0.1};
  const MechanismFamily limited(fb.model(), spec);
  const PositionResult fk = mech.forward_kinematics(VecX::Constant(1, 0.3));
  ASSERT_TRUE(fk.ok());
  const IkResult ik = limited.inverse_kinematics(fk.pose);
  EXPECT_FALSE(ik.reachable);
  EXPECT_NE(ik.reason.find("joint 'drive'"), std::string::npos) << ik.reason;
  EXPECT_NEAR(ik.q(0), 0.3, 1e-10);  // the values are still reported
}

TEST(Mechanism, BadSpecsAreInputErrors) {
  const FourBar fb;
  auto expect_error = [&](MechanismSpec s, const std::string& part) {
    try {
      MechanismFamily m(fb.model(), s);
      ADD_FAILURE() << "no error for " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  MechanismSpec s = fb.spec();
  s.task = {"x", "rz"};  // the rocker's rz follows from the x of its centre of mass
  expect_error(s, "'rz' is not a freedom");
  s = fb.spec();
  s.task = {"rx"};
  expect_error(s, "'rx' is not a freedom");
  s = fb.spec();
  s.actuated = {"ja", "drive"};
  expect_error(s, "not independent");
  s = fb.spec();
  s.platform = "ground";
  expect_error(s, "fixed");
  s = fb.spec();
  s.actuated = {};
  expect_error(s, "actuators locked");
  const auto fam = make_family("stewart_6ups");
  MechanismSpec st;
  st.platform = "platform";
  st.task = {"x", "y", "z"};
  st.actuated = {"leg1.P", "leg2.P", "leg3.P"};
  try {
    MechanismFamily m(fam->build(fam->home_pose()), st);
    ADD_FAILURE() << "no error for a short task";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("also move in rx, ry, rz"), std::string::npos) << e.what();
  }
}

TEST(Mechanism, MobilityOfTheFamilies) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  const MechanismMobility& m = mech->mechanism().mobility();
  EXPECT_EQ(m.platform, 6);
  EXPECT_EQ(m.free, 6);
  EXPECT_EQ(m.locked, 0);
  EXPECT_EQ(m.idle, 0);
  const FourBar fb;
  const MechanismFamily four(fb.model(), fb.spec());
  EXPECT_EQ(four.mechanism().mobility().free, 1);
  EXPECT_EQ(four.mechanism().mobility().locked, 0);
}

}  // namespace
}  // namespace pkmfe
