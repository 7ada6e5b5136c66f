#pragma once
/// \file static.hpp
/// Linear statics on a System: displacements, reactions, joint wrenches, beam end forces.
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {

struct StaticResult {
  /// ok; mechanism (zero-stiffness modes, named in the message); not_positive_definite;
  /// ill_conditioned (the solve's estimated error, or its refined residual, above 1e-6);
  /// invalid_input (no free unknowns); non_finite (displacements not finite); failed
  /// (dependent constraint rows when recovering the constraint forces); not_run.
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }

  VecX x;  ///< full unknowns: node and body displacements, joint coordinates
  /// Force and moment exerted by each support (per Model::supports() entry, [F; M]) and by each
  /// fixed body on the structure (per body index, zero for free bodies, about its com).
  std::vector<Vec6> support_reactions;
  std::vector<Vec6> body_reactions;
  /// Constraint wrench transmitted by each joint: the force and moment that side b exerts on
  /// side a at the joint point, global axes.
  std::vector<Vec6> joint_wrenches;
  /// Local end forces of each beam element (beam_end_forces_local).
  std::vector<Vec12> beam_end_forces;
  double strain_energy = 0.0;  ///< 1/2 z' K z = 1/2 f' x, J
  /// Relative residual ||T'f - K_z z|| / ||T'f|| of the reduced solve before and after its one
  /// step of iterative refinement, and the estimated relative error of the refined z (the size
  /// of the next correction; above 1e-6: ill_conditioned). Exact formulation; 0 for the seed
  /// formulation, which is not refined.
  double residual_before = 0.0;
  double residual_after = 0.0;
  double error_after = 0.0;

  /// [u; r] of a node or body reference (m, rad), global axes. Throws ResultError unless ok().
  Vec6 displacement(const System& s, const DofOwner& owner) const;
  /// The free coordinates of a joint (m or rad each). Throws ResultError unless ok().
  VecX joint_coordinates(const System& s, int joint) const;
};

/// Solves K_z z = T' f for one load case (factorising K_z if needed). A mechanism gives
/// status mechanism and a message naming the free directions; never throws for a numerical
/// failure of the solve.
StaticResult solve_static(System& system, const LoadCase& load_case);

}  // namespace pkmfe
