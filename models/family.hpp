#pragma once
/// \file family.hpp
/// Parametric PKM families (docs/architecture.md, "Concepts"): a parameter table, a pose, inverse
/// kinematics and a Model at that pose with the same structure at every reachable pose, so that
/// System::refill() reuses the symbolic work across the workspace.
///
/// Twist convention used by every family: the platform twist is t = [v; w] (6), v the velocity
/// of the platform reference point (Pose::position), w the angular velocity, global axes. A
/// family moves in a subspace of dimension dof() described by its task coordinates (Stewart:
/// all six; Schoenflies: vx vy vz wz); task_basis() maps task rates to the 6-twist.
#include <memory>
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// One numeric parameter of a family. Switches (e.g. the actuator mode) are integer-valued
/// parameters whose doc lists the meaning of each value.
struct FamilyParameter {
  std::string name;
  double value = 0.0;
  std::string unit;  ///< SI unit, "-" for dimensionless, "rad" for angles
  std::string doc;
  double default_value = 0.0;
  double min = 0.0;       ///< lower bound (inclusive unless min_open)
  double max = 0.0;       ///< upper bound (inclusive)
  bool min_open = false;  ///< true: value must be > min
  bool integer = false;   ///< value must be an integer

  /// A parameter at its default value.
  static FamilyParameter make(const char* name, double def, const char* unit, double min,
                              double max, const char* doc, bool min_open = true,
                              bool integer = false) {
    FamilyParameter q;
    q.name = name;
    q.value = def;
    q.default_value = def;
    q.unit = unit;
    q.min = min;
    q.max = max;
    q.doc = doc;
    q.min_open = min_open;
    q.integer = integer;
    return q;
  }
};

/// Pose of the moving platform: position of its reference point (m) and orientation (rotation
/// matrix from platform axes to global axes).
struct Pose {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();

  /// R = Rz(yaw) Ry(pitch) Rx(roll): roll about fixed x, then pitch about fixed y, then yaw
  /// about fixed z (Ch.2 eq 3 of the source book, alpha = roll, beta = pitch, gamma = yaw).
  static Pose from_rpy(const Vec3& position, double roll, double pitch, double yaw);
  /// Schoenflies pose: R = Rz(rotation_z).
  static Pose from_rotation_z(const Vec3& position, double rotation_z);
  /// [roll, pitch, yaw] of the rotation (pitch in [-pi/2, pi/2]).
  Vec3 rpy() const;
  /// Angle of the rotation about z, atan2(R10, R00) (meaningful for a Schoenflies pose).
  double rotation_z() const;
};

/// Result of the inverse kinematics.
struct IkResult {
  bool reachable = false;
  std::string reason;  ///< why not, when !reachable (first violated limit)
  /// Values of the actuated joints in the order of Family::actuated_joint_names(): leg lengths
  /// (m, Stewart) or actuated angles (rad, Schoenflies). Filled whenever they could be computed.
  VecX q;
};

/// A parametric PKM. Parameters are set by name with validation; build() gives the Model at a
/// pose. Models built at different reachable poses have the same nodes, elements, bodies, joints
/// and supports in the same order, so System::refill() applies across poses.
class Family {
 public:
  virtual ~Family() = default;

  /// Registry name ("stewart_6ups", "schonflies_4leg").
  virtual std::string name() const = 0;
  /// One line: what the family is and where its data come from.
  virtual std::string description() const = 0;

  // ---- parameters --------------------------------------------------------------------------
  const std::vector<FamilyParameter>& parameters() const { return params_; }
  /// Value of a parameter; InputError for an unknown name.
  double parameter(const std::string& name) const;
  /// Sets a parameter. Throws InputError naming the parameter for an unknown name, a
  /// non-finite value, a value out of its bounds or not an integer where one is required, or a
  /// value inconsistent with the other parameters (validate_parameters()); the old value is
  /// then kept.
  void set_parameter(const std::string& name, double value);
  /// All parameters back to their defaults.
  void reset_parameters();

  // ---- kinematics --------------------------------------------------------------------------
  virtual Pose home_pose() const = 0;
  /// Dimension of the platform's motion (6 Stewart, 4 Schoenflies).
  virtual int dof() const = 0;
  /// Names of the task coordinates ("vx", ..., "wz").
  virtual std::vector<std::string> task_coordinates() const = 0;
  /// 6 x dof(): platform twist [v; w] per unit task rate.
  virtual MatX task_basis() const = 0;
  /// Names of the actuated joints in the Model, in the order of IkResult::q.
  virtual std::vector<std::string> actuated_joint_names() const = 0;
  /// Name of the moving platform's rigid body in the Model.
  virtual std::string platform_body_name() const { return "platform"; }

  virtual IkResult inverse_kinematics(const Pose& pose) const = 0;

  /// Pose moved by task increments dx (size dof()): position += v part, rotation =
  /// exp([w part]x) rotation (w in global axes), exact for finite dx.
  Pose displaced(const Pose& pose, const VecX& dx) const;

