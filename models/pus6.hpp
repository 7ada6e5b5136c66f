#pragma once
/// \file pus6.hpp
/// The 6-PUS parallel manipulator with its linear actuators on the base of Ch.18 of the source
/// book (Nguyen Minh Thanh, Le Hoai Quoc & Victor Glazunov, "Singularity Analysis, Constraint
/// Wrenches and Optimal Design of Parallel Manipulators", in Kucuk (ed.), Serial and Parallel
/// Robot Manipulators - Kinematics, Dynamics, Control and Optimization, InTech 2012, CC BY 3.0).
///
/// Leg i (i = 0..5): a vertical slider (actuated prismatic joint P, axis z) at the base point
/// B_i = (x_Bi, y_Bi, 0) carries the point C_i = (x_Bi, y_Bi, theta_i); a link of fixed length
/// l_i joins C_i (universal joint U) to the platform point A_i (spherical joint S). theta_i,
/// the slider height (m), is the actuated coordinate (Ch.18 sec 2).
///
/// Geometry (`geometry`): 0, the chapter's parametric layout (sec 2): A_1 A_3 A_5 and A_2 A_4 A_6
/// are equilateral triangles on the platform circle of radius platform_radius, the angle
/// platform_pair_angle (psi_p) between A_1 and A_2 seen from the centre; the base points
/// likewise (base_radius, base_pair_angle psi_b); one link length. The chapter gives no
/// numbers for them: the defaults are pkmfe's own design (docs/families.md). 1, the numeric
/// example of sec 4: its points r_i (platform) and s_i (C_i) in the chapter's unit, read as
/// example_unit metres, the link lengths |r_i - s_i| of that example and its pose as the home
/// pose. That pose is a direct (type 2) singularity: det(E) = 0.
///
/// Inverse kinematics (eqs 1-4, closed form): with d_i = A_i - B_i, g_i = |d_i|_xy (eq 2),
/// h_i = sqrt(l_i^2 - g_i^2) (eq 3), theta_i = z_Ai - h_i (eq 4; the slider below the platform
/// point). Inverse Jacobian (eq 8): e_i = (A_i - C_i) / l_i, theta_i' = e_i . v_Ai / e_iz with
/// v_Ai = v + w x (A_i - p): row i = [e_i', ((A_i - p) x e_i)'] / e_iz. Its rows are the
/// chapter's wrench matrix E (eq 5: the zero-pitch wrenches of the stalled legs along C_i A_i)
/// divided by e_iz: a type 1 singularity where a link is horizontal (e_iz = 0), a type 2 one
/// where det(E) = 0.
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Pus6 : public Family {
 public:
  Pus6();

  std::string name() const override { return "pus6"; }
  std::string description() const override;

  Pose home_pose() const override;
  int dof() const override { return 6; }
  std::vector<std::string> task_coordinates() const override;
  MatX task_basis() const override { return MatX::Identity(6, 6); }
  /// "leg1.P" ... "leg6.P"; q = slider heights theta_i (m).
  std::vector<std::string> actuated_joint_names() const override;

  /// Eqs 1-4. Unreachable: a link shorter than its horizontal offset g_i (eq 3 has no root), a
  /// slider height outside [slider_min, slider_max], the link tilted beyond u_joint_max_angle
  /// from its home direction at the U joint or beyond s_joint_max_angle (seen in platform axes)
  /// at the S joint.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic (eq 8), see the file comment; rows of a horizontal link are infinite.
  MatX inverse_jacobian(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: node positions, the platform's inertial, joint axes and link reference
  /// directions, the same numbers build(pose) gives, without building a model.
  void update(Model& model, const Pose& pose) const override;

  /// Base points B_i (global, z = 0) and platform points a_i (platform axes), i = 0..5.
  std::vector<Vec3> base_points() const;
  std::vector<Vec3> platform_points() const;
  /// Link lengths l_i (m).
  std::vector<double> link_lengths() const;

  /// The chapter's wrench matrix E (eq 5), 6 x 6: row i = [e_i', (c_i x e_i)'], the unit
  /// zero-pitch wrench of stalled leg i along its link through C_i (c_i its position vector,
  /// moments about the global origin). Needs a pose where every link reaches (g_i <= l_i).
  Mat6 wrench_matrix(const Pose& pose) const;

  /// Pressure angles (eqs 18-20, rad, one per leg, in [0, pi/2]): with every actuator but i
  /// stalled the platform moves along the twist Omega_i reciprocal to the other five wrenches;
  /// alpha_i is the angle between the velocity of A_i under Omega_i and leg i's force (along
  /// e_i). pi/2 for a leg of a linearly dependent group (the type 2 singularity).
  VecX pressure_angles(const Pose& pose) const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
