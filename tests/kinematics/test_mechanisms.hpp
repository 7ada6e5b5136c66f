#pragma once
/// Mechanisms shared by the kinematics tests: the built-in families declared mechanism files,
/// and a planar four-bar with a flexible coupler.
#include <cmath>
#include <memory>
#include <pkmfe/kinematics/mechanism_family.hpp>

namespace pkmfe::testing {

/// A built-in family's model at its home pose, declared a mechanism with the family's
/// platform, task and actuated joints.
inline std::unique_ptr<MechanismFamily> family_as_mechanism(const Family& f,
                                                            std::vector<std::string> task) {
  MechanismSpec spec;
  spec.platform = f.platform_body_name();
  spec.task = std::move(task);
  spec.actuated = f.actuated_joint_names();
  return std::make_unique<MechanismFamily>(f.build(f.home_pose()), spec);
}

/// Four-bar in the x-y plane: ground pivots O2 = (0, 0, 0) and O4 = (d, 0, 0), crank O2-A of
/// length a (a beam), coupler A-B of length b (a flexible beam, 4 elements), rocker B-O4 of
/// length c (a rigid body, the platform). Written at crank angle theta2 = 90 deg and rocker
/// angle theta4 = 90 deg: a = 0.1, c = 0.2, d = 0.3, b = sqrt(0.1) m. Revolutes about z; the
/// crank joint "drive" is the actuator (node_a on the crank), locked for the elastic model.
struct FourBar {
  double a = 0.1, c = 0.2, d = 0.3, b = std::sqrt(0.1);
  Model model() const {
    Model m;
    m.name = "four_bar";
    const Material al = Material::from_nu(70e9, 0.33, 2700);
    const Section s = Section::rectangle(0.02, 0.006);
    const int g2 = m.add_node("g2", Vec3(0, 0, 0)), g4 = m.add_node("g4", Vec3(d, 0, 0));
    const int o2 = m.add_node("o2", Vec3(0, 0, 0)), ca = m.add_node("ca", Vec3(0, a, 0));
    const int ka = m.add_node("ka", Vec3(0, a, 0)), kb = m.add_node("kb", Vec3(d, c, 0));
    const int rb = m.add_node("rb", Vec3(d, c, 0)), o4 = m.add_node("o4", Vec3(d, 0, 0));
    m.add_beam("crank", o2, ca, s, al, 2);
    m.add_beam("coupler", ka, kb, s, al, 4);
    RigidBody ground;
    ground.name = "ground";
    ground.fixed = true;
    ground.nodes = {g2, g4};
    m.add_rigid_body(ground);
    RigidBody rocker;
    rocker.name = "rocker";
    rocker.mass = 0.5;
    rocker.com = Vec3(d, 0.5 * c, 0);
    rocker.inertia = Vec3(2e-3, 1e-4, 2e-3).asDiagonal();
    rocker.nodes = {rb, o4};
    m.add_rigid_body(rocker);
    auto revolute = [&](const std::string& n, int na, int nb, Actuation act) {
      Joint j;
      j.name = n;
      j.type = JointType::revolute;
      j.node_a = na;
      j.node_b = nb;
      j.axes = {Vec3::UnitZ()};
      j.actuation = {act};
      m.add_joint(j);
    };
    revolute("drive", o2, g2, Actuation::locked);
    revolute("ja", ka, ca, Actuation::passive);
    revolute("jb", rb, kb, Actuation::passive);
    revolute("jo4", o4, g4, Actuation::passive);
    return m;
  }
  MechanismSpec spec() const {
    MechanismSpec s;
    s.platform = "rocker";
    s.task = {"rz"};
    s.actuated = {"drive"};
    return s;
  }
  /// Rocker angle theta4 (rad, of O4 -> B from +x) for crank angle theta2, by intersecting the
  /// circle |B - A| = b with |B - O4| = c, on the written branch (B above the line A-O4).
  double rocker_angle(double theta2) const {
    const Vec3 A(a * std::cos(theta2), a * std::sin(theta2), 0), O4(d, 0, 0);
    const Vec3 e = O4 - A;
    const double L = e.norm();
    const double x = (b * b - c * c + L * L) / (2 * L), h = std::sqrt(b * b - x * x);
    const Vec3 u = e / L, n(-u.y(), u.x(), 0);
    const Vec3 B = A + x * u + h * n;
    return std::atan2(B.y(), B.x() - d);
  }
  /// Freudenstein: K1 cos(theta4) - K2 cos(theta2) + K3 - cos(theta2 - theta4) (zero when
  /// the loop closes), K1 = d/a, K2 = d/c, K3 = (a^2 - b^2 + c^2 + d^2) / (2 a c).
  double freudenstein(double theta2, double theta4) const {
    const double K1 = d / a, K2 = d / c, K3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
    return K1 * std::cos(theta4) - K2 * std::cos(theta2) + K3 - std::cos(theta2 - theta4);
  }
};

}  // namespace pkmfe::testing
