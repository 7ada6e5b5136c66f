#pragma once
/// \file cholmod_factor.hpp
/// RAII wrapper of a CHOLMOD sparse Cholesky factorisation of a symmetric matrix.
///
/// Usage: analyze() once per sparsity pattern (fill-reducing ordering, symbolic factorisation),
/// then factorize() for every new set of numeric values with the same pattern, then solve().
/// The input matrix is a full (both triangles) or upper-triangular Eigen column-major sparse
/// matrix; only its upper triangle is read. Explicitly stored zeros belong to the pattern, so a
/// caller that keeps the stored pattern fixed (e.g. a union pattern) keeps the analysis.
///
/// Conventions: CHOLMOD computes P A P' = L L' (llt) or L D L' (ldlt, unit L), P the
/// fill-reducing permutation (P x = x(perm)). failed_column() is in the permuted order,
/// failed_dof() is the same column in the original numbering.
///
/// Threads: one object per thread (each owns its cholmod_common and solve workspace); the const
/// members mutate that workspace, so one object must not be shared by concurrent callers.
/// A moved-from object is empty (analyzed() false) and usable again, with the same Kind.
#include <memory>
#include <pkmfe/elements/types.hpp>
#include <string>

namespace pkmfe {

class CholmodFactor {
 public:
  enum class Kind {
    llt,  ///< L L' (requires positive definite); supernodal or simplicial, see Method
    ldlt  ///< simplicial L D L' (symmetric indefinite without pivoting)
  };
  /// How an llt factor is stored and computed (ldlt is always simplicial).
  enum class Method {
    automatic,   ///< simplicial when rows <= kSimplicialMaxRows and flops / nnz(L) <
                 ///< kSupernodalSwitch (small, sparse factors), else supernodal
    simplicial,  ///< CHOLMOD's up-looking simplicial factorisation (column by column)
    supernodal   ///< CHOLMOD's supernodal factorisation (dense BLAS blocks)
  };
  /// Crossover of Method::automatic, in flops of the factorisation per entry of L (CHOLMOD's
  /// Common->supernodal_switch). Measured (docs/performance.md, "Factorisation method"):
  /// simplicial is faster below it (robot legs, long frames: tiny supernodes), supernodal above
  /// it (3D blocks: large dense supernodes).
  static constexpr double kSupernodalSwitch = 40.0;
  /// Method::automatic is supernodal above this many rows whatever the flop ratio: the gain of
  /// the simplicial method is the per-call overhead of small supernodes, and large factors
  /// keep the supernodal arithmetic (and its round-off) they always had.
  static constexpr int kSimplicialMaxRows = 1000;
  /// Supernodal amalgamation (CHOLMOD's Common->zrelax): the fraction of explicit zeros a
  /// merged supernode of fewer than 4, 16, 48 columns may hold; CHOLMOD's defaults are 0.8,
  /// 0.1, 0.05. Every solve reads the whole factor, zeros too: on the block frames these make
  /// the factor 4.6-7 % smaller (10^6 unknowns: 2.98 -> 2.71 GiB) at the same factorisation
  /// time, and the solves 3 % faster (docs/performance.md, "Huge pages, ...").
  static constexpr double kSupernodalZrelax[3] = {0.3, 0.05, 0.02};

  explicit CholmodFactor(Kind kind = Kind::llt);
  ~CholmodFactor();
  CholmodFactor(CholmodFactor&&) noexcept;
  CholmodFactor& operator=(CholmodFactor&&) noexcept;
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;

  /// The method of the next analyze() (default automatic). Changing it drops the analysis.
  void set_method(Method method);
  Method method() const;
  /// Whether the current analysis is supernodal (false: simplicial or nothing analysed).
  bool supernodal() const;
  /// Whether the current analysis factorises the pre-permuted P A P' in its natural order
  /// (triu for a simplicial factor, tril for a supernodal one), the permutation applied in the
  /// solves: CHOLMOD's factorisation of A in a fill-reducing order would form that matrix by
  /// transposing A (twice for a simplicial factor, once for a supernodal one) on every numeric
  /// factorisation. The same operations either way: factors and solves are equal bit for bit.
  /// Only P A P' is kept (not also a copy of A).
  bool prepermuted() const;

