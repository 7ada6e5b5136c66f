#pragma once
/// \file elimination_tape.hpp
/// The exact elimination of the constraint rows, x = T z: sparse Gaussian elimination with
/// threshold pivoting and rank detection, recorded on a tape of scalar operations so that a new
/// pose (refill) replays it without allocating and without new symbolic work.
#include <pkmfe/solver/detail/constraint_rows.hpp>
#include <pkmfe/solver/detail/dof_map.hpp>
#include <pkmfe/solver/system.hpp>
#include <vector>

namespace pkmfe::detail {

/// One scalar operation of the recorded constraint elimination.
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

/// The elimination of the constraint rows and its result T (full x reduced), as a CSR list of
/// entries (each remembering its tape slot) and as a sparse matrix.
struct EliminationTape {
  std::vector<TapeOp> tape;   ///< the elimination as scalar operations
  std::vector<double> slots;  ///< tape values; [0, n_coef) are the row coefficients
  int n_coef = 0;
  std::vector<int> pivots;  ///< full index eliminated by each row, -1 if redundant
  ConstraintSummary summary;
  int n_reduced = 0;                    ///< independent unknowns z
  std::vector<int> z_of_x;              ///< reduced index of a master, -1 for a slave
  std::vector<int> t_row_start, t_col;  ///< T's CSR structure (rows x, columns z)
  std::vector<double> t_val;
  std::vector<int> t_slot;     ///< tape slot of each T entry (-1: master, value 1)
  std::vector<int> t_csc_pos;  ///< position of each T entry in T's CSC value array
  SparseMat T;                 ///< x = T z (n_full x n_reduced)

  /// Eliminates the rows in order (marking each independent or redundant), records the tape,
  /// numbers the masters z and lists T's entries. Then build_T_matrix().
  void record(std::vector<ConstraintRow>& rows, const DofMap& dofs, const SystemOptions& options);
  /// Re-runs the tape at the rows' new coefficients; false if a pivot degraded or a redundant
  /// row became independent (the caller must record anew). Allocates nothing.
  bool replay(const std::vector<ConstraintRow>& rows, double rank_tolerance);
  /// T from the CSR entries, and the CSC position of each entry.
  void build_T_matrix(int n_full);
  /// Copies the replayed entries into T's values in place.
  void refresh_T_values();
  /// Full index of independent unknown z (linear search), -1 if none.
  int x_of_z(int z) const;
};

}  // namespace pkmfe::detail
