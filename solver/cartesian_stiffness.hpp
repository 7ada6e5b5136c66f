#pragma once
/// \file cartesian_stiffness.hpp
/// The 6x6 Cartesian stiffness and compliance of a System at a node or body reference.
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>

namespace pkmfe {

struct CartesianStiffnessResult {
  /// ok; mechanism, not_positive_definite, invalid_input as StaticResult; invalid_input also
  /// when the compliance at the target is singular (restrained or rigidly constrained
  /// directions); non_finite (compliance not finite); not_run.
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }

  DofOwner target;
  Mat6 K = Mat6::Zero();  ///< wrench [F; M] per displacement [u; r] at the target, global axes
  Mat6 C = Mat6::Zero();  ///< compliance, C = K^{-1}
};

/// The 6x6 compliance at a node or body reference (six solves on the cached factorisation) and
/// its inverse, the Cartesian stiffness. A target with restrained or unresolved directions
/// (singular compliance) gives status invalid_input.
CartesianStiffnessResult cartesian_stiffness(System& system, const DofOwner& target);

}  // namespace pkmfe
