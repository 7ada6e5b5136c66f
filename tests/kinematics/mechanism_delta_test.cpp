/// examples/mechanism_delta.yaml (the Delta robot written as a mechanism file with parameters
/// and repeat) against the built-in Delta family (models/delta.hpp): the generic position
/// analysis against the family's closed-form inverse kinematics (Clavel's per-leg solution) and
/// its three-sphere forward kinematics, and the elastic model at a pose against the family's
/// model at the same pose (the two constructions are the same model: 1e-8).
#include <gtest/gtest.h>

#include <map>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <pkmfe/models/delta.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <random>

namespace pkmfe {
namespace {

const std::string kFile = std::string(PKMFE_SOURCE_DIR) + "/examples/mechanism_delta.yaml";

/// The example read (at its `pose`) and its mechanism.
struct DeltaFile {
  explicit DeltaFile(const ReadOptions& o = {}) : file(read_model_file(kFile, o)) {
    mech = dynamic_cast<const MechanismFamily*>(file.family->family.get());
  }
  ModelFile file;
  const MechanismFamily* mech = nullptr;
};

/// Deterministic platform positions of the family's workspace (its closed form reaches them:
/// arm range, ball-joint cone, elbow margin), spread over x, y in [-0.25, 0.25] m and z in
/// [-1.0, -0.6] m.
std::vector<Pose> workspace_poses(const Delta& fam, int n) {
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> xy(-0.25, 0.25), z(-1.0, -0.6);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = Pose::from_rotation_z(Vec3(xy(gen), xy(gen), z(gen)), 0.0);
    if (fam.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

TEST(MechanismDelta, FileIsTheFamilysDefaultRobot) {
  const DeltaFile d;
  ASSERT_NE(d.mech, nullptr);
  const Delta fam;
  // Written at the family's home pose: the same arm angles (relative 0 there).
  EXPECT_LE((d.mech->home_pose().position - fam.home_pose().position).norm(), 1e-15);
  EXPECT_EQ(d.mech->actuated_joint_names(), fam.actuated_joint_names());
  EXPECT_EQ(d.mech->task_coordinates(), fam.task_coordinates());
  const MechanismMobility& m = d.mech->mechanism().mobility();
  EXPECT_EQ(m.free, 3);  // the universal joints leave no rod spinning about itself
  EXPECT_EQ(m.locked, 0);
  EXPECT_EQ(m.idle, 0);
  EXPECT_EQ(m.platform, 3);
}

TEST(MechanismDelta, InverseKinematicsEqualsTheClosedForm) {
  const DeltaFile d;
  ASSERT_NE(d.mech, nullptr);
  const Delta fam;
  const VecX q_home = fam.inverse_kinematics(fam.home_pose()).q;
  int n = 0;
  for (const Pose& p : workspace_poses(fam, 60)) {
    const IkResult closed = fam.inverse_kinematics(p);
    const PositionResult r = d.mech->solve(p);
    ASSERT_TRUE(r.ok()) << r.message << " at " << p.position.transpose();
    EXPECT_LE((r.actuators - (closed.q - q_home)).cwiseAbs().maxCoeff(), 1e-10)
        << p.position.transpose();
    EXPECT_LE((r.pose.position - p.position).norm(), 1e-11);
    EXPECT_LE((r.pose.rotation - Mat3::Identity()).norm(), 1e-11);  // the platform translates
    ++n;
  }
  EXPECT_EQ(n, 60);
}

TEST(MechanismDelta, ForwardKinematicsRoundTripAndThreeSpheres) {
  const DeltaFile d;
  ASSERT_NE(d.mech, nullptr);
  const Delta fam;
  const VecX q_home = fam.inverse_kinematics(fam.home_pose()).q;
  for (const Pose& p : workspace_poses(fam, 12)) {
    const PositionResult ik = d.mech->solve(p);
    ASSERT_TRUE(ik.ok()) << ik.message;
    const PositionResult fk = d.mech->forward_kinematics(ik.actuators);
    ASSERT_TRUE(fk.ok()) << fk.message;
    EXPECT_LE((fk.pose.position - p.position).norm(), 1e-10);
    EXPECT_LE((fk.pose.rotation - Mat3::Identity()).norm(), 1e-10);
    // The family's closed-form forward kinematics (three spheres) from the same arm angles.
    const auto sphere = fam.forward_kinematics(ik.actuators + q_home);
    ASSERT_TRUE(sphere.has_value());
    EXPECT_LE((sphere->position - fk.pose.position).norm(), 1e-10);
  }
  // Arm angles not taken from an inverse solution: forward against the three spheres.
  for (const Vec3& dq : {Vec3(0.1, -0.05, 0.02), Vec3(-0.2, 0.15, 0.1), Vec3(0.3, 0.3, 0.3)}) {
    const PositionResult fk = d.mech->forward_kinematics(dq);
    ASSERT_TRUE(fk.ok()) << fk.message;
    const auto sphere = fam.forward_kinematics(dq + q_home);
    ASSERT_TRUE(sphere.has_value());
    EXPECT_LE((sphere->position - fk.pose.position).norm(), 1e-10);
  }
}

/// Frequencies (Hz) of the lowest `modes` modes and the Cartesian stiffness at the platform.
std::pair<VecX, Mat6> elastic(const Model& m, int modes) {
  System sys(m, SystemOptions{});
  EigenOptions eo;
  eo.modes = modes;
  const ModalResult r = solve_modal(sys, eo);
  EXPECT_TRUE(r.ok()) << r.message;
  const CartesianStiffnessResult k =
      cartesian_stiffness(sys, DofOwner::body(*m.find_body("platform")));
  EXPECT_TRUE(k.ok()) << k.message;
  return {r.frequencies_hz, k.K};
}

TEST(MechanismDelta, ElasticModelEqualsTheFamilysAtThePose) {
  const DeltaFile d;
  ASSERT_NE(d.mech, nullptr);
  const Delta fam;
  for (const Vec3& x : {Vec3(0, 0, -0.8), Vec3(0.05, -0.03, -0.85), Vec3(-0.15, 0.1, -0.7),
                        Vec3(0.2, 0.12, -0.95)}) {
    const Pose p = Pose::from_rotation_z(x, 0.0);
    ASSERT_TRUE(fam.inverse_kinematics(p).reachable);
    const Model a = d.mech->build(p), b = fam.build(p);
    // Same nodes (names and positions), bodies' mass properties and joint axes.
    ASSERT_EQ(a.nodes().size(), b.nodes().size());
    for (const Node& n : b.nodes()) {
      const auto i = a.find_node(n.name);
      ASSERT_TRUE(i) << n.name;
      EXPECT_LE((a.nodes()[*i].x - n.x).norm(), 1e-11) << n.name;
    }
    for (const RigidBody& body : b.bodies()) {
      const RigidBody& other = a.bodies()[*a.find_body(body.name)];
      EXPECT_LE((other.com - body.com).norm(), 1e-11) << body.name;
      EXPECT_LE((other.inertia - body.inertia).norm(), 1e-15) << body.name;
      EXPECT_EQ(other.mass, body.mass);
    }
    for (const Joint& j : b.joints()) {
      const Joint& other = a.joints()[*a.find_joint(j.name)];
      ASSERT_EQ(other.axes.size(), j.axes.size()) << j.name;
      for (std::size_t k = 0; k < j.axes.size(); ++k) {
        // An axis and its opposite are the same joint freedom.
        const Vec3 u = other.axes[k].normalized(), v = j.axes[k].normalized();
        EXPECT_LE(std::min((u - v).norm(), (u + v).norm()), 1e-10) << j.name;
      }
    }
    // Circular tubes: the beams' roll (turned with the rod in the mechanism, the arm's normal in
    // the family) does not matter, so the elastic models agree to round-off.
    const auto [fa, Ka] = elastic(a, 8);
    const auto [fb, Kb] = elastic(b, 8);
    EXPECT_LE(((fa - fb).array() / fb.array()).abs().maxCoeff(), 1e-8) << x.transpose();
    EXPECT_LE((Ka - Kb).cwiseAbs().maxCoeff(), 1e-8 * Kb.cwiseAbs().maxCoeff()) << x.transpose();
  }
}

TEST(MechanismDelta, SetParametersFollowTheFamily) {
  // --set forearm_length=0.85 in the file and the family's forearm_length = 0.85: the written
  // configuration is recomputed by the file's expressions and both give the same arm angles.
  ReadOptions o;
  o.set = {{"forearm_length", "0.85"}, {"home_z", "-0.85"}};
  const DeltaFile d(o);
  ASSERT_NE(d.mech, nullptr);
  Delta fam;
  fam.set_parameter("forearm_length", 0.85);
  fam.set_parameter("home_z", -0.85);
  const VecX q_home = fam.inverse_kinematics(fam.home_pose()).q;
  for (const Pose& p : workspace_poses(fam, 10)) {
    const PositionResult r = d.mech->solve(p);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE((r.actuators - (fam.inverse_kinematics(p).q - q_home)).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(MechanismDelta, LimitsAreTheFamilysArmRange) {
  const DeltaFile d;
  ASSERT_NE(d.mech, nullptr);
  const Delta fam;
  // Low under the base the arms hang beyond 90 deg below the horizontal (arm_angle_max): at
  // z = -1.138 m the closed form gives 92.2 deg, at z = -1.13 m 86.1 deg.
  const Pose low = Pose::from_rotation_z(Vec3(0, 0, -1.138), 0.0);
  const IkResult closed = fam.inverse_kinematics(low);
  ASSERT_FALSE(closed.reachable);
  EXPECT_NE(closed.reason.find("outside its range"), std::string::npos) << closed.reason;
  const IkResult generic = d.mech->inverse_kinematics(low);
  EXPECT_FALSE(generic.reachable);
  EXPECT_NE(generic.reason.find("joint 'leg"), std::string::npos) << generic.reason;
  const Pose inside = Pose::from_rotation_z(Vec3(0, 0, -1.13), 0.0);
  const IkResult q = fam.inverse_kinematics(inside);
  EXPECT_NEAR(q.q(0), 86.1 * 3.14159265358979 / 180, 1e-3);
  const IkResult g = d.mech->inverse_kinematics(inside);
  ASSERT_TRUE(g.reachable) << g.reason;
  EXPECT_NEAR(g.q(0), q.q(0) - fam.inverse_kinematics(fam.home_pose()).q(0), 1e-10);
}

}  // namespace
}  // namespace pkmfe
