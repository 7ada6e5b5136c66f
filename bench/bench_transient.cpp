/// \file bench_transient.cpp
/// Timing harness for the transient analyses on the case study (schonflies_4leg, default
/// parameters, home pose): one second of the response to a step of the family's load case
/// fx_1000N, and one S-curve move followed by its settling, with each method (the move with fixed
/// and adaptive updates of K and M); accuracy of each against a tight-tolerance reference; the
/// floor (numeric factorisations and solves the integrator used, timed separately) as a ratio;
/// wall and CPU time. Prints Markdown tables (docs/performance.md).
///
/// usage: pkmfe_bench_transient [--repeat N] [--smoke] [--trajectory]  (--trajectory: the move
/// only)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <pkmfe/studies/trajectory_response.hpp>
#include <string>
#include <vector>

namespace {

using namespace pkmfe;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Median wall and CPU (process) time of f over `repeat` runs, s.
struct Timing {
  double wall = 0.0, cpu = 0.0;
};
Timing timed2(int repeat, const std::function<void()>& f) {
  std::vector<double> w, c;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    f();
    c.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    w.push_back(seconds_since(t0));
  }
  return {median(w), median(c)};
}

/// Median wall time of f over `repeat` runs.
double timed(int repeat, const std::function<void()>& f) { return timed2(repeat, f).wall; }

/// Rayleigh alpha, beta giving ratio zeta at omega1 and omega2.
Damping rayleigh(double zeta, double w1, double w2) {
  Damping d;
  d.kind = Damping::Kind::rayleigh;
  d.alpha = 2.0 * zeta * w1 * w2 / (w1 + w2);
  d.beta = 2.0 * zeta / (w1 + w2);
  return d;
}

/// One second of the response to a step of fx_1000N with each method against the IDA rtol
/// 1e-11 reference; `t_fact` and `t_solve` (s) make the floor.
void step_section(const Model& model, System& sys, int pb, const Damping& damp, double t_end,
                  int repeat, double t_fact, double t_solve) {
  // ---- step load -----------------------------------------------------------------------------
  const LoadCase* lc = nullptr;
  for (const auto& c : model.load_cases())
    if (c.name == "fx_1000N") lc = &c;
  const TransientLoad step{"fx_1000N", sys.load_vector(*lc), LoadHistory::make_step()};
  auto options = [&](TransientMethod m, double rtol, int modes) {
    TransientOptions o;
    o.method = m;
    o.t_end = t_end;
    o.dt_out = 1e-3;
    o.rtol = rtol;
    o.atol = rtol * 1e-6;
    o.modes = modes;
    o.damping = damp;
    o.refactor_ratio = rtol < 1e-9 ? 0.0 : 0.3;  // the references: exact Newton matrices
    o.record = {sys.dof(DofOwner::body(pb), 0)};
    return o;
  };
  const TransientResult ref = solve_transient(sys, {step}, options(TransientMethod::ida, 1e-11, 0));
  const double peak = ref.recorded.cwiseAbs().maxCoeff();
  std::printf(
      "Step of fx_1000N, %.3g s, output every 1 ms; reference IDA rtol 1e-11 "
      "(%ld steps); peak platform ux %.4g mm.\n\n",
      t_end, ref.stats.steps, peak * 1e3);
  std::printf(
      "| method | rtol / modes | wall s | steps | factorisations | solves | floor s | "
      "wall / floor | max error / peak |\n|---|---|---|---|---|---|---|---|---|\n");
  struct Case {
    TransientMethod m;
    double rtol;
    int modes;
  };
  const std::vector<Case> cases = {
      {TransientMethod::ida, 1e-6, 0},   {TransientMethod::ida, 1e-8, 0},
      {TransientMethod::cvode, 1e-6, 0}, {TransientMethod::cvode, 1e-8, 0},
      {TransientMethod::modal, 0, 10},   {TransientMethod::modal, 0, 50}};
  for (const Case& c : cases) {
    TransientResult r;
    const double wall = timed(repeat, [&] {
      r = solve_transient(sys, {step}, options(c.m, c.rtol > 0 ? c.rtol : 1e-8, c.modes));
    });
    if (!r.ok()) {
      std::printf("| %s | failed: %s |\n", to_string(c.m), r.message.c_str());
      continue;
    }
    const double err = (r.recorded - ref.recorded).cwiseAbs().maxCoeff() / peak;
    const double floor = r.stats.setups * t_fact + r.stats.solves * t_solve;
    char what[32];
    if (c.m == TransientMethod::modal)
      std::snprintf(what, sizeof what, "%d modes", c.modes);
    else
      std::snprintf(what, sizeof what, "%.0e", c.rtol);
    std::printf("| %s | %s | %.3f | %ld | %ld | %ld | %.3f | %s | %.2e |\n", to_string(c.m), what,
                wall, r.stats.steps, r.stats.setups, r.stats.solves, floor,
                floor > 0 ? (std::to_string(wall / floor).substr(0, 4) + "x").c_str() : "-", err);
  }
}

