/// Rigid-body trajectories: motion laws against finite differences and closed forms
/// (Biagiotti & Melchiorri 2008 Sec. 3.2/3.4; the Ch.12 moves of the source book), Kane's
/// transition function (Ch.10 eq 6), the circle's kinematics, the butterfly of Ch.1 eqs 57-58,
/// twist and acceleration against finite differences of the pose, input errors, model-file specs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <vector>

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Sample times strictly inside (0, T), not on a regular grid (avoids hitting breakpoints).
std::vector<double> interior_times(double T, int n = 997) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(T * (i + 0.5 + 0.3819660113 * std::sin(i)) / n);
  return t;
}

bool near_any(double t, const std::vector<double>& points, double h) {
  for (double p : points)
    if (std::abs(t - p) < 3.0 * h) return true;
  return false;
}

/// ds and dds against central differences of s and ds, relative to their peaks; `kinks`: times
/// where s'' jumps (the difference of s' is skipped there).
void check_law_fd(const MotionLaw& law, const std::vector<double>& kinks = {}) {
  const double T = law.duration();
  const double h = 1e-6 * T;
  double vpeak = 0.0, apeak = 0.0;
  for (double t : interior_times(T)) {
    vpeak = std::max(vpeak, std::abs(law.at(t).ds));
    apeak = std::max(apeak, std::abs(law.at(t).dds));
  }
  ASSERT_GT(vpeak, 0.0);
  for (double t : interior_times(T)) {
    if (t - h <= 0.0 || t + h >= T) continue;
    const MotionSample m = law.at(t), mp = law.at(t + h), mm = law.at(t - h);
    EXPECT_NEAR((mp.s - mm.s) / (2.0 * h), m.ds, 1e-6 * vpeak) << law.describe() << " t " << t;
    if (apeak > 0.0 && !near_any(t, kinks, h)) {
      EXPECT_NEAR((mp.ds - mm.ds) / (2.0 * h), m.dds, 1e-6 * apeak) << law.describe() << " t " << t;
    }
  }
}

/// s(0) = 0, s(T) = 1, clamped outside; at rest at both ends when `rest`.
void check_law_ends(const MotionLaw& law, bool rest, bool rest_acc) {
  const double T = law.duration();
  EXPECT_NEAR(law.at(0.0).s, 0.0, 1e-14);
  EXPECT_NEAR(law.at(T).s, 1.0, 1e-14);
  const MotionSample before = law.at(-0.1 * T), after = law.at(1.1 * T);
  EXPECT_EQ(before.s, 0.0);
  EXPECT_EQ(before.ds, 0.0);
  EXPECT_EQ(before.dds, 0.0);
  EXPECT_EQ(after.s, 1.0);
  EXPECT_EQ(after.ds, 0.0);
  EXPECT_EQ(after.dds, 0.0);
  EXPECT_EQ(law.at(std::nan("")).s, 0.0);  // a NaN time gives the start, never NaN
  if (rest) {                              // the one-sided limits inside the interval
    const double e = 1e-9 * T;
    EXPECT_NEAR(law.at(e).ds * T, 0.0, 1e-6);
    EXPECT_NEAR(law.at(T - e).ds * T, 0.0, 1e-6);
    EXPECT_NEAR(law.at(e).s, 0.0, 1e-12);
    EXPECT_NEAR(law.at(T - e).s, 1.0, 1e-12);
  }
  if (rest_acc) {  // s'' is continuous: it vanishes at the ends
    const double e = 1e-12 * T;
    EXPECT_NEAR(law.at(e).dds * T * T, 0.0, 1e-6);
    EXPECT_NEAR(law.at(T - e).dds * T * T, 0.0, 1e-6);
  }
}

/// Peaks of d s', d s'', d s''' (the last from differences of s'') on a dense sample.
struct Peaks {
  double v = 0, a = 0, j = 0;
};
Peaks law_peaks(const MotionLaw& law, double d, int n = 20001) {
  Peaks p;
  const double T = law.duration();
  const double h = T / (n - 1);
  double prev = law.at(0.0).dds;
  for (int i = 0; i <= n; ++i) {
    const double t = std::min(T, i * h);
    const MotionSample m = law.at(t);
    p.v = std::max(p.v, std::abs(d * m.ds));
    p.a = std::max(p.a, std::abs(d * m.dds));
    if (i > 0) p.j = std::max(p.j, std::abs(d * (m.dds - prev) / h));
    prev = m.dds;
  }
  return p;
}

// ---- trapezoid ------------------------------------------------------------------------------

