#pragma once
/// \file stewart_6ups.hpp
/// The 6-UPS Gough-Stewart platform of Ch.2 of the source book (docs/book-notes.md) (Bingul &
/// Karahan, "Dynamic Modeling and Simulation of Stewart Platform", in Kucuk (ed.), Serial and
/// Parallel Robot Manipulators - Kinematics, Dynamics, Control and Optimization, InTech 2012, CC
/// BY 3.0).
///
/// Geometry from the chapter's point tables (Table 1: platform points GT_i, Table 2: base points
/// B_i; the attachment formulas eqs 1-2 disagree with them and are not used), treated as a 6-6
/// platform, leg i from B_i to T_i. The points keep the tables' angles; base_radius and
/// platform_radius scale them (defaults: the tables' radii, i.e. half of Table 3's "r_base",
/// "r_p", which are diameters). Masses and the platform inertia from Table 3.
///
/// Each leg: ground -U- lower tube (beam) -P (actuated)- upper tube (beam) -S- platform (rigid
/// body). U: first axis fixed in the base, horizontal and normal to the home leg direction;
/// second axis fixed in the leg, normal to the leg and to the first axis. P: along the leg; its
/// coordinate is the extension (upper relative to lower). The lower tube has the fixed length
/// lower_tube_length from the U centre to the P joint; the upper tube takes up the rest of the
/// leg length. See docs/families.md for the parameter table.
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Stewart6Ups : public Family {
 public:
  Stewart6Ups();

  std::string name() const override { return "stewart_6ups"; }
  std::string description() const override;

  Pose home_pose() const override;
  int dof() const override { return 6; }
  std::vector<std::string> task_coordinates() const override;
  MatX task_basis() const override { return MatX::Identity(6, 6); }
  /// "leg1.P" ... "leg6.P"; q = leg lengths |T_i - B_i| (m).
  std::vector<std::string> actuated_joint_names() const override;

  /// Leg lengths; unreachable when a length leaves [leg_length_min, leg_length_max] or a U or
  /// S joint leaves its cone (u_joint_max_angle, s_joint_max_angle from the home direction).
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic: row i = [u_i', ((R g_i) x u_i)'], u_i the unit leg vector, g_i the platform
  /// point in platform axes (qdot_i = u_i . (v + w x R g_i)).
  MatX inverse_jacobian(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: node positions, the platform's inertial, joint axes and tube reference
  /// directions, the same numbers build(pose) gives, without building a model.
  void update(Model& model, const Pose& pose) const override;

  /// Base attachment points B_i (global) and platform points g_i (platform axes), i = 0..5.
  std::vector<Vec3> base_points() const;
  std::vector<Vec3> platform_points() const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
