#pragma once
/// \file ups_legged.hpp
/// The 6-dof UPS parallel manipulators of Ch.3 of the source book (M.H. Abedinnasab, Y.-J.
/// Yoon and H. Zohoor, "Exploiting Higher Kinematic Performance - Using a 4-Legged Redundant PM
/// Rather than Gough-Stewart Platforms", in Kucuk (ed.), Serial and Parallel Robot Manipulators,
/// InTech 2012, CC BY 3.0): the non-redundant 3-legged mechanism (`ups3`, after Beji & Pascal
/// 1999) and the redundantly actuated 4-legged one (`ups4`).
///
/// Architecture (Ch.3 sec 2): n legs (3 or 4), each base -U- lower tube -P- upper tube -S-
/// platform. Both the U joint's first rotation theta_i (about the shaft s_i of a rotary
/// actuator resting on the base) and the prismatic extension d_i (a linear actuator) are
/// actuated; the U's second rotation psi_i and the S are passive. The platform has 6 dof; the
/// 3-legged mechanism has 6 actuators, the 4-legged one 8 (2 redundant).
///
/// Geometry (sec 3): base points a_i = g (cos gamma_i, sin gamma_i, 0), platform points
/// b_i = h (cos gamma_i, sin gamma_i, 0) in platform axes, gamma = 0, 120, -120 deg (ups3) or
/// -45, 45, 135, -135 deg (ups4). The actuator shaft s_i is radial, (cos gamma_i, sin gamma_i,
/// 0) (the x axis of the chapter's frame C_i, eq 10). Leg vector d_i = p + R b_i - a_i (eq 4);
/// in C_i, d_i = |d_i| (sin psi, -sin theta cos psi, cos theta cos psi) (eq 8).
///
/// q = [theta_1..theta_n, d_1..d_n] (eq 13, 14): rad, then m. Inverse Jacobian (eqs 20-25):
/// row theta_i = [w_i', (b_i x w_i)'] / |w_i|^2 with w_i = s_i x d_i (|w_i| = d_i cos psi_i),
/// row d_i = [u_i', (b_i x u_i)'] with u_i = d_i / |d_i|; b_i = R b_i (global), twist at p.
#include <pkmfe/models/family.hpp>

namespace pkmfe {

/// The n-legged UPS mechanism of Ch.3 (n = 3 or 4); see the file comment.
class UpsLegged : public Family {
 public:
  std::string name() const override { return legs_ == 4 ? "ups4" : "ups3"; }
  std::string description() const override;

  Pose home_pose() const override;
  int dof() const override { return 6; }
  std::vector<std::string> task_coordinates() const override;
  MatX task_basis() const override { return MatX::Identity(6, 6); }
  /// "leg1.U" ... "legn.U" (the U's first coordinate, theta_i, rad), then "leg1.P" ...
  /// "legn.P" (the leg length d_i, m): the order of eq 13.
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed form (eqs 5-12). Unreachable: a rotation that is not one, a leg length outside
  /// [leg_length_min, leg_length_max], a leg more than u_joint_max_angle from the base normal or
  /// more than s_joint_max_angle from the platform normal.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic, 2n x 6 (eqs 20-25): see the file comment.
  MatX inverse_jacobian(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: node positions, the platform's inertial, joint axes and tube reference
  /// directions, the same numbers build(pose) gives, without building a model.
  void update(Model& model, const Pose& pose) const override;

  int legs() const { return legs_; }
  /// gamma_i (rad), i = 0..n-1.
  std::vector<double> leg_angles() const;
  /// Base points a_i (global, m) and platform points b_i (platform axes, m).
  std::vector<Vec3> base_points() const;
  std::vector<Vec3> platform_points() const;
  /// The rotary actuators' shafts s_i (global, unit, radial).
  std::vector<Vec3> shaft_axes() const;

 protected:
  explicit UpsLegged(int legs);
  void validate_parameters() const override;

 private:
  int legs_;
};

/// Ch.3's non-redundant 3-legged mechanism: 6 actuators, 6 dof.
class Ups3 : public UpsLegged {
 public:
  Ups3() : UpsLegged(3) {}
};

/// Ch.3's redundantly actuated 4-legged mechanism: 8 actuators, 6 dof.
class Ups4 : public UpsLegged {
 public:
  Ups4() : UpsLegged(4) {}
};

}  // namespace pkmfe
