#pragma once
/// \file kinematic_indices.hpp
/// Kinematic performance indices and singularity measures of any Family at a pose, computed
/// from its inverse Jacobian J_inv (actuators x dof(): qdot = J_inv xdot) and its task basis
/// (docs/indices.md has every formula with its source):
///
/// - Yoshikawa's manipulability of the forward Jacobian J = J_inv^+ (Ch.3 eq 31 of the source
///   book, Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012);
/// - the condition number kappa of the homogenised inverse Jacobian J_h (Ch.20 eq 35) and its
///   inverse, the isotropy of manipulability / local dexterity (Ch.3 eq 32, Ch.20 sec 4.2);
/// - the dexterity of Ch.3 eqs 33-35 (the Frobenius-norm condition number, normalised);
/// - the displacement and rotation sensitivities of Ch.3 eqs 38-39 (2-norms);
/// - distances to the inverse (type 1), direct (type 2) and constraint singularities.
///
/// Homogenisation: J_h = D_q J_inv D_x with D_x = diag(1, 1/L) over (translational,
/// rotational) task coordinates and D_q = diag(1, L) over (linear, angular) actuators, so J_h
/// is dimensionless. L, the homogenising length (m), is the family's characteristic length:
/// chosen once, at a reference pose (the home pose), so that the mean squared norm of J_h's
/// rotational columns equals that of its translational ones (characteristic_length()). It
/// scales with the family's lengths, so kappa is unchanged when every length is scaled.
#include <limits>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// What an actuated joint coordinate measures: a length (m, prismatic) or an angle (rad).
enum class ActuatorKind { linear, angular };

/// The kind of each actuated joint of a model built by `family` (order of IkResult::q): the
/// first non-passive coordinate of the joint ("trans..." is linear, "rot..." angular); a joint
/// without one is linear when prismatic, else angular. Throws InputError if a joint is missing.
std::vector<ActuatorKind> actuator_kinds(const Family& family, const Model& model);

/// Options of kinematic_indices().
struct KinematicIndexOptions {
  /// A pose is flagged singular (of a type) when that type's distance is below this (the
  /// distances are 1 at a well-conditioned pose and 0 at the singularity).
  double singular_tolerance = 0.05;

  /// Throws InputError("singular_tolerance: must be in [0, 1) (got V)").
  void validate() const;
};

/// The constants of a family's indices, fixed at a reference pose: the actuator kinds, the
/// homogenising length and the reference row norms of J_h (the type 1 distance's scale).
struct KinematicReference {
  Status status = Status::not_run;
  std::string message;
  bool ok() const { return status == Status::ok; }

  Pose pose;                        ///< the reference pose (the home pose)
  std::vector<ActuatorKind> kinds;  ///< one per actuator
  /// Homogenising length L (m); NaN when J_inv's entries all have one unit (no rotational
  /// task coordinate with one actuator kind, or no translational one with angular actuators):
  /// kappa needs no length then and L = 1 is used.
  double length = std::numeric_limits<double>::quiet_NaN();
  VecX row_norms;  ///< |row i of J_h| at the reference pose
};

/// The reference of a family at `pose` (its home pose, normally) with the given kinds.
/// Status::failed when the pose is unreachable or J_inv is not finite or has a zero row there.
KinematicReference kinematic_reference(const Family& family, const Pose& pose,
                                       const std::vector<ActuatorKind>& kinds);

