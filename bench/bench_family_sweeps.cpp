/// Sweep throughput of each built-in family at its example file's grid: what `pkmfe sweep
/// examples/<family>.yaml --threads 1` computes per pose (the family's update, refill, the
/// file's modes, the Cartesian stiffness, the kinematic indices), without the files and maps.
/// Prints a Markdown table (docs/performance.md, "Family sweeps"): per pose the minimum CPU
/// time of this thread over the repetitions (the machine is shared: wall time would count the
/// other processes), the modal path (dense or sparse) and the independent unknowns.
///
///   pkmfe_bench_family_sweeps [--reps=N]   (default 5; --smoke: one repetition of one file)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <string>
#include <vector>

#include "thread_cpu_time.hpp"

#ifndef PKMFE_SOURCE_DIR
#error "PKMFE_SOURCE_DIR must point at the source tree (examples/)"
#endif

namespace {

using namespace pkmfe;

using bench::thread_cpu_seconds;

void row(const std::string& example, int reps) {
  const ModelFile file = read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/" + example);
  const FamilySpec& spec = *file.family;
  SweepOptions so;
  so.threads = 1;  // run_sweep works in the calling thread: its CPU time is this thread's
  so.modes = file.analysis.run_modal ? file.analysis.modal.modes : 3;
  so.shift = file.analysis.modal.shift;
  so.system = file.analysis.system;
  double best = 1e300, f1 = 0.0;
  int reachable = 0;
  for (int r = 0; r < reps; ++r) {
    const double t0 = thread_cpu_seconds();
    const SweepResult res = run_sweep(*spec.family, spec.sweep, so);
    best = std::min(best, thread_cpu_seconds() - t0);
    reachable = res.reachable;
    f1 = 0.0;
    for (const SweepPoint& p : res.points)
      if (p.valid() && std::isfinite(p.f1())) f1 += p.f1();
  }
  const System sys(file.model);
  const int n = static_cast<int>(sys.K().rows());
  const bool dense = n <= EigenOptions().dense_threshold || 2 * so.modes > n;
  const int poses = spec.sweep.size();
  std::printf("| %s | %s | %d / %d | %d | %d | %s | %.3f | %.0f | %.10g |\n",
              spec.family->name().c_str(), example.c_str(), reachable, poses, n, so.modes,
              dense ? "dense" : "sparse", 1e3 * best / poses, poses / best, f1);
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--reps=", 7) == 0) reps = std::max(1, std::atoi(argv[i] + 7));
    if (std::strcmp(argv[i], "--smoke") == 0) smoke = true;
  }
  std::vector<std::string> examples = {"stewart_6ups.yaml",
                                       "schonflies_sweep.yaml",
                                       "delta.yaml",
                                       "rrr3_planar.yaml",
                                       "h4.yaml",
                                       "ups3.yaml",
                                       "ups4.yaml",
                                       "pus6.yaml",
                                       "planar_2dof_redundant.yaml"};
  if (smoke) {
    reps = 1;
    examples = {"pus6.yaml"};
  }
  std::printf(
      "| family | file | reachable / poses | independent unknowns | modes | modal path | CPU ms "
      "per pose | poses per CPU-second | sum of f1 (Hz) |\n");
  std::printf("|---|---|---:|---:|---:|---|---:|---:|---:|\n");
  for (const std::string& e : examples) row(e, reps);
  return 0;
}
