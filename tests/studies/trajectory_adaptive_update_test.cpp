// Adaptive updates along a trajectory (TrajectoryResponseOptions::update_tolerance): the same
// response as fixed updates, no update while the pose is constant, and the accuracy of the
// default settings against a tight-tolerance reference with fixed updates.
#include <gtest/gtest.h>

#include <pkmfe/models/family.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <pkmfe/studies/trajectory_response.hpp>

namespace pkmfe {
namespace {

struct Move {
  std::unique_ptr<Family> family = make_family("schonflies_4leg");
  Pose home = family->home_pose();
  /// examples/schonflies_move.yaml: 0.1 m along x, S-curve 1 m/s, 10 m/s^2, 500 m/s^3.
  std::unique_ptr<Trajectory> traj =
      make_line(home, Pose::from_rotation_z(home.position + Vec3(0.1, 0.0, 0.0), 0.0),
                make_scurve(0.1, 1.0, 10.0, 500.0));
};

/// The example's analysis: output 1 ms, updates every 5 ms, rtol 1e-6, its Rayleigh damping
/// and gravity.
TrajectoryResponseOptions example(double settle_window, double update_tolerance) {
  TrajectoryResponseOptions o;
  o.integrator.dt_out = 1e-3;
  o.update_interval = 5e-3;
  o.integrator.rtol = 1e-6;
  o.integrator.atol = 1e-10;
  o.integrator.damping.kind = Damping::Kind::rayleigh;
  o.integrator.damping.alpha = 5.3;
  o.integrator.damping.beta = 2e-5;
  o.gravity = Vec3(0, 0, -9.81);
  o.settle_window = settle_window;
  o.update_tolerance = update_tolerance;
  return o;
}

/// max |u - u_ref| over the output times (platform translations) / max |u_ref|.
double relative_difference(const TrajectoryResponseResult& r, const TrajectoryResponseResult& ref) {
  EXPECT_EQ(r.time.size(), ref.time.size());
  const MatX d = r.deviation.topRows(3) - ref.deviation.topRows(3);
  return d.cwiseAbs().maxCoeff() / ref.deviation.topRows(3).cwiseAbs().maxCoeff();
}

TEST(TrajectoryAdaptiveUpdate, SameResponseAsFixedUpdatesOnTheExample) {
  Move m;
  const auto fixed = solve_trajectory_response(*m.family, *m.traj, {}, example(0.3, 0.0));
  const auto adaptive = solve_trajectory_response(*m.family, *m.traj, {}, example(0.3, 1e-5));
  ASSERT_TRUE(fixed.ok()) << fixed.message;
  ASSERT_TRUE(adaptive.ok()) << adaptive.message;
  // Fixed: every 5 ms over 0.521 s (and the stop); adaptive: the move only.
  EXPECT_GE(fixed.updates, 105);
  EXPECT_EQ(fixed.updates, fixed.intervals);
  EXPECT_LE(adaptive.updates, 46);
  EXPECT_LT(adaptive.stats.setups, fixed.stats.setups);
  // Both integrate to rtol 1e-6: they differ by the integrator's error, a few 1e-6 of the peak.
  EXPECT_LT(relative_difference(adaptive, fixed), 3e-5);
  EXPECT_NEAR(adaptive.peak_deviation, fixed.peak_deviation, 1e-5 * fixed.peak_deviation);
  EXPECT_NEAR(adaptive.residual_amplitude, fixed.residual_amplitude,
              1e-4 * fixed.residual_amplitude);
}

TEST(TrajectoryAdaptiveUpdate, NoUpdateWhileThePoseIsConstant) {
  Move m;
  // After the stop: one interval whatever its length, with the matrices of the end pose (the
  // update at the stop); a longer settling adds no update.
  const auto moved = solve_trajectory_response(*m.family, *m.traj, {}, example(0.0, 1e-5));
  const auto brief = solve_trajectory_response(*m.family, *m.traj, {}, example(0.02, 1e-5));
  const auto settled = solve_trajectory_response(*m.family, *m.traj, {}, example(0.3, 1e-5));
  ASSERT_TRUE(moved.ok()) << moved.message;
  ASSERT_TRUE(brief.ok()) << brief.message;
  ASSERT_TRUE(settled.ok()) << settled.message;
  EXPECT_EQ(settled.updates, brief.updates);
  EXPECT_EQ(settled.intervals, brief.intervals);
  EXPECT_LE(settled.updates, moved.updates + 1);
  EXPECT_EQ(settled.intervals, moved.intervals + 1);
  // A move of zero length: the start's evaluation only, one interval.
  const auto rest_traj = make_line(m.home, m.home, nullptr);
  const auto rest = solve_trajectory_response(*m.family, *rest_traj, {}, example(0.1, 1e-5));
  ASSERT_TRUE(rest.ok()) << rest.message;
  EXPECT_EQ(rest.updates, 1);
  EXPECT_EQ(rest.intervals, 1);
  // Fixed updates re-evaluate at every update time all the same.
  const auto rest_fixed = solve_trajectory_response(*m.family, *rest_traj, {}, example(0.1, 0.0));
  ASSERT_TRUE(rest_fixed.ok()) << rest_fixed.message;
  EXPECT_EQ(rest_fixed.updates, 20);
  // At rest in the static deflection: both stay there.
  EXPECT_LT(rest.residual_amplitude, 1e-9);
  EXPECT_LT(rest_fixed.residual_amplitude, 1e-9);
}

TEST(TrajectoryAdaptiveUpdate, ALargeToleranceSkipsUpdatesDuringTheMove) {
  // 1 mm: the slow start and end of the move keep the matrices; the load is still followed
  // at every update time, and the stop re-evaluates them.
  Move m;
  const auto coarse = solve_trajectory_response(*m.family, *m.traj, {}, example(0.05, 1e-3));
  const auto fine = solve_trajectory_response(*m.family, *m.traj, {}, example(0.05, 1e-5));
  ASSERT_TRUE(coarse.ok()) << coarse.message;
  ASSERT_TRUE(fine.ok()) << fine.message;
  EXPECT_LT(coarse.updates, fine.updates);
  EXPECT_EQ(coarse.intervals, fine.intervals);
  // The deflection under gravity follows the pose: 1 mm of stale pose costs ~1e-3 of the peak.
  EXPECT_LT(relative_difference(coarse, fine), 5e-3);
  EXPECT_GT(relative_difference(coarse, fine), 1e-5);
}

TEST(TrajectoryAdaptiveUpdate, DefaultIsAsAccurateAsTheIntegratorAgainstATightReference) {
  // The move with 50 ms of settling; the reference: rtol 1e-10, exact Newton matrices, fixed
  // updates every 5 ms. The defaults (adaptive, rtol 1e-6) stay within 1e-5 of the peak, as
  // fixed updates do.
  Move m;
  auto tight = example(0.05, 0.0);
  tight.integrator.rtol = 1e-10;
  tight.integrator.atol = 1e-16;
  tight.integrator.refactor_ratio = 0.0;
  const auto ref = solve_trajectory_response(*m.family, *m.traj, {}, tight);
  ASSERT_TRUE(ref.ok()) << ref.message;
  auto o = example(0.05, TrajectoryResponseOptions{}.update_tolerance);
  o.integrator.atol = 1e-12;
  const auto def = solve_trajectory_response(*m.family, *m.traj, {}, o);
  ASSERT_TRUE(def.ok()) << def.message;
  EXPECT_LT(relative_difference(def, ref), 1e-5);
  // The same model at tight tolerance: adaptive and fixed updates agree to 1e-8.
  auto tight_adaptive = tight;
  tight_adaptive.update_tolerance = TrajectoryResponseOptions{}.update_tolerance;
  const auto ref_adaptive = solve_trajectory_response(*m.family, *m.traj, {}, tight_adaptive);
  ASSERT_TRUE(ref_adaptive.ok()) << ref_adaptive.message;
  EXPECT_LT(relative_difference(ref_adaptive, ref), 1e-8);
}

}  // namespace
}  // namespace pkmfe
