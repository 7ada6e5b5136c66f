/// Inverse kinematics per pose: the generic position analysis of a mechanism (Newton on the
/// joint equations, kinematics/mechanism.hpp; sparse LU path and the dense reference) against
/// the closed-form inverse kinematics of the built-in families, on the same poses; then the
/// same sweep (3 modes, 1 thread) of each family and of its model declared a mechanism file.
/// Prints two Markdown tables (docs/performance.md). Times are CPU times of this thread.
///
///   pkmfe_bench_kinematics [--poses=N]   (default 50; --smoke: 3 poses, a 4-pose sweep)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <pkmfe/kinematics/detail/mechanism_data.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <random>
#include <string>

#include "thread_cpu_time.hpp"

namespace {

using namespace pkmfe;

using bench::thread_cpu_seconds;

std::unique_ptr<MechanismFamily> as_mechanism(const Family& f, std::vector<std::string> task) {
  MechanismSpec spec;
  spec.platform = f.platform_body_name();
  spec.task = std::move(task);
  spec.actuated = f.actuated_joint_names();
  return std::make_unique<MechanismFamily>(f.build(f.home_pose()), spec);
}

std::vector<Pose> poses(const Pose& home, double dx, double da, bool full, int n) {
  std::mt19937 gen(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = home.position + dx * Vec3(u(gen), u(gen), u(gen));
    const double a = da * u(gen), b = da * u(gen), c = da * u(gen);
    out.push_back(full ? Pose::from_rpy(p, a, b, c) : Pose::from_rotation_z(p, c));
  }
  return out;
}

/// Mean time per call (microseconds) of f over the poses.
template <class F>
double per_pose_us(const std::vector<Pose>& ps, F&& f) {
  const double t0 = thread_cpu_seconds();
  int reps = 0;
  do {  // at least 0.2 s of CPU
    for (const Pose& p : ps) f(p);
    ++reps;
  } while (thread_cpu_seconds() - t0 < 0.2);
  return 1e6 * (thread_cpu_seconds() - t0) / static_cast<double>(ps.size() * reps);
}

PositionResult dense_inverse(const Mechanism& m, const Pose& p) {
  const detail::DenseReference dense;  // the dense decomposition at every iteration
  return m.inverse(p);
}

void row(const char* name, const Family& closed, const MechanismFamily& generic,
         const std::vector<Pose>& ps) {
  int reachable = 0, iterations = 0, steps = 0;
  double worst = 0.0, gap = 0.0;
  const Mechanism& m = generic.mechanism();
  const VecX q0 = closed.inverse_kinematics(closed.home_pose()).q;
  for (const Pose& p : ps) {
    const IkResult c = closed.inverse_kinematics(p);
    const PositionResult g = m.inverse(p);
    const PositionResult d = dense_inverse(m, p);
    if (!c.reachable || !g.ok()) continue;
    ++reachable;
    iterations += g.iterations;
    steps += g.steps;
    worst = std::max(worst, (g.actuators - (c.q - q0)).cwiseAbs().maxCoeff());
    gap = std::max(gap, (g.actuators - d.actuators).cwiseAbs().maxCoeff());
  }
  const double tc = per_pose_us(ps, [&](const Pose& p) { closed.inverse_kinematics(p); });
  const double tg = per_pose_us(ps, [&](const Pose& p) { m.inverse(p); });
  const double td = per_pose_us(ps, [&](const Pose& p) { dense_inverse(m, p); });
  std::printf("| %s | %d / %zu | %.1f | %.0f | %.0f | %.0f | %.1f | %.1f | %.2g | %.2g |\n", name,
              reachable, ps.size(), tc, tg, tg / tc, td,
              reachable ? double(iterations) / reachable : 0.0,
              reachable ? double(steps) / reachable : 0.0, worst, gap);
}

/// The same sweep of a family and of its mechanism file: CPU ms per pose and sum of f1.
void sweep_row(const char* name, const Family& closed, const MechanismFamily& generic,
               const SweepGrid& grid) {
  SweepOptions o;
  o.threads = 1;
  o.modes = 3;
  double t[2], f1[2];
  int reachable[2];
  const Family* fams[2] = {&closed, &generic};
  for (int k = 0; k < 2; ++k) {
    const double t0 = thread_cpu_seconds();
    const SweepResult r = run_sweep(*fams[k], grid, o);
    t[k] = 1e3 * (thread_cpu_seconds() - t0) / grid.size();
    f1[k] = 0.0;
    reachable[k] = r.reachable;
    for (const SweepPoint& p : r.points)
      if (p.valid() && std::isfinite(p.f1())) f1[k] += p.f1();
  }
  std::printf("| %s | %d | %d / %d | %.3f | %.3f | %.2f | %.15g | %.15g |\n", name, grid.size(),
              reachable[0], reachable[1], t[0], t[1], t[1] / t[0], f1[0], f1[1]);
}

SweepGrid grid_around(const Pose& home, double half, int n, std::vector<double> rz) {
  SweepGrid g;
  const double step = n > 1 ? 2.0 * half / (n - 1) : 1.0;
  g.x = {home.position.x() - half, home.position.x() + half, step};
  g.y = {home.position.y() - half, home.position.y() + half, step};
  g.z = {home.position.z(), home.position.z(), 1.0};
  g.rotations_z = std::move(rz);
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 50;
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0) smoke = true, n = 3;
    if (std::strncmp(argv[i], "--poses=", 8) == 0) n = std::atoi(argv[i] + 8);
  }
  std::printf(
      "| family | poses ok | closed form, us/pose | generic Newton, us/pose | generic / closed | "
      "dense reference, us/pose | iterations/pose | path steps/pose | max |dq| vs closed form | "
      "max |dq| vs dense |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  const auto st = make_family("stewart_6ups");
  const auto st_m = as_mechanism(*st, {"x", "y", "z", "rx", "ry", "rz"});
  row("stewart_6ups", *st, *st_m, poses(st->home_pose(), 0.01, 0.05, true, n));
  const auto sc = make_family("schonflies_4leg");
  const auto sc_m = as_mechanism(*sc, {"x", "y", "z", "rz"});
  row("schonflies_4leg", *sc, *sc_m, poses(sc->home_pose(), 0.1, 0.3, false, n));

  std::printf(
      "\n| machine | poses | reachable (family / mechanism) | family sweep, CPU ms/pose | "
      "mechanism sweep, CPU ms/pose | mechanism / family | sum f1, family (Hz) | sum f1, "
      "mechanism (Hz) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  const int g = smoke ? 2 : 7;
  sweep_row("stewart_6ups", *st, *st_m, grid_around(st->home_pose(), 0.01, g, {0.0}));
  sweep_row("schonflies_4leg", *sc, *sc_m, grid_around(sc->home_pose(), 0.1, g, {0.0, 0.2}));
  return 0;
}
