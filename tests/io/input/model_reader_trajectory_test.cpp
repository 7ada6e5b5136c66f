/// A family file's `trajectory` and the analysis.transient keys that go with it: every key, the
/// defaults, the time span (the move plus settle_window), and one error per kind of mistake with
/// its "FILE:LINE: KEY: what" (suggestions for misspelt keys and names, t_end refused, an
/// unreachable end pose or pose on the way, the keys in the wrong kind of file).
#include <gtest/gtest.h>

#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <string>

#include "io/input/reader_fixture.hpp"

namespace pkmfe {
namespace {

// The case-study robot at home moving 50 mm along x; the tests append from line 7 on.
const char* kHead =
    "pkmfe: 1\n"                                         // 1
    "family: schonflies_4leg\n"                          // 2
    "pose: {position: [0, 0, -0.70], rotation_z: 0}\n";  // 3
const char* kLine =
    "trajectory: {type: line, to: {position: [0.05, 0, -0.70]}, law: scurve,"
    " vmax: 1.0, amax: 10, jmax: 500}\n";  // 4
const char* kAnalysis =
    "analysis:\n"      // 5
    "  transient:\n";  // 6

std::string with(const std::string& block) {
  return std::string(kHead) + kLine + kAnalysis + block;
}

ModelFile read(const std::string& text) { return read_model_string(text, "move.yaml"); }

void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& what) {
  test::expect_reader_error(text, "move.yaml", line, key + ": ", what);
}

TEST(TrajectoryReaderTest, EveryKey) {
  const ModelFile f =
      read(with("    method: cvode\n"
                "    dt_out: 2.0e-3\n"
                "    rtol: 1.0e-5\n"
                "    atol: 1.0e-9\n"
                "    max_step: 1.0e-3\n"
                "    damping: {rayleigh: [5.3, 2.0e-5]}\n"
                "    settle_window: 0.2\n"
                "    update_interval: 0.01\n"
                "    gravity: [0, 0, -9.81]\n"
                "    settle_tolerance: 1.0e-6\n"));
  ASSERT_TRUE(f.family.has_value());
  ASSERT_TRUE(f.family->trajectory);
  EXPECT_EQ(f.family->trajectory_where, "move.yaml:4: trajectory");
  const double T = f.family->trajectory->duration();
  EXPECT_GT(T, 0.1);
  EXPECT_LT(T, 0.3);
  const Pose end = f.family->trajectory->at(T).pose;
  EXPECT_NEAR((end.position - Vec3(0.05, 0, -0.70)).norm(), 0.0, 1e-12);
  ASSERT_TRUE(f.analysis.has_transient);
  const TransientSettings& s = f.analysis.transient;
  EXPECT_TRUE(s.trajectory);
  EXPECT_EQ(s.integrator.method, TransientMethod::cvode);
  EXPECT_DOUBLE_EQ(s.integrator.dt_out, 2e-3);
  EXPECT_DOUBLE_EQ(s.integrator.rtol, 1e-5);
  EXPECT_DOUBLE_EQ(s.integrator.atol, 1e-9);
  EXPECT_DOUBLE_EQ(s.integrator.max_step, 1e-3);
  EXPECT_EQ(s.integrator.damping.kind, Damping::Kind::rayleigh);
  EXPECT_DOUBLE_EQ(s.integrator.damping.alpha, 5.3);
  EXPECT_DOUBLE_EQ(s.integrator.damping.beta, 2e-5);
  EXPECT_DOUBLE_EQ(s.settle_window, 0.2);
  EXPECT_DOUBLE_EQ(s.update_interval, 0.01);
  EXPECT_EQ(s.gravity, Vec3(0, 0, -9.81));
  EXPECT_DOUBLE_EQ(s.settle_tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(s.move_duration, T);
  EXPECT_DOUBLE_EQ(s.integrator.t_end, T + 0.2);
  EXPECT_TRUE(s.loads.empty());
  EXPECT_TRUE(s.outputs.empty());
}

TEST(TrajectoryReaderTest, Defaults) {
  const ModelFile f = read(with("    method: ida\n"));
  const TransientSettings& s = f.analysis.transient;
  const double T = f.family->trajectory->duration();
  EXPECT_TRUE(s.trajectory);
  EXPECT_DOUBLE_EQ(s.settle_window, 0.5);
  EXPECT_DOUBLE_EQ(s.update_interval, 0.0);  // dt_out
  EXPECT_EQ(s.gravity, Vec3::Zero());
  EXPECT_DOUBLE_EQ(s.settle_tolerance, 1e-5);
  EXPECT_DOUBLE_EQ(s.integrator.t_end, T + 0.5);
  EXPECT_DOUBLE_EQ(s.integrator.dt_out, 0.0);  // t_end / 1000 when run
}

TEST(TrajectoryReaderTest, WithoutATransientBlockTheDefaultsApply) {
  const ModelFile f = read(std::string(kHead) + kLine);
  ASSERT_TRUE(f.family->trajectory);
  EXPECT_FALSE(f.analysis.has_transient);
  const TransientSettings& s = f.analysis.transient;
  EXPECT_TRUE(s.trajectory);
  EXPECT_DOUBLE_EQ(s.integrator.t_end, f.family->trajectory->duration() + 0.5);
  EXPECT_EQ(s.where, "move.yaml:4: trajectory");
}

TEST(TrajectoryReaderTest, OtherPathsAndLaws) {
  const ModelFile c = read(std::string(kHead) +
                           "trajectory: {type: circle, radius: 0.05, law: constant_speed, "
                           "duration: 0.5}\n");
  EXPECT_DOUBLE_EQ(c.family->trajectory->duration(), 0.5);
  const ModelFile b = read(std::string(kHead) +
                           "trajectory: {type: butterfly, size: 0.05, law: kane, duration: 1}\n");
  EXPECT_DOUBLE_EQ(b.family->trajectory->duration(), 1.0);
  // A line to the pose itself is at rest (duration 0): the simulated time is settle_window.
  const ModelFile z = read(std::string(kHead) +
                           "trajectory: {type: line, to: {position: [0, 0, -0.70]}, law: "
                           "trapezoid, vmax: 1, amax: 10}\n" +
                           kAnalysis + "    settle_window: 0.1\n");
  EXPECT_DOUBLE_EQ(z.analysis.transient.integrator.t_end, 0.1);
}

TEST(TrajectoryReaderTest, TransientKeyErrors) {
  expect_error(with("    t_end: 1.0\n"), 7, "analysis.transient.t_end",
               "not allowed with a trajectory: the simulated time is the move");
  expect_error(with("    t_end: 1.0\n"), 7, "analysis.transient.t_end", "settle_window");
  expect_error(with("    loads: [{load: fx_1000N}]\n"), 7, "analysis.transient.loads",
               "not used along a trajectory");
  expect_error(with("    outputs: [platform]\n"), 7, "analysis.transient.outputs",
               "not used along a trajectory");
  expect_error(with("    initial: rest\n"), 7, "analysis.transient.initial",
               "not used along a trajectory");
  expect_error(with("    method: modal\n"), 7, "analysis.transient.method",
               "'modal' is not available along a trajectory");
  expect_error(with("    settle_window: -1\n"), 7, "analysis.transient.settle_window",
               "must not be negative");
  expect_error(with("    update_interval: 0\n"), 7, "analysis.transient.update_interval",
               "must be positive");
  expect_error(with("    update_interval: 1.0e-9\n"), 7, "analysis.transient.update_interval",
               "at most 1,000,000");
  expect_error(with("    gravity: [0, -9.81]\n"), 7, "analysis.transient.gravity",
               "expected a list of 3 numbers");
  expect_error(with("    gravity: [0, 0, .nan]\n"), 7, "analysis.transient.gravity[2]", "finite");
  expect_error(with("    settle_tolerance: 0\n"), 7, "analysis.transient.settle_tolerance",
               "must be positive");
  expect_error(with("    settle_windw: 0.3\n"), 7, "analysis.transient.settle_windw",
               "did you mean 'settle_window'");
  expect_error(with("    dt_out: 5\n"), 7, "analysis.transient.dt_out",
               "must not exceed the move plus settle_window");
  // A move of zero duration needs a settle window.
  expect_error(std::string(kHead) +
                   "trajectory: {type: line, to: {position: [0, 0, -0.70]}, law: trapezoid, "
                   "vmax: 1, amax: 10}\n" +
                   kAnalysis + "    settle_window: 0\n",
               7, "analysis.transient.settle_window", "must be positive");
}

TEST(TrajectoryReaderTest, TrajectoryKeyErrors) {
  const std::string h = kHead;
  expect_error(h + "trajectory: {type: lien, to: {position: [0.05, 0, -0.7]}, law: trapezoid, "
                   "vmax: 1, amax: 10}\n",
               4, "trajectory.type", "unknown value 'lien' (did you mean 'line'?)");
  expect_error(h + "trajectory: {type: line, to: {position: [0.05, 0, -0.7]}, law: scurv, "
                   "vmax: 1, amax: 10}\n",
               4, "trajectory.law", "did you mean 'scurve'");
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {position: [0.05, 0, -0.7]}\n"
                   "  law: trapezoid\n"
                   "  vmx: 1\n",
               8, "trajectory.vmx", "did you mean 'vmax'");
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {postion: [0.05, 0, -0.7]}\n",
               6, "trajectory.to.postion", "did you mean 'position'");
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {position: [0.05, 0, -0.7]}\n"
                   "  law: trapezoid\n"
                   "  vmax: -1\n"
                   "  amax: 10\n",
               8, "trajectory.vmax", "must be > 0");
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {position: [0.05, 0, -0.7]}\n"
                   "  law: trapezoid\n"
                   "  vmax: .inf\n",
               8, "trajectory.vmax", "finite");
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {position: [0.05, 0, -0.7]}\n"
                   "  radius: 0.1\n"
                   "  law: trapezoid\n"
                   "  vmax: 1\n"
                   "  amax: 10\n",
               7, "trajectory.radius", "not a key of a line");
  expect_error(h + "trajectory: {type: line, to: {position: [0.05, 0, -0.7]}, law: trapezoid}\n", 4,
               "trajectory.vmax", "missing");
  expect_error(h + "trajectory: [line]\n", 4, "trajectory", "expected a map");
}

