/// Mechanism files through the reader: the model is posed at `pose` (the platform where the
/// pose says, the legs' slides as the position analysis gives them), `sweep` and `trajectory`
/// are accepted, and the errors carry FILE:LINE: KEY.
#include <gtest/gtest.h>

#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <sstream>

namespace pkmfe {
namespace {

std::string example() {
  std::ifstream in(std::string(PKMFE_SOURCE_DIR) + "/examples/mechanism_3rps.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(MechanismReader, PosesTheModel) {
  const ModelFile f = read_model_string(example(), "m.yaml");
  ASSERT_TRUE(f.family);
  const auto* mech = dynamic_cast<const MechanismFamily*>(f.family->family.get());
  ASSERT_NE(mech, nullptr);
  const RigidBody& plat = f.model.bodies()[*f.model.find_body("platform")];
  EXPECT_NEAR(plat.com.z(), 0.52, 1e-12);
  const Vec3 rpy = Pose{plat.com, mech->solve(f.family->pose).pose.rotation}.rpy();
  EXPECT_NEAR(rpy.x(), 0.05, 1e-12);
  EXPECT_NEAR(rpy.y(), -0.03, 1e-12);
  // Each leg's length |platform_i - base_i| grew by its actuator's slide; the slide is node_a's
  // (the lower tube's) relative to node_b's (the rod's) along the axis, so it is negative.
  const PositionResult r = mech->solve(f.family->pose);
  for (int i = 1; i <= 3; ++i) {
    const std::string k = std::to_string(i);
    const Model& ref = mech->mechanism().reference();
    auto length = [&](const Model& m) {
      return (m.nodes()[*m.find_node("platform" + k)].x - m.nodes()[*m.find_node("base" + k)].x)
          .norm();
    };
    EXPECT_NEAR(length(f.model) - length(ref), -r.actuators(i - 1), 1e-12);
  }
  EXPECT_TRUE(f.family->has_sweep);
  EXPECT_EQ(f.family->sweep.nz(), 6);
}

TEST(MechanismReader, TrajectoryIsAccepted) {
  const std::string text = example() +
                           "trajectory: {type: line, to: {position: [0, 0, 0.54]}, law: scurve, "
                           "vmax: 0.1, amax: 1, jmax: 50}\n";
  const ModelFile f = read_model_string(text, "m.yaml");
  ASSERT_TRUE(f.family && f.family->trajectory);
  EXPECT_TRUE(f.analysis.transient.trajectory);
}

TEST(MechanismReader, ErrorsNameFileLineAndKey) {
  auto message = [](const std::string& text) {
    try {
      read_model_string(text, "m.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(replaced(example(), "platform: platform\n", "platform: platfrom\n"))
                .find("mechanism.platform: no rigid body 'platfrom' (did you mean 'platform'?)"),
            std::string::npos);
  EXPECT_NE(message(replaced(example(), "sweep: {z:", "sweep: {x: [-0.01, 0.01, 0.01], z:"))
                .find("sweep.x: 'x' is not a task coordinate"),
            std::string::npos);
  EXPECT_NE(message(replaced(example(), "task: [z, rx, ry]", "task: [z, rx, rq]"))
                .find("mechanism.task[2]"),
            std::string::npos);
  const std::string far = message(replaced(example(), "[0, 0, 0.52]", "[0, 0, 0.9]"));
  EXPECT_NE(far.find("m.yaml:"), std::string::npos) << far;
  EXPECT_NE(far.find(": pose: unreachable: "), std::string::npos) << far;
}

}  // namespace
}  // namespace pkmfe
