#pragma once
/// \file mechanism.hpp
/// The generic position analysis of a model file declared a mechanism (docs/model-format.md
/// "Mechanism files"): the rigid links of the Model (nodes joined by beams and rigid bodies),
/// the finite joint equations between them, and Newton's method on those equations plus the
/// task equations (inverse kinematics) or the actuator equations (forward kinematics).
///
/// Frames and units: global axes; positions m, rotations rad. A link's pose is relative to
/// its written configuration (the written model is pose zero, rotation identity). Actuator
/// values are the actuated joints' finite coordinates relative to the written configuration
/// (m for a prismatic, rad for a revolute).
///
/// All const; the sparse LUs and last 4 solved poses are kept per thread: thread-safe.
#include <array>
#include <map>
#include <memory>
#include <pkmfe/kinematics/link_poses.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

namespace detail {
struct MechanismData;
}

/// `mechanism:` of a model file.
struct MechanismSpec {
  std::string platform;               ///< the moving rigid body
  std::string point;                  ///< node whose position is the pose's ("" = body's com)
  std::vector<std::string> task;      ///< platform coordinates: x y z rx ry rz, in this order
  std::vector<std::string> actuated;  ///< joints whose (single) coordinate is an actuator
  /// Joint-coordinate limits [min, max] (m or rad, relative to the written configuration).
  std::map<std::string, std::array<double, 2>> limits;
};

/// Outcome of a position analysis.
struct PositionResult {
  Status status = Status::not_run;
  std::string message;  ///< why not (unreachable, singular, a limit), when !ok()
  bool ok() const { return status == Status::ok; }

  int iterations = 0;  ///< Newton iterations, all path steps together
  int steps = 0;       ///< accepted path steps from the written configuration
  LinkPoses links;     ///< the configuration reached (the last converged one when !ok())
  Pose pose;           ///< the platform: position of the pose's point, rotation from written
  VecX actuators;      ///< actuated coordinates (order of MechanismSpec::actuated)
};

/// Rigid mobility of the written configuration (ranks of the linearised joint equations).
struct MechanismMobility {
  int free = 0;      ///< freedoms with the actuators free (task size + idle)
  int locked = 0;    ///< freedoms with the actuators locked (= idle)
  int idle = 0;      ///< freedoms that move neither the platform nor an actuator
  int platform = 0;  ///< independent platform twist components the mechanism allows
  /// One line per idle freedom: the links that move in it ("beam 'leg2' (rotation 1.00)").
  std::vector<std::string> idle_motions;
};

class Mechanism {
 public:
  /// Checks the spec against the model (names, actuator types, the written configuration
  /// assembled within 1e-9 m, task size = platform freedoms, actuators independent and
  /// controlling the platform); throws InputError naming what is wrong.
  Mechanism(const Model& reference, const MechanismSpec& spec);
  ~Mechanism();
  Mechanism(const Mechanism&) = delete;
  Mechanism& operator=(const Mechanism&) = delete;

  const Model& reference() const;
  const MechanismSpec& spec() const;
  /// The written pose: the pose point's written position, rotation identity.
  Pose written_pose() const;
  /// 6 x task size: the twist [v; w] of the pose's point per unit task rate.
  MatX task_basis() const;
  const MechanismMobility& mobility() const;
  /// Number of links (ground links included).
  int links() const;
  /// Name of a link ("body 'platform'", "beam 'crank'").
  const std::string& link_name(int link) const;

  /// Inverse kinematics: the configuration with the pose's task components at `target` (the
  /// other components follow the mechanism), continued from the written configuration along
  /// the straight task-space path with adaptive steps. Not ok: no convergence, a singular
  /// configuration (naming the joints), a violated limit (naming it).
  PositionResult inverse(const Pose& target) const;
  /// Forward kinematics: the configuration with the actuators at `actuators` (relative to the
  /// written configuration), same engine with the actuator equations instead of the task's.
  PositionResult forward(const VecX& actuators) const;
  /// Actuator rates per unit task rate (actuators x task size; task rates: v of the pose's
  /// point and w, global axes) at a configuration, eliminating the passive coordinates.
  MatX inverse_jacobian(const LinkPoses& links) const;

  /// The reference Model with every node moved with its link, joint axes turned, bodies' com
  /// and inertia (R I R^T) and beams' local axes turned: same structure at every pose. Where
  /// a prismatic, cylindrical or planar joint has slid, its node_a is placed on node_b (its
  /// link's beams stretch by the stroke) and subdivided beams stay evenly divided.
  Model posed_model(const LinkPoses& links) const;
  /// The same into a Model of the reference's structure (set_* functions only).
  void pose_model(Model& model, const LinkPoses& links) const;

  // ---- for tests and diagnostics --------------------------------------------------------------
  /// The written configuration.
  LinkPoses written() const;
  /// Joint-equation residuals (position rows / L) and their Jacobian w.r.t. the scaled link
  /// twists (dp / L, dtheta), L = characteristic_length().
  void constraint_equations(const LinkPoses& links, VecX& r, MatX& J) const;
  /// The links moved by scaled twists dz (size 6 x moving links).
  LinkPoses moved(const LinkPoses& links, const VecX& dz) const;
  /// Bounding-box diagonal of the reference model (m).
  double characteristic_length() const;
  /// Finite coordinate of a one-coordinate joint at a configuration (m or rad).
  double joint_coordinate(const LinkPoses& links, const std::string& joint) const;

 private:
  std::unique_ptr<detail::MechanismData> d_;
};

}  // namespace pkmfe
