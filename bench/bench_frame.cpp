/// \file bench_frame.cpp
/// Cost per stage of a 3D steel space frame of N beam elements (bench/frame_model.hpp), for
/// N = 1e2 .. 1e5: assembly setup (System construction), numeric refill, CHOLMOD symbolic
/// analysis and numeric factorisation of K, one application of the shift-invert operator, and
/// the 10-mode eigen solve (solve_modal), with the ratio of the modal total to one numeric
/// factorisation of the same K. Results and how to run it: docs/performance.md.
///
/// Benchmark names are "<shape>/N:<target>/<stage>", e.g. "block/N:10000/factorize". Extra
/// options (stripped before Google Benchmark sees the arguments):
///   --sizes=100,1000,...   element-count targets (default 100,1000,10000,100000)
///   --shapes=block,bar     lattice shapes (default block,bar)
///   --smoke                one iteration per benchmark (the bench-smoke test)
///   --ordering=automatic   CHOLMOD ordering of the analyze/factorize benchmarks and of their
///                          reported nnz(L) and flops: automatic (= default: CHOLMOD's suite,
///                          as CholmodFactor), amd, metis, nesdis; the System's own factors
///                          (solve_modal, the pipeline, whose nnz(L), flops and ordering are
///                          those of its factor of K) always use CHOLMOD's default suite
///   --pipeline             instead of the benchmarks: once per case, what `pkmfe solve` does
///                          for a 10-mode modal analysis (model, System, mobility check with
///                          the L L' of K, solve_modal), with wall and CPU time, system time,
///                          page faults, peak and current RSS per stage (stderr) and the
///                          operator-solve share of the modal time, one Markdown row per case
///                          on stdout
///   --ncv=30 --nocheck     EigenOptions of the pipeline (ncv, check_missing_modes = false)
///   --reuse                the pipeline's modes on K's factor at shift 0, as `pkmfe solve` does
///                          without a shift in the file (no factor of K - sigma M)
#include <benchmark/benchmark.h>
#include <cholmod.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <optional>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/blas_threads.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/mobility.hpp>
#include <pkmfe/solver/system.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bench/frame_model.hpp"

namespace {

using pkmfe::CholmodFactor;
using pkmfe::EigenOptions;
using pkmfe::Model;
using pkmfe::SparseMat;
using pkmfe::System;
using pkmfe::VecX;
using pkmfe::bench::FrameShape;
using pkmfe::bench::FrameSpec;
using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the process, s (all threads): with the machine shared, a proxy for the
/// wall-clock time on a quiet one.
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Wall-clock and CPU time per iteration of a timed loop.
struct Timing {
  double wall = 0.0, cpu = 0.0;
};

class Stopwatch {
 public:
  Stopwatch() : t0_(Clock::now()), c0_(cpu_seconds()) {}
  Timing per(long long iterations) const {
    const double n = static_cast<double>(std::max<long long>(1, iterations));
    return {seconds_since(t0_) / n, (cpu_seconds() - c0_) / n};
  }

