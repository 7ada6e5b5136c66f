/// Workspace sweeps: per-thread refill across poses equals fresh builds, thread count does not
/// change the results, the global index of a uniform grid is the plain mean (Ch.5 eq 51); a
/// sweep stopped part-way (cancel, max_poses) and resumed with skip + merge_sweep_points()
/// equals one uninterrupted run.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/studies/sweep.hpp>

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
    ASSERT_TRUE(mr.ok()) << mr.message;
    for (int k = 0; k < 3; ++k)
      EXPECT_LT(rel(p.frequencies_hz(k), mr.frequencies_hz(k)), 1e-9) << p.index << " f" << k;
    const CartesianStiffnessResult ks =
        cartesian_stiffness(fresh, DofOwner::body(f->platform_body(m)));
    ASSERT_TRUE(ks.ok());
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
    EXPECT_EQ(p.ok(), q.ok());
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

TEST(SweepRun, ResultsAreAFunctionOfThePoseAloneBitForBit) {
  // The grid of examples/schonflies_sweep.yaml: its refills rebuild the elimination at some
  // poses, which made a pose's last digits depend on the poses its thread computed before.
  SweepGrid g;
  g.x = {-0.15, 0.15, 0.05};
  g.y = {-0.15, 0.15, 0.05};
  g.z = {-0.80, -0.60, 0.05};
  SweepOptions o;
  o.threads = 1;
  const SweepResult one = run_sweep(*family(), g, o);
  o.threads = 2;
  const SweepResult two = run_sweep(*family(), g, o);
  o.threads = 1;
  for (int i = 0; i < g.size(); ++i)
    if (i % 7 != 3) o.skip.insert(i);  // every 7th pose alone, with other neighbours
  const SweepResult sparse = run_sweep(*family(), g, o);
  ASSERT_EQ(one.points.size(), two.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    const SweepPoint& p = one.points[i];
    for (const SweepPoint* q : {&two.points[i], &sparse.points[i]}) {
      if (q->skipped) continue;
      ASSERT_EQ(p.frequencies_hz.size(), q->frequencies_hz.size()) << i;
      for (int k = 0; k < p.frequencies_hz.size(); ++k)
        EXPECT_EQ(p.frequencies_hz(k), q->frequencies_hz(k)) << i << " f" << k;  // bit for bit
      if (!std::isnan(p.kmin)) {
        EXPECT_EQ(p.kmin, q->kmin) << i;
      }
    }
  }
  std::cout << "[ sweep    ] " << one.summary() << ", " << one.systems_built << " systems built, "
            << one.rebuilds << " rebuilds\n";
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
  EXPECT_TRUE(p.ok()) << p.message;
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

/// Points of two results agree: flags exactly, numbers to 1e-9 (refill vs fresh systems).
void expect_same_points(const SweepResult& a, const SweepResult& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const SweepPoint &p = a.points[i], &q = b.points[i];
    EXPECT_EQ(p.index, q.index);
    EXPECT_EQ(p.skipped, q.skipped) << i;
    EXPECT_EQ(p.reachable, q.reachable) << i;
    EXPECT_EQ(p.ok(), q.ok()) << i;
    EXPECT_EQ(p.singular, q.singular) << i;
    EXPECT_EQ(p.message, q.message) << i;
    ASSERT_EQ(p.frequencies_hz.size(), q.frequencies_hz.size()) << i;
    for (int k = 0; k < p.frequencies_hz.size(); ++k)
      EXPECT_LT(rel(q.frequencies_hz(k), p.frequencies_hz(k)), 1e-9) << i << " f" << k;
    EXPECT_LT(rel(q.kmin, p.kmin), 1e-9) << i;
    EXPECT_EQ(p.pose.position, q.pose.position) << i;
  }
  EXPECT_EQ(a.computed, b.computed);
  EXPECT_EQ(a.reachable, b.reachable);
  EXPECT_EQ(a.singular, b.singular);
  EXPECT_EQ(a.failed, b.failed);
  EXPECT_LT(rel(a.max_f1, b.max_f1), 1e-9);
  EXPECT_LT(rel(global_index_f1(a), global_index_f1(b)), 1e-9);
}