  /// Symbolic analysis of A's pattern. Throws InputError if A is not square, NumericalError if
  /// CHOLMOD fails (e.g. out of memory).
  void analyze(const SparseMat& A);
  /// Numeric factorisation of A (same pattern as analyze()). Returns false if A is not positive
  /// definite (llt) or a pivot is exactly zero (ldlt); then failed_column() says where.
  /// Refreshes the values of the stored upper triangle in place (no reallocation of the stored
  /// matrix, factor or solve workspace; CHOLMOD itself still makes a few small temporary
  /// allocations per numeric factorisation, e.g. a supernodal factor's permuted copy of A); if A's
  /// size or upper pattern differs from the analysed one (or nothing was analysed), it calls
  /// analyze(A) first. Throws NumericalError for CHOLMOD failures other than "not positive
  /// definite".
  bool factorize(const SparseMat& A);
  /// factorize(triu(K - s M)) without forming the matrix when K and M are compressed with the
  /// same stored pattern (as a System's are): the values are computed into the stored upper
  /// triangle, entry by entry as Eigen's K - s * M does (the same numbers). Other K, M: the
  /// matrix is formed and factorize() called.
  bool factorize_shifted(const SparseMat& K, double s, const SparseMat& M);
  /// analyze() if needed (no analysis yet, size or pattern changed), then factorize().
  bool compute(const SparseMat& A);

  bool analyzed() const;
  bool ok() const;  ///< last factorize() succeeded
  int rows() const;
  int failed_column() const;  ///< CHOLMOD's `minor` (column in the permuted order), -1 if none
  int failed_dof() const;     ///< failed_column() in the original numbering (perm[minor]), or -1
  double rcond() const;       ///< CHOLMOD's cheap reciprocal condition estimate (diag ratio)
  Kind kind() const;
  /// Number of symbolic analyses done so far (to check that the analysis is reused).
  int analysis_count() const;
  /// CHOLMOD's estimates from the current analysis (0 when nothing is analysed): the
  /// factorisation's floating-point operations and the nonzeros of L.
  double analysis_flops() const;
  double analysis_lnz() const;
  /// The fill-reducing ordering of the current analysis ("amd", "metis", "nesdis", "colamd",
  /// "natural", "given"; "" when nothing is analysed).
  std::string analysis_ordering() const;
  /// Kind::ldlt only, after a successful factorize(A): the number of negative entries of D in
  /// P A P' = L D L'. By Sylvester's law of inertia this is the number of negative eigenvalues
  /// of A (a Sturm count when A = K - s M), as far as the factorisation without pivoting is
  /// accurate. -1 when there is no successful factorisation or for Kind::llt.
  int negative_pivots() const;
  /// A Kind::ldlt factor kept with this object (created on first use, same thread rules), for
  /// Sturm counts on the same pattern as this factor's matrix without a second owner.
  CholmodFactor& companion_ldlt();

  /// x = A^{-1} b. Requires ok() (throws NumericalError otherwise; InputError on a size
  /// mismatch).
  VecX solve(const VecX& b) const;
  MatX solve(const MatX& B) const;

  /// For llt only, with P A P' = L L': y = L^{-1} P x  (apply_Linv_P) and
  /// x = P' L^{-T} y (apply_Pt_Ltinv), so apply_Pt_Ltinv(apply_Linv_P(b)) = A^{-1} b. Used by
  /// the shift-invert eigen operator S = L^{-1} P M P' L^{-T}, which is symmetric even when M is
  /// only semi-definite. x and y are arrays of rows() doubles and may alias. Requires ok();
  /// throws std::logic_error for Kind::ldlt (its L is unit-diagonal, D would be skipped).
  /// A simplicial factor is applied in place with Eigen's sparse triangular solves on a view of
  /// CHOLMOD's L (no CHOLMOD call, no copy); a supernodal one with one cholmod_solve2 call each.
  void apply_Linv_P(const double* x, double* y) const;
  void apply_Pt_Ltinv(const double* y, double* x) const;

 private:
  struct Impl;
  Impl& impl();  ///< creates a fresh Impl in a moved-from object
  void require_ok(const char* where) const;
  bool factorize_numeric();  ///< the numeric step of factorize(), values already stored
  Kind kind_;
  Method method_ = Method::automatic;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pkmfe
