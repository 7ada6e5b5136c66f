/// examples/mechanism_3rps.yaml against the closed-form inverse kinematics of the 3-RPS
/// (derived below): the leg lengths and the parasitic motions x, y and rz from the task
/// coordinates z, roll and pitch.
///
/// Geometry (the file): base points B_i = R_b u_i and platform points r u_i about the platform
/// centre c (its centre of mass, the pose's point), u_i = (cos t_i, sin t_i, 0), t_i = 90, 210,
/// 330 deg, R_b = 0.3 m, r = 0.15 m, the platform written at c = (0, 0, 0.5) m. Leg i turns
/// about the base tangent a_i = (-sin t_i, cos t_i, 0) (its revolute), so it stays in the
/// vertical plane through B_i normal to a_i: a_i . (c + r R u_i) = 0 (a_i . B_i = 0).
/// With the platform's rotation R and the three angles 120 deg apart (t_i = 90 deg + phi_i,
/// phi_i = 0, 120, 240 deg), writing the constraint with sin 2t, cos 2t:
///   -x cos(phi) - y sin(phi) + r [ (R11 - R00) / 2 sin(phi) - (R10 + R01) / 2 cos(phi)
///                                   + (R10 - R01) / 2 ] = 0  for the three phi,
/// and 1, cos(phi), sin(phi) are independent over three points 120 deg apart, so
///   R10 = R01,  x = -r (R10 + R01) / 2 = -r R01,  y = r (R11 - R00) / 2.
/// The position analysis imposes z and the x, y components of log(R_target R^T) (the task's
/// rx, ry), so R = Rz(psi) R_t (R_t = Ry(pitch) Rx(roll)); R10 = R01 gives
///   psi = atan2(T01 - T10, T00 + T11)  (T = R_t; the branch through psi = 0 at no tilt).
/// Leg lengths l_i = |c + r R u_i - B_i|; the actuators are the slides of the lower tube
/// (node_a) relative to the rod (node_b) along the written leg direction: l_i0 - l_i.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <random>

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBaseRadius = 0.3, kPlatformRadius = 0.15, kWrittenZ = 0.5;

Vec3 radial(int i) {
  const double t = (90.0 + 120.0 * i) * kPi / 180.0;
  return Vec3(std::cos(t), std::sin(t), 0.0);
}

/// The closed form: the platform's full pose and the three actuator values.
struct Closed3Rps {
  Pose pose;
  Vec3 actuators;
};

Closed3Rps closed_form(double z, double roll, double pitch) {
  const Mat3 T = Pose::from_rpy(Vec3::Zero(), roll, pitch, 0.0).rotation;
  const double psi = std::atan2(T(0, 1) - T(1, 0), T(0, 0) + T(1, 1));
  const Mat3 R = Eigen::AngleAxisd(psi, Vec3::UnitZ()).toRotationMatrix() * T;
  Closed3Rps out;
  out.pose.rotation = R;
  out.pose.position =
      Vec3(-kPlatformRadius * R(0, 1), kPlatformRadius * (R(1, 1) - R(0, 0)) / 2.0, z);
  const double l0 = std::hypot(kBaseRadius - kPlatformRadius, kWrittenZ);
  for (int i = 0; i < 3; ++i) {
    const Vec3 P = out.pose.position + kPlatformRadius * R * radial(i);
    out.actuators(i) = l0 - (P - kBaseRadius * radial(i)).norm();
  }
  return out;
}

const MechanismFamily& example() {
  static const ModelFile f =
      read_model_file(std::string(PKMFE_SOURCE_DIR) + "/examples/mechanism_3rps.yaml");
  return dynamic_cast<const MechanismFamily&>(*f.family->family);
}

struct TaskPose {
  double z, roll, pitch;
};

std::vector<TaskPose> task_poses(int n) {
  std::mt19937 gen(31);
  std::uniform_real_distribution<double> z(0.46, 0.56), a(-0.1, 0.1);
  std::vector<TaskPose> out;
  for (int i = 0; i < n; ++i) out.push_back({z(gen), a(gen), a(gen)});
  return out;
}

TEST(Mechanism3Rps, ClosedFormKeepsEachLegInItsPlane) {
  // The derivation's check: the closed-form pose satisfies the three plane constraints.
  for (const TaskPose& t : task_poses(20)) {
    const Closed3Rps c = closed_form(t.z, t.roll, t.pitch);
    for (int i = 0; i < 3; ++i) {
      const Vec3 a = Vec3::UnitZ().cross(radial(i));
      const Vec3 P = c.pose.position + kPlatformRadius * c.pose.rotation * radial(i);
      EXPECT_NEAR(a.dot(P - kBaseRadius * radial(i)), 0.0, 1e-15);
    }
  }
}

TEST(Mechanism3Rps, InverseKinematicsEqualsTheClosedForm) {
  const MechanismFamily& mech = example();
  double worst_parasitic = 0.0;
  for (const TaskPose& t : task_poses(60)) {
    const Closed3Rps c = closed_form(t.z, t.roll, t.pitch);
    // Only z, roll and pitch are imposed: x, y and the rotation about z follow the legs.
    const PositionResult r = mech.solve(Pose::from_rpy(Vec3(0, 0, t.z), t.roll, t.pitch, 0.0));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_LE((r.actuators - c.actuators).cwiseAbs().maxCoeff(), 1e-10)
        << t.z << " " << t.roll << " " << t.pitch;
    EXPECT_LE((r.pose.position - c.pose.position).norm(), 1e-10);
    EXPECT_LE((r.pose.rotation - c.pose.rotation).norm(), 1e-10);
    worst_parasitic = std::max(worst_parasitic, r.pose.position.head<2>().norm());
  }
  EXPECT_GT(worst_parasitic, 1e-4);  // the parasitic motion is exercised (mm, not zero)
}

TEST(Mechanism3Rps, ForwardOfInverseIsIdentity) {
  const MechanismFamily& mech = example();
  for (const TaskPose& t : task_poses(10)) {
    const Closed3Rps c = closed_form(t.z, t.roll, t.pitch);
    const PositionResult fk = mech.forward_kinematics(c.actuators);
    ASSERT_TRUE(fk.ok()) << fk.message;
    EXPECT_LE((fk.pose.position - c.pose.position).norm(), 1e-10);
    EXPECT_LE((fk.pose.rotation - c.pose.rotation).norm(), 1e-10);
  }
}

}  // namespace
}  // namespace pkmfe
