/// \file bench_case_study.cpp
/// Cost per pose of the book's case study (schonflies_4leg, docs/case-study.md) at its default
/// mesh and with the beam elements of every link multiplied by 2, 4 and 8, and the throughput
/// of the full default workspace map (examples/schonflies_sweep.yaml) on 1 and 2 threads.
/// Results and how to run it: docs/performance.md ("Case study").
///
/// Benchmarks:
///   schonflies/refine:R/pose   one iteration = one pose, cycling over a few poses of the Fig.13
///                              grid. Manual time = the total per pose:
///                              update (IK + Family::update + System::refill)
///                              + factorize (numeric CHOLMOD factorisation of K)
///                              + modal (solve_modal, 10 modes, sparse shift-invert path).
///                              Counters (ms per pose): update (family_update: IK and
///                              Family::update; refill: System::refill), factorize, factorize_shift
///                              (K - sigma M, what the eigen solve factorises), modal,
///                              modal_default (solve_modal with default options: dense below
///                              300 unknowns), opsolve (one shift-invert operator application),
///                              solves (operator applications of the modal solve), floor =
///                              factorize_shift + solves x opsolve, ratio = total / floor,
///                              ratio_modal = modal / floor.
///   sweep/threads:T            run_sweep over the grid of examples/schonflies_sweep.yaml (3
///                              modes and the Cartesian stiffness per pose, as `pkmfe sweep`),
///                              one iteration; counter poses_per_s.
///   sweep_modes:10/threads:T   the same grid with 10 modes per pose (the design-loop case).
///   sweep_stages:10            the same 245 poses, 10 modes, on this thread, each stage of the
///                              sweep's per-pose work timed in thread CPU time (the machine is
///                              shared: wall time is not usable). Counters, us of CPU per pose:
///                              ik_update (Family::update), refill (System::refill), rebuild
///                              (System constructions after a refill that redid the symbolic
///                              work, as the sweep does), stiffness (cartesian_stiffness: the
///                              factorisation of K, its checks, the six solves), modal
///                              (solve_modal), kinematics (the kinematic indices), total; the
///                              floor with the same kernels: fact (one numeric factorisation of
///                              K - sigma M), op (one shift-invert operator application), solve
///                              (one solve with K's factor), floor = fact + solves x op + 6 solve;
///                              solves (operator applications per pose).
/// Extra options (stripped before Google Benchmark sees the arguments):
///   --refine=1,2,4,8   element multipliers (default 1,2,4,8)
///   --threads=1,2      sweep threads (default 1,2)
///   --smoke            one iteration per benchmark and a one-slice sweep (the bench-smoke test)
///   --modes=3,6,10     sweep_stages: modes per pose, one benchmark each (default 10)
///   --ncv=N            Lanczos basis size of sweep_stages (default: EigenOptions' own)
///   --no-reuse         sweep_stages: the modes on their own factor of K - sigma M (sigma -1), not
///                      on K's factor at shift 0 (EigenOptions::reuse_stiffness_factor)
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef PKMFE_SOURCE_DIR
#error "PKMFE_SOURCE_DIR must point at the source tree (examples/schonflies_sweep.yaml)"
#endif

