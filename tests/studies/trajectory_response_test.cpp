// Kineto-elastodynamics along a trajectory: the rigid-motion load against the trajectory's own
// kinematics, its scaling with speed, the quasi-static limit, stiff links, the residual
// vibration after the stop.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/studies/trajectory_response.hpp>

namespace pkmfe {
namespace {

struct Robot {
  std::unique_ptr<Family> family = make_family("schonflies_4leg");
  Pose home = family->home_pose();
  Pose away(double dx, double dy, double dz) const {
    return Pose::from_rotation_z(home.position + Vec3(dx, dy, dz), 0.0);
  }
};

TrajectoryResponseOptions quick() {
  TrajectoryResponseOptions o;
  o.integrator.dt_out = 1e-3;
  o.update_interval = 5e-3;
  o.settle_window = 0.1;
  o.integrator.rtol = 1e-6;
  o.integrator.atol = 1e-11;
  o.integrator.damping.kind = Damping::Kind::rayleigh;
  o.integrator.damping.beta = 2e-5;
  return o;
}

TEST(TrajectoryResponse, PlatformLoadIsMinusMassTimesTheTrajectoryAcceleration) {
  Robot r;
  const auto traj = make_line(r.home, r.away(0.08, -0.05, 0.03), make_trapezoid(0.1, 0.5, 4.0));
  Model m = r.family->build(r.home);
  System sys(m);
  const int pb = r.family->platform_body(m);
  const double mass = m.bodies()[pb].mass;
  for (const double t : {0.05, 0.1, 0.15, 0.25}) {  // away from the phase switches
    const TrajectorySample s = traj->at(t);
    r.family->update(m, s.pose);
    sys.refill(m);
    const VecX f = rigid_motion_load(*r.family, *traj, m, sys, t, TrajectoryResponseOptions{});
    Vec3 fp;
    for (int d = 0; d < 3; ++d) fp(d) = f(sys.dof(DofOwner::body(pb), d));
    const Vec3 expect = -mass * s.acceleration.head<3>();
    EXPECT_LT((fp - expect).norm(), 1e-5 * mass * 4.0) << "t " << t;
    // pure translation: no angular acceleration of the platform
    for (int d = 3; d < 6; ++d) EXPECT_NEAR(f(sys.dof(DofOwner::body(pb), d)), 0.0, 1e-6);
  }
}

TEST(TrajectoryResponse, ConstantVelocityLoadIsQuadraticInSpeedAndZeroOnThePlatform) {
  Robot r;
  const Pose a = r.away(-0.06, 0.0, 0.0), b = r.away(0.06, 0.0, 0.0);
  const auto slow = make_line(a, b, make_constant_speed(0.4));
  const auto fast = make_line(a, b, make_constant_speed(0.2));
  Model m = r.family->build(slow->at(0.2).pose);  // the mid pose of both
  System sys(m);
  const VecX fs = rigid_motion_load(*r.family, *slow, m, sys, 0.2, {});
  const VecX ff = rigid_motion_load(*r.family, *fast, m, sys, 0.1, {});
  ASSERT_GT(fs.norm(), 0.0);  // the legs accelerate although the platform does not
  EXPECT_LT((ff - 4.0 * fs).norm(), 1e-4 * ff.norm());
  const int pb = r.family->platform_body(m);
  for (int d = 0; d < 6; ++d) EXPECT_NEAR(ff(sys.dof(DofOwner::body(pb), d)), 0.0, 1e-6);
}

TEST(TrajectoryResponse, QuasiStaticDuringAConstantAcceleration) {
  // A long constant-acceleration phase with heavy damping: the deviation settles on the static
  // deflection under the inertia load of that instant.
  Robot r;
  const auto traj =
      make_line(r.home, r.away(0.10, 0.0, 0.0), make_trapezoid(0.10, 0.5, 2.0));  // 0.25 s ramp
  auto o = quick();
  o.settle_window = 0.0;
  o.integrator.damping.alpha = 400.0;  // zeta ~ 1.5 at f1 ~ 21 Hz
  const auto res = solve_trajectory_response(*r.family, *traj, {}, o);
  ASSERT_TRUE(res.ok()) << res.message;
  const double t = 0.2;
  const int k = static_cast<int>(std::lround(t / o.integrator.dt_out));
  Model m = r.family->build(traj->at(t).pose);
  System sys(m);
  const VecX f = rigid_motion_load(*r.family, *traj, m, sys, t, o);
  const VecX x = sys.static_response(f);
  const int pb = r.family->platform_body(m);
  Vec3 us;
  for (int d = 0; d < 3; ++d) us(d) = x(sys.dof(DofOwner::body(pb), d));
  const Vec3 ud = res.deviation.col(k).head<3>();
  EXPECT_GT(us.norm(), 1e-6);
  // the platform point and com coincide in x here; compare the translations
  EXPECT_LT((ud - us).norm(), 0.05 * us.norm()) << ud.transpose() << " vs " << us.transpose();
}

TEST(TrajectoryResponse, DeviationVanishesAsTheLinksStiffen) {
  Robot r;
  const auto traj =
      make_line(r.home, r.away(0.05, 0.05, 0.0), make_scurve(0.0707, 0.5, 5.0, 100.0));
  std::vector<double> peak;
  const double E = r.family->parameter("youngs_modulus");
  const double ka = r.family->parameter("actuator_stiffness");
  for (const double scale : {1.0, 100.0, 10000.0}) {
    // links and actuators stiffer together (the actuators alone would bound the deviation)
    r.family->set_parameter("youngs_modulus", E * scale);
    r.family->set_parameter("actuator_stiffness", ka * scale);
    auto o = quick();
    o.settle_window = 0.0;
    o.update_interval = 0.01;
    o.integrator.damping.beta = 2e-5 / std::sqrt(scale);  // same damping ratios
    const auto res = solve_trajectory_response(*r.family, *traj, {}, o);
    ASSERT_TRUE(res.ok()) << res.message;
    peak.push_back(res.peak_deviation);
  }
  ASSERT_GT(peak[0], 1e-6);
  EXPECT_LT(peak[1], 0.03 * peak[0]);
  EXPECT_LT(peak[2], 0.03 * peak[1]);
}

TEST(TrajectoryResponse, ResidualVibrationDecaysAndGravityCentresIt) {
  Robot r;
  const auto traj = make_line(r.home, r.away(0.0, 0.08, 0.0), make_trapezoid(0.08, 1.0, 20.0));
  auto o = quick();
  o.settle_window = 0.4;
  o.gravity = Vec3(0, 0, -9.81);
  o.integrator.damping.alpha = 5.0;  // light: zeta ~ 0.02 at f1
  o.settle_tolerance = 1e-6;
  const auto res = solve_trajectory_response(*r.family, *traj, {}, o);
  ASSERT_TRUE(res.ok()) << res.message;
  EXPECT_GT(res.residual_amplitude, 1e-6);
  EXPECT_GT(res.end_static.norm(), 0.0);
  // the amplitude about the static deflection falls from the first to the last 0.1 s
  double first = 0.0, last = 0.0;
  for (int k = 0; k < res.time.size(); ++k) {
    const double t = res.time(k) - res.move_end;
    const double d = (res.deviation.col(k).head<3>() - res.end_static).norm();
    if (t > 0 && t < 0.1) first = std::max(first, d);
    if (t > 0.3) last = std::max(last, d);
  }
  EXPECT_LT(last, 0.8 * first);
  EXPECT_GT(res.updates, 10);
}

TEST(TrajectoryResponse, AtRestUnderGravityStartsAndStaysInTheStaticDeflection) {
  // A move of zero length: with initial_static (the default) the platform sits in its static
  // deflection from t = 0 and nothing vibrates; started undeformed, gravity acts as a step.
  Robot r;
  const auto traj = make_line(r.home, r.home, nullptr);
  auto o = quick();
  o.settle_window = 0.05;
  o.gravity = Vec3(0, 0, -9.81);
  const auto res = solve_trajectory_response(*r.family, *traj, {}, o);
  ASSERT_TRUE(res.ok()) << res.message;
  ASSERT_GT(res.end_static.norm(), 1e-6);
  EXPECT_LT(res.residual_amplitude, 1e-6 * res.end_static.norm());
  EXPECT_EQ(res.settling_time, 0.0);
  EXPECT_LT((res.deviation.col(0).head<3>() - res.end_static).norm(), 1e-9 * res.end_static.norm());
  o.initial_static = false;
  const auto cold = solve_trajectory_response(*r.family, *traj, {}, o);
  ASSERT_TRUE(cold.ok()) << cold.message;
  EXPECT_GT(cold.residual_amplitude, 0.5 * cold.end_static.norm());
}

TEST(TrajectoryResponse, KeepingTheIntegratorHistoryAcrossUpdatesChangesNothing) {
  Robot r;
  const auto traj = make_line(r.home, r.away(0.05, 0.0, 0.0), make_scurve(0.05, 1.0, 10.0, 500.0));
  auto o = quick();
  o.integrator.rtol = 1e-8;
  o.integrator.atol = 1e-14;
  o.settle_window = 0.05;
  o.keep_history = false;
  const auto restart = solve_trajectory_response(*r.family, *traj, {}, o);
  o.keep_history = true;
  const auto carry = solve_trajectory_response(*r.family, *traj, {}, o);
  ASSERT_TRUE(restart.ok() && carry.ok()) << restart.message << carry.message;
  const double peak = restart.deviation.topRows(3).cwiseAbs().maxCoeff();
  EXPECT_LT((carry.deviation - restart.deviation).topRows(3).cwiseAbs().maxCoeff(), 1e-5 * peak);
  EXPECT_LT(carry.stats.setups, restart.stats.setups);
}

TEST(TrajectoryResponse, RejectsBadOptions) {
  Robot r;
  const auto traj = make_line(r.home, r.away(0.01, 0, 0), make_trapezoid(0.01, 0.5, 5.0));
  auto o = quick();
  o.integrator.method = TransientMethod::modal;
  EXPECT_THROW(solve_trajectory_response(*r.family, *traj, {}, o), InputError);
  o = quick();
  o.integrator.dt_out = 0.0;
  EXPECT_THROW(solve_trajectory_response(*r.family, *traj, {}, o), InputError);
  // The integrator's own settings are checked by TransientOptions::validate, naming the field.
  o = quick();
  o.integrator.rtol = 0.0;
  try {
    solve_trajectory_response(*r.family, *traj, {}, o);
    ADD_FAILURE() << "rtol 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("trajectory response: rtol: must be > 0 (got 0)", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace pkmfe
