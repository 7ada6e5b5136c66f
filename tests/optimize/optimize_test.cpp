// Design optimisation (optimize/): the block reader, the evaluation of a design, the algorithms
// on problems with closed-form optima, reproducibility and thread-count independence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/optimize/checkpoint.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/optimize/optimizer.hpp>
#include <pkmfe/optimize/output.hpp>
#include <pkmfe/optimize/spec.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <string>

#include "optimize_test_util.hpp"

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kE = 210e9, kRho = 7850.0, kL = 1.0, kT = 0.002;

/// A steel tube cantilever (L = 1 m, 10 elements) with parameters d, t and the given block.
std::string cantilever(const std::string& optimize,
                       const std::string& analysis = "  modal: {modes: 2}\n") {
  return "pkmfe: 1\nname: tube\nparameters: {L: 1.0, d: 0.06, t: 0.002, n: 10}\n"
         "materials:\n  steel: {E: 210e9, nu: 0.3, rho: 7850}\n"
         "sections:\n  tube: {shape: tube, d: d, t: t}\n"
         "nodes:\n  root: [0, 0, 0]\n  tip: [L, 0, 0]\n"
         "beams:\n  - {name: b, nodes: [root, tip], section: tube, material: steel, elements: n}\n"
         "supports:\n  root: fixed\nanalysis:\n" +
         analysis + "optimize:\n" + optimize;
}

using optimize_test::block_error;
using optimize_test::Problem;
using optimize_test::setup;

/// Closed-form minimum-mass outer diameter of a tube cantilever with f1 >= f_min (Euler-
/// Bernoulli: f1 = beta1^2 / (2 pi L^2) sqrt(E I / (rho A)), I / A = (d^2 + (d - 2t)^2) / 16;
/// f1 and the mass both grow with d, so f1(d*) = f_min): d* = t + sqrt(8 c^2 - t^2) with
/// c = 2 pi L^2 f_min / (beta1^2 sqrt(E / rho)).
double optimal_diameter(double f_min) {
  const double beta1 = 1.875104068711961;
  const double c = 2 * kPi * kL * kL * f_min / (beta1 * beta1 * std::sqrt(kE / kRho));
  return kT + std::sqrt(8 * c * c - kT * kT);
}

TEST(OptimizeSpec, ReadsTheBlock) {
  const Problem s =
      setup(cantilever("  variables: {d: [0.02, 0.10]}\n  objectives: [{minimize: mass}]\n"
                       "  constraints: [{f1: \">= 50\"}, {f2: \"<= 1e4\"}]\n"
                       "  algorithm: {name: de, population: 10, generations: 5, seed: 7}\n"));
  ASSERT_EQ(s.spec.variables.size(), 1u);
  EXPECT_EQ(s.spec.variables[0].name, "d");
  EXPECT_DOUBLE_EQ(s.spec.variables[0].min, 0.02);
  EXPECT_DOUBLE_EQ(s.spec.variables[0].nominal, 0.06);
  ASSERT_EQ(s.spec.constraints.size(), 2u);
  EXPECT_TRUE(s.spec.constraints[0].lower);
  EXPECT_DOUBLE_EQ(s.spec.constraints[0].bound, 50.0);
  EXPECT_FALSE(s.spec.constraints[1].lower);
  EXPECT_EQ(s.spec.algorithm.name, "de");
  EXPECT_EQ(s.spec.algorithm.seed, 7u);
}