TEST(MotionLaw, TrapezoidClosedFormsChapter12Moves) {
  // Ch.12 (seed) friction-compensation line: 0.17 m at vmax 0.2 m/s, amax 5 m/s^2 (low speed)
  // and 0.5 m/s, 10 m/s^2 (high speed): vmax reached, T = d/vmax + vmax/amax.
  struct Case {
    double d, v, a;
  };
  for (const Case c : {Case{0.17, 0.2, 5.0}, Case{0.17, 0.5, 10.0}, Case{1.0, 1.0, 1.0}}) {
    const auto law = make_trapezoid(c.d, c.v, c.a);
    EXPECT_NEAR(law->duration(), c.d / c.v + c.v / c.a, 1e-14) << law->describe();
    const double Ta = c.v / c.a;
    check_law_fd(*law, {Ta, law->duration() - Ta});
    check_law_ends(*law, true, false);
    const Peaks p = law_peaks(*law, c.d);
    EXPECT_NEAR(p.v, c.v, 1e-12 * c.v);
    EXPECT_NEAR(p.a, c.a, 1e-12 * c.a);
    EXPECT_NEAR(c.d * law->at(law->duration() / 2).ds, c.v, 1e-12);
    EXPECT_NEAR(c.d * law->at(0.5 * Ta).dds, c.a, 1e-12);
    EXPECT_NEAR(law->at(Ta).s * c.d, c.v * c.v / (2 * c.a), 1e-14);  // distance to reach vmax
  }
}

TEST(MotionLaw, TrapezoidTriangularCase) {
  const double d = 0.01, v = 0.5, a = 10.0;  // d < vmax^2/amax = 0.025
  const auto law = make_trapezoid(d, v, a);
  EXPECT_NEAR(law->duration(), 2.0 * std::sqrt(d / a), 1e-14);
  check_law_fd(*law, {law->duration() / 2});
  check_law_ends(*law, true, false);
  const Peaks p = law_peaks(*law, d);
  EXPECT_NEAR(p.v, std::sqrt(d * a), 1e-12);  // peak speed sqrt(d amax) < vmax
  EXPECT_LT(p.v, v);
  EXPECT_NEAR(p.a, a, 1e-12);
  // Boundary d = vmax^2/amax: both formulas agree.
  EXPECT_NEAR(make_trapezoid(0.025, v, a)->duration(), 2.0 * std::sqrt(0.025 / a), 1e-14);
}

// ---- S-curve --------------------------------------------------------------------------------

/// Closed-form duration of the rest-to-rest double S (Biagiotti & Melchiorri 2008, Sec. 3.4.1,
/// with v0 = v1 = 0), written out independently of the implementation.
double scurve_duration_bm(double h, double vmax, double amax, double jmax) {
  double Tj, Ta;
  if (vmax * jmax >= amax * amax) {
    Tj = amax / jmax;
    Ta = Tj + vmax / amax;
  } else {
    Tj = std::sqrt(vmax / jmax);
    Ta = 2 * Tj;
  }
  const double Tv = h / vmax - Ta;  // Ta = Td
  if (Tv > 0) return Ta + Ta + Tv;
  Tj = amax / jmax;  // vmax not reached: Delta = amax^4/jmax^2 + 4 h amax (v0 = v1 = 0)
  const double delta = std::pow(amax, 4) / (jmax * jmax) + 4 * h * amax;
  Ta = (amax * amax / jmax + std::sqrt(delta)) / (2 * amax);
  if (Ta >= 2 * Tj) return 2 * Ta;
  return 4 * std::cbrt(h / (2 * jmax));  // neither limit: four jerk phases, h = 2 jmax Tj^3
}

