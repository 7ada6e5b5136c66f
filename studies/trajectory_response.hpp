#pragma once
/// \file trajectory_response.hpp
/// Kineto-elastodynamics of a PKM family along a rigid-body trajectory of its platform.
///
/// The rigid motion comes from the inverse kinematics: at each time the family's model is moved
/// to the trajectory's pose. The elastic deflection z (independent unknowns of the System at that
/// pose) obeys the frozen-configuration equations  M(t) z'' + C z' + K(t) z = T(t)' f(t), with
///   f = M_full (g - a_rigid) - [0; w x J w]_bodies,
/// where a_rigid is the acceleration of the rigid motion of every node (translations) and rigid
/// body (centre of mass and angular acceleration), obtained by central differences of the
/// positions of the models at t -/+ h (bodies: the rotation fitted to their attachment points
/// and centre of mass). K, M, T and the load are re-evaluated every `update_interval`; the load
/// is linear in time in between, the matrices are frozen at the start of each interval.
/// Approximations (documented in docs/transient.md): the rotational acceleration of beam nodes
/// is not applied (the rotary inertia of slender sections, O((r/L)^2) of the translational
/// inertia); Coriolis and centrifugal coupling of the elastic motion with the rigid motion are
/// neglected (small deflections relative to a moving frame).
#include <functional>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <vector>

namespace pkmfe {

struct TrajectoryResponseOptions {
  /// The integrator's defaults along a trajectory: TransientOptions' own, except dt_out 1e-3 s,
  /// rtol 1e-6, atol 1e-10 and 10 modes.
  static TransientOptions default_integrator();

  /// The integrator's settings: method (ida or cvode), dt_out (output interval, s), rtol, atol,
  /// max_step, max_steps, control_velocities, refactor_ratio, damping (modal: the modes are
  /// recomputed at every update), modes (for modal damping), snapshot_every (keep the full
  /// elastic x at every k-th output time, 0 = never, e.g. for a VTK animation) and progress
  /// (called after every output time with (t, t_end); may be empty). Its t_end and record are
  /// not used: the response runs to the end of the move plus settle_window and records the
  /// platform body.
  TransientOptions integrator = default_integrator();
  double settle_window = 0.5;    ///< time simulated after the end of the move, s
  double update_interval = 0.0;  ///< re-evaluation of K, M and the load, s (0: dt_out)
  /// Adaptive updates (> 0): at an update time K, M and T are re-evaluated only when the platform
  /// pose has moved by more than this since their last evaluation (position m, or rotation
  /// angle rad), and never after the stop (the pose is constant: the settling is one interval
  /// with the matrices and the gravity load of the end pose). The rigid-motion load is still
  /// re-evaluated at every update time of the move (with the matrices of the last evaluation).
  /// 0: fixed updates, K, M, T and the load at every update time, also during the settling.
  double update_tolerance = 1e-5;
  Vec3 gravity = Vec3::Zero();     ///< m/s^2, e.g. (0, 0, -9.81)
  double settle_tolerance = 1e-5;  ///< m: the platform has settled when its residual deviation
                                   ///< stays within this
  double fd_step = 1e-4;           ///< s, central-difference step for the rigid accelerations
  bool gyroscopic = true;          ///< include -w x J w on the rigid bodies
  /// IDA: continue the integrator across updates with its BDF history (the matrices change by
  /// small steps) instead of restarting it at order 1 at every update; an interval where that
  /// fails is redone from a restart. CVODE always restarts (carried across the jumps of its
  /// right-hand side M^-1 (f - K z) it lost accuracy: 1.4e-5 instead of 3.5e-7 at rtol 1e-8).
  bool keep_history = true;
  /// Start in the static deflection under gravity at the start pose (the robot at rest before
  /// the move) rather than undeformed, so that switching gravity on does not excite a
  /// vibration of its own. No effect without gravity.
  bool initial_static = true;

  /// Throws InputError("<key>: <what is wrong> (got <value>)"), the key as
  /// analysis.transient spells it (method, dt_out, settle_window, update_interval,
  /// update_tolerance, settle_tolerance, gravity, snapshot_every; fd_step by its name here), for
  /// a setting the
  /// response cannot take. The integrator's tolerances are checked by solve_transient
  /// (TransientOptions::validate).
  void validate() const;
};

struct TrajectoryResponseResult {
  /// ok; not_converged (the integrator gave up), not_positive_definite (M, or K at the start
  /// pose for the initial static deflection), invalid_input (the elimination pivots changed
  /// along the path outside the exact formulation), non_finite (the response), failed (anything
  /// else, see the message).
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }
  VecX time;              ///< output times, s
  MatX deviation;         ///< 6 x time: elastic [u; r] of the platform reference point (m, rad)
  MatX path;              ///< 3 x time: rigid position of the platform reference point
  VecX kinetic, strain;   ///< elastic kinetic and strain energy, J
  double move_end = 0.0;  ///< duration of the move, s
  double peak_deviation = 0.0;  ///< max |u| during the move (translation norm), m
  double peak_time = 0.0;       ///< when, s
  /// Static deflection of the platform point at the end pose under gravity (zero without),
  /// the centre of the residual vibration.
  Vec3 end_static = Vec3::Zero();
  double residual_amplitude = 0.0;  ///< max |u - end_static| after the stop, m
  /// Time after the stop from which |u - end_static| stays <= settle_tolerance, s; negative
  /// if the platform has not settled within settle_window.
  double settling_time = -1.0;
  std::vector<VecX> snapshots;  ///< elastic x (full unknowns) at the snapshot times
  VecX snapshot_time;
  int updates = 0;    ///< re-evaluations of K, M and T (the first at t = 0 included)
  int intervals = 0;  ///< integration intervals (re-evaluations of the rigid-motion load)
  int rebuilds = 0;   ///< of those, how many had to redo the symbolic work
  TransientStats stats;
};

/// Integrates the elastic response along the trajectory, starting at rest at the trajectory's
/// start pose (in the static deflection under gravity, see initial_static). Throws InputError for
/// invalid options or an unreachable pose on the way (naming the time); numerical failures give a
/// status that is not ok and a message.
TrajectoryResponseResult solve_trajectory_response(const Family& family,
                                                   const Trajectory& trajectory,
                                                   const SystemOptions& system_options,
                                                   const TrajectoryResponseOptions& options);

/// The load of the rigid motion at time t (over the full unknowns of `system`, which must be
/// at the pose of time t): M_full (g - a_rigid) - gyroscopic moments. Exposed for tests.
VecX rigid_motion_load(const Family& family, const Trajectory& trajectory, const Model& model,
                       const System& system, double t, const TrajectoryResponseOptions& options);

}  // namespace pkmfe
