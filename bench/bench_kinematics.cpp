/// Inverse kinematics per pose: the generic position analysis of a mechanism (Newton on the
/// joint equations, kinematics/mechanism.hpp) against the closed-form inverse kinematics of
/// the built-in families, on the same poses. Prints a Markdown table (docs/performance.md).
///
///   pkmfe_bench_kinematics [--poses=N]   (default 50; --smoke: 3)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <random>
#include <string>

namespace {

using namespace pkmfe;
using Clock = std::chrono::steady_clock;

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
  const auto t0 = Clock::now();
  for (const Pose& p : ps) f(p);
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  return 1e6 * s / static_cast<double>(ps.size());
}

void row(const char* name, const Family& closed, const MechanismFamily& generic,
         const std::vector<Pose>& ps) {
  int reachable = 0, iterations = 0, steps = 0;
  double worst = 0.0;
  const VecX q0 = closed.inverse_kinematics(closed.home_pose()).q;
  for (const Pose& p : ps) {
    const IkResult c = closed.inverse_kinematics(p);
    const PositionResult g = generic.solve(p);
    if (!c.reachable || !g.ok()) continue;
    ++reachable;
    iterations += g.iterations;
    steps += g.steps;
    worst = std::max(worst, (g.actuators - (c.q - q0)).cwiseAbs().maxCoeff());
  }
  const double tc = per_pose_us(ps, [&](const Pose& p) { closed.inverse_kinematics(p); });
  const double tg = per_pose_us(ps, [&](const Pose& p) { generic.solve(p); });
  std::printf("| %s | %d / %zu | %.1f | %.0f | %.1f | %.1f | %.2g |\n", name, reachable, ps.size(),
              tc, tg, reachable ? double(iterations) / reachable : 0.0,
              reachable ? double(steps) / reachable : 0.0, worst);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 50;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") == 0) n = 3;
    if (std::strncmp(argv[i], "--poses=", 8) == 0) n = std::atoi(argv[i] + 8);
  }
  std::printf(
      "| family | poses ok | closed form, us/pose | generic Newton, us/pose | "
      "iterations/pose | path steps/pose | max |dq| vs closed form |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const auto st = make_family("stewart_6ups");
  row("stewart_6ups", *st, *as_mechanism(*st, {"x", "y", "z", "rx", "ry", "rz"}),
      poses(st->home_pose(), 0.01, 0.05, true, n));
  const auto sc = make_family("schonflies_4leg");
  row("schonflies_4leg", *sc, *as_mechanism(*sc, {"x", "y", "z", "rz"}),
      poses(sc->home_pose(), 0.1, 0.3, false, n));
  return 0;
}