TEST(MotionLaw, ScurveLimitsAndDurationsAllCases) {
  struct Case {
    double d, v, a, j;
    double T;  // expected duration, hand-computed where the case is a standard one (0 = B&M only)
    bool v_reached, a_reached;
    const char* what;
  };
  const std::vector<Case> cases = {
      // Ch.12 ANPD line: 0.17 m, 0.2 m/s, 5 m/s^2, 200 m/s^3: Tj = 0.025, Ta = 0.065, T = 0.915
      {0.17, 0.2, 5.0, 200.0, 0.915, true, true, "Ch.12 low speed"},
      // high speed 0.5 m/s, 10 m/s^2, 400 m/s^3: Tj = 0.025, Ta = 0.075, T = 0.415
      {0.17, 0.5, 10.0, 400.0, 0.415, true, true, "Ch.12 high speed"},
      // Ch.12 NCT line: 0.164 m: T = 0.075 + 0.328 = 0.403
      {0.164, 0.5, 10.0, 400.0, 0.403, true, true, "Ch.12 NCT line"},
      // vmax jmax = 80 < amax^2 = 100: amax not reached, Ta = 2 sqrt(vmax/jmax)
      {0.17, 0.2, 10.0, 400.0, 2 * std::sqrt(0.2 / 400) + 0.17 / 0.2, true, false, "amax not"},
      // short move: vmax not reached, amax reached
      {0.02, 0.5, 10.0, 400.0, 0, false, true, "vmax not"},
      // very short move: neither reached, T = 4 cbrt(d / (2 jmax))
      {0.001, 0.5, 10.0, 400.0, 4 * std::cbrt(0.001 / 800), false, false, "neither"},
      {2.0, 1.0, 10.0, 200.0, 0, true, true, "brief's example limits"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const auto law = make_scurve(c.d, c.v, c.a, c.j);
    const double T = law->duration();
    EXPECT_NEAR(T, scurve_duration_bm(c.d, c.v, c.a, c.j), 1e-12) << law->describe();
    if (c.T > 0) {
      EXPECT_NEAR(T, c.T, 1e-12) << law->describe();
    }
    check_law_fd(*law);
    check_law_ends(*law, true, true);
    const Peaks p = law_peaks(*law, c.d);
    EXPECT_LE(p.v, c.v * (1 + 1e-12));
    EXPECT_LE(p.a, c.a * (1 + 1e-12));
    EXPECT_LE(p.j, c.j * (1 + 1e-9));
    EXPECT_GT(p.j, 0.99 * c.j);  // jerk phases always at the limit
    if (c.v_reached) {
      EXPECT_NEAR(c.d * law->at(T / 2).ds, c.v, 1e-12);
    }
    if (!c.v_reached) {
      EXPECT_LT(p.v, c.v * (1 - 1e-6));
    }
    if (c.a_reached) {
      EXPECT_NEAR(p.a, c.a, 1e-9 * c.a);
    }
    if (!c.a_reached) {
      EXPECT_LT(p.a, c.a * (1 - 1e-6));
    }
    // symmetric: s(T - t) = 1 - s(t)
    for (double t : {0.1 * T, 0.3 * T, 0.45 * T})
      EXPECT_NEAR(law->at(T - t).s, 1 - law->at(t).s, 1e-13);
  }
}

TEST(MotionLaw, ScurveDurationIsContinuousAcrossCases) {
  // Sweep the distance through all three regimes: T(d) must be continuous and increasing.
  double prev = 0;
  for (int i = 1; i <= 400; ++i) {
    const double d = 1e-4 * std::pow(1.03, i);
    const double T = make_scurve(d, 0.5, 10.0, 400.0)->duration();
    EXPECT_GT(T, prev);
    if (i > 1) {
      EXPECT_LT(T - prev, 0.05 * T + 1e-3);
    }
    prev = T;
  }
}

// ---- Kane and constant speed ----------------------------------------------------------------

TEST(MotionLaw, KaneTransitionFunctionChapter10Eq6) {
  const double T = 2.0;  // Fig. 15 of Ch.10 shows two seconds
  const auto law = make_kane(T);
  EXPECT_EQ(law->duration(), T);
  check_law_fd(*law);
  check_law_ends(*law, true, true);  // "velocity and acceleration start and finish with zero"
  // eq 6 as printed, y0 = 0.1, yf = 0.35, t0 = 1, tf = 3: y(t) = y0 + (yf - y0) s(t - t0)
  const double y0 = 0.1, yf = 0.35, t0 = 1.0, tf = 3.0;
  for (double t = t0; t <= tf; t += 0.0625) {
    const double u = (t - t0) / (tf - t0);
    const double y = y0 + (yf - y0) * u - (yf - y0) / (2 * kPi) * std::sin(2 * kPi * u);
    EXPECT_NEAR(y0 + (yf - y0) * law->at(t - t0).s, y, 1e-15);
  }
  // peaks: s' = 2/T at T/2 (twice the mean speed), |s''| = 2 pi/T^2 at T/4 and 3T/4
  EXPECT_NEAR(law->at(T / 2).ds, 2 / T, 1e-15);
  EXPECT_NEAR(law->at(T / 4).dds, 2 * kPi / (T * T), 1e-14);
  EXPECT_NEAR(law->at(3 * T / 4).dds, -2 * kPi / (T * T), 1e-14);
  const Peaks p = law_peaks(*law, 1.0);
  EXPECT_NEAR(p.v, 2 / T, 1e-9);
  EXPECT_NEAR(p.a, 2 * kPi / (T * T), 1e-6);
  EXPECT_NEAR(p.j, 4 * kPi * kPi / (T * T * T), 1e-3);  // jerk 4 pi^2/T^3, at the ends
  const double e = 1e-7;
  EXPECT_NEAR(law->at(e).dds / e, 4 * kPi * kPi / (T * T * T), 1e-5);  // jerk jumps at t = 0
  for (double t : {0.2, 0.7, 1.3}) EXPECT_NEAR(law->at(T - t).s, 1 - law->at(t).s, 1e-15);
}

TEST(MotionLaw, ConstantSpeed) {
  const auto law = make_constant_speed(0.5);
  check_law_fd(*law);
  check_law_ends(*law, false, false);
  for (double t : {0.0, 0.1, 0.25, 0.5}) {
    EXPECT_NEAR(law->at(t).s, t / 0.5, 1e-15);
    EXPECT_EQ(law->at(t).ds, 2.0);
    EXPECT_EQ(law->at(t).dds, 0.0);
  }
  EXPECT_EQ(law->at(-1e-12).ds, 0.0);  // velocity jump at the start
  EXPECT_EQ(law->at(0.5 + 1e-12).ds, 0.0);
}

TEST(MotionLaw, BadParametersNameTheParameter) {
  const double nan = std::nan("");
  const auto throws_naming = [](const std::function<void()>& f, const char* word) {
    try {
      f();
      ADD_FAILURE() << "no exception for " << word;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  throws_naming([] { make_trapezoid(0.0, 1, 1); }, "distance");
  throws_naming([] { make_trapezoid(-1.0, 1, 1); }, "distance");
  throws_naming([&] { make_trapezoid(1.0, nan, 1); }, "vmax");
  throws_naming([] { make_trapezoid(1.0, 1, 0); }, "amax");
  throws_naming([] { make_scurve(1.0, 1, 1, -1); }, "jmax");
  throws_naming([] { make_scurve(1.0, INFINITY, 1, 1); }, "vmax");
  throws_naming([&] { make_scurve(nan, 1, 1, 1); }, "distance");
  throws_naming([] { make_kane(0.0); }, "duration");
  throws_naming([&] { make_constant_speed(nan); }, "duration");
  const Pose c;
  throws_naming([&] { make_circle(c, 0.0, 0, 1, make_kane(1)); }, "radius");
  throws_naming([&] { make_circle(c, nan, 0, 1, make_kane(1)); }, "radius");
  throws_naming([&] { make_circle(c, 1.0, Vec3::Zero(), 0, 1, make_kane(1)); }, "normal");
  throws_naming([&] { make_circle(c, 1.0, 0, 0, make_kane(1)); }, "turns");
  throws_naming([&] { make_circle(c, 1.0, nan, 1, make_kane(1)); }, "start_angle");
  throws_naming([&] { make_circle(c, 1.0, 0, 1, nullptr); }, "law");
  throws_naming([&] { make_butterfly(c, nan, make_kane(1)); }, "size");
  throws_naming([&] { make_butterfly(c, 1.0, nullptr); }, "law");
  Pose bad;
  bad.position.x() = nan;
  throws_naming([&] { make_line(bad, c, make_kane(1)); }, "from");
  throws_naming([&] { make_line(c, bad, make_kane(1)); }, "to");
  Pose skewed;
  skewed.rotation(0, 1) = 0.5;
  throws_naming([&] { make_butterfly(skewed, 1.0, make_kane(1)); }, "rotation");
  throws_naming([&] { make_line(c, Pose::from_rotation_z(Vec3(1, 0, 0), 0), nullptr); }, "law");
}

// ---- trajectories: twist and acceleration against the pose ----------------------------------

/// w from R' R^T (central differences), the skew part.
Vec3 angular_velocity_fd(const Trajectory& tr, double t, double h) {
  const Mat3 Rp = tr.at(t + h).pose.rotation, Rm = tr.at(t - h).pose.rotation;
  const Mat3 W = (Rp - Rm) / (2 * h) * tr.at(t).pose.rotation.transpose();
  return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
}

void check_trajectory_fd(const Trajectory& tr, const std::vector<double>& kinks = {}) {
  const double T = tr.duration();
  const double h = 1e-6 * T;
  double vpeak = 0, wpeak = 0, apeak = 0, alpeak = 0;
  for (double t : interior_times(T, 301)) {
    const TrajectorySample x = tr.at(t);
    vpeak = std::max(vpeak, x.twist.head<3>().norm());
    wpeak = std::max(wpeak, x.twist.tail<3>().norm());
    apeak = std::max(apeak, x.acceleration.head<3>().norm());
    alpeak = std::max(alpeak, x.acceleration.tail<3>().norm());
  }
  for (double t : interior_times(T, 301)) {
    if (t - h <= 0 || t + h >= T) continue;
    const TrajectorySample x = tr.at(t), xp = tr.at(t + h), xm = tr.at(t - h);
    // rotation stays orthonormal
    EXPECT_LT((x.pose.rotation.transpose() * x.pose.rotation - Mat3::Identity()).norm(), 1e-12);
    const Vec3 v_fd = (xp.pose.position - xm.pose.position) / (2 * h);
    EXPECT_LT((v_fd - x.twist.head<3>()).norm(), 1e-6 * vpeak + 1e-12)
        << tr.describe() << " t " << t;
    const Vec3 w_fd = angular_velocity_fd(tr, t, h);
    EXPECT_LT((w_fd - x.twist.tail<3>()).norm(), 1e-6 * wpeak + 1e-10)
        << tr.describe() << " t " << t;
    if (near_any(t, kinks, h)) continue;
    const Vec6 acc_fd = (xp.twist - xm.twist) / (2 * h);
    EXPECT_LT((acc_fd.head<3>() - x.acceleration.head<3>()).norm(), 1e-6 * apeak + 1e-10)
        << tr.describe() << " t " << t;
    EXPECT_LT((acc_fd.tail<3>() - x.acceleration.tail<3>()).norm(), 1e-6 * alpeak + 1e-10)
        << tr.describe() << " t " << t;
  }
}

void expect_at_rest(const TrajectorySample& x) {
  EXPECT_EQ(x.twist.norm(), 0.0);
  EXPECT_EQ(x.acceleration.norm(), 0.0);
}

TEST(Trajectory, LineStewartPosesScurve) {
  const Pose from = Pose::from_rpy(Vec3(0.01, -0.02, 0.55), 0.05, -0.03, 0.1);
  const Pose to = Pose::from_rpy(Vec3(0.08, 0.03, 0.60), -0.04, 0.06, -0.2);
  const double d = (to.position - from.position).norm();
  const auto tr = make_line(from, to, make_scurve(d, 1.0, 10.0, 200.0));
  const double T = tr->duration();
  EXPECT_NEAR(T, make_scurve(d, 1.0, 10.0, 200.0)->duration(), 0);
  check_trajectory_fd(*tr);
  const TrajectorySample a = tr->at(0), b = tr->at(T), after = tr->at(T + 1), before = tr->at(-1);
  EXPECT_LT((a.pose.position - from.position).norm(), 1e-15);
  EXPECT_LT((a.pose.rotation - from.rotation).norm(), 1e-15);
  EXPECT_LT((b.pose.position - to.position).norm(), 1e-15);
  EXPECT_LT((b.pose.rotation - to.rotation).norm(), 1e-14);
  EXPECT_LT((after.pose.rotation - to.rotation).norm(), 1e-14);
  expect_at_rest(a);
  expect_at_rest(b);
  expect_at_rest(after);
  expect_at_rest(before);
  // the path speed limit is the physical speed of the reference point
  double vmax = 0;
  for (double t : interior_times(T)) vmax = std::max(vmax, tr->at(t).twist.head<3>().norm());
  EXPECT_LE(vmax, 1.0 * (1 + 1e-12));
  // straight: every position on the segment
  for (double t : interior_times(T, 37)) {
    const Vec3 p = tr->at(t).pose.position - from.position;
    EXPECT_LT(p.cross(to.position - from.position).norm(), 1e-15);
  }
}

TEST(Trajectory, LineChapter12AnpdMove) {
  // Ch.12: from (0.22, 0.29) to (0.37, 0.21) m, "the motion distance is 0.17m", S-curve at
  // 0.2 m/s, 5 m/s^2, 200 m/s^3.
  const Pose from = Pose::from_rotation_z(Vec3(0.22, 0.29, 0), 0);
  const Pose to = Pose::from_rotation_z(Vec3(0.37, 0.21, 0), 0);
  const double d = (to.position - from.position).norm();
  EXPECT_NEAR(d, 0.17, 1e-15);
  const auto tr = make_line(from, to, make_scurve(d, 0.2, 5.0, 200.0));
  EXPECT_NEAR(tr->duration(), 0.915, 1e-12);
  check_trajectory_fd(*tr);
  double vpeak = 0, apeak = 0;
  for (double t : interior_times(tr->duration())) {
    vpeak = std::max(vpeak, tr->at(t).twist.head<3>().norm());
    apeak = std::max(apeak, tr->at(t).acceleration.head<3>().norm());
  }
  EXPECT_NEAR(vpeak, 0.2, 1e-12);
  EXPECT_LE(apeak, 5.0 * (1 + 1e-12));
  EXPECT_GT(apeak, 4.99);
}

TEST(Trajectory, LineSchoenfliesRotatesAboutZWithTheLaw) {
  const double rz0 = 0.3, rz1 = -0.5;
  const Pose from = Pose::from_rotation_z(Vec3(0, 0, -0.8), rz0);
  const Pose to = Pose::from_rotation_z(Vec3(0.1, 0.05, -0.75), rz1);
  const auto probe = make_trapezoid(1.0, 2.0, 20.0);
  const auto tr = make_line(from, to, make_trapezoid(1.0, 2.0, 20.0));
  const double T = tr->duration();
  const double Ta = 0.1;
  check_trajectory_fd(*tr, {Ta, T - Ta});
  for (double t : interior_times(T, 41)) {
    const TrajectorySample x = tr->at(t);
    const MotionSample m = probe->at(t);
    EXPECT_NEAR(x.pose.rotation_z(), rz0 + m.s * (rz1 - rz0), 1e-14);
    EXPECT_NEAR(x.twist(5), m.ds * (rz1 - rz0), 1e-13);
    EXPECT_NEAR(x.acceleration(5), m.dds * (rz1 - rz0), 1e-12);
    EXPECT_NEAR(x.twist(3), 0.0, 1e-15);
    EXPECT_NEAR(x.twist(4), 0.0, 1e-15);
    EXPECT_NEAR(x.pose.rotation(2, 2), 1.0, 1e-15);  // stays a pure z rotation
  }
}

TEST(Trajectory, LineRotatingMoreThanHalfATurn) {
  const Pose from = Pose::from_rotation_z(Vec3(0, 0, 1), 0.2);
  const auto tr = make_line_rotating(from, Vec3(0, 0, 1), Vec3(0, 0, 3 * kPi), make_kane(1.5));
  check_trajectory_fd(*tr);
  EXPECT_NEAR(tr->at(1.5).pose.rotation_z(), 0.2 + 3 * kPi - 4 * kPi, 1e-13);
  EXPECT_NEAR(tr->at(0.75).twist(5), 3 * kPi * 2 / 1.5, 1e-12);  // peak of Kane: 2/T
  EXPECT_EQ(tr->at(0.75).twist.head<3>().norm(), 0.0);
}

TEST(Trajectory, ZeroDistanceLineIsAtRest) {
  const Pose p = Pose::from_rpy(Vec3(0.1, 0.2, 0.3), 0.1, 0.2, 0.3);
  for (const bool with_law : {false, true}) {
    const auto tr = make_line(p, p, with_law ? make_kane(1.0) : nullptr);
    EXPECT_EQ(tr->duration(), 0.0);
    for (double t : {-1.0, 0.0, 0.5, 2.0}) {
      const TrajectorySample x = tr->at(t);
      EXPECT_EQ(x.pose.position, p.position);
      EXPECT_EQ(x.pose.rotation, p.rotation);
      expect_at_rest(x);
    }
    EXPECT_NE(tr->describe().find("rest"), std::string::npos);
  }
}

TEST(Trajectory, CircleConstantSpeedChapter12) {
  // Ch.12 NCT circle: centre (0.29, 0.25), start (0.29, 0.31) (r = 0.06, start angle pi/2),
  // constant speed 0.5 m/s.
  const double r = 0.06, v = 0.5;
  const double T = 2 * kPi * r / v;
  const Pose centre = Pose::from_rotation_z(Vec3(0.29, 0.25, 0), 0.4);
  const auto tr = make_circle(centre, r, kPi / 2, 1.0, make_constant_speed(T));
  EXPECT_NEAR(tr->duration(), T, 1e-15);
  EXPECT_LT((tr->at(0).pose.position - Vec3(0.29, 0.31, 0)).norm(), 1e-15);
  EXPECT_LT((tr->at(T).pose.position - Vec3(0.29, 0.31, 0)).norm(), 1e-15);
  EXPECT_LT((tr->at(T / 4).pose.position - Vec3(0.23, 0.25, 0)).norm(),
            1e-15);  // counter-clockwise
  check_trajectory_fd(*tr);
  for (double t : interior_times(T, 101)) {
    const TrajectorySample x = tr->at(t);
    const Vec3 rr = x.pose.position - centre.position;
    EXPECT_NEAR(rr.norm(), r, 1e-15);
    EXPECT_NEAR(x.twist.head<3>().norm(), v, 1e-14);
    EXPECT_NEAR(x.twist.head<3>().dot(rr), 0.0, 1e-15);
    const Vec3 a = x.acceleration.head<3>();
    EXPECT_NEAR(a.norm(), v * v / r, 1e-12);                       // centripetal v^2/r
    EXPECT_NEAR(a.dot(rr) / r, -v * v / r, 1e-12);                 // toward the centre
    EXPECT_LT((x.pose.rotation - centre.rotation).norm(), 1e-15);  // orientation fixed
    EXPECT_EQ(x.twist.tail<3>().norm(), 0.0);
  }
  // the velocity jump of a constant-speed circle at its ends
  expect_at_rest(tr->at(-1e-9));
  EXPECT_NEAR(tr->at(1e-9).twist.head<3>().norm(), v, 1e-12);
  expect_at_rest(tr->at(T + 1e-9));
}

TEST(Trajectory, CircleTiltedClockwiseWithKane) {
  const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
  const Pose centre = Pose::from_rpy(Vec3(0.05, 0.0, 0.6), 0.1, -0.05, 0.2);
  const double r = 0.07, turns = -2.0, T = 1.2;
  const auto tr = make_circle(centre, r, Vec3(0.3, -0.2, 1.0), 0.3, turns, make_kane(T));
  check_trajectory_fd(*tr);
  expect_at_rest(tr->at(0));
  expect_at_rest(tr->at(T));
  EXPECT_LT((tr->at(0).pose.position - tr->at(T).pose.position).norm(), 1e-14);
  for (double t : interior_times(T, 51)) {
    const TrajectorySample x = tr->at(t);
    const Vec3 rr = x.pose.position - centre.position;
    EXPECT_NEAR(rr.norm(), r, 1e-15);
    EXPECT_NEAR(rr.dot(n), 0.0, 1e-15);                    // in the plane
    EXPECT_LT(rr.cross(x.twist.head<3>()).dot(n), 1e-15);  // clockwise about n
    const double speed = x.twist.head<3>().norm();
    const Vec3 er = rr / r;
    EXPECT_NEAR(x.acceleration.head<3>().dot(er), -speed * speed / r, 1e-11);  // centripetal
  }
  // peak speed: arc length times Kane's peak 2/T
  EXPECT_NEAR(tr->at(T / 2).twist.head<3>().norm(), 2 * kPi * r * 2 * 2 / T, 1e-12);
  // u axis: global x projected on the plane
  const Vec3 u = (Vec3::UnitX() - n.x() * n).normalized();
  const auto tr0 = make_circle(centre, r, n, 0.0, 1.0, make_kane(T));
  EXPECT_LT((tr0->at(0).pose.position - centre.position - r * u).norm(), 1e-15);
  // normal along x: u = global y projected
  const auto trx = make_circle(Pose(), 1.0, Vec3::UnitX(), 0.0, 1.0, make_kane(T));
  EXPECT_LT((trx->at(0).pose.position - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((trx->at(T / 2).pose.position + Vec3::UnitY()).norm(), 1e-15);  // s(T/2) = 1/2
  const auto trx4 = make_circle(Pose(), 1.0, Vec3::UnitX(), 0.0, 1.0, make_constant_speed(T));
  EXPECT_LT((trx4->at(T / 4).pose.position - Vec3::UnitZ()).norm(), 1e-15);  // v = n x u
}

TEST(Trajectory, ButterflyMatchesChapter1Eqs57And58) {
  // Ch.1 case study: P_X = 15 + 0.5 cos(0.4 pi t), P_Y = 15 + 0.5 sin(0.8 pi t), 0 <= t <= 5 s,
  // constant orientation phi = 30 deg.
  const Pose centre = Pose::from_rotation_z(Vec3(15, 15, 0), kPi / 6);
  const auto tr = make_butterfly(centre, 0.5, make_constant_speed(5.0));
  EXPECT_EQ(tr->duration(), 5.0);
  for (double t : {0.0, 0.3, 1.0, 1.25, 2.5, 3.1, 3.75, 4.6, 5.0}) {
    const TrajectorySample x = tr->at(t);
    EXPECT_NEAR(x.pose.position.x(), 15 + 0.5 * std::cos(0.4 * kPi * t), 1e-13) << t;
    EXPECT_NEAR(x.pose.position.y(), 15 + 0.5 * std::sin(0.8 * kPi * t), 1e-13) << t;
    EXPECT_EQ(x.pose.position.z(), 0.0);
    EXPECT_NEAR(x.pose.rotation_z(), kPi / 6, 1e-15);
    if (t > 0 && t < 5) {  // derivatives of eqs 57-58
      EXPECT_NEAR(x.twist(0), -0.5 * 0.4 * kPi * std::sin(0.4 * kPi * t), 1e-13);
      EXPECT_NEAR(x.twist(1), 0.5 * 0.8 * kPi * std::cos(0.8 * kPi * t), 1e-13);
      EXPECT_NEAR(x.acceleration(0), -0.5 * std::pow(0.4 * kPi, 2) * std::cos(0.4 * kPi * t),
                  1e-13);
      EXPECT_NEAR(x.acceleration(1), -0.5 * std::pow(0.8 * kPi, 2) * std::sin(0.8 * kPi * t),
                  1e-13);
    }
  }
  // crosses its centre at t = 1.25 s and 3.75 s
  EXPECT_LT((tr->at(1.25).pose.position - centre.position).norm(), 1e-14);
  EXPECT_LT((tr->at(3.75).pose.position - centre.position).norm(), 1e-14);
  check_trajectory_fd(*tr);
}

TEST(Trajectory, ButterflyWithKaneIsRestToRestAndClosed) {
  const Pose centre = Pose::from_rotation_z(Vec3(0.0, 0.0, -0.8), 0.1);
  const auto tr = make_butterfly(centre, 0.1, make_kane(1.0));
  check_trajectory_fd(*tr);
  expect_at_rest(tr->at(0));
  expect_at_rest(tr->at(1));
  EXPECT_LT((tr->at(0).pose.position - Vec3(0.1, 0, -0.8)).norm(), 1e-15);
  EXPECT_LT((tr->at(1).pose.position - Vec3(0.1, 0, -0.8)).norm(), 1e-15);
  // length: polyline of a fine sample
  const auto lin = make_butterfly(centre, 0.1, make_constant_speed(1.0));
  double L = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i)
    L += (lin->at((i + 1.0) / n).pose.position - lin->at(double(i) / n).pose.position).norm();
  EXPECT_NEAR(butterfly_length(0.1), L, 1e-9);
  EXPECT_NEAR(butterfly_length(1.0), 9.429431296943877, 1e-12);
}

// ---- model-file specs -----------------------------------------------------------------------

TEST(TrajectorySpec, LineScurveFromTheProposedSyntax) {
  // trajectory: {type: line, to: {position: [x,y,z], rotation_z: 0}, law: scurve, vmax: 1.0,
  //              amax: 10, jmax: 200}
  const Pose start = Pose::from_rotation_z(Vec3(0.0, 0.0, -0.8), 0.2);
  TrajectorySpec s;
  s.type = "line";
  s.to_position = Vec3(0.1, 0.05, -0.75);
  s.to_rotation = 0.0;
  s.law = "scurve";
  s.vmax = 1.0;
  s.amax = 10;
  s.jmax = 200;
  const auto tr = trajectory_from_spec(s, start);
  const double d = (*s.to_position - start.position).norm();
  EXPECT_NEAR(tr->duration(), make_scurve(d, 1.0, 10, 200)->duration(), 0.0);
  const TrajectorySample end = tr->at(tr->duration());
  EXPECT_LT((end.pose.position - *s.to_position).norm(), 1e-15);
  EXPECT_NEAR(end.pose.rotation_z(), 0.0, 1e-15);
  check_trajectory_fd(*tr);
  // rotation_z beyond pi is a multi-turn rotation, not wrapped
  s.to_position.reset();
  s.to_rotation = 4.0;
  s.vmax = 2.0;
  const auto rot = trajectory_from_spec(s, start);
  EXPECT_NEAR(rot->duration(), make_scurve(3.8, 2.0, 10, 200)->duration(), 1e-15);
  EXPECT_NEAR(rot->at(rot->duration() / 2).twist(5), 2.0, 1e-12);
  // zero-distance line: at rest, duration 0
  s.to_rotation = 0.2;
  EXPECT_EQ(trajectory_from_spec(s, start)->duration(), 0.0);
}

TEST(TrajectorySpec, CircleAndButterflyStartAtThePose) {
  const Pose start = Pose::from_rotation_z(Vec3(0.02, -0.01, -0.8), 0.3);
  TrajectorySpec c;
  c.type = "circle";
  c.radius = 0.05;
  c.turns = 1;
  c.law = "constant_speed";
  c.duration = 0.5;
  const auto circle = trajectory_from_spec(c, start);
  EXPECT_EQ(circle->duration(), 0.5);
  EXPECT_LT((circle->at(0).pose.position - start.position).norm(), 1e-15);
  EXPECT_LT((circle->at(0).pose.rotation - start.rotation).norm(), 1e-15);
  EXPECT_NEAR(circle->at(0.2).twist.head<3>().norm(), 2 * kPi * 0.05 / 0.5, 1e-13);
  c.start_angle = 1.0;
  c.law = "trapezoid";
  c.duration.reset();
  c.vmax = 0.5;
  c.amax = 5.0;
  const auto circle2 = trajectory_from_spec(c, start);
  EXPECT_LT((circle2->at(0).pose.position - start.position).norm(), 1e-15);
  EXPECT_NEAR(circle2->duration(), make_trapezoid(2 * kPi * 0.05, 0.5, 5.0)->duration(), 0.0);

  TrajectorySpec b;
  b.type = "butterfly";
  b.size = 0.1;
  b.law = "kane";
  b.duration = 1;
  const auto bf = trajectory_from_spec(b, start);
  EXPECT_LT((bf->at(0).pose.position - start.position).norm(), 1e-15);
  // Kane: s(T/2) = 1/2, the far end of the figure-eight, 2 size from the start
  EXPECT_LT((bf->at(0.5).pose.position - (start.position - Vec3(0.2, 0, 0))).norm(), 1e-15);
  b.centre = start.position - Vec3(0.1, 0, 0);
  EXPECT_NO_THROW(trajectory_from_spec(b, start));
}

TEST(TrajectorySpec, ErrorsNameTheKey) {
  const Pose start;
  const auto expect_key = [&](const TrajectorySpec& s, const char* key) {
    try {
      trajectory_from_spec(s, start);
      ADD_FAILURE() << "no exception for " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("trajectory.") + key), std::string::npos)
          << e.what();
    }
  };
  TrajectorySpec s;
  expect_key(s, "type");
  s.type = "spiral";
  expect_key(s, "type");
  s.type = "circle";
  s.law = "kane";
  s.duration = 1;
  expect_key(s, "radius");  // missing
  s.radius = -1;
  expect_key(s, "radius");
  s.radius = 0.1;
  s.turns = 0;
  expect_key(s, "turns");
  s.turns = 1;
  s.vmax = 1;
  expect_key(s, "vmax");  // kane takes a duration
  s.vmax.reset();
  s.centre = Vec3(1, 1, 1);
  expect_key(s, "centre");  // does not start at the pose
  s.centre.reset();
  s.size = 1;
  expect_key(s, "size");  // not a key of a circle
  s.size.reset();
  s.law = "scurve";
  s.duration.reset();
  s.vmax = 1;
  s.amax = 10;
  expect_key(s, "jmax");  // missing
  s.law = "bang_bang";
  expect_key(s, "law");
  s.law = "";
  expect_key(s, "law");
  TrajectorySpec l;
  l.type = "line";
  l.law = "kane";
  l.duration = 1;
  expect_key(l, "to");
  l.to_position = Vec3(std::nan(""), 0, 0);
  expect_key(l, "to.position");
  l.to_position = Vec3(1, 0, 0);
  l.to_rotation = 0.1;
  l.to_rpy = Vec3(0, 0, 0.1);
  expect_key(l, "to.rpy");
  l.to_rpy.reset();
  l.radius = 1;
  expect_key(l, "radius");
  l.radius.reset();
  EXPECT_NO_THROW(trajectory_from_spec(l, start));
  TrajectorySpec b;
  b.type = "butterfly";
  b.law = "constant_speed";
  b.duration = 2;
  expect_key(b, "size");
  b.size = 0.1;
  b.normal = Vec3::UnitX();
  expect_key(b, "normal");
}

}  // namespace
}  // namespace pkmfe