/// The S-curve move of examples/schonflies_move.yaml settled to 1 s: each method with fixed
/// (every 5 ms, update_tolerance 0) and adaptive updates (the default tolerance) against the
/// IDA rtol 1e-10 reference with fixed updates. False if the reference fails.
bool trajectory_section(const Family& family, const Pose& home, const Damping& damp, bool smoke,
                        int repeat) {
  const Pose to = Pose::from_rotation_z(home.position + Vec3(0.1, 0.0, 0.0), 0.0);
  const auto traj = make_line(home, to, make_scurve(0.1, 1.0, 10.0, 500.0));
  auto kopt = [&](TransientMethod m, double rtol, double update_tolerance) {
    TrajectoryResponseOptions o;
    o.integrator.method = m;
    o.integrator.dt_out = 1e-3;
    o.settle_window = smoke ? 0.0 : std::max(0.0, 1.0 - traj->duration());
    o.update_interval = 5e-3;
    o.update_tolerance = update_tolerance;
    o.integrator.rtol = rtol;
    o.integrator.atol = rtol * 1e-6;
    o.integrator.damping = damp;
    o.gravity = Vec3(0, 0, -9.81);
    o.integrator.refactor_ratio = rtol < 1e-9 ? 0.0 : 0.3;
    return o;
  };
  const auto kref =
      solve_trajectory_response(family, *traj, {}, kopt(TransientMethod::ida, 1e-10, 0.0));
  if (!kref.ok()) {
    std::fprintf(stderr, "trajectory reference failed: %s\n", kref.message.c_str());
    return false;
  }
  const double adaptive = TrajectoryResponseOptions{}.update_tolerance;
  std::printf(
      "\nS-curve move of 0.1 m along x (vmax 1 m/s, amax 10 m/s^2, jmax 500 m/s^3, "
      "%.3f s) then settling to %.2f s, gravity, update_interval 5 ms; reference IDA rtol 1e-10 "
      "with fixed updates (%d): peak deviation %.4g mm, residual %.4g mm. Updates: fixed = "
      "update_tolerance 0, adaptive = %.0e (the default).\n\n",
      traj->duration(), kref.time(kref.time.size() - 1), kref.updates, kref.peak_deviation * 1e3,
      kref.residual_amplitude * 1e3, adaptive);
  std::printf(
      "| method | rtol | updates | wall s | CPU s | steps | factorisations | K, M updates | "
      "max error / peak |\n|---|---|---|---|---|---|---|---|---|\n");
  struct Run {
    TransientMethod m;
    double rtol, tol;
  };
  for (const Run& c : std::vector<Run>{{TransientMethod::ida, 1e-6, 0.0},
                                       {TransientMethod::ida, 1e-6, adaptive},
                                       {TransientMethod::ida, 1e-8, 0.0},
                                       {TransientMethod::ida, 1e-8, adaptive},
                                       {TransientMethod::cvode, 1e-6, 0.0},
                                       {TransientMethod::cvode, 1e-6, adaptive},
                                       {TransientMethod::cvode, 1e-8, 0.0},
                                       {TransientMethod::cvode, 1e-8, adaptive}}) {
    TrajectoryResponseResult r;
    const Timing t = timed2(repeat, [&] {
      r = solve_trajectory_response(family, *traj, {}, kopt(c.m, c.rtol, c.tol));
    });
    if (!r.ok()) {
      std::printf("| %s | failed: %s |\n", to_string(c.m), r.message.c_str());
      continue;
    }
    const double err = (r.deviation.topRows(3) - kref.deviation.topRows(3)).cwiseAbs().maxCoeff() /
                       kref.deviation.topRows(3).cwiseAbs().maxCoeff();
    std::printf("| %s | %.0e | %s | %.3f | %.3f | %ld | %ld | %d | %.2e |\n", to_string(c.m),
                c.rtol, c.tol > 0 ? "adaptive" : "fixed", t.wall, t.cpu, r.stats.steps,
                r.stats.setups, r.updates, err);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  bool smoke = false, only_trajectory = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--smoke")) smoke = true;
    if (!std::strcmp(argv[i], "--trajectory")) only_trajectory = true;
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) repeat = std::atoi(argv[++i]);
  }
  if (smoke) repeat = 1;
  const double t_end = smoke ? 0.02 : 1.0;

  auto family = make_family("schonflies_4leg");
  const Pose home = family->home_pose();
  Model model = family->build(home);
  System sys(model);
  const int pb = family->platform_body(model);
  EigenOptions eo;
  eo.modes = 10;
  const ModalResult modal = solve_modal(sys, eo);
  if (!modal.ok()) {
    std::fprintf(stderr, "modal failed: %s\n", modal.message.c_str());
    return 1;
  }
  const double w1 = 2 * M_PI * modal.frequencies_hz(0), w10 = 2 * M_PI * modal.frequencies_hz(9);
  const Damping damp = rayleigh(0.02, w1, w10);

  // The floor: one numeric factorisation of K + c C + c^2 M and one solve with it.
  CholmodFactor f;
  const SparseMat A = sys.K() + 1e6 * sys.M();
  f.analyze(A);
  const double t_fact = timed(smoke ? 1 : 20, [&] { f.factorize(A); });
  const VecX b = VecX::Ones(A.rows());
  const double t_solve = timed(smoke ? 1 : 200, [&] { (void)f.solve(b); });

  std::printf(
      "Case study: schonflies_4leg at home, %d independent unknowns, f1 = %.2f Hz; "
      "Rayleigh damping 2%% at f1 and f10 (alpha %.3g 1/s, beta %.3g s).\n"
      "One numeric factorisation %.3g ms, one solve %.3g ms.\n\n",
      sys.reduced_dofs(), modal.frequencies_hz(0), damp.alpha, damp.beta, t_fact * 1e3,
      t_solve * 1e3);

  if (!only_trajectory) step_section(model, sys, pb, damp, t_end, repeat, t_fact, t_solve);
  if (!trajectory_section(*family, home, damp, smoke, repeat)) return 1;
  std::printf("\nModal superposition is not offered along a trajectory (K and M change).\n");
  return 0;
}
