#pragma once
/// \file planar_2dof_redundant.hpp
/// The 2-dof redundantly actuated planar parallel manipulator of Ch.12 of the source book (W.
/// Shang and S. Cong, "Nonlinear Dynamic Control and Friction Compensation of Parallel
/// Manipulators", in Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012, CC BY
/// 3.0): three 2R chains from the base points A1 (0, 0.25), A2 (0.433, 0), A3 (0.433, 0.5) m,
/// all links l = 0.244 m (sec 2), meeting at the common joint O, the end-effector. Task
/// coordinates [x, y] of O in the plane z = 0; 3 actuators for 2 dof.
///
/// Chain i (i = 0..2): base -R (actuated, q_ai)- proximal link to the elbow
/// E_i = A_i + l1 (cos q_ai, sin q_ai) -R (passive)- distal link to O = E_i + l2 (cos q_bi,
/// sin q_bi); q_ai, q_bi are absolute angles from global x (the chapter's W and S of eqs 5, 9
/// are written in them). At O the end-effector shaft (the `platform` body) is carried by chain
/// 1's distal link; the distal links of chains 2 and 3 turn on it (revolutes about z). The
/// platform therefore turns with chain 1's distal link (w_z = qdot_b1) while O translates.
///
/// Inverse kinematics per chain: q_ai = atan2(d) + branch_i acos((l1^2 + |d|^2 - l2^2) /
/// (2 l1 |d|)), d = O - A_i; branch_i = +1 puts the elbow to the left of A_i -> O. Inverse
/// Jacobian (the chapter's S, eq 9, re-derived from d/dt of O = E_i + l2 e_bi): row i =
/// (cos q_bi, sin q_bi) / (l1 sin(q_bi - q_ai)).
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Planar2DofRedundant : public Family {
 public:
  Planar2DofRedundant();

  std::string name() const override { return "planar_2dof_redundant"; }
  std::string description() const override;

  /// O at the centre of the chapter's circular trajectories, (0.29, 0.25, 0) m (sec 4.2, 5).
  Pose home_pose() const override;
  int dof() const override { return 2; }
  std::vector<std::string> task_coordinates() const override;
  /// Columns: vx, vy.
  MatX task_basis() const override;
  /// "leg1.R1" ... "leg3.R1"; q = q_a1, q_a2, q_a3 (rad).
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed form per chain. Unreachable: a pose out of the plane z = 0 or rotated, a chain
  /// that cannot close, an elbow within elbow_margin of its stretched / folded singularity.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic, 3 x 2 (the chapter's S): see the file comment.
  MatX inverse_jacobian(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: the nodes, the links' internal nodes and the platform's inertia moved to the
  /// pose (every number equal to build()'s); InputError for a model of another structure.
  void update(Model& model, const Pose& pose) const override;

  /// One chain's solved configuration (angles rad, points global).
  struct LegState {
    bool ok = false;
    std::string reason;
    double qa = 0.0, qb = 0.0;  ///< absolute angles of the proximal and distal links
    Vec3 A, E, O;
  };
  LegState solve_leg(int leg, const Pose& pose) const;
  /// The base points A_i (global, m).
  std::vector<Vec3> base_points() const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
