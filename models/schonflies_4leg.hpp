#pragma once
/// \file schonflies_4leg.hpp
/// A four-leg 3T1R (Schoenflies-motion) PKM with the leg architecture of the case study of Ch.5
/// sec 7 of the source book (Cammarata, in Kucuk (ed.), Serial and Parallel Robot Manipulators,
/// InTech 2012, CC BY 3.0): base -R(actuated)- first link -R- parallelogram (Pi joint: rigid
/// input and output links, two flexible couplers, four revolutes) -R- second link -R(vertical)-
/// moving platform. The book gives no geometry (it cites Salgado et al. 2008); the geometry here
/// is our own (docs/families.md).
///
/// Leg i (i = 0..3) sits at azimuth gamma_i = i * 90 deg. Leg frame: r_i = (cos, sin, 0) radial,
/// e_i = z x r_i tangential, z up; base plane z = 0, platform below it.
/// - A_i = base_radius r_i + s_i leg_offset e_i (s_i = +1, -1, +1, -1): actuated revolute about
///   e_i, base (rigid, fixed) to first link. The alternating offset makes the layout symmetric
///   about the two diagonals of the square base and lets the platform's rotation about z move
///   the actuators (without it, at the symmetric home pose the rotation only tilts the
///   parallelograms: a singular pose).
/// - First link (flexible, arm_elements beams) from A_i to the elbow B_i = A_i + arm_length
///   R_e(q_i) r_i, with R_e(t) r = cos t r - sin t z: q_i is the arm's angle below horizontal.
/// - Revolute about e_i at B_i to the Pi joint's input link I (a rigid bar along e_i, length
///   pa_width, centred at B_i). I's orientation is R_e(phi_i).
/// - Parallelogram: couplers (flexible) from B_i +- pa_width/2 e_i to C_i +- pa_width/2 e_i,
///   direction s = R_e(phi)(-cos(alpha) z + sin(alpha) e), revolutes about f = -R_e(phi) r
///   (normal to the parallelogram's plane, which contains e_i). The output link O (rigid bar
///   along e_i centred at C_i) keeps I's orientation.
/// - Revolute about e_i at C_i to the second link (flexible), which runs from C_i to the
///   platform point D_i = C_i - link2_length r_i = p + Rz(psi) (platform_radius r_i +
///   s_i leg_offset e_i); vertical revolute at D_i to the platform.
///
/// Why Schoenflies: all revolute axes of leg i are normal to n_i = e_i x z, so each leg exerts
/// one constraint couple along n_i (horizontal); legs 0/2 and 1/3 give couples along x and y, so
/// the platform cannot tilt: 3 translations and the rotation about z remain (two of the four
/// couples are redundant). With the platform orientation Rz(psi), the second link never rotates
/// (its orientation R_e(phi + theta3) must equal Rz(psi - theta4)), so D_i - C_i is constant.
///
/// Inverse kinematics per leg, in the leg frame with (X, Y, Z) = C_i - A_i:
///   Y = l2 sin(alpha), and with rho = l2 cos(alpha) a planar 2R chain
///   X = l1 cos q - rho sin phi, -Z = l1 sin q + rho cos phi,
/// solved by the circle intersection with the elbow-out branch (parameter `branch`).
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class Schonflies4Leg : public Family {
 public:
  Schonflies4Leg();

  std::string name() const override { return "schonflies_4leg"; }
  std::string description() const override;

  Pose home_pose() const override;
  int dof() const override { return 4; }
  std::vector<std::string> task_coordinates() const override;
  /// Columns: vx, vy, vz, wz.
  MatX task_basis() const override;
  /// "leg1.R1" ... "leg4.R1"; q = arm angles below horizontal (rad).
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed-form per leg. Unreachable: tilted rotation, circle intersection empty, arm angle
  /// outside [arm_angle_min, arm_angle_max], |alpha| > pa_angle_max, elbow too close to its
  /// stretched/folded singularity (elbow_margin), coupler too close to its beam reference.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic: per leg, the 3x3 derivative of C_i - A_i with respect to (q, phi, alpha)
  /// inverted, applied to the velocity of C_i = v + wz z x (D_i - p).
  MatX inverse_jacobian(const Pose& pose) const override;
  /// One couple per leg along n_i = e_i x z (horizontal, fixed): rank 2 at every pose, so a
  /// constraint singularity cannot occur.
  std::optional<MatX> constraint_wrenches(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: the numbers build() computes at the pose, written into `model` (built by this
  /// family with the same parameters), bit for bit equal to build(pose); no allocation of
  /// names or items.
  void update(Model& model, const Pose& pose) const override;

  /// The solved configuration of one leg (angles in rad, points global).
  struct LegState {
    bool ok = false;
    std::string reason;
    double q = 0.0, phi = 0.0, alpha = 0.0;
    Vec3 A, B, C, D, r, e;
  };
  LegState solve_leg(int leg, const Pose& pose) const;

 protected:
  void validate_parameters() const override;
};

}  // namespace pkmfe