namespace {

using pkmfe::CholmodFactor;
using pkmfe::Model;
using pkmfe::Pose;
using pkmfe::SparseMat;
using pkmfe::System;
using pkmfe::VecX;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return 1e3 * std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Settings {
  std::vector<int> refine{1, 2, 4, 8};
  std::vector<int> threads{1, 2};
  bool smoke = false;
  std::vector<int> modes{10};  ///< sweep_stages: modes per pose
  int ncv = 0;                 ///< Lanczos basis of sweep_stages (0: EigenOptions' default)
  bool reuse = true;           ///< sweep_stages: the modes on K's factor (as the sweep does)
};

/// The family with its element counts multiplied by r (defaults 3, 2, 1 per first link,
/// coupler and second link).
std::unique_ptr<pkmfe::Family> family_refined(int r) {
  auto f = pkmfe::make_family("schonflies_4leg");
  for (const char* p : {"arm_elements", "coupler_elements", "link2_elements"})
    f->set_parameter(p, r * f->parameter(p));
  return f;
}

/// A few poses of the Fig. 13 grid (5 cm cells, rotation 0), spread over the workspace; the
/// unreachable ones are dropped.
std::vector<Pose> bench_poses(const pkmfe::Family& f) {
  const double pts[][3] = {{0.0, 0.0, -0.70},    {0.05, 0.05, -0.65}, {-0.10, 0.05, -0.75},
                           {0.10, -0.10, -0.70}, {0.15, 0.0, -0.60},  {0.0, -0.15, -0.80}};
  std::vector<Pose> out;
  for (const auto& p : pts) {
    const Pose pose = Pose::from_rotation_z(pkmfe::Vec3(p[0], p[1], p[2]), 0.0);
    if (f.inverse_kinematics(pose).reachable) out.push_back(pose);
  }
  return out;
}

void bm_pose(benchmark::State& state, int r) {
  const auto fam = family_refined(r);
  const std::vector<Pose> poses = bench_poses(*fam);
  if (poses.size() < 3) {
    state.SkipWithError("fewer than 3 reachable benchmark poses");
    return;
  }
  Model model = fam->build(poses[0]);
  System sys(model);
  pkmfe::EigenOptions eo;
  eo.modes = 10;
  eo.force_sparse = true;
  const pkmfe::EigenOptions eo_default;  // 10 modes, dense path below 300 unknowns
  CholmodFactor& kf = sys.stiffness_factor();
  CholmodFactor shift_f(CholmodFactor::Kind::llt);
  // Warm-up: symbolic analyses (K, K - sigma M, the eigen solver's own factor).
  kf.analyze(sys.K());
  shift_f.analyze(SparseMat((sys.K() - eo.shift * sys.M()).triangularView<Eigen::Upper>()));
  if (!pkmfe::solve_modal(sys, eo).ok()) {
    state.SkipWithError("modal solve failed at the first pose");
    return;
  }
  const int n = static_cast<int>(sys.K().rows());
  VecX x = VecX::Ones(n), t(n), u(n), y(n);
  const int op_reps = 20;
  double s_family = 0, s_update = 0, s_fact = 0, s_fshift = 0, s_modal = 0, s_modal_def = 0,
         s_op = 0, s_solves = 0, s_total = 0, s_floor = 0;
  double f1 = 0, f10 = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose& pose = poses[k++ % poses.size()];
    auto t0 = Clock::now();
    fam->update(model, pose);  // IK + new positions, axes and inertias
    const double t_family = ms_since(t0);
    sys.refill(model);
    const double t_update = ms_since(t0);
    t0 = Clock::now();
    const bool kok = kf.factorize(sys.K());
    const double t_fact = ms_since(t0);
    t0 = Clock::now();
    const pkmfe::ModalResult res = pkmfe::solve_modal(sys, eo);
    const double t_modal = ms_since(t0);
    const double total = t_update + t_fact + t_modal;
    state.SetIterationTime(1e-3 * total);
    if (!kok || !res.ok()) {
      state.SkipWithError(kok ? res.message.c_str() : "K is not positive definite");
      break;
    }
    // Not part of the total: the shifted factorisation alone, one operator application, and
    // the default (dense below 300 unknowns) modal path.
    const SparseMat A = (sys.K() - eo.shift * sys.M()).triangularView<Eigen::Upper>();
    t0 = Clock::now();
    shift_f.factorize(A);
    const double t_fshift = ms_since(t0);
    t0 = Clock::now();
    for (int i = 0; i < op_reps; ++i) {
      shift_f.apply_Pt_Ltinv(x.data(), t.data());
      u.noalias() = sys.M().selfadjointView<Eigen::Upper>() * t;
      shift_f.apply_Linv_P(u.data(), y.data());
      benchmark::DoNotOptimize(y.data());
    }
    const double t_op = ms_since(t0) / op_reps;
    t0 = Clock::now();
    const pkmfe::ModalResult rd = pkmfe::solve_modal(sys, eo_default);
    const double t_modal_def = ms_since(t0);
    benchmark::DoNotOptimize(rd.frequencies_hz.data());
    const double floor = t_fshift + res.operator_solves * t_op;
    s_family += t_family;
    s_update += t_update;
    s_fact += t_fact;
    s_fshift += t_fshift;
    s_modal += t_modal;
    s_modal_def += t_modal_def;
    s_op += t_op;
    s_solves += res.operator_solves;
    s_total += total;
    s_floor += floor;
    f1 = res.frequencies_hz(0);
    f10 = res.frequencies_hz(res.frequencies_hz.size() - 1);
  }
  if (sys.rebuilds() != 0) state.SkipWithError("refill redid the symbolic work");
  const auto avg = [](double v) {
    return benchmark::Counter(v, benchmark::Counter::kAvgIterations);
  };
  state.counters["update"] = avg(s_update);
  state.counters["family_update"] = avg(s_family);
  state.counters["refill"] = avg(s_update - s_family);
  state.counters["factorize"] = avg(s_fact);
  state.counters["factorize_shift"] = avg(s_fshift);
  state.counters["modal"] = avg(s_modal);
  state.counters["modal_default"] = avg(s_modal_def);
  state.counters["opsolve"] = avg(s_op);
  state.counters["solves"] = avg(s_solves);
  state.counters["total"] = avg(s_total);
  state.counters["floor"] = avg(s_floor);
  state.counters["ratio"] = s_floor > 0 ? s_total / s_floor : 0.0;
  state.counters["ratio_modal"] = s_floor > 0 ? s_modal / s_floor : 0.0;
  state.counters["unknowns"] = n;
  state.counters["beams"] = static_cast<double>(model.beams().size());
  state.counters["nnzK"] = static_cast<double>(sys.K().nonZeros());
  state.counters["poses"] = static_cast<double>(poses.size());
  state.counters["f1_Hz"] = f1;
  state.counters["f10_Hz"] = f10;
}

