#pragma once
/// \file assembly.hpp
/// The assembly of a System: element-level blocks (stiffness and/or mass over a few full
/// dofs), their scatter into the reduced matrices K_z = T' K T and M_z = T' M T through a
/// pattern computed once, and the numeric refill (which allocates nothing).
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/detail/dof_map.hpp>
#include <pkmfe/solver/detail/elimination_tape.hpp>
#include <pkmfe/solver/system.hpp>
#include <vector>

namespace pkmfe::detail {

/// An element-level contribution (stiffness and/or mass) over a few full dofs, with its scatter
/// into the reduced matrices precomputed.
struct Block {
  enum class Kind {
    beam,
    body_mass,
    point_mass,
    joint_mass_a,
    joint_mass_b,
    joint_stiffness,
    spring
  };
  Kind kind = Kind::beam;
  int item = -1;
  std::vector<int> dofs;           ///< full dofs (<= 12)
  std::vector<int> z;              ///< sorted reduced dofs reached through T
  std::vector<int> row_start;      ///< per local dof: range in entry_* (size dofs + 1)
  std::vector<int> entry_local_z;  ///< index into z
  std::vector<int> entry_t_index;  ///< index into EliminationTape::t_val
  std::vector<int> pos;            ///< CSC value index of (z[r], z[c]) at pos[c * |z| + r]

  bool has_stiffness() const {
    return kind == Kind::beam || kind == Kind::spring || kind == Kind::joint_stiffness;
  }
  bool has_mass() const { return kind != Kind::spring && kind != Kind::joint_stiffness; }
};

/// The blocks of a model and the reduced (exact) stiffness and mass they fill.
struct Assembly {
  std::vector<Block> blocks;
  int max_block_dofs = 0, max_block_z = 0;
  SparseMat K, M;  ///< reduced, full symmetric storage, one common pattern
  /// fill_numeric()'s scatter workspace, max_block_z (max_block_dofs + max_block_z) doubles
  /// (sized by build_reduced_pattern(), so a refill allocates nothing).
  std::vector<double> scatter_work;

  /// One block per beam, body, point mass, joint side mass, stiff joint and spring.
  void build_blocks(const Model& model, const DofMap& dofs);
  /// The reduced dofs each block reaches through T, the common pattern of K and M and each
  /// block's positions in it.
  void build_reduced_pattern(const EliminationTape& elim);
  /// K and M's values at the model's current numbers (allocates nothing).
  void fill_numeric(const Model& model, const SystemOptions& options, const EliminationTape& elim);

  /// Unreduced matrices over x (n_full x n_full): which = 0 stiffness, 1 mass.
  SparseMat assemble_full(const Model& model, const SystemOptions& options, int n_full,
                          int which) const;
  /// Reduced Gram matrix of all stiffness blocks (same pattern as K).
  SparseMat assemble_gram(const Model& model, const SystemOptions& options,
                          const EliminationTape& elim) const;
};

/// Element stiffness and mass over the block's dofs (top-left n x n of the 12x12).
void element_matrices(const Model& model, const SystemOptions& options, const Block& b, Mat12& Ke,
                      Mat12& Me, int& n);

}  // namespace pkmfe::detail