 private:
  Clock::time_point t0_;
  double c0_;
};

/// Fill-reducing orderings of --ordering: CHOLMOD's default suite (what CholmodFactor uses:
/// AMD, then METIS too when AMD's fill is high, the better kept) or one method forced.
enum class Ordering { automatic, amd, metis, nesdis };

/// The ordering of the analyze / factorize stages and of the reported nnz(L) and flops.
Ordering g_ordering = Ordering::automatic;

/// CHOLMOD's ordering methods for `ordering`.
void set_cholmod_ordering(cholmod_common& c, Ordering ordering) {
  c.nmethods = ordering == Ordering::automatic ? 0 : 1;
  c.method[0].ordering = ordering == Ordering::amd     ? CHOLMOD_AMD
                         : ordering == Ordering::metis ? CHOLMOD_METIS
                                                       : CHOLMOD_NESDIS;
}

/// A cholmod_sparse header (stype = 1) over an upper-triangular Eigen matrix.
cholmod_sparse upper_view(const SparseMat& U) {
  cholmod_sparse A;
  A.nrow = static_cast<std::size_t>(U.rows());
  A.ncol = static_cast<std::size_t>(U.cols());
  A.nzmax = static_cast<std::size_t>(U.nonZeros());
  A.p = const_cast<int*>(U.outerIndexPtr());
  A.i = const_cast<int*>(U.innerIndexPtr());
  A.nz = nullptr;
  A.x = const_cast<double*>(U.valuePtr());
  A.z = nullptr;
  A.stype = 1;
  A.itype = CHOLMOD_INT;
  A.xtype = CHOLMOD_REAL;
  A.dtype = CHOLMOD_DOUBLE;
  A.sorted = 1;
  A.packed = 1;
  return A;
}

std::string ordering_name(int o) {
  return o == CHOLMOD_AMD      ? "amd"
         : o == CHOLMOD_METIS  ? "metis"
         : o == CHOLMOD_NESDIS ? "nesdis"
         : o == CHOLMOD_COLAMD ? "colamd"
                               : "other";
}

/// A supernodal CHOLMOD L L' of K with the ordering of --ordering (settings otherwise as
/// CholmodFactor's for large matrices), for the analyze / factorize stages.
class OrderedFactor {
 public:
  explicit OrderedFactor(const SparseMat& K) : U_(K.triangularView<Eigen::Upper>()) {
    cholmod_start(&c_);
    c_.print = 0;
    c_.supernodal = CHOLMOD_SUPERNODAL;
    c_.final_ll = 1;
    set_cholmod_ordering(c_, g_ordering);
    A_ = upper_view(U_);
  }
  ~OrderedFactor() {
    if (L_ != nullptr) cholmod_free_factor(&L_, &c_);
    cholmod_finish(&c_);
  }
  OrderedFactor(const OrderedFactor&) = delete;
  OrderedFactor& operator=(const OrderedFactor&) = delete;

  void analyze() {
    if (L_ != nullptr) cholmod_free_factor(&L_, &c_);
    L_ = cholmod_analyze(&A_, &c_);
    if (L_ == nullptr) throw std::runtime_error("cholmod_analyze failed");
  }
  bool factorize() { return cholmod_factorize(&A_, L_, &c_) != 0 && c_.status == CHOLMOD_OK; }
  std::string ordering() const { return L_ != nullptr ? ordering_name(L_->ordering) : ""; }