/// modes = 0: the file's (3), as `pkmfe sweep`; else that many modes per pose.
void bm_sweep(benchmark::State& state, int threads, int modes, bool smoke) {
  const pkmfe::ModelFile file =
      pkmfe::read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/schonflies_sweep.yaml");
  const pkmfe::FamilySpec& spec = *file.family;
  pkmfe::SweepGrid grid = spec.sweep;
  if (smoke) grid.z.max = grid.z.min;  // one z-slice
  pkmfe::SweepOptions so;
  so.threads = threads;
  so.modes = modes > 0 ? modes : (file.analysis.run_modal ? file.analysis.modal.modes : 3);
  pkmfe::SweepResult res;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    res = pkmfe::run_sweep(*spec.family, grid, so);
    state.SetIterationTime(1e-3 * ms_since(t0));
  }
  if (res.failed != 0) state.SkipWithError("poses failed in the sweep");
  state.counters["poses"] = res.computed;
  state.counters["reachable"] = res.reachable;
  state.counters["poses_per_s"] = res.poses_per_s;
  state.counters["threads"] = res.threads;
  state.counters["rebuilds"] = res.rebuilds;
  state.counters["modes"] = so.modes;
  double f1_sum = 0.0;  // a checksum of the results (equal across builds to 1e-9 relative)
  for (const pkmfe::SweepPoint& pt : res.points)
    if (pt.valid()) f1_sum += pt.f1();
  state.counters["f1_sum_Hz"] = f1_sum;
}

/// CPU time of this thread, us.
double cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

