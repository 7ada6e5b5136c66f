#pragma once
/// \file h4.hpp
/// The H4 parallel manipulator (Pierrot and Company 1999) in the variant of Ch.20 of the source
/// book (M. Falahian, H.M. Daniali and S.M. Varedi, "Optimization of H4 Parallel Manipulator
/// Using Genetic Algorithm", in Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech
/// 2012, CC BY 3.0): four P-(S-S)2 chains with vertical linear actuators, two translating
/// lateral bars and a central bar (the end effector) joined to them by vertical revolutes.
/// Task coordinates [x, y, z, theta] of the central bar's centre B and its rotation about z.
///
/// Chain i (i = 1..4): the carriage slides along z from P_i = (a_i, b_i, 0) to A_i = P_i + q_i z
/// (actuated prismatic, base to carriage), a parallelogram of two rods of length M_i joins the
/// carriage to the point B_i of a lateral bar (Ch.20 eq 13, with the sign vectors that
/// reproduce the chapter's eq 26: E1 = (-1, -1, +1, +1), E2 = (-1, +1, +1, -1)):
///   B_i = B + Rz(theta) (h E1_i, 0, 0) + (0, d E2_i, 0).
/// Chains 1, 2 carry lateral bar 1 (through C1 = B - h Rz(theta) x), chains 3, 4 lateral bar 2
/// (C2 = B + h Rz(theta) x); the lateral bars translate, the central bar C1 C2 turns by theta.
/// Each rod has a universal joint at the carriage and a spherical one at the lateral bar (as in
/// models/delta.hpp: no idle spin), the rod pair's width is horizontal and normal to the home
/// direction of its chain (the chapter gives no width). Inverse kinematics (eq 11, the "+"
/// root: the carriage above the lateral bar): q_i = d_i.z + sqrt((d_i.z)^2 + M_i^2 - |d_i|^2),
/// d_i = B_i - P_i.
#include <optional>
#include <pkmfe/models/family.hpp>
#include <string>
#include <vector>

namespace pkmfe {

class H4 : public Family {
 public:
  H4();

  std::string name() const override { return "h4"; }
  std::string description() const override;

  /// B = (0, 0, -Qz), theta = 0 (all q_i = 0 with the chapter's data).
  Pose home_pose() const override;
  int dof() const override { return 4; }
  std::vector<std::string> task_coordinates() const override;
  /// Columns: vx, vy, vz, wz.
  MatX task_basis() const override;
  /// "chain1.P" ... "chain4.P"; q = carriage heights above the base plane (m).
  std::vector<std::string> actuated_joint_names() const override;

  /// Closed form (eq 11). Unreachable: a tilted pose, a negative discriminant, q outside
  /// [stroke_min, stroke_max], the rods within rod_margin of the horizontal (the serial
  /// singularity A_iB_i . z = 0) or tilted sideways beyond ball_joint_max_angle.
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic (eqs 28-34 re-derived): row i = [AB_i^T, AB_i . (z x BC_j)] / (AB_i . z),
  /// AB_i = B_i - A_i, C_j the lateral bar's revolute.
  MatX inverse_jacobian(const Pose& pose) const override;

  Model build(const Pose& pose) const override;
  /// In place: node positions, inertials, joint axes and beam reference directions, the same
  /// numbers build(pose) gives, without building a model (the structure is checked).
  void update(Model& model, const Pose& pose) const override;

  /// Guide origins P_i (m, z = 0, chains 1..4). guide_mode 0 (default): the chapter's example
  /// A_i at q = 0 as printed (Ch.20 sec 3.2.1); 1: eq 25's A_i at q = 0 of the current h, d, Qz,
  /// (-h-Qz, -d-Qz), (-h-Qz, d+Qz), (h, d+Qz), (h+Qz, -d), so that the home pose has q = 0
  /// with the rods of eq 25 (M1 = M2 = sqrt(3) Qz, M3 = M4 = sqrt(2) Qz) for any design.
  std::vector<Vec3> guide_points() const;

  /// The solved configuration of one chain (q m, points global).
  struct ChainState {
    bool ok = false;
    std::string reason;
    double q = 0.0;
    Vec3 A, B, C, w, u;  ///< C: the lateral bar's revolute; w: rod pair width; u: unit A->B
  };
  ChainState solve_chain(int chain, const Pose& pose) const;

 protected:
  void validate_parameters() const override;

 public:
  // ---- forward kinematics (models/h4_forward.cpp) ------------------------------------------
  /// One real solution of the forward kinematics.
  struct ForwardSolution {
    Pose pose;               ///< B (m) and Rz(theta), theta in (-pi, pi]
    double residual = 0;     ///< max_i | |B_i - A_i| - M_i | after polishing (m)
    bool on_branch = false;  ///< every carriage at or above its ball joints (eq 11's "+" root)
    bool reachable = false;  ///< on the branch and accepted by inverse_kinematics()
    std::string reason;      ///< why not reachable ("" when reachable)
  };
  /// Every real solution for carriage positions q (m, size 4), sorted by theta: the real roots
  /// of forward_polynomial(q) (and theta = pi when its leading coefficient vanishes), each
  /// completed by Cramer's rule (x, y, z) and polished by Newton's method on the four sphere
  /// equations; a root whose polished residual exceeds 1e-10 m is dropped. Empty when the rods
  /// cannot close the chains. Throws InputError unless q has 4 finite entries.
  std::vector<ForwardSolution> forward_kinematics_all(const VecX& q) const;
  /// The reachable on-branch solution nearest to `near` (assembly-mode continuity: along a path
  /// of q, passing the previous pose keeps the mode), by the distance
  /// sqrt(|B - B_near|^2 + (L dtheta)^2), dtheta wrapped to (-pi, pi], L the family's
  /// characteristic length (characteristic_length() of models/kinematic_indices.hpp at the home
  /// pose; h when the home pose is unreachable). Nothing when no solution is reachable.
  std::optional<Pose> forward_kinematics(const VecX& q, const Pose& near) const;
  /// The univariate forward-kinematics polynomial in T = tan(theta / 2) (coefficients in
  /// ascending powers, size 9: degree eight, Ch.20 eq 24), scaled to a largest magnitude of 1.
  /// Throws InputError unless q has 4 finite entries.
  VecX forward_polynomial(const VecX& q) const;
};

}  // namespace pkmfe
