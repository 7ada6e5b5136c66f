#pragma once
/// \file seed_formulation.hpp
/// The seed formulation (Formulation::seed): Ch.5's static condensation of the joint
/// coordinates (and, where a joint couples two flexible links, the joint nodes) on top of the
/// exact system, z = Psi z_R (see seed_formulation.cpp for the derivation).
#include <Eigen/Cholesky>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/detail/assembly.hpp>
#include <pkmfe/solver/detail/dof_map.hpp>
#include <pkmfe/solver/detail/elimination_tape.hpp>
#include <vector>

namespace pkmfe::detail {

/// One independent group of coordinates condensed by the seed formulation.
struct SeedBlock {
  std::vector<int> c;        ///< indices into SeedFormulation::condensed
  Eigen::LDLT<MatX> factor;  ///< of K_CC restricted to the group
};

/// The condensation z = Psi z_R of the exact unknowns z and the condensed matrices.
struct SeedFormulation {
  std::vector<int> retained, condensed;  ///< exact unknowns kept (R) and condensed (C)
  std::vector<SeedBlock> groups;         ///< independent groups of C
  SparseMat Psi;                         ///< n_reduced x |R|
  SparseMat Ks, Ms;                      ///< Psi' K Psi, Psi' M Psi (common pattern)
  SparseMat Ts;                          ///< T Psi (n_full x |R|)

  /// Condenses the exact system (K and M of `exact`). Throws NumericalError if a group has no
  /// stiffness of its own (a mechanism). Allocates.
  void build(const Model& model, const DofMap& dofs, const EliminationTape& elim,
             const Assembly& exact);
  /// The condensed coordinates' response to their own loads, z_C = K_CC^{-1} f_C (zero on R),
  /// for exact reduced loads fz.
  VecX correction(const VecX& fz) const;
};

}  // namespace pkmfe::detail