/// Per-stage CPU time of the sweep's per-pose work (see the file comment), summed over poses.
struct StageTimes {
  double ik_update = 0, refill = 0, rebuild = 0, stiffness = 0, modal = 0, kinematics = 0;
  double fact = 0, op = 0, solve = 0, solves = 0;
  int poses = 0;
};

/// The floor kernels at the current pose: one numeric factorisation of K - sigma M, one
/// operator application and one solve with K's factor (means of `reps`), added to t.
void time_floor_kernels(System& sys, double sigma, CholmodFactor& shift_f, StageTimes& t) {
  const SparseMat A = (sys.K() - sigma * sys.M()).triangularView<Eigen::Upper>();
  const int n = static_cast<int>(A.rows());
  const int reps = 5;
  VecX x = VecX::Ones(n), u(n), y(n);
  double t0 = cpu_us();
  for (int i = 0; i < reps; ++i) shift_f.factorize(A);
  t.fact += (cpu_us() - t0) / reps;
  t0 = cpu_us();
  for (int i = 0; i < reps; ++i) {
    shift_f.apply_Pt_Ltinv(x.data(), y.data());
    u.noalias() = sys.M().selfadjointView<Eigen::Upper>() * y;
    shift_f.apply_Linv_P(u.data(), y.data());
    benchmark::DoNotOptimize(y.data());
  }
  t.op += (cpu_us() - t0) / reps;
  const CholmodFactor& kf = sys.stiffness_factor();
  t0 = cpu_us();
  for (int i = 0; i < reps; ++i) benchmark::DoNotOptimize(kf.solve(x).data());
  t.solve += (cpu_us() - t0) / reps;
}

void bm_sweep_stages(benchmark::State& state, int modes, bool smoke, int ncv, bool reuse) {
  const pkmfe::ModelFile file =
      pkmfe::read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/schonflies_sweep.yaml");
  const pkmfe::Family& fam = *file.family->family;
  pkmfe::SweepGrid grid = file.family->sweep;
  if (smoke) grid.z.max = grid.z.min;
  const Pose canonical = fam.home_pose();
  const pkmfe::KinematicReference ref = pkmfe::sweep_kinematic_reference(fam, canonical);
  const pkmfe::KinematicIndexOptions kio;
  pkmfe::EigenOptions eo;
  eo.modes = modes;
  eo.ncv = ncv;
  eo.reuse_stiffness_factor = reuse;  // SweepOptions' default
  StageTimes t;
  double f1_sum = 0.0;
  for (auto _ : state) {
    std::unique_ptr<Model> model;
    std::unique_ptr<System> sys;
    CholmodFactor shift_f(CholmodFactor::Kind::llt);
    t = StageTimes();
    f1_sum = 0.0;
    for (int i = 0; i < grid.size(); ++i) {
      pkmfe::SweepPoint pt;
      pt.pose = grid.pose(i);
      if (!fam.inverse_kinematics(pt.pose).reachable) continue;
      double t0 = cpu_us();
      if (!sys) {
        model = std::make_unique<Model>(fam.build(canonical));
        sys = std::make_unique<System>(*model);
        t.rebuild += cpu_us() - t0;
        t0 = cpu_us();
      }
      fam.update(*model, pt.pose);
      double t1 = cpu_us();
      t.ik_update += t1 - t0;
      sys->refill(*model);
      t0 = cpu_us();
      (sys->rebuilds() > 0 ? t.rebuild : t.refill) += t0 - t1;
      const pkmfe::CartesianStiffnessResult ks =
          pkmfe::cartesian_stiffness(*sys, pkmfe::DofOwner::body(fam.platform_body(*model)));
      t1 = cpu_us();
      t.stiffness += t1 - t0;
      const pkmfe::ModalResult mr = pkmfe::solve_modal(*sys, eo);
      t0 = cpu_us();
      t.modal += t0 - t1;
      pt.reachable = true;
      pt.status = pkmfe::Status::ok;
      pkmfe::add_point_kinematics(fam, ref, kio, pt);
      t.kinematics += cpu_us() - t0;
      if (!ks.ok() || !mr.ok()) {
        state.SkipWithError(("pose " + std::to_string(i) + ": " + ks.message + mr.message).c_str());
        return;
      }
      f1_sum += mr.frequencies_hz(0);
      t.solves += mr.operator_solves;
      time_floor_kernels(*sys, eo.shift, shift_f, t);
      ++t.poses;
      if (sys->rebuilds() > 0) sys.reset();  // back to the canonical pose, as the sweep
    }
  }
  const double n = std::max(t.poses, 1);
  const double total = t.ik_update + t.refill + t.rebuild + t.stiffness + t.modal + t.kinematics;
  const double floor = t.fact + t.solves / n * t.op + 6.0 * t.solve;
  state.counters["poses"] = t.poses;
  state.counters["ik_update"] = t.ik_update / n;
  state.counters["refill"] = t.refill / n;
  state.counters["rebuild"] = t.rebuild / n;
  state.counters["stiffness"] = t.stiffness / n;
  state.counters["modal"] = t.modal / n;
  state.counters["kinematics"] = t.kinematics / n;
  state.counters["total"] = total / n;
  state.counters["fact"] = t.fact / n;
  state.counters["op"] = t.op / n;
  state.counters["solve"] = t.solve / n;
  state.counters["solves"] = t.solves / n;
  state.counters["floor"] = floor / n;
  state.counters["total_over_floor"] = floor > 0 ? total / floor : 0.0;
  state.counters["poses_per_cpu_s"] = total > 0 ? 1e6 * n / total : 0.0;
  state.counters["f1_sum_Hz"] = f1_sum;
}

