/// The dense / sparse crossover of the generalized eigen solve (EigenOptions::dense_threshold):
/// the same reduced K, M solved by the dense path (all eigenpairs, Eigen) and by the sparse path
/// (shift-invert Lanczos on a CHOLMOD factor, with its missing-mode check), for the built-in
/// families at their home pose and for clamped tubes cut into N elements, for several numbers
/// of modes. Prints a Markdown table (docs/performance.md, "Dense or sparse eigen solve").
/// Times are the minimum CPU time of this thread over the repetitions (the machine is shared).
///
///   pkmfe_bench_eigen_crossover [--reps=N]   (default 20; --smoke: 2 repetitions, 2 models)
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

#include "thread_cpu_time.hpp"

namespace {

using namespace pkmfe;

using bench::thread_cpu_seconds;

/// A steel tube (d 20 mm, t 2 mm, 1 m) clamped at x = 0, cut into n elements.
Model tube(int n) {
  Model m;
  const int a = m.add_node("root", Vec3(0, 0, 0)), b = m.add_node("tip", Vec3(1, 0, 0));
  m.add_beam("tube", a, b, Section::tube(0.020, 0.002), Material::from_nu(210e9, 0.3, 7850.0), n);
  m.add_support(a, {true, true, true, true, true, true});
  return m;
}

struct Case {
  std::string name;
  Model model;
};

/// Minimum CPU time (ms) of `reps` solves; `ok` false when any solve failed.
double time_solve(const SparseMat& K, const SparseMat& M, const EigenOptions& eo, int reps,
                  bool& ok, double& f_last) {
  CholmodFactor factor(CholmodFactor::Kind::llt);
  double best = 1e300;
  for (int r = 0; r < reps + 1; ++r) {  // the first call also does the symbolic analysis
    const double t0 = thread_cpu_seconds();
    const EigenResult er = solve_generalized_eigs(K, M, eo, factor);
    const double t = 1e3 * (thread_cpu_seconds() - t0);
    ok = ok && er.ok();
    if (er.ok()) f_last = er.eigenvalues(er.eigenvalues.size() - 1);
    if (r > 0) best = std::min(best, t);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 20;
  bool smoke = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--reps=", 7) == 0) reps = std::max(1, std::atoi(argv[i] + 7));
    if (std::strcmp(argv[i], "--smoke") == 0) smoke = true;
  }
  if (smoke) reps = 2;
  std::vector<Case> cases;
  const std::vector<std::string> families =
      smoke ? std::vector<std::string>{"ups3"} : family_names();
  for (const std::string& f : families) {
    auto fam = make_family(f);
    cases.push_back({f, fam->build(fam->home_pose())});
  }
  for (int n : smoke ? std::vector<int>{8} : std::vector<int>{4, 6, 8, 10, 12, 16, 20, 30})
    cases.push_back({"tube " + std::to_string(n), tube(n)});

  std::printf(
      "| model | n | modes | dense ms | sparse ms | sparse / dense | lambda_top dense/sparse - 1 "
      "|\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  bool all_ok = true;
  for (const Case& c : cases) {
    System sys(c.model);
    const SparseMat& K = sys.K();
    const SparseMat& M = sys.M();
    const int n = static_cast<int>(K.rows());
    for (int modes : {3, 6, 10}) {
      if (2 * modes > n) continue;
      EigenOptions eo;
      eo.modes = modes;
      eo.force_dense = true;
      bool ok = true;
      double fd = 0, fs = 0;
      const double td = time_solve(K, M, eo, reps, ok, fd);
      eo.force_dense = false;
      eo.force_sparse = true;
      const double ts = time_solve(K, M, eo, reps, ok, fs);
      all_ok = all_ok && ok;
      std::printf("| %s | %d | %d | %.3f | %.3f | %.2f | %.1e |\n", c.name.c_str(), n, modes, td,
                  ts, ts / td, fd / fs - 1.0);
    }
  }
  return all_ok ? 0 : 1;
}
