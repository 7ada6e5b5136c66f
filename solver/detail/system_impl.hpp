#pragma once
/// \file system_impl.hpp
/// Internal state of a System (not installed, not a stable API): the DOF map, the constraint
/// rows, their elimination tape, the assembly and, for the seed formulation, the condensation.
#include <pkmfe/solver/detail/assembly.hpp>
#include <pkmfe/solver/detail/constraint_rows.hpp>
#include <pkmfe/solver/detail/dof_map.hpp>
#include <pkmfe/solver/detail/elimination_tape.hpp>
#include <pkmfe/solver/detail/seed_formulation.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// A beam element shorter than this times the model's size (bounding-box diagonal) is an input
/// error: its stiffness, ~ 1/l^3, is beyond what double precision resolves next to the rest.
constexpr double kMinElementLengthRatio = 1e-6;

struct SystemImpl {
  SystemImpl() = default;
  SystemImpl(const SystemImpl&) = delete;
  SystemImpl& operator=(const SystemImpl&) = delete;

  const Model* model = nullptr;
  SystemOptions options;

  DofMap dofs;
  std::vector<ConstraintRow> rows;
  EliminationTape elim;          ///< x = T z
  Assembly assembly;             ///< exact K_z, M_z
  SeedFormulation condensation;  ///< z = Psi z_R (options.formulation == seed only)

  int rebuilds = 0;
  std::vector<std::string> warnings;
  CholmodFactor factor{CholmodFactor::Kind::llt};
  CholmodFactor shifted{CholmodFactor::Kind::llt};  ///< K - sigma M, for the eigensolver
  bool factor_current = false;
  /// Probe estimate of the relative forward error of solves with `factor` (< 0: not yet
  /// computed for the current factorisation).
  double factor_error = -1.0;
  /// The likely cause of an ill-conditioned K: the member with the largest member length /
  /// shortest element length ratio (empty without beams).
  std::string conditioning_hint;

  bool seed() const { return options.formulation == Formulation::seed; }
  const SparseMat& active_K() const { return seed() ? condensation.Ks : assembly.K; }
  const SparseMat& active_M() const { return seed() ? condensation.Ms : assembly.M; }
  const SparseMat& active_T() const { return seed() ? condensation.Ts : elim.T; }

  /// Validates, then does all the symbolic and numeric work from the model.
  void build_all();
  /// New numbers on the recorded elimination and patterns; false if the elimination must be
  /// recorded anew (a pivot degraded).
  bool refill_numbers();
  /// Numerical warnings of the model (beams cut into very many elements).
  void check_conditioning();
  /// K and M's values from the current model and T (allocates nothing).
  void fill_numeric();
};

}  // namespace pkmfe::detail
