#pragma once
/// \file delta.hpp
/// The classic Delta robot (R. Clavel, "Delta, a fast robot with parallel geometry", 18th Int.
/// Symposium on Industrial Robots, 1988): three identical legs 3-R(SS)2, each an actuated
/// revolute on the base, an upper arm and a parallelogram forearm of two rods, carrying a
/// platform that only translates. Task coordinates [x, y, z] of the platform centre.
///
/// Leg i (i = 0..2) at azimuth gamma_i = i * 120 deg. Leg frame: r_i = (cos, sin, 0) radial,
/// e_i = z x r_i tangential, z up; base plane z = 0, platform below it.
/// - A_i = base_radius r_i: actuated revolute about e_i, base (fixed rigid body) to upper arm.
/// - Upper arm (flexible tube, arm_elements beams) from A_i to the elbow
///   B_i = A_i + arm_length (cos q_i r_i - sin q_i z): q_i is the arm's angle below the
///   horizontal (a positive rotation about e_i).
/// - Elbow bar (rigid body, elbow_mass) along e_i of length forearm_width centred at B_i.
/// - Forearm: two parallel rods (flexible tubes) from B_i +- w/2 e_i to C_i +- w/2 e_i,
///   C_i = p + platform_radius r_i, all of length forearm_length; each rod has a universal joint
///   at the elbow (axes e_i on the bar and e_i x u_i on the rod) and a spherical joint at the
///   platform.
///
/// Mobility: with ball joints at both rod ends (the usual S-S rods) each rod could spin about
/// its own axis without energy, 6 idle internal freedoms that make the stiffness matrix
/// singular even with the actuators held. A universal joint at the elbow end of each rod blocks
/// that spin and nothing else (the rod keeps both swings of the parallelogram), so the model
/// counts 10 moving bodies (60 dofs) against 3 R (15) + 6 U (24) + 6 S (18) constraints:
/// mobility 3 with passive actuators, 0 with held ones, no redundant constraint.
///
/// Inverse kinematics per leg (closed form): with (X, Y, Z) = C_i - A_i in the leg frame,
/// |B_i - C_i| = forearm_length gives X cos q - Z sin q = (L^2 + |d|^2 - l^2) / (2 L), solved
/// as cos(q + beta) = K / (2 L rho), rho = |(X, Z)|, beta = atan2(Z, X); the elbow-out branch
/// is q = -beta - acos(K / (2 L rho)). Forward kinematics: the intersection of the three
/// spheres of radius l about B_i - platform_radius r_i, the branch below the base.
#include <optional>
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Delta : public Family {
 public:
  Delta();

  std::string name() const override { return "delta"; }
  std::string description() const override;

  Pose home_pose() const override;
  int dof() const override { return 3; }
  std::vector<std::string> task_coordinates() const override;
  /// Columns: vx, vy, vz.
  MatX task_basis() const override;
  /// "leg1.R1" ... "leg3.R1"; q = upper arm angles below the horizontal (rad).
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed form per leg. Unreachable: a rotated platform, the forearm sphere missing the arm
  /// circle, an arm angle outside [arm_angle_min, arm_angle_max], a rod tilted sideways by more
  /// than ball_joint_max_angle, the elbow within elbow_margin of its stretched / folded
  /// (serial) singularity.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic: row i = u_i^T / (arm_length u_i . dB_i/dq), u_i the unit forearm direction;
  /// from d/dt |C_i - B_i|^2 = 0.
  MatX inverse_jacobian(const Pose& pose) const override;
  /// One couple per leg along e_i x u_i, the normal of its parallelogram's plane (the leg's
  /// R and the rods' U and S joints allow every other motion of the elbow bar's orientation).
  /// They lose rank where the three normals are coplanar, e.g. all rods vertical.
  std::optional<MatX> constraint_wrenches(const Pose& pose) const override;
  /// Three-sphere intersection for arm angles q (rad, size 3): the platform position below
  /// the base (pose without rotation), or nothing if the spheres do not meet.
  std::optional<Pose> forward_kinematics(const VecX& q) const;

  Model build(const Pose& pose) const override;
  /// In place: node positions, inertials, joint axes and beam reference directions, the same
  /// numbers build(pose) gives, without building a model (the structure is checked).
  void update(Model& model, const Pose& pose) const override;

  /// The solved configuration of one leg (angles rad, points global).
  struct LegState {
    bool ok = false;
    std::string reason;
    double q = 0.0;
    Vec3 A, B, C, r, e, u;  ///< u: unit forearm direction (C - B) / forearm_length
  };
  LegState solve_leg(int leg, const Pose& pose) const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
