/// BLAS thread control: with OpenBLAS loaded (Debian's libopenblas0-pthread selected by the
/// BLAS alternatives) the count can be set, a scope for W > 1 workers sets one thread and
/// restores the previous count, W <= 1 leaves it, OPENBLAS_NUM_THREADS is never overridden,
/// and a sweep on two worker threads runs its poses with one BLAS thread. Without OpenBLAS
/// every control is a no-op reporting one thread.
#include <gtest/gtest.h>

#include <cstdlib>
#include <mutex>
#include <pkmfe/solver/blas_threads.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <set>

namespace pkmfe {
namespace {

/// Skips the test unless OpenBLAS's controls are present and the user left them to us.
#define REQUIRE_CONTROLLABLE_BLAS()                                                      \
  do {                                                                                   \
    if (!blas_threads_controllable()) GTEST_SKIP() << "the loaded BLAS is not OpenBLAS"; \
    if (blas_threads_set_by_user()) GTEST_SKIP() << "OPENBLAS_NUM_THREADS is set";       \
  } while (0)

TEST(BlasThreads, WithoutOpenBlasEveryControlIsANoOp) {
  if (blas_threads_controllable()) GTEST_SKIP() << "OpenBLAS is loaded";
  EXPECT_EQ(blas_threads(), 1);
  EXPECT_FALSE(set_blas_threads(2));
  const ScopedBlasThreads scope(4);
  EXPECT_EQ(blas_threads(), 1);
}

TEST(BlasThreads, SetAndReadBack) {
  REQUIRE_CONTROLLABLE_BLAS();
  const int before = blas_threads();
  set_blas_threads(2);
  EXPECT_EQ(blas_threads(), 2);
  EXPECT_FALSE(set_blas_threads(2));  // unchanged: no call
  EXPECT_TRUE(set_blas_threads(1));
  EXPECT_EQ(blas_threads(), 1);
  EXPECT_FALSE(set_blas_threads(0));  // invalid: ignored
  EXPECT_EQ(blas_threads(), 1);
  set_blas_threads(before);
  EXPECT_NE(blas_description().find("OpenBLAS"), std::string::npos) << blas_description();
}

TEST(BlasThreads, ScopeForSeveralWorkersSetsOneThreadAndRestores) {
  REQUIRE_CONTROLLABLE_BLAS();
  const int before = blas_threads();
  set_blas_threads(2);
  {
    const ScopedBlasThreads scope(2);
    EXPECT_EQ(blas_threads(), 1);
  }
  EXPECT_EQ(blas_threads(), 2);
  {
    const ScopedBlasThreads scope(1);  // one worker: the BLAS keeps its threads
    EXPECT_EQ(blas_threads(), 2);
  }
  set_blas_threads(before);
}

TEST(BlasThreads, TheUsersOpenBlasNumThreadsIsNeverOverridden) {
  if (!blas_threads_controllable()) GTEST_SKIP() << "the loaded BLAS is not OpenBLAS";
  const char* old = std::getenv("OPENBLAS_NUM_THREADS");
  const std::string saved = old != nullptr ? old : "";
  const int before = blas_threads();
  setenv("OPENBLAS_NUM_THREADS", "2", 1);
  EXPECT_FALSE(set_blas_threads(before == 1 ? 2 : 1));
  {
    const ScopedBlasThreads scope(4);
    EXPECT_EQ(blas_threads(), before);
  }
  if (old != nullptr) {
    setenv("OPENBLAS_NUM_THREADS", saved.c_str(), 1);
  } else {
    unsetenv("OPENBLAS_NUM_THREADS");
  }
  EXPECT_EQ(blas_threads(), before);
}

TEST(BlasThreads, ASweepOnTwoWorkersRunsItsPosesOnOneBlasThread) {
  REQUIRE_CONTROLLABLE_BLAS();
  const int before = blas_threads();
  set_blas_threads(2);
  SweepGrid g;
  g.x = {-0.06, 0.06, 0.12};
  g.y = {-0.06, 0.06, 0.12};
  g.z = {-0.70, -0.70, 0.04};
  SweepOptions o;
  o.threads = 2;
  std::mutex m;
  std::set<int> seen;
  o.on_point = [&](const SweepPoint&) {
    const std::lock_guard<std::mutex> lock(m);
    seen.insert(blas_threads());
  };
  const SweepResult r = run_sweep(*make_family("schonflies_4leg"), g, o);
  EXPECT_EQ(r.threads, 2);
  EXPECT_EQ(seen, std::set<int>{1});
  EXPECT_EQ(blas_threads(), 2);  // restored after the sweep
  set_blas_threads(before);
}

}  // namespace
}  // namespace pkmfe