TEST(TrajectoryReaderTest, UnreachablePosesNameTheTimeAndThePose) {
  const std::string h = kHead;
  // The end pose out of the workspace: at the line of `to`.
  expect_error(h + "trajectory:\n"
                   "  type: line\n"
                   "  to: {position: [0.8, 0, -0.7]}\n"
                   "  law: trapezoid\n"
                   "  vmax: 1\n"
                   "  amax: 10\n",
               6, "trajectory.to", "the end pose (t = ");
  expect_error(h + "trajectory: {type: line, to: {position: [0.8, 0, -0.7]}, law: trapezoid, "
                   "vmax: 1, amax: 10}\n",
               4, "trajectory.to", "position [0.8, 0, -0.7] m, rotation_z 0 rad) is unreachable");
  // A circle through the pose that leaves the workspace on the way.
  expect_error(h + "trajectory: {type: circle, radius: 0.4, law: kane, duration: 1}\n", 4,
               "trajectory", "the pose at t = ");
}

TEST(TrajectoryReaderTest, KeysInTheWrongKindOfFile) {
  // `trajectory` belongs to a family file.
  expect_error(
      "pkmfe: 1\n"
      "nodes: {a: [0, 0, 0]}\n"
      "trajectory: {type: line, law: kane, duration: 1}\n",
      3, "trajectory", "belongs to a family file");
  // The trajectory keys of analysis.transient need a trajectory.
  const std::string no_traj = std::string(kHead) + kAnalysis;
  for (const char* k : {"settle_window: 0.3", "update_interval: 0.01", "gravity: [0, 0, -9.81]",
                        "settle_tolerance: 1.0e-5"}) {
    const std::string key = std::string(k).substr(0, std::string(k).find(':'));
    expect_error(no_traj + "    " + k + "\n    t_end: 1\n    loads: [{load: fx_1000N}]\n", 6,
                 "analysis.transient." + key, "only along a trajectory");
  }
}

}  // namespace
}  // namespace pkmfe
