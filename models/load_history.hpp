#pragma once
/// \file load_history.hpp
/// Time histories of loads (problem data of a transient analysis): a scalar factor g(t) (step,
/// ramp, harmonic, pulse, table, ...) multiplying a spatial load pattern over the full unknowns.
/// The integrators (solver/transient.hpp) stop exactly at every time where a history jumps or
/// kinks (breakpoints) and restart there, so discontinuities are resolved, not smeared.
#include <pkmfe/elements/types.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// Scalar time factor of a load pattern (dimensionless; times in s).
struct LoadHistory {
  enum class Kind {
    constant,  ///< 1 for all t (the load acts before t = 0 too)
    step,      ///< 0 for t < t0, 1 for t >= t0
    ramp,      ///< 0 before t0, linear to 1 at t0 + duration, then held at 1
    harmonic,  ///< sin(2 pi f (t - t0) + phase) for t >= t0, 0 before
    impulse,   ///< rectangular pulse: 1 for t0 <= t < t0 + duration, 0 otherwise
    table      ///< linear between rows (t_i, g_i); g_0 before the first row, g_last after
  };
  Kind kind = Kind::step;
  double t0 = 0.0;
  double duration = 0.0;                 ///< ramp rise time, impulse length (s, > 0)
  double frequency_hz = 0.0;             ///< harmonic
  double phase = 0.0;                    ///< harmonic, rad
  std::vector<double> table_t, table_g;  ///< table rows, t strictly increasing
  std::string source;                    ///< where it came from (a table's file), for messages

  static LoadHistory make_constant();
  static LoadHistory make_step(double t0 = 0.0);
  static LoadHistory make_ramp(double duration, double t0 = 0.0);
  static LoadHistory make_harmonic(double frequency_hz, double phase = 0.0, double t0 = 0.0);
  static LoadHistory make_impulse(double duration, double t0 = 0.0);
  static LoadHistory make_table(std::vector<double> t, std::vector<double> g,
                                std::string source = {});

  /// g(t) at time t (s).
  double value(double t) const;
  /// Throws InputError naming `where` if the parameters are invalid.
  void validate(const std::string& where) const;
  /// Times in (t_begin, t_end) where the factor or its slope is discontinuous.
  std::vector<double> breakpoints(double t_begin, double t_end) const;
  /// True if the factor is linear between consecutive breakpoints (all kinds but harmonic).
  bool piecewise_linear() const { return kind != Kind::harmonic; }
  std::string describe() const;
};

/// One load pattern over the full unknowns (System::load_vector of a load case, or any vector;
/// size System::full_dofs(), N and N m) times its history.
struct TransientLoad {
  std::string name;
  VecX f_full;
  LoadHistory history;
};

}  // namespace pkmfe
