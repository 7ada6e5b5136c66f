#pragma once
/// \file system_impl.hpp
/// Internal state of a System (not a stable API; used by solver/*.cpp).
#include <Eigen/Cholesky>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe::detail {

/// One constraint equation sum_j c_j x_j = 0 over the full unknowns.
struct ConstraintRow {
  enum class Kind { support, fixed_body, locked, attachment, joint } kind = Kind::support;
  int owner = -1;  ///< support entry, body, joint or node index
  int local = 0;   ///< dof (0..5) or joint coordinate
  std::string what;
  std::vector<std::pair<int, double>> terms;
  bool independent = true;  ///< false: redundant (dropped)
};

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
  std::vector<int> entry_t_index;  ///< index into SystemImpl::t_val
  std::vector<int> pos;            ///< CSC value index of (z[r], z[c]) at pos[c * |z| + r]
};

/// Orthonormal frame of a joint (rows e1, e2, e3) in which its constraint rows are written.
Mat3 joint_frame(const Mat6X& H);

/// One scalar operation of the recorded constraint elimination (see SystemImpl::eliminate).
struct TapeOp {
  enum class Kind : unsigned char {
    add,             ///< s[dst] += s[a]
    add_product,     ///< s[dst] += s[a] * s[b]
    neg_div,         ///< s[dst] = -s[a] / s[b]
    check_pivot,     ///< pivot s[b] still acceptable in the row s[dst .. a)
    check_redundant  ///< row s[dst .. a) still dependent (max below rank tol * ref)
  };
  Kind kind = Kind::add;
  int dst = -1, a = -1, b = -1;
  double ref = 0.0;
};

/// One independent group of coordinates condensed by the seed formulation.
struct SeedBlock {
  std::vector<int> c;        ///< indices into SystemImpl::seed_c
  Eigen::LDLT<MatX> factor;  ///< of K_CC restricted to the group
};

struct SystemImpl {
  const Model* model = nullptr;
  SystemOptions options;

  // DOF map
  int n_nodes = 0, n_bodies = 0, n_full = 0, n_reduced = 0;
  std::vector<int> joint_offset, joint_count;
  std::vector<DofInfo> info;

  // Constraints and elimination x = T z
  std::vector<ConstraintRow> rows;
  std::vector<int> pivots;  ///< full index eliminated by each row, -1 if redundant
  ConstraintSummary summary;
  std::vector<TapeOp> tape;   ///< the elimination as scalar operations
  std::vector<double> slots;  ///< tape values; [0, n_coef) are the row coefficients
  int n_coef = 0;
  int rebuilds = 0;
  std::vector<std::string> warnings;
  std::vector<int> z_of_x;  ///< reduced index of a master, -1 for a slave
  std::vector<int> t_row_start, t_col;
  std::vector<double> t_val;
  std::vector<int> t_slot;     ///< tape slot of each T entry (-1: master, value 1)
  std::vector<int> t_csc_pos;  ///< position of each T entry in T's CSC value array
  SparseMat T;

  // Reduced matrices
  std::vector<Block> blocks;
  int max_block_dofs = 0, max_block_z = 0;
  SparseMat K, M;
  // Seed formulation (options.formulation == seed): z = Psi z_R.
  std::vector<int> seed_r, seed_c;  ///< retained and condensed exact unknowns
  std::vector<SeedBlock> seed_blocks;
  SparseMat Psi, Ks, Ms, Ts;
  bool seed() const { return options.formulation == Formulation::seed; }
  const SparseMat& active_K() const { return seed() ? Ks : K; }
  const SparseMat& active_M() const { return seed() ? Ms : M; }
  const SparseMat& active_T() const { return seed() ? Ts : T; }
  void build_seed();
  VecX seed_correction(const VecX& fz) const;
  int x_of_z(int z) const;  ///< full index of an independent unknown (linear search)

  CholmodFactor factor{CholmodFactor::Kind::llt};
  CholmodFactor shifted{CholmodFactor::Kind::llt};  ///< K - sigma M, for the eigensolver
  bool factor_current = false;

  void build_all();
  void check_conditioning();
  void build_dof_map();
  void build_constraint_rows();
  void refresh_row_values();  ///< coefficients of the rows at the model's current pose
  void eliminate();
  bool replay();  ///< re-runs the tape at new coefficients; false if a pivot degraded
  void build_T_matrix();
  void build_blocks();
  void build_reduced_pattern();
  void fill_numeric();

  static bool block_has_stiffness(const Block& b);
  static bool block_has_mass(const Block& b);
  /// Element stiffness and mass over the block's dofs (top-left n x n of the 12x12).
  void element_matrices(const Block& b, Mat12& Ke, Mat12& Me, int& n) const;
  /// Unit-stiffness matrix with the element stiffness's null space (for mobility analysis).
  /// member_length: length of the beam's whole member (0 for other blocks).
  void deformation_gram(const Block& b, double member_length, Mat12& Ge) const;
  /// values[pos] += (T_b' A T_b) for the block.
  void scatter(const Block& b, const Mat12& Ae, double* values) const;
  /// Unreduced matrices over x: which = 0 stiffness, 1 mass.
  SparseMat assemble_full(int which) const;
  /// Reduced Gram matrix of all stiffness blocks (same pattern as K).
  SparseMat assemble_gram() const;

  int dof(const DofOwner& owner, int d) const;
  std::string describe(int full_index) const;
};

}  // namespace pkmfe::detail