/// The per-pose scalar measures (NaN when not computed; see docs/indices.md).
struct KinematicMeasures {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  /// sqrt(det(J^T J)) = prod 1 / sigma_i(J_inv) of the raw forward Jacobian (Ch.3 eq 31); its
  /// unit is the product of (task unit / actuator unit) over the dof. Infinite at a type 2
  /// singularity, 0 at a type 1 one.
  double manipulability = nan;
  double condition_number = nan;   ///< kappa = sigma_max / sigma_min of J_h, >= 1 (Ch.20 eq 35)
  double inverse_condition = nan;  ///< 1 / kappa in [0, 1] (Ch.3 eq 32, Ch.20's dexterity)
  /// nu = n / sqrt(sum sigma_i^2 sum sigma_i^-2) over the n = dof() singular values of J_h, in
  /// [0, 1] (Ch.3 eqs 33-35 with ||J|| = sqrt(tr(J J^T) / n)).
  double dexterity = nan;
  /// max |v| per unit-norm actuator displacement: ||J_p||_2, J_p the translational rows of the
  /// twist map T J (Ch.3 eq 39); m per actuator unit. NaN when the task has no translation.
  double displacement_sensitivity = nan;
  /// max |w| per unit-norm actuator displacement: ||J_r||_2 (Ch.3 eq 38); rad per actuator
  /// unit. NaN when the task has no rotation.
  double rotation_sensitivity = nan;
  /// Type 2 (direct) distance: sigma_min / sigma_max of J_h with its rows scaled to unit
  /// length, in [0, 1]; 0 where a task motion needs no actuator motion.
  double direct_distance = nan;
  /// Type 1 (inverse) distance: min over actuators of |row i of J_h| at the reference pose /
  /// |row i| here; 0 where an actuator can move with the platform at rest (J_inv unbounded).
  double inverse_distance = nan;
  /// Constraint distance: sigma_r / sigma_1 of the family's unit constraint wrenches W
  /// (Family::constraint_wrenches(), moments divided by the homogenising length), r = 6 - dof()
  /// the number of directions the legs must forbid, in [0, 1]; 0 where they forbid fewer (the
  /// platform gains a freedom outside the task space). 1 when r = 0 (none can occur); NaN when
  /// the family does not provide its constraint wrenches.
  double constraint_distance = nan;
  bool direct_singular = false;      ///< direct_distance < singular_tolerance
  bool inverse_singular = false;     ///< inverse_distance < singular_tolerance
  bool constraint_singular = false;  ///< constraint_distance < singular_tolerance
  bool singular() const { return direct_singular || inverse_singular || constraint_singular; }
};

/// Everything about the kinematics of one pose (results.json's "kinematics").
struct KinematicIndices {
  /// ok: computed (a singular pose is ok, with its flags). failed: unreachable, or the
  /// reference is not ok (see message). invalid_input: fewer actuators than dof().
  Status status = Status::not_run;
  std::string message;
  bool ok() const { return status == Status::ok; }

  Pose pose;
  std::vector<std::string> actuator_names;  ///< Family::actuated_joint_names()
  VecX actuators;                           ///< IkResult::q (m linear, rad angular)
  std::vector<std::string> task;            ///< Family::task_coordinates()
  MatX inverse_jacobian;                    ///< J_inv, actuators x dof(), raw units
  double homogenising_length = std::numeric_limits<double>::quiet_NaN();  ///< m (see reference)
  VecX singular_values;  ///< of J_h, descending (dof() of them)
  KinematicMeasures measures;
  /// True when the family provides its constraint wrenches (measures.constraint_distance is
  /// then computed; "not available" in the outputs otherwise).
  bool constraint_available = false;
  MatX constraint_wrenches;  ///< Family::constraint_wrenches(), 6 x c (empty if not available)
};

/// The measures of a pose from its inverse Jacobian, task basis (6 x dof) and the reference.
/// Non-finite entries of J_inv (a pose at a type 1 singularity) give inverse_distance 0.
KinematicMeasures kinematic_measures(const MatX& inverse_jacobian, const MatX& task_basis,
                                     const KinematicReference& reference,
                                     const KinematicIndexOptions& options = {});

/// Indices of `family` at `pose` against `reference`. Never throws for a bad pose: the status
/// says what happened.
KinematicIndices kinematic_indices(const Family& family, const Pose& pose,
                                   const KinematicReference& reference,
                                   const KinematicIndexOptions& options = {});

/// The indices of one pose of a family (`pkmfe solve` of a family file): the reference at the
/// family's home pose (at `pose` itself when the home pose is unreachable), the actuator kinds
/// read from `model` (built by `family`). Never throws: failures are the status and message.
KinematicIndices pose_kinematics(const Family& family, const Pose& pose, const Model& model,
                                 const KinematicIndexOptions& options = {});

/// The homogenising length of an inverse Jacobian (m): the L > 0 for which the mean squared
/// column norm of J_h over the rotational task coordinates equals that over the translational
/// ones; when only one of the two exists, the one balancing the rows of linear and angular
/// actuators. NaN when J_inv has one unit throughout (then any L gives the same kappa) or the
/// balance has no positive solution.
double characteristic_length(const MatX& inverse_jacobian, const MatX& task_basis,
                             const std::vector<ActuatorKind>& kinds);

/// The constraint distance of unit constraint wrenches W (6 x c, [f; m], m about the reference
/// point) for a family of `dof` task coordinates, moments divided by the length L (NaN: L = 1;
/// see KinematicMeasures::constraint_distance). Columns are normalised to unit length first; a
/// zero column counts as a lost constraint. Throws InputError if W has not 6 rows.
double constraint_distance(const MatX& wrenches, int dof, double length);

/// J_h = D_q J_inv D_x for the length L (NaN: L = 1).
MatX homogenised_jacobian(const MatX& inverse_jacobian, const MatX& task_basis,
                          const std::vector<ActuatorKind>& kinds, double length);

}  // namespace pkmfe
