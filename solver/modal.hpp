#pragma once
/// \file modal.hpp
/// Lowest natural frequencies and mode shapes of a System.
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>

namespace pkmfe {

struct ModalResult {
  /// ok; invalid_input (modes outside 1..independent unknowns, or the eigensolver's);
  /// otherwise the eigensolver's status (EigenResult::status); not_run.
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }

  VecX eigenvalues;     ///< rad^2/s^2, ascending
  VecX frequencies_hz;  ///< sqrt(max(lambda, 0)) / (2 pi)
  MatX modes;           ///< full unknowns x per mode (columns), mass-normalised
  VecX residuals;
  bool dense = false;
  int operator_solves = 0;
};

/// The options.modes lowest natural frequencies and mode shapes, 1 <= modes <= the number of
/// independent unknowns (all of them through the dense path).
ModalResult solve_modal(System& system, const EigenOptions& options);

}  // namespace pkmfe
