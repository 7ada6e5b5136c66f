#pragma once
/// \file square_system.hpp
/// The fast linear algebra of the position analysis (private to kinematics/): when the
/// linearised equations [joint rows; goal rows] of the written configuration have full column
/// rank (no idle freedom), a square subset of them (every goal row, and as many independent
/// joint rows as complete the rank) is factorised by a sparse LU whose symbolic analysis (the
/// pattern: the 6 columns of each row's links) is done once per mechanism and thread. On a
/// consistent system (an assembled or converging configuration) its solution is the minimum-
/// norm least-squares step of the dense complete orthogonal decomposition; the left-out joint
/// rows are redundant there and still enter every residual norm.
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <array>
#include <cstdint>
#include <pkmfe/kinematics/detail/loop_equations.hpp>
#include <vector>

namespace pkmfe::detail {

/// The square subset of a list of rows and its sparse pattern.
struct SquareRows {
  std::vector<int> position;  ///< per row of the list: its row in the square system, or -1
  int size = 0;               ///< rows kept = unknowns (0: no square subset, dense path only)
  Eigen::SparseMatrix<double> pattern;  ///< size x size, ones where a kept row has a gradient
  /// Per kept row: value index in `pattern` of the 6 columns of link a, then of link b (-1:
  /// no entry).
  std::vector<std::array<int, 12>> slot;
  std::uint64_t id = 0;  ///< unique per construction (keys the per-thread factorisations)
  bool usable() const { return size > 0; }
};

/// The square subset of `rows` (the last `goal` of them are goal rows, all kept) when their
/// linearisation at the written configuration has full column rank; not usable otherwise.
SquareRows square_rows(const LinkGraph& graph, const std::vector<LoopRow>& rows, int goal);

/// A sparse LU of the kept rows' Jacobian (one per mechanism and thread, square_lu()).
class SquareLu {
 public:
  /// Residuals of every row (scaled as assemble()) into r, the kept rows' Jacobian into the
  /// matrix, and the Frobenius norm of the whole Jacobian (frobenius()).
  void assemble(const SquareRows& sq, const std::vector<LoopRow>& rows, const LinkGraph& graph,
                const LinkState& s, const Mat3& target, bool rates, VecX& r);
  /// Numeric factorisation of the assembled matrix (pattern analysed once); false when the
  /// LU breaks down (a zero pivot).
  bool factorize();
  /// x with J_S x = b, b over the kept rows in the order of the square system.
  VecX solve(const VecX& b) const;
  /// The kept rows' values of a vector over every row.
  VecX kept(const SquareRows& sq, const VecX& all) const;
  /// True when the factorised matrix is far from singular: a lower bound of its smallest
  /// singular value (power iteration on (J_S' J_S)^-1, overestimates by at most a small
  /// factor) above `ratio` times the whole Jacobian's Frobenius norm. False: undecided.
  bool clearly_full_rank(double ratio) const;
  double frobenius() const { return frobenius_; }
  std::uint64_t id() const { return id_; }

  explicit SquareLu(const SquareRows& sq);

 private:
  std::uint64_t id_ = 0;
  Eigen::SparseMatrix<double> J_;
  mutable Eigen::SparseLU<Eigen::SparseMatrix<double>> lu_;  // transpose() is not const
  double frobenius_ = 0.0;
};

/// This thread's factorisation object for `sq` (created, and the pattern analysed, on first
/// use; a few mechanisms are kept per thread).
SquareLu& square_lu(const SquareRows& sq);

}  // namespace pkmfe::detail