  /// Inverse kinematic Jacobian J_inv (actuators x dof()): actuated joint rates qdot = J_inv
  /// xdot for task rates xdot (twist at the reference point, global axes). The default is a
  /// central finite difference of inverse_kinematics() along displaced() with step h (m and
  /// rad); families override it with the analytic form. Throws InputError if the pose (or a
  /// perturbed pose) is unreachable.
  virtual MatX inverse_jacobian(const Pose& pose) const;
  /// Central finite difference of the inverse kinematics (the check for inverse_jacobian()).
  MatX inverse_jacobian_fd(const Pose& pose, double h = 1e-6) const;
  /// Forward Jacobian J = J_inv^{-1} (dof() x actuators, square families only): xdot = J qdot.
  /// Throws NumericalError at a singular pose (J_inv rank-deficient to 1e-12 relative).
  MatX jacobian(const Pose& pose) const;
  /// Constraint wrenches (docs/indices.md, "Constraint singularities"): the unit wrenches the
  /// legs exert on the platform with every actuator released, 6 x c, columns [f; m] (N-like
  /// force direction, moment about the reference point Pose::position, global axes), spanning
  /// the 6 - dof() directions the legs forbid at a regular pose; each is reciprocal to the task
  /// twists (f . v + m . w = 0). A pose where they span fewer directions is a constraint
  /// singularity: the platform gains a freedom outside the task space. The default: none
  /// needed (6 x 0) for a family of dof() 6, std::nullopt ("not available") otherwise.
  virtual std::optional<MatX> constraint_wrenches(const Pose& pose) const;

  // ---- models ------------------------------------------------------------------------------
  /// The Model at a pose (with a load case "fx_1000N": 1000 N along x on the platform body).
  /// Throws InputError naming the reason if the pose is unreachable.
  virtual Model build(const Pose& pose) const = 0;
  /// Moves an existing model (built by this family with the same parameters) to a new pose
  /// with Model::set_node_position / set_joint_axes / set_body_inertial / set_beam_orientation
  /// only. Throws InputError if the pose is unreachable or the structure is not this family's.
  /// The default builds the model at the pose and copies those numbers; a family may override
  /// it to compute them in place, giving the same model bit for bit (sweeps and trajectories
  /// call it once per pose).
  virtual void update(Model& model, const Pose& pose) const;

  /// Index of the platform body in a model built by this family.
  int platform_body(const Model& model) const;
  /// Indices of the actuated joints in a model built by this family (order of IkResult::q).
  std::vector<int> actuated_joints(const Model& model) const;

 protected:
  /// Adds a parameter (constructors only).
  void add_parameter(const FamilyParameter& p);
  /// Whole-table consistency checks (e.g. min < max pairs); throws InputError naming the
  /// offending parameter. Called after each set_parameter().
  virtual void validate_parameters() const {}
  /// Value of a parameter (fast path for the implementations; asserts the name exists).
  double p(const std::string& name) const { return parameter(name); }
  /// Throws InputError "<family>: pose unreachable: <reason>" unless reachable.
  IkResult require_reachable(const Pose& pose) const;

  /// One leg's inverse kinematics, as collect_legs() gathers it.
  struct LegOutcome {
    double q = 0.0;  ///< the leg's actuated coordinate (m or rad)
    bool ok = false;
    std::string reason;  ///< why not, when !ok
  };
  /// r.q(i) = solve(i).q for each of `legs` legs (r.q already sized); r is reachable unless a
  /// leg is not, with the first failing leg's reason.
  template <class Solve>
  static void collect_legs(IkResult& r, int legs, Solve&& solve) {
    r.reachable = true;
    for (int i = 0; i < legs; ++i) {
      const LegOutcome s = solve(i);
      r.q(i) = s.q;
      if (!s.ok && r.reachable) {
        r.reachable = false;
        r.reason = s.reason;
      }
    }
  }
  /// "" when R is a rotation about z only (to 1e-9); otherwise why not: "rotation is not a
  /// rotation matrix", or `tilted` when R also turns the z axis.
  static std::string z_rotation_problem(const Mat3& R, const std::string& tilted);

 private:
  std::vector<FamilyParameter> params_;
};

/// The registry: a family of family_names() (docs/families.md) with its default parameters.
/// Throws InputError for an unknown name (listing the known ones).
std::unique_ptr<Family> make_family(const std::string& name);
/// Names known to make_family().
std::vector<std::string> family_names();

/// The joints of a parallelogram's two rods (Delta, H4): rod r's top end (top[r][0]) joins
/// top[r][1] by a universal joint with axes {bar_axis, swing} (which blocks the rod's idle spin
/// about its own axis) and its bottom end bottom[r][1] joins bottom[r][0] by a spherical joint;
/// named "<prefix>U1", "<prefix>U2", "<prefix>S1", "<prefix>S2".
void add_rod_pair_joints(Model& m, const std::string& prefix, const int top[2][2],
                         const int bottom[2][2], const Vec3& bar_axis, const Vec3& swing);

/// A family's moving platform at `pose`: a rigid body `name` of `mass` (kg), its centre of mass
/// at pose.position, its inertia diag(`inertia_diag`) (kg m^2, platform axes) turned to global
/// axes by pose.rotation (and symmetrised); no attached nodes yet.
RigidBody posed_platform(const std::string& name, const Pose& pose, double mass,
                         const Vec3& inertia_diag);

}  // namespace pkmfe