TEST(OptimizeSpec, RefusesBadBlocksNamingFileLineAndKey) {
  const std::string obj = "  objectives: [{minimize: mass}]\n";
  EXPECT_NE(
      block_error(cantilever("  variables: {dd: [0.02, 0.1]}\n" + obj))
          .find("t.yaml:18: optimize.variables.dd: unknown parameter 'dd' (did you mean 'd'?)"),
      std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.1, 0.02]}\n" + obj))
                .find("optimize.variables.d: empty or inverted bounds"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {n: [2, 20]}\n" + obj))
                .find("optimize.variables.n: 'n' is used where an integer is needed"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n  objectives: [{minimize: "
                                   "mas}]\n"))
                .find("unknown quantity 'mas' (did you mean 'mass'?)"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj +
                                   "  constraints: [{k_min: \">= 1e5\"}]\n"))
                .find("'k_min' needs analysis.cartesian_stiffness"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj +
                                   "  constraints: [{f3: \">= 1\"}]\n"))
                .find("'f3' needs at least 3 modes"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj +
                                   "  constraints: [{f1: \"> 1\"}]\n"))
                .find("expected \">= v\" or \"<= v\", got '> 1'"),
            std::string::npos);
  EXPECT_NE(block_error(
                cantilever("  variables: {d: [0.02, 0.1]}\n" + obj + "  algorithm: {name: psoo}\n"))
                .find("optimize.algorithm.name: unknown algorithm 'psoo' (did you mean 'pso'?)"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj +
                                   "  algorithm: {name: de, population: 3}\n"))
                .find("optimize.algorithm.population: expected an integer in [5, 10000]"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj +
                                   "  algorithm: {name: nsga2, population: 8}\n"))
                .find("nsga2 is for several objectives"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n" + obj + "  seed: 3\n"))
                .find("optimize.seed: unknown key"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: [0.02, 0.1]}\n  objectives: "
                                   "[{minimize: gdi}]\n"))
                .find("'gdi' is a global index of a sweep"),
            std::string::npos);
}