std::vector<int> split_ints(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(std::stoi(item));
  return out;
}

Settings parse_settings(int& argc, char** argv) {
  Settings s;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--refine=", 0) == 0) {
      s.refine = split_ints(a.substr(9));
    } else if (a.rfind("--threads=", 0) == 0) {
      s.threads = split_ints(a.substr(10));
    } else if (a == "--smoke") {
      s.smoke = true;
    } else if (a.rfind("--modes=", 0) == 0) {
      s.modes = split_ints(a.substr(8));
    } else if (a.rfind("--ncv=", 0) == 0) {
      s.ncv = std::stoi(a.substr(6));
    } else if (a == "--no-reuse") {
      s.reuse = false;
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  for (int m : s.modes)
    if (m < 1 || m > 100) throw std::invalid_argument("--modes values must be in 1..100");
  for (int r : s.refine)
    if (r < 1 || r > 100) throw std::invalid_argument("--refine values must be in 1..100");
  for (int t : s.threads)
    if (t < 1) throw std::invalid_argument("--threads values must be positive");
  return s;
}

void register_all(const Settings& s) {
  for (int r : s.refine) {
    auto* b = benchmark::RegisterBenchmark(
        ("schonflies/refine:" + std::to_string(r) + "/pose").c_str(), bm_pose, r);
    b->Unit(benchmark::kMillisecond)->UseManualTime();
    if (s.smoke) {
      b->Iterations(3);
    } else {
      b->MinTime(r >= 8 ? 2.0 : 1.0);
    }
  }
  for (int modes : {0, 10})
    for (int t : s.threads) {
      const std::string name =
          modes == 0 ? "sweep/threads:" + std::to_string(t)
                     : "sweep_modes:" + std::to_string(modes) + "/threads:" + std::to_string(t);
      auto* b = benchmark::RegisterBenchmark(name.c_str(), bm_sweep, t, modes, s.smoke);
      b->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
    }
  for (const int modes : s.modes) {
    auto* b = benchmark::RegisterBenchmark(("sweep_stages:" + std::to_string(modes)).c_str(),
                                           bm_sweep_stages, modes, s.smoke, s.ncv, s.reuse);
    b->Unit(benchmark::kMillisecond)->Iterations(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    register_all(parse_settings(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pkmfe_bench_case_study: %s\n", e.what());
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
