// The sweep's reach as optimisation quantities (workspace_volume, reachable_fraction) and the
// weighted-sum objective, on grids whose reachable poses are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/optimize/distributed.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/optimize/optimizer.hpp>
#include <pkmfe/optimize/output.hpp>
#include <pkmfe/optimize/spec.hpp>
#include <string>

#include "optimize_test_util.hpp"

namespace pkmfe {
namespace {

/// An H4 with the guides following the design (eq 25) and the given sweep and block.
std::string h4(const std::string& sweep, const std::string& optimize,
               const std::string& strokes = "stroke_min: -0.305, stroke_max: 0.305") {
  return "pkmfe: 1\nfamily: h4\nparameters: {guide_mode: 1, Qz: 0.42, rod_length_12: sqrt(3) * "
         "Qz,\n             rod_length_34: sqrt(2) * Qz, " +
         strokes + "}\nanalysis:\n  modal: {modes: 1}\nsweep: " + sweep + "\noptimize:\n" +
         optimize;
}

using optimize_test::block_error;
using optimize_test::Problem;
using optimize_test::setup;

const std::string kLine = "{x: [0, 0, 0.1], y: [0, 0, 0.1], z: [-1.0, 0.0, 0.01], rotation_z: 0}";

/// The grid poses z of a vertical line through x = y = 0, theta = 0 that the H4 reaches: with
/// the guides following the design and eq 25's rods, every carriage is at q = z + Qz there (the
/// rods keep their home directions, 35.3 and 45 degrees from the horizontal), so the reach is
/// the stroke: stroke_min <= z + Qz <= stroke_max.
int line_reach(const SweepGrid& g, double Qz, double stroke_min, double stroke_max) {
  int n = 0;
  for (int k = 0; k < g.nz(); ++k) {
    const double q = g.z.value(k) + Qz;
    if (q >= stroke_min && q <= stroke_max) ++n;
  }
  return n;
}

// Stroke +-0.305 m, Qz = 0.42 m: z in [-0.725, -0.115] m, the 61 grid values -0.72 ... -0.12
// (none on the boundary) of 101; the volume (here a length) 61 x 0.01 m is the stroke's 0.61 m
// within one cell, whatever Qz.
TEST(OptimizeWorkspace, AVerticalLineReachesTheStroke) {
  const Problem s = setup(h4(kLine,
                             "  variables: {Qz: [0.35, 0.55]}\n"
                             "  objectives: [{maximize: workspace_volume}]\n"
                             "  constraints: [{reachable_fraction: \">= 0.1\"}]\n"
                             "  algorithm: {name: sga, population: 4, generations: 1}\n"));
  EXPECT_EQ(line_reach(s.file.family->sweep, 0.42, -0.305, 0.305), 61);
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  for (const double Qz : {0.42, 0.5}) {
    const DesignEvaluation e = ev.evaluate({Qz});
    ASSERT_TRUE(e.ok()) << e.message;
    EXPECT_NEAR(e.quantities.at("workspace_volume"), 61 * 0.01, 1e-15) << Qz;
    EXPECT_NEAR(e.quantities.at("workspace_volume"), 0.61, 0.01) << Qz;
    EXPECT_EQ(e.quantities.at("reachable_fraction"), 61.0 / 101.0) << Qz;
  }
  EXPECT_EQ(s.spec.objectives[0].unit, "m");
  EXPECT_EQ(s.spec.constraints[0].unit, "");
}

// A box inside the reach (x, y in [-2, 2] cm, z in [-44, -40] cm, theta in {-0.1, 0, 0.1}):
// every pose is reachable, the fraction is 1 and the volume is the grid's n_k h_k product,
// (3 x 0.02 m)^3 x (3 x 0.1 rad): the box's 0.04^3 m^3 x 0.2 rad extended by one cell per
// coordinate; its unit m^3 rad is in optimize.json next to the value.
TEST(OptimizeWorkspace, ABoxInsideTheReachIsReachedWhole) {
  const Problem s =
      setup(h4("{x: [-0.02, 0.02, 0.02], y: [-0.02, 0.02, 0.02], "
               "z: [-0.44, -0.40, 0.02], rotation_z: [-0.1, 0, 0.1]}",
               "  variables: {Qz: [0.35, 0.55]}\n"
               "  objectives: [{maximize: workspace_volume}]\n"
               "  constraints: [{reachable_fraction: \">= 0.5\"}]\n"
               "  algorithm: {name: sga, population: 2, generations: 1}\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const DesignEvaluation e = ev.evaluate({0.42});
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(e.quantities.at("reachable_fraction"), 1.0);
  const double box = std::pow(0.06, 3) * 0.3;
  EXPECT_NEAR(e.quantities.at("workspace_volume"), box, 1e-12 * box);
  EXPECT_EQ(sweep_cell_unit(s.file.family->sweep), "m^3 rad");
  OptimizeOptions opt;
  opt.threads = 1;
  const nlohmann::json j = optimize_json(s.spec, run_optimization(ev, opt));
  EXPECT_EQ(j.at("objectives")[0].at("unit"), "m^3 rad");
  EXPECT_EQ(j.at("best").at("units").at("workspace_volume"), "m^3 rad");
  EXPECT_NEAR(j.at("best").at("objectives").at("workspace_volume").get<double>(), box, 1e-12 * box);
}

// In a run: maximising the reach of the line over stroke_max in [0, 0.305] m; every evaluated
// design's volume is 0.01 m times the closed-form count of its stroke, and the best one reaches
// at least as far as the initial population's best.
TEST(OptimizeWorkspace, TheVolumeInARunIsTheClosedFormReach) {
  const Problem s = setup(h4(kLine,
                             "  variables: {stroke_max: [0.0, 0.305]}\n"
                             "  objectives: [{maximize: workspace_volume}]\n"
                             "  algorithm: {name: pso, population: 4, generations: 2, seed: 2}\n",
                             "stroke_min: -0.305, stroke_max: 0.2"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  OptimizeOptions opt;
  opt.threads = 2;
  const OptimizeResult r = run_optimization(ev, opt);
  ASSERT_EQ(r.history.size(), 12u);
  const SweepGrid& g = s.file.family->sweep;
  double best = 0.0;
  for (const auto& e : r.history) {
    ASSERT_TRUE(e.ok()) << e.message;
    const int n = line_reach(g, 0.42, -0.305, e.x[0]);
    EXPECT_NEAR(e.quantities.at("workspace_volume"), 0.01 * n, 1e-15) << e.x[0];
    best = std::max(best, 0.01 * n);
  }
  ASSERT_GE(r.best, 0);
  EXPECT_EQ(r.history[r.best].quantities.at("workspace_volume"), best);
}

// A weighted sum of two quantities is one objective, recorded under its name, with the value
// sum w_i Q_i of the design's own quantities (recorded too).
TEST(OptimizeWorkspace, AWeightedSumObjective) {
  const Problem s = setup(h4(kLine,
                             "  variables: {Qz: [0.35, 0.55]}\n"
                             "  objectives: [{maximize: {gdi: 0.25, reachable_fraction: 0.75}}]\n"
                             "  algorithm: {name: sga, population: 2, generations: 1}\n"));
  ASSERT_EQ(s.spec.objectives.size(), 1u);
  EXPECT_EQ(s.spec.objectives[0].quantity, "0.25*gdi + 0.75*reachable_fraction");
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const DesignEvaluation e = ev.evaluate({0.42});
  ASSERT_TRUE(e.ok()) << e.message;
  const double gdi = e.quantities.at("gdi");
  EXPECT_GT(gdi, 0.0);
  EXPECT_EQ(e.quantities.at("reachable_fraction"), 61.0 / 101.0);
  EXPECT_DOUBLE_EQ(e.quantities.at(s.spec.objectives[0].quantity), 0.25 * gdi + 0.75 * 61 / 101.0);
  EXPECT_NE(block_error(h4(kLine,
                           "  variables: {Qz: [0.35, 0.55]}\n"
                           "  objectives: [{maximize: {gdi: 0.5, volume: 0.5}}]\n"))
                .find("t.yaml:10: optimize.objectives[0].maximize.volume: unknown quantity"),
            std::string::npos);
  EXPECT_NE(block_error(h4(kLine,
                           "  variables: {Qz: [0.35, 0.55]}\n"
                           "  objectives: [{maximize: {gdi: heavy}}]\n"))
                .find("t.yaml:10: optimize.objectives[0].maximize.gdi: the weight 'heavy' is no "
                      "number and no parameter of the file"),
            std::string::npos);
  EXPECT_NE(block_error(h4(kLine,
                           "  variables: {Qz: [0.35, 0.55]}\n"
                           "  objectives: [{maximize: {gdi: 0.5, gdi: 0.5}}]\n"))
                .find("optimize.objectives[0].maximize.gdi: quantity given twice"),
            std::string::npos);
}

// A weight may be a parameter of the file, taken from each design: here 1 / Qz, so the sum is
// reachable_fraction / Qz at every design.
TEST(OptimizeWorkspace, AWeightFromTheDesignsParameters) {
  std::string yaml = h4(kLine,
                        "  variables: {Qz: [0.35, 0.55]}\n"
                        "  objectives: [{maximize: {reachable_fraction: per_Qz}}]\n"
                        "  algorithm: {name: sga, population: 2, generations: 1}\n");
  yaml.insert(yaml.find("parameters:"), "variables: {per_Qz: 1 / Qz}\n");
  const Problem s = setup(yaml);
  ASSERT_EQ(s.spec.objectives[0].terms.size(), 1u);
  EXPECT_EQ(s.spec.objectives[0].terms[0].weight_parameter, "per_Qz");
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  for (const double Qz : {0.4, 0.5}) {
    const DesignEvaluation e = ev.evaluate({Qz});
    ASSERT_TRUE(e.ok()) << e.message;
    EXPECT_NEAR(e.quantities.at("per_Qz*reachable_fraction"), 61.0 / 101.0 / Qz, 1e-15) << Qz;
  }
}

// Bad uses: the volume of a file without a sweep, of a sweep whose rotations have no step.
TEST(OptimizeWorkspace, BadUsesNameFileAndLine) {
  const std::string no_sweep =
      "pkmfe: 1\nfamily: h4\nparameters: {Qz: 0.42}\noptimize:\n"
      "  variables: {Qz: [0.35, 0.55]}\n  objectives: [{maximize: workspace_volume}]\n";
  EXPECT_NE(block_error(no_sweep).find("t.yaml:6: optimize.objectives[0].maximize: "
                                       "'workspace_volume' is a global index of a sweep"),
            std::string::npos)
      << block_error(no_sweep);
  const std::string uneven =
      h4("{x: [0, 0, 0.1], y: [0, 0, 0.1], z: [-0.4, -0.4, 0.1], "
         "rotation_z: [0, 0.1, 0.3]}",
         "  variables: {Qz: [0.35, 0.55]}\n"
         "  objectives: [{minimize: mass}]\n"
         "  constraints: [{workspace_volume: \">= 0.1\"}]\n");
  EXPECT_NE(block_error(uneven).find("optimize.constraints[0].workspace_volume: "
                                     "'workspace_volume' needs a step of the rotation"),
            std::string::npos)
      << block_error(uneven);
  EXPECT_EQ(block_error(h4("{x: [0, 0, 0.1], y: [0, 0, 0.1], z: [-0.4, -0.4, 0.1], "
                           "rotation_z: [0, 0.1, 0.3]}",
                           "  variables: {Qz: [0.35, 0.55]}\n"
                           "  objectives: [{maximize: reachable_fraction}]\n")),
            "");
}

// A batch of fewer designs than threads gives each design's sweep the spare threads; the
// quantities are the one-thread sweep's, bit for bit (a pose's result does not depend on the
// schedule).
TEST(OptimizeWorkspace, SpareThreadsGoToTheSweepWithoutChangingIt) {
  const Problem s =
      setup(h4("{x: [-0.1, 0.1, 0.05], y: [-0.1, 0.1, 0.05], z: [-0.5, -0.3, 0.1], "
               "rotation_z: [-0.3, 0, 0.3]}",
               "  variables: {Qz: [0.35, 0.55]}\n"
               "  objectives: [{maximize: gdi}]\n"
               "  constraints: [{f1: \">= 1\"}, {k_min: \">= 1\"}, "
               "{workspace_volume: \">= 0\"}]\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const DesignEvaluation one = ev.evaluate({0.45}, 1);
  ASSERT_TRUE(one.ok()) << one.message;
  const DesignEvaluation two = ev.evaluate({0.45}, 2);
  const std::vector<DesignEvaluation> batch = evaluate_batch(ev, {{0.45}}, 2);
  ASSERT_EQ(batch.size(), 1u);
  EXPECT_EQ(one.quantities, two.quantities);
  EXPECT_EQ(one.quantities, batch[0].quantities);
  EXPECT_EQ(one.quantities.size(), 5u);  // with the mass
}

// --refine: the grid with its steps divided by k keeps its bounds, and the final design's
// volume on it is again the closed-form count of the finer grid's values inside the stroke
// (at steps of 10/3 mm no value lies on the stroke's ends: the 0.61 m stroke to one cell).
TEST(OptimizeWorkspace, RefinedGridAndTheFinalDesignOnIt) {
  SweepGrid g;
  g.x = {0.0, 1.0, 0.5};
  g.z = {-0.3, -0.3, 1.0};
  g.rotations_z = {0.0, 0.3};
  const SweepGrid r = refined_grid(g, 3);
  EXPECT_EQ(r.nx(), 7);
  EXPECT_DOUBLE_EQ(r.x.value(6), 1.0);
  EXPECT_EQ(r.nz(), 1);
  ASSERT_EQ(r.nr(), 4);
  EXPECT_DOUBLE_EQ(r.rotations_z[1], 0.1);
  EXPECT_DOUBLE_EQ(r.rotations_z[3], 0.3);
  EXPECT_EQ(refined_grid(g, 1).size(), g.size());

  const Problem s = setup(h4(kLine,
                             "  variables: {Qz: [0.35, 0.55]}\n"
                             "  objectives: [{maximize: workspace_volume}]\n"
                             "  constraints: [{reachable_fraction: \">= 0.1\"}]\n"
                             "  algorithm: {name: sga, population: 4, generations: 1}\n"));
  const DesignEvaluator ev(s.yaml, "t.yaml", s.file, s.spec);
  const SweepGrid fine = refined_grid(s.file.family->sweep, 3);
  ASSERT_EQ(fine.size(), 301);
  const int n = line_reach(fine, 0.42, -0.305, 0.305);
  EXPECT_EQ(n, 183);
  const DesignEvaluation e = ev.evaluate({0.42}, 2, 3);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_NEAR(e.quantities.at("workspace_volume"), n * 0.01 / 3, 1e-15);
  EXPECT_NEAR(e.quantities.at("workspace_volume"), 0.61, 0.01 / 3);
  EXPECT_EQ(e.quantities.at("reachable_fraction"), n / 301.0);
}

}  // namespace
}  // namespace pkmfe