TEST(OptimizeEvaluate, TubeMassAndFrequencyAgainstClosedForms) {
  const Problem s =
      setup(cantilever("  variables: {d: [0.02, 0.1], t: [0.001, 0.004]}\n"
                       "  objectives: [{minimize: mass}]\n"
                       "  constraints: [{f1: \">= 50\"}]\n",
                       "  modal: {modes: 2}\n  cartesian_stiffness: {node: tip}\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const double d = 0.04, t = 0.003, di = d - 2 * t;
  const DesignEvaluation e = ev.evaluate({d, t});
  ASSERT_TRUE(e.ok()) << e.message;
  const double A = kPi / 4 * (d * d - di * di), I = kPi / 64 * (d * d * d * d - di * di * di * di);
  EXPECT_NEAR(e.quantities.at("mass"), kRho * A * kL, 1e-12 * kRho * A * kL);
  const double beta1 = 1.875104068711961;
  const double f1 = beta1 * beta1 / (2 * kPi * kL * kL) * std::sqrt(kE * I / (kRho * A));
  // Euler-Bernoulli with consistent mass (rotary inertia of the tube included): within 0.2%.
  EXPECT_NEAR(e.quantities.at("f1"), f1, 2e-3 * f1);
  EXPECT_GT(e.violations.size(), 0u);
  EXPECT_EQ(e.feasible, e.quantities.at("f1") >= 50.0);
}

TEST(OptimizeEvaluate, AnInvalidDesignIsInfeasibleNotACrash) {
  const Problem s =
      setup(cantilever("  variables: {d: [0.001, 0.1]}\n"
                       "  objectives: [{minimize: mass}]\n"
                       "  constraints: [{f1: \">= 50\"}]\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const DesignEvaluation e = ev.evaluate({0.003});  // t = 2 mm > d/2: not a tube
  EXPECT_EQ(e.status, Status::invalid_input);
  EXPECT_FALSE(e.feasible);
  EXPECT_NE(e.message.find("t.yaml"), std::string::npos) << e.message;
}

/// Minimum mass with f1 >= 50 Hz, d in [20, 100] mm: every algorithm within 0.5% of d*
/// (closed form above; the FE's rotary inertia moves the discrete optimum by about 0.1%).
void expect_reaches_optimum(const std::string& algorithm) {
  const Problem s =
      setup(cantilever("  variables: {d: [0.02, 0.10]}\n  objectives: [{minimize: mass}]\n"
                       "  constraints: [{f1: \">= 50\"}]\n  algorithm: " +
                       algorithm + "\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  OptimizeOptions opt;
  opt.threads = 2;
  const OptimizeResult r = run_optimization(ev, opt);
  ASSERT_TRUE(r.best_feasible()) << algorithm;
  const DesignEvaluation& best = r.history[r.best];
  const double dstar = optimal_diameter(50.0);
  EXPECT_NEAR(best.x[0], dstar, 5e-3 * dstar) << algorithm << " after " << r.history.size();
  EXPECT_GE(best.quantities.at("f1"), 50.0);
  const long budget =
      static_cast<long>(s.spec.algorithm.population) * (s.spec.algorithm.generations + 1);
  EXPECT_LE(static_cast<long>(r.history.size()), budget) << algorithm;
}

TEST(OptimizeAlgorithms, PsoReachesTheClosedFormOptimum) {
  expect_reaches_optimum("{name: pso, population: 12, generations: 25, seed: 1}");
}
TEST(OptimizeAlgorithms, DeReachesTheClosedFormOptimum) {
  expect_reaches_optimum("{name: de, population: 10, generations: 30, seed: 1}");
}
TEST(OptimizeAlgorithms, SgaReachesTheClosedFormOptimum) {
  expect_reaches_optimum("{name: sga, population: 16, generations: 40, seed: 1}");
}
TEST(OptimizeAlgorithms, CmaesReachesTheClosedFormOptimum) {
  expect_reaches_optimum("{name: cmaes, population: 8, generations: 30, seed: 1}");
}
TEST(OptimizeAlgorithms, SaReachesTheClosedFormOptimum) {
  expect_reaches_optimum("{name: sa, population: 20, generations: 20, seed: 1}");
}

/// Two objectives, minimum mass and maximum k_min (tip stiffness, 12 E I / L^3 for the
/// translational block of the tip's 6x6 stiffness), over d in [20, 60] mm and t in [1, 4] mm.
/// At a given mass (area A = m / (rho L)), I = A (2 d^2 - 4A/pi) / 16 grows with d, and
/// A = pi t (d - t) with t >= 1 mm bounds d by A / (pi t_min) + t_min: the front is
/// d = min(60 mm, A / (pi t_min) + t_min), k(m) = 12 E A (2 d^2 - 4A/pi) / (16 L^3), for A from
/// pi t_min (d_min - t_min) to pi t_max (d_max - t_max). Every front point must lie within 2%
/// of the objectives' ranges of that curve (distance in the plane of the objectives divided by
/// their ranges over the front), the mean distance within 0.5%, and the front must span it.
TEST(OptimizeAlgorithms, Nsga2FrontOnTheAnalyticCurve) {
  const Problem s =
      setup(cantilever("  variables: {d: [0.02, 0.06], t: [0.001, 0.004]}\n"
                       "  objectives: [{minimize: mass}, {maximize: k_min}]\n"
                       "  algorithm: {name: nsga2, population: 32, generations: 40, seed: 3}\n",
                       "  cartesian_stiffness: {node: tip}\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  OptimizeOptions opt;
  opt.threads = 2;
  const OptimizeResult r = run_optimization(ev, opt);
  ASSERT_GE(r.pareto.size(), 20u);
  const double dmin = 0.02, dmax = 0.06, tmin = 0.001, tmax = 0.004;
  auto front = [&](double A) {
    const double d = std::min(dmax, A / (kPi * tmin) + tmin);
    return std::make_pair(kRho * kL * A,
                          12 * kE * A * (2 * d * d - 4 * A / kPi) / (16 * kL * kL * kL));
  };
  const double A0 = kPi * tmin * (dmin - tmin), A1 = kPi * tmax * (dmax - tmax);
  std::vector<std::pair<double, double>> curve;
  for (int i = 0; i <= 4000; ++i) curve.push_back(front(A0 + (A1 - A0) * i / 4000.0));
  const double mr = curve.back().first - curve.front().first;
  const double kr = curve.back().second - curve.front().second;
  double sum = 0.0, mmin = 1e9, mmax = 0.0;
  for (const long i : r.pareto) {
    const double m = r.history[i].quantities.at("mass"), k = r.history[i].quantities.at("k_min");
    double dist = 1e9;
    for (const auto& [cm, ck] : curve)
      dist = std::min(dist, std::hypot((m - cm) / mr, (k - ck) / kr));
    EXPECT_LT(dist, 0.02) << "mass " << m << " k_min " << k;
    sum += dist;
    mmin = std::min(mmin, m), mmax = std::max(mmax, m);
  }
  EXPECT_LT(sum / r.pareto.size(), 0.005);
  EXPECT_LT(mmin, curve.front().first + 0.05 * mr);
  EXPECT_GT(mmax, curve.back().first - 0.05 * mr);
}

/// The same seed gives the same history on 1 and on 3 threads; another seed another history.
TEST(OptimizeAlgorithms, SameSeedSameResultWhateverTheThreads) {
  const std::string block =
      "  variables: {d: [0.02, 0.10], t: [0.001, 0.004]}\n  objectives: [{minimize: mass}]\n"
      "  constraints: [{f1: \">= 50\"}]\n  algorithm: {name: pso, population: 8, generations: 4, "
      "seed: ";
  auto run = [&](int seed, int threads) {
    const Problem s = setup(cantilever(block + std::to_string(seed) + "}\n"));
    const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
    OptimizeOptions opt;
    opt.threads = threads;
    return optimize_json(s.spec, run_optimization(ev, opt)).dump();
  };
  const std::string one = run(5, 1);
  EXPECT_EQ(one, run(5, 3));
  EXPECT_NE(one, run(6, 3));
}

TEST(OptimizeOutput, BestYamlKeepsTheFileAndSolvesToTheBestDesign) {
  const std::string yaml =
      cantilever("  variables: {d: [0.02, 0.10]}\n  objectives: [{minimize: mass}]\n");
  const Problem s = setup(yaml);
  const std::string best = best_yaml(yaml, "dir/t.yaml", s.spec, {0.0512345678901234});
  EXPECT_NE(best.find("d: 0.0512345678901234, "), std::string::npos) << best;
  EXPECT_NE(best.find("L: 1.0, "), std::string::npos);
  const ModelFile f = read_model_string(best, "best.yaml");
  for (const auto& [n, v] : f.parameters)
    if (n == "d") {
      EXPECT_EQ(v, 0.0512345678901234);
    }
}

/// A run stopped after 2 generations and replayed over its checkpoint gives the uninterrupted
/// run's result; a checkpoint of another block is refused naming what differs.
TEST(OptimizeCheckpoint, ReplayEqualsOneRunAndAnotherBlockIsRefused) {
  const std::string block =
      "  variables: {d: [0.02, 0.10]}\n  objectives: [{minimize: mass}]\n"
      "  constraints: [{f1: \">= 50\"}]\n  algorithm: {name: de, population: 6, generations: 5, "
      "seed: ";
  const Problem s = setup(cantilever(block + "4}\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  OptimizeOptions opt;
  opt.threads = 2;
  const std::string whole = optimize_json(s.spec, run_optimization(ev, opt)).dump();
  opt.max_generations = 2;
  const OptimizeResult part = run_optimization(ev, opt);
  ASSERT_TRUE(part.stopped);
  const std::string path =
      (std::filesystem::temp_directory_path() / "pkmfe_optimize_checkpoint_test.json").string();
  write_checkpoint(path, s.file, s.spec, part.history);
  opt.max_generations = 0;
  opt.replay = read_checkpoint(path, s.file, s.spec);
  EXPECT_EQ(opt.replay.size(), part.history.size());
  EXPECT_EQ(optimize_json(s.spec, run_optimization(ev, opt)).dump(), whole);
  const Problem other = setup(cantilever(block + "5}\n"));
  try {
    read_checkpoint(path, other.file, other.spec);
    ADD_FAILURE() << "a checkpoint of another seed was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("optimize block (algorithm differs)"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

/// A family file with a sweep: the quantities are the sweep's (omega_1 its global index, f1 its
/// worst pose), computed by run_sweep() directly here.
TEST(OptimizeEvaluate, SweepQuantitiesAreTheSweepsWorstAndGlobalValues) {
  const std::string yaml =
      "pkmfe: 1\nfamily: schonflies_4leg\nparameters: {arm_diameter: 0.06}\n"
      "analysis:\n  modal: {modes: 2}\n"
      "sweep: {x: [-0.1, 0.1, 0.1], y: [0, 0, 0.1], z: [-0.7, -0.7, 0.1], rotation_z: 0}\n"
      "optimize:\n  variables: {arm_diameter: [0.03, 0.08]}\n"
      "  objectives: [{maximize: omega_1}]\n  constraints: [{f1: \">= 1\"}, {k_min: \">= 1\"}]\n";
  const Problem s = setup(yaml);
  const DesignEvaluator ev(yaml, "t.yaml", s.file, s.spec);
  const DesignEvaluation e = ev.evaluate({0.05});
  ASSERT_TRUE(e.ok()) << e.message;
  ReadOptions read;
  read.set.push_back({"arm_diameter", "0.05"});
  const ModelFile f = read_model_string(yaml, "t.yaml", read);
  SweepOptions so;
  so.threads = 1;
  so.modes = 2;
  const SweepResult r = run_sweep(*f.family->family, f.family->sweep, so);
  double f1 = 1e300, kmin = 1e300;
  for (const auto& p : r.points)
    if (p.valid()) f1 = std::min(f1, p.f1()), kmin = std::min(kmin, p.kmin);
  EXPECT_EQ(e.quantities.at("omega_1"), global_index_f1(r));
  EXPECT_EQ(e.quantities.at("f1"), f1);
  EXPECT_EQ(e.quantities.at("k_min"), kmin);
  EXPECT_LT(f1, global_index_f1(r));  // the worst pose is below the mean
}

/// The design's sweep uses the file's analysis.modal.shift, as `pkmfe sweep`: a shift above the
/// lowest eigenvalue makes every pose fail, so the design cannot be evaluated.
TEST(OptimizeEvaluate, TheSweepUsesTheFilesModalShift) {
  auto file = [](const std::string& modal) {
    return "pkmfe: 1\nfamily: schonflies_4leg\nparameters: {arm_diameter: 0.06}\n"
           "analysis:\n  modal: " +
           modal +
           "\n"
           "sweep: {x: [-0.1, 0.1, 0.1], y: [0, 0, 0.1], z: [-0.7, -0.7, 0.1], rotation_z: 0}\n"
           "optimize:\n  variables: {arm_diameter: [0.03, 0.08]}\n"
           "  objectives: [{maximize: omega_1}]\n";
  };
  for (const char* modal : {"{modes: 2}", "{modes: 2, shift: -10}", "{modes: 2, shift: 1.0e6}"}) {
    const std::string yaml = file(modal);
    const Problem s = setup(yaml);
    const DesignEvaluator ev(yaml, "t.yaml", s.file, s.spec);
    const DesignEvaluation e = ev.evaluate({0.05});
    // f1 is about 20 Hz (lambda about 1.6e4 rad^2/s^2): a shift of 1e6 lies above it.
    EXPECT_EQ(e.ok(), std::string(modal).find("1.0e6") == std::string::npos)
        << modal << ": " << e.message;
  }
}

/// A catalogue of diameters: minimum mass with f1 >= 50 Hz. The mass grows with d, so the
/// optimum is the smallest catalogue diameter whose f1 (the same FE model, evaluated for every
/// catalogue value here) is at least 50 Hz; every algorithm finds it, and the history holds
/// catalogue values only. The closed-form d* (optimal_diameter) lies between two entries.
TEST(OptimizeAlgorithms, DiscreteSetGivesTheLightestFeasibleCatalogueValue) {
  const std::vector<double> catalogue = {0.020, 0.025, 0.032, 0.040, 0.050, 0.063, 0.080};
  std::string values;
  for (double d : catalogue) values += (values.empty() ? "" : ", ") + std::to_string(d);
  for (const char* algorithm : {"{name: pso, population: 8, generations: 10, seed: 3}",
                                "{name: sga, population: 8, generations: 10, seed: 3}",
                                "{name: de, population: 8, generations: 10, seed: 3}"}) {
    const Problem s = setup(cantilever("  variables: {d: {values: [" + values +
                                       "]}}\n  objectives: [{minimize: mass}]\n"
                                       "  constraints: [{f1: \">= 50\"}]\n  algorithm: " +
                                       std::string(algorithm) + "\n"));
    ASSERT_TRUE(s.spec.variables[0].discrete());
    EXPECT_DOUBLE_EQ(s.spec.variables[0].min, 0.020);
    EXPECT_DOUBLE_EQ(s.spec.variables[0].max, 0.080);
    const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
    double expected = 0.0;  // by enumeration of the catalogue
    for (double d : catalogue) {
      const DesignEvaluation e = ev.evaluate({d});
      if (e.ok() && e.quantities.at("f1") >= 50.0) {
        expected = d;
        break;
      }
    }
    const double dstar = optimal_diameter(50.0);
    ASSERT_GT(expected, dstar);  // the catalogue has no entry at d*: the set matters
    OptimizeOptions opt;
    opt.threads = 2;
    const OptimizeResult r = run_optimization(ev, opt);
    ASSERT_TRUE(r.best_feasible()) << algorithm;
    EXPECT_EQ(r.history[r.best].x[0], expected) << algorithm;
    for (const DesignEvaluation& e : r.history)
      EXPECT_NE(std::find(catalogue.begin(), catalogue.end(), e.x[0]), catalogue.end())
          << algorithm << ": " << e.x[0] << " is not in the catalogue";
  }
}

TEST(OptimizeSpec, DiscreteSetsAreValidated) {
  const std::string obj = "  objectives: [{minimize: mass}]\n";
  EXPECT_NE(block_error(cantilever("  variables: {d: {values: [0.02]}}\n" + obj))
                .find("optimize.variables.d.values: expected a list of at least two numbers"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: {values: [0.02, 0.03, 0.02]}}\n" + obj))
                .find("the value 0.02 appears twice"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: {value: [0.02, 0.03]}}\n" + obj))
                .find("optimize.variables.d.value: unknown key"),
            std::string::npos);
  EXPECT_NE(block_error(cantilever("  variables: {d: {values: [0.02, x]}}\n" + obj))
                .find("t.yaml:18: optimize.variables.d.values"),
            std::string::npos);
  // The search coordinate: each value owns [i, i + 1), the top end belongs to the last value.
  DesignVariable v;
  v.values = {1.0, 2.0, 5.0};
  EXPECT_EQ(v.value_at(0.0), 1.0);
  EXPECT_EQ(v.value_at(0.999), 1.0);
  EXPECT_EQ(v.value_at(1.0), 2.0);
  EXPECT_EQ(v.value_at(2.5), 5.0);
  EXPECT_EQ(v.value_at(3.0), 5.0);
  EXPECT_EQ(v.search_max(), 3.0);
}

}  // namespace
}  // namespace pkmfe
