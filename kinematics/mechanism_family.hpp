#pragma once
/// \file mechanism_family.hpp
/// A model file declared a mechanism, as a Family (models/family.hpp): sweeps, poses and
/// trajectories work on it through the same path as the built-in families. The pose's
/// position is the pose point's (MechanismSpec::point), its rotation the platform's from the
/// written orientation; only the task components of a pose are imposed, the others follow the
/// mechanism. build() keeps the file's load cases (it adds no "fx_1000N").
#include <memory>
#include <pkmfe/kinematics/mechanism.hpp>
#include <pkmfe/models/family.hpp>

namespace pkmfe {

class MechanismFamily : public Family {
 public:
  /// The mechanism of `reference` (throws InputError as Mechanism does). `name` is the model's
  /// name, reported as the family's.
  MechanismFamily(const Model& reference, const MechanismSpec& spec);

  std::string name() const override;
  std::string description() const override;
  /// The written pose (pose point as written, rotation identity).
  Pose home_pose() const override;
  int dof() const override;
  /// "vx", "vy", "vz", "wx", "wy", "wz" for the task's x, y, z, rx, ry, rz, in its order.
  std::vector<std::string> task_coordinates() const override;
  MatX task_basis() const override;
  std::vector<std::string> actuated_joint_names() const override;
  std::string platform_body_name() const override;
  /// q = the actuated joints' coordinates relative to the written configuration (m, rad).
  IkResult inverse_kinematics(const Pose& pose) const override;
  /// Analytic: the linearised joint and task equations at the solved configuration, passive
  /// coordinates eliminated. Throws InputError if the pose is unreachable.
  MatX inverse_jacobian(const Pose& pose) const override;
  /// The reference model moved to the pose (Mechanism::posed_model). Throws InputError naming
  /// the reason if the pose is unreachable.
  Model build(const Pose& pose) const override;

  /// The full position analysis at a pose (iterations, the pose reached, links).
  PositionResult solve(const Pose& pose) const;
  /// Forward kinematics from actuator values (order of actuated_joint_names()).
  PositionResult forward_kinematics(const VecX& actuators) const;
  const Mechanism& mechanism() const { return *mechanism_; }

 private:
  std::shared_ptr<const Mechanism> mechanism_;
};

/// The lines `pkmfe info` prints for a mechanism file: platform, task, actuators, the rigid
/// mobility with the actuators free and locked, and each idle freedom by its moving links.
std::string mechanism_summary(const MechanismFamily& family);

}  // namespace pkmfe
