/// The `trajectory` map of a family file (docs/trajectories.md): the proposed syntax reads into
/// the same trajectories as the C++ factories; errors carry FILE:LINE and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/trajectory_yaml.hpp>

namespace pkmfe {
namespace {

const Pose kStart = Pose::from_rotation_z(Vec3(0.0, 0.0, -0.8), 0.2);

std::string error_of(const std::string& text) {
  try {
    read_trajectory_text(text, "f.yaml", kStart);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryYaml, TheThreeExamplesOfTheProposal) {
  const auto line = read_trajectory_text(
      "family: x\n"
      "trajectory: {type: line, to: {position: [0.1, 0.05, -0.75], rotation_z: 0}, law: scurve,\n"
      "             vmax: 1.0, amax: 10, jmax: 200}\n",
      "f.yaml", kStart);
  const double d = (Vec3(0.1, 0.05, -0.75) - kStart.position).norm();
  EXPECT_EQ(line->duration(), make_scurve(d, 1.0, 10, 200)->duration());
  EXPECT_LT((line->at(1.0).pose.position - Vec3(0.1, 0.05, -0.75)).norm(), 1e-15);
  EXPECT_NEAR(line->at(1.0).pose.rotation_z(), 0.0, 1e-15);

  const auto circle = read_trajectory_text(
      "trajectory:\n  type: circle\n  radius: 0.05\n  turns: 1\n  law: constant_speed\n"
      "  duration: 0.5\n",
      "f.yaml", kStart);
  EXPECT_EQ(circle->duration(), 0.5);
  EXPECT_LT((circle->at(0).pose.position - kStart.position).norm(), 1e-15);
  EXPECT_NEAR(circle->at(0.25).twist.head<3>().norm(), 2 * 3.14159265358979323846 * 0.05 / 0.5,
              1e-13);

  const auto bf = read_trajectory_text(
      "trajectory: {type: butterfly, size: 0.1, law: kane, duration: 1}\n", "f.yaml", kStart);
  EXPECT_EQ(bf->duration(), 1.0);
  EXPECT_LT((bf->at(1.0).pose.position - kStart.position).norm(), 1e-15);
}

TEST(TrajectoryYaml, ErrorsCarryFileLineAndKey) {
  EXPECT_EQ(error_of("trajectory:\n  type: circle\n  radius: -1\n  law: kane\n  duration: 1\n"),
            "f.yaml:3: trajectory.radius: must be > 0 and finite (got -1)");
  // missing key: the line of the trajectory map
  EXPECT_EQ(error_of("a: 1\ntrajectory:\n  type: circle\n  law: kane\n  duration: 1\n"),
            "f.yaml:3: trajectory.radius: missing");
  const std::string unknown = error_of("trajectory:\n  type: line\n  radiuss: 1\n");
  EXPECT_NE(unknown.find("f.yaml:3: trajectory.radiuss: unknown key"), std::string::npos)
      << unknown;
  const std::string to_key = error_of("trajectory:\n  type: line\n  to:\n    positon: [1, 2, 3]\n");
  EXPECT_NE(to_key.find("f.yaml:4: trajectory.to.positon: unknown key"), std::string::npos)
      << to_key;
  EXPECT_EQ(error_of("trajectory:\n  type: line\n  to: {position: [1, 2]}\n  law: kane\n"),
            "f.yaml:3: trajectory.to.position: expected a list of 3 numbers [x, y, z]");
  EXPECT_EQ(error_of("trajectory:\n  type: circle\n  radius: big\n"),
            "f.yaml:3: trajectory.radius: expected a number, got 'big'");
  EXPECT_EQ(error_of("trajectory:\n  type: circle\n  radius: 0.1\n  law: kane\n  vmax: 2\n"
                     "  duration: 1\n"),
            "f.yaml:5: trajectory.vmax: not a key of law 'kane' (it takes a duration)");
  EXPECT_EQ(error_of("trajectory:\n  type: line\n  to: {position: [0, 0, 1]}\n  law: scurve\n"
                     "  vmax: 1\n  amax: 1\n"),
            "f.yaml:2: trajectory.jmax: missing");
  EXPECT_EQ(error_of("b: 2\n"), "f.yaml:1: trajectory: missing");
}

}  // namespace
}  // namespace pkmfe