 private:
  SparseMat U_;
  cholmod_common c_;
  cholmod_sparse A_;
  cholmod_factor* L_ = nullptr;
};

/// What CHOLMOD's analysis predicts for the numeric factorisation of K (supernodal, the
/// ordering of --ordering).
struct FactorStats {
  double lnz = 0.0;    ///< nonzeros of L
  double flops = 0.0;  ///< floating-point operations of the numeric factorisation
  std::string ordering;
};

FactorStats factor_stats(const SparseMat& K) {
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.supernodal = CHOLMOD_SUPERNODAL;
  set_cholmod_ordering(c, g_ordering);
  const SparseMat U = K.triangularView<Eigen::Upper>();
  cholmod_sparse A = upper_view(U);
  FactorStats s;
  cholmod_factor* L = cholmod_analyze(&A, &c);
  if (L != nullptr) {
    s.lnz = c.lnz;
    s.flops = c.fl;
    s.ordering = ordering_name(c.method[c.selected].ordering);
    cholmod_free_factor(&L, &c);
  }
  cholmod_finish(&c);
  return s;
}

/// One benchmark case: a lattice shape and a target element count.
struct Case {
  FrameShape shape;
  long long target;
  std::string key() const {
    return std::string(pkmfe::bench::shape_name(shape)) + "/N:" + std::to_string(target);
  }
};

/// The model and system of the case being benchmarked. Only one case is kept at a time (the
/// benchmarks of one case are registered together), so that memory stays bounded.
struct CaseData {
  std::string key;
  FrameSpec spec;
  Model model;
  std::unique_ptr<System> system;
  FactorStats stats;
  /// Per-repetition means of the factorize benchmark, wall-clock and CPU, s.
  std::vector<double> factorize_wall, factorize_cpu;
};

std::unique_ptr<CaseData> g_data;

CaseData& data_for(const Case& c) {
  if (g_data && g_data->key == c.key()) return *g_data;
  g_data.reset();  // free the previous case first
  auto d = std::make_unique<CaseData>();
  d->key = c.key();
  d->spec = pkmfe::bench::frame_for_elements(c.target, c.shape);
  d->model = pkmfe::bench::make_frame(d->spec);
  d->system = std::make_unique<System>(d->model);
  d->stats = factor_stats(d->system->K());
  g_data = std::move(d);
  return *g_data;
}

void set_common_counters(benchmark::State& state, const CaseData& d) {
  const System& s = *d.system;
  state.counters["N"] = static_cast<double>(d.model.beams().size());
  state.counters["dofs"] = s.reduced_dofs();
  state.counters["nnzK"] = static_cast<double>(s.K().nonZeros());
  state.counters["nnzL"] = d.stats.lnz;
  state.counters["GFlop"] = d.stats.flops * 1e-9;
  std::ostringstream label;
  label << d.spec.nx << "x" << d.spec.ny << "x" << d.spec.nz << " " << d.stats.ordering;
  state.SetLabel(label.str());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 == 1 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// ---- stages ----------------------------------------------------------------------------------

/// (a) System construction: DOF map, constraint elimination, pattern, scatter, first fill.
void bm_setup(benchmark::State& state, Case c) {
  CaseData& d = data_for(c);
  std::optional<System> sys;
  for (auto _ : state) {
    state.PauseTiming();
    sys.reset();
    state.ResumeTiming();
    sys.emplace(d.model);
    benchmark::DoNotOptimize(sys->K().valuePtr());
  }
  set_common_counters(state, d);
}

/// (b) Numeric refill of K and M on the existing structure (the per-pose assembly cost).
void bm_refill(benchmark::State& state, Case c) {
  CaseData& d = data_for(c);
  for (auto _ : state) {
    d.system->refill(d.model);
    benchmark::DoNotOptimize(d.system->K().valuePtr());
  }
  if (d.system->rebuilds() != 0) state.SkipWithError("refill redid the symbolic work");
  set_common_counters(state, d);
}

/// (c) CHOLMOD symbolic analysis (fill-reducing ordering, supernodal structure) of K.
void bm_analyze(benchmark::State& state, Case c) {
  CaseData& d = data_for(c);
  OrderedFactor f(d.system->K());
  for (auto _ : state) f.analyze();
  set_common_counters(state, d);
}

/// (d) CHOLMOD numeric factorisation of K on a kept analysis: the floor of the modal solve.
void bm_factorize(benchmark::State& state, Case c) {
  CaseData& d = data_for(c);
  OrderedFactor f(d.system->K());
  f.analyze();
  const Stopwatch watch;
  for (auto _ : state)
    if (!f.factorize()) state.SkipWithError("K is not positive definite");
  const Timing t = watch.per(state.iterations());
  d.factorize_wall.push_back(t.wall);
  d.factorize_cpu.push_back(t.cpu);
  set_common_counters(state, d);
  state.counters["GFlop/s"] =
      benchmark::Counter(d.stats.flops * 1e-9 * state.iterations(), benchmark::Counter::kIsRate);
}

/// One application of the shift-invert operator y = L^{-1} P M P' L^{-T} x (two triangular
/// solves and one product with M), on the factorisation of K.
void bm_opsolve(benchmark::State& state, Case c) {
  CaseData& d = data_for(c);
  CholmodFactor& f = d.system->stiffness_factor();
  const SparseMat& M = d.system->M();
  VecX x = VecX::Ones(M.rows()), t(M.rows()), u(M.rows()), y(M.rows());
  for (auto _ : state) {
    f.apply_Pt_Ltinv(x.data(), t.data());
    u.noalias() = M.selfadjointView<Eigen::Upper>() * t;
    f.apply_Linv_P(u.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  set_common_counters(state, d);
}

/// Solves K x = b with `columns` right-hand sides in one call (CHOLMOD_A), reported per column:
/// what a block eigensolver would pay per vector, against 1 column for a single-vector Lanczos.
void bm_solve_block(benchmark::State& state, Case c, int columns) {
  CaseData& d = data_for(c);
  CholmodFactor& f = d.system->stiffness_factor();
  const pkmfe::MatX B = pkmfe::MatX::Ones(d.system->K().rows(), columns);
  const Stopwatch watch;
  for (auto _ : state) {
    const pkmfe::MatX X = f.solve(B);
    benchmark::DoNotOptimize(X.data());
  }
  const Timing t = watch.per(state.iterations());
  set_common_counters(state, d);
  state.counters["ms_per_column"] = 1e3 * t.wall / columns;
}

/// (e) The 10 lowest modes by solve_modal (factorisation of K - sigma M on the kept analysis,
/// Lanczos, missing-mode check, residuals, expansion), and (f) its ratio to the median numeric
/// factorisation of K. The first call (symbolic analysis of K - sigma M) is not timed.
/// shift_fraction > 0: the shift is that fraction of the lowest eigenvalue found by a first
/// solve with the given options (what a pose sweep could take from the previous pose).
void bm_modal(benchmark::State& state, Case c, EigenOptions options, double shift_fraction) {
  CaseData& d = data_for(c);
  System& sys = *d.system;
  if (shift_fraction > 0.0) {
    const pkmfe::EigenResult first =
        pkmfe::solve_generalized_eigs(sys.K(), sys.M(), options, sys.shifted_factor());
    if (!first.ok()) {
      state.SkipWithError(first.message.c_str());
      return;
    }
    options.shift = shift_fraction * first.eigenvalues(0);
  }
  if (d.factorize_wall.empty()) {  // factorize not run before (filtered out): measure it
    CholmodFactor f(CholmodFactor::Kind::llt);
    f.analyze(sys.K());
    for (int r = 0; r < 3; ++r) {
      const Stopwatch watch;
      f.factorize(sys.K());
      const Timing t = watch.per(1);
      d.factorize_wall.push_back(t.wall);
      d.factorize_cpu.push_back(t.cpu);
    }
  }
  // Warm-up through the eigensolver itself (the symbolic analysis of K - sigma M, and the
  // counters that ModalResult does not carry). Skipped where one factorisation costs more than
  // 20 GFlop (minutes here): there the first timed call includes that analysis (about 1% of it).
  std::optional<pkmfe::EigenResult> er;
  if (d.stats.flops < 2e10) {
    er = pkmfe::solve_generalized_eigs(sys.K(), sys.M(), options, sys.shifted_factor());
    if (!er->ok()) {
      state.SkipWithError(er->message.c_str());
      return;
    }
  }
  pkmfe::ModalResult res;
  const Stopwatch watch;
  for (auto _ : state) {
    res = pkmfe::solve_modal(sys, options);
    if (!res.ok()) state.SkipWithError(res.message.c_str());
  }
  const Timing t = watch.per(state.iterations());
  set_common_counters(state, d);
  state.counters["solves"] = res.operator_solves;
  if (er) {
    state.counters["restarts"] = er->iterations;
    state.counters["passes"] = er->deflation_passes;
    state.counters["recovered"] = er->recovered_modes;
  }
  state.counters["dense"] = res.dense ? 1 : 0;
  state.counters["f10_Hz"] =
      res.frequencies_hz.size() > 0 ? res.frequencies_hz(res.frequencies_hz.size() - 1) : 0.0;
  state.counters["f1_Hz"] = res.frequencies_hz.size() > 0 ? res.frequencies_hz(0) : 0.0;
  state.counters["maxres"] = res.residuals.size() > 0 ? res.residuals.maxCoeff() : 0.0;
  state.counters["ratio"] = t.wall / median(d.factorize_wall);
  state.counters["ratio_cpu"] = t.cpu / median(d.factorize_cpu);
}

/// The options of this program (parse_settings).
struct Settings {
  std::vector<long long> sizes{100, 1000, 10000, 100000};
  std::vector<FrameShape> shapes{FrameShape::block, FrameShape::bar};
  bool smoke = false;
  bool pipeline = false;
  int ncv = 0;
  bool check_missing_modes = true;
  bool reuse = false;  ///< --reuse: the modes on K's factor at shift 0 (no K - sigma M factor)
};

// ---- pipeline (--pipeline) -------------------------------------------------------------------

/// Peak resident set size of the process so far, GiB.
double peak_rss_gib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / (1024.0 * 1024.0);  // ru_maxrss is in KiB
}

/// Resident set size of the process now, GiB (VmRSS of /proc/self/status; 0 if unreadable).
double current_rss_gib() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return 0.0;
  char line[256];
  double kib = 0.0;
  while (std::fgets(line, sizeof line, f) != nullptr)
    if (std::sscanf(line, "VmRSS: %lf", &kib) == 1) break;
  std::fclose(f);
  return kib / (1024.0 * 1024.0);
}

/// System CPU time, s, and minor page faults of the process so far.
std::pair<double, long> system_time_and_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return {static_cast<double>(u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_stime.tv_usec),
          u.ru_minflt};
}

/// One stage of the pipeline: wall and CPU time, s, the peak RSS after it, GiB, and the
/// system time (s) and minor page faults it took (the kernel's share of the CPU time).
struct Stage {
  std::string name;
  Timing t;
  double rss = 0.0;
  double sys = 0.0;
  long faults = 0;
};

/// Runs `f` as a stage, prints it to stderr at once (the runs are long) and appends it.
template <class F>
void run_stage(std::vector<Stage>& stages, const std::string& name, F&& f) {
  const auto [sys0, faults0] = system_time_and_faults();
  const Stopwatch watch;
  f();
  const Timing t = watch.per(1);
  const auto [sys1, faults1] = system_time_and_faults();
  stages.push_back({name, t, peak_rss_gib(), sys1 - sys0, faults1 - faults0});
  const Stage& s = stages.back();
  std::fprintf(stderr,
               "  %-12s wall %8.2f s  cpu %8.2f s (system %6.2f s, %8ld page faults)  peak RSS "
               "%.2f GiB (now %.2f)\n",
               name.c_str(), s.t.wall, s.t.cpu, s.sys, s.faults, s.rss, current_rss_gib());
}

/// Mean time of one shift-invert operator application on `f` (the factor of K - sigma M), s.
Timing opsolve_time(const CholmodFactor& f, const SparseMat& M, int repetitions) {
  VecX x = VecX::Ones(M.rows()), t(M.rows()), u(M.rows()), y(M.rows());
  const Stopwatch watch;
  for (int r = 0; r < repetitions; ++r) {
    f.apply_Pt_Ltinv(x.data(), t.data());
    u.noalias() = M.selfadjointView<Eigen::Upper>() * t;
    f.apply_Linv_P(u.data(), y.data());
    x = y / y.norm();
  }
  return watch.per(repetitions);
}

/// Builds the case and runs `pkmfe solve`'s stages for a 10-mode modal analysis once; prints
/// one Markdown row: shape, N, unknowns, nnz(L), ordering, then wall (cpu) s per stage, solves,
/// restarts, solve share, f1 .. f10, peak RSS.
void run_pipeline(const Case& c, const Settings& settings) {
  std::vector<Stage> st;
  const char* huge = std::getenv("PKMFE_HUGE_PAGES");
  std::fprintf(stderr, "%s (BLAS: %s; PKMFE_HUGE_PAGES=%s)\n", c.key().c_str(),
               pkmfe::blas_description().c_str(), huge != nullptr ? huge : "");
  const FrameSpec spec = pkmfe::bench::frame_for_elements(c.target, c.shape);
  Model model;
  run_stage(st, "model", [&] { model = pkmfe::bench::make_frame(spec); });
  std::unique_ptr<System> sys;
  run_stage(st, "setup", [&] { sys = std::make_unique<System>(model); });
  std::fprintf(stderr, "  nnz(K) %lld (both triangles)\n",
               static_cast<long long>(sys->K().nonZeros()));
  run_stage(st, "factor K", [&] { sys->stiffness_factor(); });
  // The analysis of factor K (its symbolic analysis is part of that stage).
  FactorStats fs;
  fs.flops = sys->stiffness_factor().analysis_flops();
  fs.lnz = sys->stiffness_factor().analysis_lnz();
  fs.ordering = sys->stiffness_factor().analysis_ordering();
  pkmfe::MobilityResult mob;
  run_stage(st, "mobility", [&] { mob = pkmfe::mobility_of(*sys); });
  EigenOptions o;
  o.modes = 10;
  o.ncv = settings.ncv;
  o.check_missing_modes = settings.check_missing_modes;
  pkmfe::EigenResult er;
  run_stage(st, "modal", [&] {
    if (settings.reuse) {  // what solve_modal does with reuse_stiffness_factor, K being definite
      o.shift = 0.0;
      er = pkmfe::solve_generalized_eigs_prefactored(sys->K(), sys->M(), o, sys->stiffness_factor(),
                                                     sys->stiffness_solve_error());
    } else {
      er = pkmfe::solve_generalized_eigs(sys->K(), sys->M(), o, sys->shifted_factor());
    }
  });
  if (!er.ok()) std::fprintf(stderr, "  modal failed: %s\n", er.message.c_str());
  std::fprintf(stderr, "  flops / nnz(L) %.0f; Sturm count %d, deflation passes %d\n",
               fs.lnz > 0 ? fs.flops / fs.lnz : 0.0, er.sturm_count, er.deflation_passes);
  CholmodFactor& used = settings.reuse ? sys->stiffness_factor() : sys->shifted_factor();
  const Timing op = er.ok() ? opsolve_time(used, sys->M(), 3) : Timing{};
  double total_wall = 0.0, total_cpu = 0.0;
  for (const Stage& s : st) total_wall += s.t.wall, total_cpu += s.t.cpu;
  std::printf("| %s | %lld | %d | %.3gM | %s |", pkmfe::bench::shape_name(c.shape),
              static_cast<long long>(model.beams().size()), sys->reduced_dofs(), fs.lnz * 1e-6,
              fs.ordering.c_str());
  for (const Stage& s : st) std::printf(" %.1f (%.1f) |", s.t.wall, s.t.cpu);
  std::printf(" %.1f (%.1f) | %d | %d | %.2f (%.2f) | %d | %.3g-%.3g | %.2e | %.2f |\n", total_wall,
              total_cpu, er.operator_solves, er.iterations, op.wall * er.operator_solves,
              op.cpu * er.operator_solves, mob.mobility,
              er.ok() ? std::sqrt(er.eigenvalues(0)) / (2 * kPi) : 0.0,
              er.ok() ? std::sqrt(er.eigenvalues(er.eigenvalues.size() - 1)) / (2 * kPi) : 0.0,
              er.ok() ? er.residuals.maxCoeff() : 0.0, peak_rss_gib());
  std::fflush(stdout);
}

int run_pipelines(const Settings& s) {
  std::printf(
      "| shape | N | unknowns | nnz(L) | ordering | model s | setup s | "
      "factor K s | mobility s | modal s | total s | solves | restarts | "
      "solves s | mobility | f1-f10 Hz | max residual | peak RSS GiB |\n");
  for (const FrameShape shape : s.shapes)
    for (const long long n : s.sizes) run_pipeline(Case{shape, n}, s);
  return 0;
}

// ---- registration ------------------------------------------------------------------------------

Ordering parse_ordering(const std::string& t) {
  const std::map<std::string, Ordering> names{{"automatic", Ordering::automatic},
                                              {"default", Ordering::automatic},
                                              {"amd", Ordering::amd},
                                              {"metis", Ordering::metis},
                                              {"nesdis", Ordering::nesdis}};
  const auto it = names.find(t);
  if (it == names.end())
    throw std::invalid_argument("unknown ordering " + t +
                                " (automatic, default, amd, metis, nesdis)");
  return it->second;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

/// Takes our own options out of argv (Google Benchmark rejects unknown ones).
Settings parse_settings(int& argc, char** argv) {
  Settings s;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--sizes=", 0) == 0) {
      s.sizes.clear();
      for (const auto& t : split(a.substr(8))) s.sizes.push_back(std::stoll(t));
    } else if (a.rfind("--shapes=", 0) == 0) {
      s.shapes.clear();
      for (const auto& t : split(a.substr(9))) {
        if (t == "block") {
          s.shapes.push_back(FrameShape::block);
        } else if (t == "bar") {
          s.shapes.push_back(FrameShape::bar);
        } else {
          throw std::invalid_argument("unknown shape " + t + " (block, bar)");
        }
      }
    } else if (a == "--smoke") {
      s.smoke = true;
    } else if (a == "--pipeline") {
      s.pipeline = true;
    } else if (a == "--nocheck") {
      s.check_missing_modes = false;
    } else if (a == "--reuse") {
      s.reuse = true;
    } else if (a.rfind("--ncv=", 0) == 0) {
      s.ncv = std::stoi(a.substr(6));
    } else if (a.rfind("--ordering=", 0) == 0) {
      g_ordering = parse_ordering(a.substr(11));
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  return s;
}

struct ModalVariant {
  std::string name;
  EigenOptions options;
  double shift_fraction = 0.0;
};

/// Modal variants for the cost investigation (options of the public EigenOptions only).
std::vector<ModalVariant> modal_variants() {
  std::vector<ModalVariant> v;
  EigenOptions o;
  o.modes = 10;
  v.push_back({"modal", o});
  EigenOptions nocheck = o;
  nocheck.check_missing_modes = false;
  v.push_back({"modal:nocheck", nocheck});
  for (int ncv : {21, 40, 60}) {
    EigenOptions n = o;
    n.ncv = ncv;
    v.push_back({"modal:ncv=" + std::to_string(ncv), n});
  }
  EigenOptions tol = o;
  tol.tolerance = 1e-8;
  v.push_back({"modal:tol=1e-8", tol});
  v.push_back({"modal:shift=0.5l1", o, 0.5});
  EigenOptions lean = o;
  lean.check_missing_modes = false;
  lean.tolerance = 1e-8;
  v.push_back({"modal:nocheck+tol=1e-8", lean});
  return v;
}

void register_all(const Settings& s) {
  for (const FrameShape shape : s.shapes)
    for (const long long n : s.sizes) {
      const Case c{shape, n};
      auto tune = [&s, n](benchmark::internal::Benchmark* b) {
        b->Unit(benchmark::kMillisecond);
        if (s.smoke || n >= 100000) {
          b->Iterations(1);
        } else {
          b->MinTime(n >= 10000 ? 1.0 : 0.3);
        }
      };
      const std::string k = c.key() + "/";
      tune(benchmark::RegisterBenchmark((k + "setup").c_str(), bm_setup, c));
      tune(benchmark::RegisterBenchmark((k + "refill").c_str(), bm_refill, c));
      tune(benchmark::RegisterBenchmark((k + "analyze").c_str(), bm_analyze, c));
      tune(benchmark::RegisterBenchmark((k + "factorize").c_str(), bm_factorize, c));
      tune(benchmark::RegisterBenchmark((k + "opsolve").c_str(), bm_opsolve, c));
      tune(benchmark::RegisterBenchmark((k + "solve:1").c_str(), bm_solve_block, c, 1));
      tune(benchmark::RegisterBenchmark((k + "solve:10").c_str(), bm_solve_block, c, 10));
      for (const ModalVariant& m : modal_variants())
        tune(benchmark::RegisterBenchmark((k + m.name).c_str(), bm_modal, c, m.options,
                                          m.shift_fraction));
    }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Settings settings = parse_settings(argc, argv);
    if (settings.pipeline) return run_pipelines(settings);
    register_all(settings);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pkmfe_bench_frame: %s\n", e.what());
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
