/// Workspace sweeps: per-thread refill across poses equals fresh builds, thread count does not
/// change the results, the global index of a uniform grid is the plain mean (Ch.5 eq 51).
#include "solver/sweep.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <memory>

#include "elements/error.hpp"
#include "solver/analysis.hpp"

namespace pkmfe {
namespace {

/// 3 x 3 x 2 interior grid around the Schoenflies home pose (z = -0.70 m).
SweepGrid small_grid() {
  SweepGrid g;
  g.x = {-0.06, 0.06, 0.06};
  g.y = {-0.06, 0.06, 0.06};
  g.z = {-0.72, -0.68, 0.04};
  return g;
}

std::unique_ptr<Family> family() { return make_family("schonflies_4leg"); }

/// Shared sweep results (computed once for the whole suite: each costs seconds).
const SweepResult& sweep_with(int threads) {
  static SweepResult r1, r2;
  static bool done1 = false, done2 = false;
  SweepResult& r = threads == 1 ? r1 : r2;
  bool& done = threads == 1 ? done1 : done2;
  if (!done) {
    SweepOptions o;
    o.threads = threads;
    r = run_sweep(*family(), small_grid(), o);
    done = true;
  }
  return r;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

TEST(SweepGrid, RangesIncludeMaxWithinHalfAStepAndIndexRoundTrips) {
  EXPECT_EQ((SweepRange{0.0, 1.0, 0.1}).count(), 11);
  EXPECT_EQ((SweepRange{0.0, 1.0 - 1e-12, 0.1}).count(), 11);
  EXPECT_EQ((SweepRange{0.0, 1.0, 0.3}).count(), 4);
  EXPECT_EQ((SweepRange{0.5, 0.5, 0.1}).count(), 1);
  SweepGrid g = small_grid();
  g.rotations_z = {0.0, 0.1};
  EXPECT_EQ(g.size(), 36);
  for (int i = 0; i < g.size(); ++i) {
    int ix, iy, iz, ir;
    g.coordinates(i, ix, iy, iz, ir);
    EXPECT_EQ(g.index(ix, iy, iz, ir), i);
    EXPECT_NEAR(g.pose(i).rotation_z(), g.rotations_z[ir], 1e-14);
    EXPECT_NEAR(g.pose(i).position.z(), g.z.value(iz), 1e-14);
  }
  g.x.step = 0.0;
  EXPECT_THROW(g.validate(), InputError);
  SweepOptions o;
  o.modes = 0;
  EXPECT_THROW(run_sweep(*family(), small_grid(), o), InputError);
}

TEST(SweepRun, EveryPoseEqualsAFreshSystemAndNoSymbolicRework) {
  const auto f = family();
  const SweepResult& r = sweep_with(1);
  ASSERT_EQ(static_cast<int>(r.points.size()), 18);
  EXPECT_EQ(r.computed, 18);
  EXPECT_EQ(r.reachable, 18);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(r.systems_built, 1);
  EXPECT_EQ(r.rebuilds, 0);
  for (const SweepPoint& p : r.points) {
    ASSERT_TRUE(p.valid()) << p.index << ": " << p.reason << p.message;
    ASSERT_EQ(p.frequencies_hz.size(), 3);
    const Model m = f->build(p.pose);
    System fresh(m);
    EigenOptions eo;
    eo.modes = 3;
    const ModalResult mr = solve_modal(fresh, eo);
    ASSERT_TRUE(mr.ok) << mr.message;
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(rel(p.frequencies_hz(k), mr.frequencies_hz(k)), 1e-9) << p.index << " f" << k;
    const CartesianStiffnessResult ks =
        cartesian_stiffness(fresh, DofOwner::body(f->platform_body(m)));
    ASSERT_TRUE(ks.ok);
    Eigen::SelfAdjointEigenSolver<Mat3> es(Mat3(ks.K.topLeftCorner<3, 3>()));
    EXPECT_LT(rel(p.kmin, es.eigenvalues()(0)), 1e-9) << p.index;
    EXPECT_GT(p.kmin, 0.0);
    EXPECT_FALSE(p.singular);  // interior, away from singularities
  }
}

TEST(SweepRun, OneAndTwoThreadsGiveTheSameResults) {
  const SweepResult& a = sweep_with(1);
  const SweepResult& b = sweep_with(2);
  EXPECT_EQ(b.threads, 2);
  EXPECT_EQ(b.rebuilds, 0);
  EXPECT_LE(b.systems_built, 2);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const SweepPoint &p = a.points[i], &q = b.points[i];
    EXPECT_EQ(p.index, q.index);
    EXPECT_EQ(p.reachable, q.reachable);
    EXPECT_EQ(p.singular, q.singular);
    EXPECT_EQ(p.ok, q.ok);
    ASSERT_EQ(p.frequencies_hz.size(), q.frequencies_hz.size());
    for (int k = 0; k < p.frequencies_hz.size(); ++k)
      EXPECT_LT(rel(q.frequencies_hz(k), p.frequencies_hz(k)), 1e-9);
    EXPECT_LT(rel(q.kmin, p.kmin), 1e-9);
  }
  RecordProperty("poses_per_s_1", std::to_string(a.poses_per_s));
  RecordProperty("poses_per_s_2", std::to_string(b.poses_per_s));
  std::cout << "[ sweep    ] 1 thread: " << a.summary()
            << "\n[ sweep    ] 2 threads: " << b.summary() << "\n";
}

TEST(SweepRun, GlobalIndexOfAUniformGridIsTheMean) {
  const SweepResult& r = sweep_with(1);
  double s1 = 0, sk = 0;
  int n = 0;
  for (const SweepPoint& p : r.points)
    if (p.valid()) {
      s1 += p.f1();
      sk += p.kmin;
      ++n;
    }
  ASSERT_GT(n, 0);
  EXPECT_NEAR(global_index_f1(r), s1 / n, 1e-12 * s1 / n);
  EXPECT_NEAR(global_index_kmin(r), sk / n, 1e-12 * sk / n);
  EXPECT_NEAR(global_index(r, [](const SweepPoint&) { return 2.0; }), 2.0, 1e-15);
}

TEST(SweepRun, FarPosesAreUnreachableWithAReason) {
  SweepGrid g;
  g.x = {0.0, 0.0, 1.0};
  g.y = {0.0, 0.0, 1.0};
  g.z = {-1.3, -0.7, 0.6};  // -1.3 beyond reach, -0.7 home
  SweepOptions o;
  o.threads = 1;
  const SweepResult r = run_sweep(*family(), g, o);
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_FALSE(r.points[0].reachable);
  EXPECT_FALSE(r.points[0].reason.empty());
  EXPECT_TRUE(r.points[1].valid());
  EXPECT_EQ(r.reachable, 1);
  // A single reachable cell: Omega_1 is its f1.
  EXPECT_DOUBLE_EQ(global_index_f1(r), r.points[1].f1());
}

TEST(SweepRun, SkippedIndicesAreNotComputedAndProgressCountsTheRest) {
  SweepOptions o;
  o.threads = 2;
  o.skip = {0, 3, 17, 99};
  int calls = 0, last_done = 0, last_total = 0;
  o.progress = [&](int done, int total, double rate) {
    ++calls;  // serialised by the sweep's mutex
    EXPECT_GE(rate, 0.0);
    last_done = std::max(last_done, done);
    last_total = total;
  };
  const SweepResult r = run_sweep(*family(), small_grid(), o);
  EXPECT_EQ(r.computed, 15);
  EXPECT_EQ(calls, 15);
  EXPECT_EQ(last_done, 15);
  EXPECT_EQ(last_total, 15);
  for (int i : {0, 3, 17}) {
    EXPECT_TRUE(r.points[i].skipped);
    EXPECT_FALSE(r.points[i].valid());
    EXPECT_EQ(r.points[i].frequencies_hz.size(), 0);
  }
  const SweepResult& full = sweep_with(1);
  for (const SweepPoint& p : r.points)
    if (!p.skipped) {
      ASSERT_TRUE(p.valid());
      EXPECT_LT(rel(p.f1(), full.points[p.index].f1()), 1e-9);
    }
}

TEST(SweepRun, AMechanismIsFlaggedSingularNotFailed) {
  auto f = family();
  f->set_parameter("actuator_mode", 0);  // passive actuators: the platform is free (mobility 4)
  SweepGrid g;
  g.z = {-0.70, -0.70, 1.0};
  SweepOptions o;
  o.threads = 1;
  const SweepResult r = run_sweep(*f, g, o);
  ASSERT_EQ(r.points.size(), 1u);
  const SweepPoint& p = r.points[0];
  EXPECT_TRUE(p.reachable);
  EXPECT_TRUE(p.ok) << p.message;
  EXPECT_TRUE(p.singular);
  EXPECT_EQ(p.kmin, 0.0);
  EXPECT_NEAR(p.f1(), 0.0, 1e-3);
  EXPECT_EQ(r.failed, 0);
  EXPECT_EQ(r.singular, 1);
}

TEST(SweepRun, PostPassFlagsCellsFarBelowTheMaximum) {
  // With a ratio close to 1 every cell but the stiffest ones falls below ratio * max.
  SweepOptions o;
  o.threads = 1;
  o.singular_ratio = 0.999999;
  const SweepResult r = run_sweep(*family(), small_grid(), o);
  EXPECT_GT(r.singular, 0);
  for (const SweepPoint& p : r.points)
    if (p.singular) {
      EXPECT_TRUE(p.f1() < o.singular_ratio * r.max_f1 || p.kmin < o.singular_ratio * r.max_kmin);
      EXPECT_NE(p.message.find("near-singular"), std::string::npos);
    }
}

}  // namespace
}  // namespace pkmfe
