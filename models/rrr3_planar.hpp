#pragma once
/// \file rrr3_planar.hpp
/// The planar 3-RRR parallel manipulator of Ch.1 of the source book (S. Kucuk, "Inverse
/// Dynamics of RRR Fully Planar Parallel Manipulator Using DH Method", in Kucuk (ed.), Serial
/// and Parallel Robot Manipulators, InTech 2012, CC BY 3.0), with the kinematic and mass data
/// of its Table 1. Task coordinates [x, y, rz] of the end-effector point P in the plane z = 0.
///
/// Leg i (i = 0..2): base point O_i -R(actuated, theta_i)- proximal link (length l_(2i-1))
/// to the elbow E_i = O_i + l_(2i-1) (cos theta_i, sin theta_i) -R- distal link (l_(2i)) to the
/// platform point M_i = P + Rz(phi) b_i -R- platform (a rigid equilateral triangle M1 M2 M3
/// with P at its centre). All revolute axes are along z. Table 1 is dimensionless: pkmfe reads
/// its length unit as 0.1 m (links 1 m, base O1 (0, 0), O2 (2, 0), O3 (1, 3.2) m, platform
/// side 1 m).
///
/// Inverse kinematics per leg (Ch.1 eqs 4-7, re-derived): |M_i - E_i| = l_(2i) gives
/// theta_i = atan2(d_y, d_x) + branch_i acos((l1^2 + |d|^2 - l2^2) / (2 l1 |d|)), d = M_i - O_i;
/// branch_i = +1 puts the elbow to the left of O_i -> M_i (counter-clockwise), -1 to the right.
/// The passive angles are alpha_i = atan2(M_i - E_i) - theta_i (eq 7b).
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Rrr3Planar : public Family {
 public:
  Rrr3Planar();

  std::string name() const override { return "rrr3_planar"; }
  std::string description() const override;

  /// The centre of the chapter's butterfly path: P = (1.5, 1.5, 0) m, phi = 30 deg (Ch.1 sec 3).
  Pose home_pose() const override;
  int dof() const override { return 3; }
  std::vector<std::string> task_coordinates() const override;
  /// Columns: vx, vy, wz.
  MatX task_basis() const override;
  /// "leg1.R1" ... "leg3.R1"; q = theta_i, the proximal links' angles from global x (rad).
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed form per leg. Unreachable: a pose out of the plane z = 0 or tilted, a leg that
  /// cannot close (|d| outside [|l1 - l2|, l1 + l2]), an elbow within elbow_margin of its
  /// stretched / folded (serial) singularity.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic, from d/dt |M_i - E_i|^2 = 0 with w_i = M_i - E_i, t_i = (-sin, cos) theta_i:
  /// row i = [w_i^T, w_i . (z x Rz(phi) b_i)] / (l_(2i-1) w_i . t_i).
  MatX inverse_jacobian(const Pose& pose) const override;
  /// The out-of-plane wrenches every planar leg exerts (f_z, m_x, m_y about the reference
  /// point): rank 3 at every pose, so a constraint singularity cannot occur.
  std::optional<MatX> constraint_wrenches(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: the nodes, the links' internal nodes and the platform's inertia moved to the
  /// pose (every number equal to build()'s); InputError for a model of another structure.
  void update(Model& model, const Pose& pose) const override;

  /// Base points O_i and platform points b_i (platform axes, relative to P), m, z = 0.
  std::vector<Vec3> base_points() const;
  std::vector<Vec3> platform_points() const;

  /// The solved configuration of one leg (angles rad, points global).
  struct LegState {
    bool ok = false;
    std::string reason;
    double theta = 0.0, alpha = 0.0;
    Vec3 O, E, M;
  };
  LegState solve_leg(int leg, const Pose& pose) const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