TEST(SweepResume, CancelStopsAfterThePosesInFlightAndTheResumedMapEqualsOneRun) {
  const SweepResult& full = sweep_with(1);
  const int n = small_grid().size();

  // Run 1: cancelled once 5 poses are done, on 2 threads (at most one more pose in flight).
  std::atomic<int> seen{0};
  std::vector<SweepPoint> first;
  SweepOptions o;
  o.threads = 2;
  o.on_point = [&](const SweepPoint& p) {  // serialised
    first.push_back(p);
    seen.store(static_cast<int>(first.size()));
  };
  o.cancel = [&] { return seen.load() >= 5; };
  const SweepResult r1 = run_sweep(*family(), small_grid(), o);
  EXPECT_TRUE(r1.stopped);
  EXPECT_GE(r1.computed, 5);
  EXPECT_LE(r1.computed, 5 + o.threads - 1);
  EXPECT_EQ(r1.pending, n - r1.computed);
  EXPECT_EQ(static_cast<int>(first.size()), r1.computed);
  EXPECT_NE(r1.summary().find("stopped with"), std::string::npos);
  std::set<int> done;
  for (const SweepPoint& p : first) done.insert(p.index);
  for (const SweepPoint& p : r1.points) EXPECT_EQ(p.skipped, done.count(p.index) == 0) << p.index;

  // Run 2: the rest.
  SweepOptions o2;
  o2.threads = 2;
  o2.skip = done;
  int calls = 0;
  o2.on_point = [&](const SweepPoint&) { ++calls; };
  SweepResult r2 = run_sweep(*family(), small_grid(), o2);
  EXPECT_FALSE(r2.stopped);
  EXPECT_EQ(r2.pending, 0);
  EXPECT_EQ(r2.computed, n - static_cast<int>(done.size()));
  EXPECT_EQ(calls, r2.computed);
  merge_sweep_points(r2, first, o2.singular_ratio);
  expect_same_points(full, r2);

  // A pose computed by both runs, an index outside the grid.
  EXPECT_THROW(merge_sweep_points(r2, first, o2.singular_ratio), InputError);
  SweepPoint far;
  far.index = n;
  SweepResult r3 = r1;
  EXPECT_THROW(merge_sweep_points(r3, {far}, 0.05), InputError);
}

TEST(SweepResume, MaxPosesComputesExactlyNThenTimeSlicesCompleteTheMap) {
  const SweepResult& full = sweep_with(1);
  const int n = small_grid().size();
  std::vector<SweepPoint> earlier;
  std::set<int> skip;
  int slices = 0;
  SweepResult last;
  for (;;) {  // slices of 7 poses, like `pkmfe sweep --resume --max-poses 7` in a batch loop
    SweepOptions o;
    o.threads = 2;
    o.max_poses = 7;
    o.skip = skip;
    int last_total = 0;
    o.progress = [&](int, int total, double) { last_total = total; };
    std::vector<SweepPoint> now;
    o.on_point = [&](const SweepPoint& p) { now.push_back(p); };
    last = run_sweep(*family(), small_grid(), o);
    ++slices;
    const int expect = std::min(7, n - static_cast<int>(skip.size()));
    EXPECT_EQ(last.computed, expect);
    EXPECT_EQ(static_cast<int>(now.size()), expect);
    EXPECT_EQ(last_total, expect);
    if (!last.stopped) break;
    EXPECT_EQ(last.pending, n - static_cast<int>(skip.size()) - 7);
    for (const SweepPoint& p : now) {
      skip.insert(p.index);
      earlier.push_back(p);
    }
    ASSERT_LT(slices, 10);
  }
  EXPECT_EQ(slices, 3);  // 7 + 7 + 4
  merge_sweep_points(last, earlier, SweepOptions().singular_ratio);
  expect_same_points(full, last);

  SweepOptions bad;
  bad.max_poses = -1;
  EXPECT_THROW(bad.validate(), InputError);
}

TEST(SweepResume, NearSingularFlagsOfAMergedMapUseTheMaximaOfAllRuns) {
  // Three cells computed in two runs: f1 = 1 Hz in the first, 100 and 50 Hz in the second.
  // Alone, the first run's cell is its own maximum; merged, 1 < 0.05 x 100 flags it.
  SweepResult r;
  r.grid.x = {0.0, 0.2, 0.1};
  r.modes = 1;
  const double f1[3] = {1.0, 100.0, 50.0};
  for (int i = 0; i < 3; ++i) {
    SweepPoint p;
    p.index = i;
    p.pose = r.grid.pose(i);
    p.reachable = true;
    p.status = Status::ok;
    p.frequencies_hz = VecX::Constant(1, f1[i]);
    p.kmin = 1e6;
    r.points.push_back(p);
  }
  SweepResult part = r;
  part.points[1].skipped = part.points[2].skipped = true;
  finish_sweep(part, 0.05);
  EXPECT_FALSE(part.points[0].singular);
  EXPECT_EQ(part.computed, 1);

  SweepResult rest = r;
  rest.points[0].skipped = true;
  merge_sweep_points(rest, {r.points[0]}, 0.05);
  EXPECT_EQ(rest.computed, 3);
  EXPECT_TRUE(rest.points[0].singular);
  EXPECT_FALSE(rest.points[1].singular);
  EXPECT_FALSE(rest.points[2].singular);
  EXPECT_EQ(rest.singular, 1);
  EXPECT_DOUBLE_EQ(rest.max_f1, 100.0);
}

}  // namespace
}  // namespace pkmfe
