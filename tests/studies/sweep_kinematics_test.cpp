// Kinematic indices over a sweep (studies/sweep_kinematics.hpp): every reachable pose gets the
// measures of kinematic_indices() at that pose against the sweep's reference (the home pose),
// bit for bit whatever the number of threads; the GDI is the plain mean of 1/kappa over equal
// cells (Ch.20 eq 36), the worst kappa the largest; an unreachable pose has none.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe {
namespace {

/// 3 x 2 positions at the Stewart home height (one column beyond reach), identity orientation.
SweepGrid stewart_grid() {
  SweepGrid g;
  g.x = {-0.02, 0.02, 0.02};
  g.y = {0.0, 0.4, 0.4};  // y = 0.4 m is unreachable
  g.z = {0.25, 0.25, 0.01};
  return g;
}

const SweepResult& stewart_sweep(int threads) {
  static SweepResult r[2];
  static bool done[2] = {false, false};
  if (!done[threads - 1]) {
    SweepOptions o;
    o.threads = threads;
    o.modes = 1;
    r[threads - 1] = run_sweep(*make_family("stewart_6ups"), stewart_grid(), o);
    done[threads - 1] = true;
  }
  return r[threads - 1];
}

TEST(SweepKinematics, EveryReachablePoseHasTheIndicesOfItsPose) {
  const SweepResult& r = stewart_sweep(1);
  const auto f = make_family("stewart_6ups");
  ASSERT_TRUE(r.kinematic_reference.ok()) << r.kinematic_reference.message;
  EXPECT_EQ(r.kinematic_reference.pose.position, f->home_pose().position);
  EXPECT_GT(r.kinematic_reference.length, 0.0);
  int reachable = 0;
  for (const SweepPoint& p : r.points) {
    if (!p.reachable) {
      EXPECT_TRUE(std::isnan(p.kinematics.condition_number)) << p.index;
      EXPECT_FALSE(p.kinematics.singular());
      continue;
    }
    ++reachable;
    const KinematicIndices k = kinematic_indices(*f, p.pose, r.kinematic_reference);
    ASSERT_TRUE(k.ok()) << k.message;
    EXPECT_EQ(p.kinematics.condition_number, k.measures.condition_number) << p.index;
    EXPECT_EQ(p.kinematics.inverse_distance, k.measures.inverse_distance) << p.index;
    EXPECT_GE(p.kinematics.condition_number, 1.0);
  }
  EXPECT_EQ(reachable, 3);
}

TEST(SweepKinematics, ThreadsDoNotChangeTheIndices) {
  const SweepResult& a = stewart_sweep(1);
  const SweepResult& b = stewart_sweep(2);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (const KinematicMeasureField& f : kinematic_measure_fields()) {
      const double x = a.points[i].kinematics.*f.value, y = b.points[i].kinematics.*f.value;
      if (std::isnan(x))
        EXPECT_TRUE(std::isnan(y));
      else
        EXPECT_EQ(x, y) << i << " " << f.name;
    }
}

TEST(SweepKinematics, GdiIsTheMeanOfTheInverseConditionNumber) {
  const SweepResult& r = stewart_sweep(1);
  const SweepKinematicSummary s = sweep_kinematic_summary(r);
  double sum = 0.0, worst = 0.0, lo = 1.0, hi = 0.0;
  int n = 0;
  for (const SweepPoint& p : r.points)
    if (p.valid()) {
      sum += 1.0 / p.kinematics.condition_number;
      worst = std::max(worst, p.kinematics.condition_number);
      lo = std::min(lo, p.kinematics.dexterity);
      hi = std::max(hi, p.kinematics.dexterity);
      ++n;
    }
  ASSERT_EQ(n, 3);
  EXPECT_NEAR(s.gdi, sum / n, 1e-15);
  EXPECT_NEAR(s.uniformity, lo / hi, 1e-15);
  const auto kappa = std::find_if(s.indices.begin(), s.indices.end(),
                                  [](const auto& st) { return st.name == "condition_number"; });
  ASSERT_NE(kappa, s.indices.end());
  EXPECT_EQ(kappa->worst, worst);
  EXPECT_EQ(s.direct_singular + s.inverse_singular, 0);  // a small, regular workspace
}

TEST(SweepKinematics, BadToleranceIsRefused) {
  SweepOptions o;
  o.kinematics.singular_tolerance = -0.1;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace pkmfe
