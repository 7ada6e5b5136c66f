#pragma once
/// \file transient.hpp
/// Linear elastodynamics at a frozen configuration (Ch.5 eq 50 with damping):
///   M z'' + C z' + K z = f(t),  over the independent unknowns z of a System (x = T z).
///
/// Methods:
/// - ida:   SUNDIALS IDA (variable-order BDF) on the residual form with y = [z; v]:
///          F = [z' - v;  M v' + C v + K z - f(t)].  Newton matrix dF/dy + cj dF/dy' is solved
///          by block elimination:  (K + cj C + cj^2 M) dz = r2 + (C + cj M) r1,  dv = cj dz - r1,
///          one CHOLMOD factorisation per linear-solver setup (symbolic analysis reused).
/// - cvode: SUNDIALS CVODE (BDF) on y' = [v; M^{-1}(f - C v - K z)]; Newton matrix I - g J:
///          (M + g C + g^2 K) dv = M r2 - g K r1,  dz = r1 + g dv.  Needs a factorisation of M.
/// - modal: superposition of the first k mass-normalised modes, each oscillator integrated
///          exactly for loads that are linear between consecutive sample times, plus (by default)
///          the static correction of the truncated modes (mode-acceleration method).
/// Damping: none; Rayleigh C = alpha M + beta K; or modal ratios zeta_i (for ida/cvode a
/// low-rank C = M Phi diag(2 zeta_i w_i) Phi' M over the first `modes` modes, solved with the
/// Woodbury identity on the sparse factor: the higher modes are undamped).
///
/// Load histories (models/load_history.hpp) are scalar factors g(t) multiplying spatial load
/// patterns (load cases). The integrators stop exactly at every time where a history jumps or
/// kinks (step start, ramp end, impulse ends, table rows) and restart there, so discontinuities
/// are resolved, not smeared.
///
/// This header is the public entry; the parts (the SUNDIALS driver with its callbacks and linear
/// solver, the modal superposition, the frozen-configuration matrices, the segment-wise load and
/// the output recorder) are private, in solver/detail/.
#include <functional>
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/models/load_history.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

class System;

enum class TransientMethod { ida, cvode, modal };

/// Model-file spelling (analysis.transient.method): "ida", "cvode", "modal".
const char* to_string(TransientMethod method);
/// The TransientMethod spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<TransientMethod> parse_transient_method(const std::string& name);

struct Damping {
  enum class Kind { none, rayleigh, modal };
  Kind kind = Kind::none;
  double alpha = 0.0;  ///< Rayleigh mass factor, 1/s
  double beta = 0.0;   ///< Rayleigh stiffness factor, s
  double ratio = 0.0;  ///< modal damping ratio of every mode (Kind::modal), -
  /// ratio zeta of mode i with circular frequency w (Rayleigh: alpha / (2 w) + beta w / 2).
  double zeta(double omega) const;
  std::string describe() const;
};

/// Model-file spelling of a damping kind (analysis.transient.damping): "none", "rayleigh",
/// "modal".
const char* to_string(Damping::Kind kind);
/// The Damping::Kind spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<Damping::Kind> parse_damping_kind(const std::string& name);

struct TransientOptions {
  TransientMethod method = TransientMethod::ida;
  double t_end = 0.0;             ///< s, > 0
  double dt_out = 0.0;            ///< output interval, s, > 0 (outputs at 0, dt_out, ..., t_end)
  double rtol = 1e-8;             ///< ida/cvode relative tolerance
  double atol = 1e-12;            ///< ida/cvode absolute tolerance (m, and m/s for velocities)
  double max_step = 0.0;          ///< ida/cvode largest internal step, 0 = no limit
  long max_steps = 500000;        ///< ida/cvode internal steps allowed between two output times
  int modes = 20;                 ///< modal superposition modes; modal damping modes for ida/cvode
  bool static_correction = true;  ///< modal: add the static response of the truncated modes
  /// ida/cvode: include the velocities in the local error test. Off (the default), only the
  /// displacements are controlled to rtol/atol: modes whose displacement amplitude is below the
  /// tolerance (the stiff, high-frequency end of a fine mesh) need not be resolved in time and
  /// are damped numerically by BDF, which is what makes a step load on an undamped model
  /// affordable. On, every excited mode is followed to tolerance (energy-accurate, slower).
  bool control_velocities = false;
  /// ida/cvode: the Newton matrix is refactorised when cj (IDA) or gamma (CVODE) has changed by
  /// more than this fraction since its factorisation (in between, the correction is scaled like
  /// SUNDIALS' own direct solvers do). 0 = refactorise at every change (for very tight
  /// tolerances, where a stale matrix makes Newton fail), larger = fewer factorisations.
  double refactor_ratio = 0.3;
  Damping damping;
  /// Full-unknown indices (System::dof / joint_dof) whose history is recorded.
  std::vector<int> record;
  /// Keep the full x at every k-th output time (0 = never), e.g. for a VTK time series.
  int snapshot_every = 0;
  /// Called after every output time with (t, t_end); may be empty.
  std::function<void(double, double)> progress;

  /// Throws InputError("<key>: <what is wrong> (got <value>)"), the key as analysis.transient
  /// spells it (t_end, dt_out, rtol, atol, max_step, modes, snapshot_every,
  /// damping.rayleigh, damping.modal; max_steps and refactor_ratio by their names here), for
  /// a setting solve_transient cannot take. The record indices and the loads are checked
  /// against the System by solve_transient.
  void validate() const;
};

struct TransientStats {
  long steps = 0;      ///< internal integrator steps (modal: sample intervals)
  long rhs_evals = 0;  ///< residual / right-hand-side evaluations
  long setups = 0;     ///< linear-solver setups = sparse numeric factorisations
  long solves = 0;     ///< linear solves
  long error_test_fails = 0;
  long nonlinear_fails = 0;
  int modes = 0;  ///< modes used (modal method, modal damping)
  double wall_s = 0.0;
};

struct TransientResult {
  /// ok; not_converged (the integrator gave up), not_positive_definite (M, or K for the modal
  /// static correction), mechanism (modal: a zero-frequency mode), non_finite (the initial state
  /// or the response), failed (anything else, see the message).
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }
  VecX time;      ///< output times
  MatX recorded;  ///< options.record.size() x time.size(): x[record[i]] at each time
  MatX recorded_velocity;
  VecX kinetic;                 ///< 1/2 v' M v, J
  VecX strain;                  ///< 1/2 z' K z, J
  VecX load_power;              ///< f(t)' v, W (the rate of work of the external loads)
  std::vector<VecX> snapshots;  ///< full x at the snapshot times
  VecX snapshot_time;
  VecX z_end, v_end;  ///< reduced state at t_end
  TransientStats stats;
};

/// Initial state over the reduced unknowns; empty vectors mean zero (rest at the origin).
struct TransientInitial {
  VecX z;
  VecX v;
};

/// Integrates the response of the system (at its current configuration, with its formulation's
/// K, M and T) to the loads. Never throws for numerical failures (a status that is not ok and
/// a message); throws InputError for invalid options or loads (naming the option).
TransientResult solve_transient(System& system, const std::vector<TransientLoad>& loads,
                                const TransientOptions& options,
                                const TransientInitial& initial = {});

}  // namespace pkmfe
