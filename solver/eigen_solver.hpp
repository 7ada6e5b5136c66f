#pragma once
/// \file eigen_solver.hpp
/// Lowest eigenpairs of the generalised symmetric problem K phi = lambda M phi.
///
/// K symmetric positive semi-definite, M symmetric positive semi-definite (lumped masses with
/// massless rotations are allowed), K - sigma M positive definite for the shift sigma < 0.
/// Sparse path: shift-and-invert with Spectra's SymEigsSolver on the symmetric operator
/// S = L^{-1} P M P' L^{-T}, where P (K - sigma M) P' = L L' is a CHOLMOD factorisation; its
/// eigenvalues are nu = 1/(lambda - sigma) and phi = P' L^{-T} y. Dense path: the same
/// transformation with Eigen's LLT and SelfAdjointEigenSolver (all eigenpairs).
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>

namespace pkmfe {

struct EigenOptions {
  int modes = 10;       ///< number of lowest eigenpairs wanted, 1 <= modes <= n (n: dense path)
  double shift = -1.0;  ///< sigma, rad^2/s^2; must be < lowest eigenvalue (negative is safe)
  int ncv = 0;          ///< Lanczos basis size; 0 = max(2 modes + 1, modes + 20), <= n
  int max_iterations = 1000;  ///< restarts of the Lanczos process
  double tolerance = 1e-10;   ///< Spectra's relative convergence tolerance
  /// Dense path when n <= dense_threshold, or when 2 modes > n (unless force_sparse), and
  /// always when modes = n (Spectra's Lanczos needs modes < n; force_sparse cannot change that).
  /// Measured crossover (bench/bench_eigen_crossover.cpp, 3-10 modes): dense 0.09 / 0.17 /
  /// 0.28 ms against sparse 0.10-0.18 / 0.12-0.22 / 0.14-0.26 ms at n = 36 / 48 / 60 (tubes); at
  /// n = 60-78 (the ups3, ups4, pus6 families) the sparse path costs 0.5-0.8 of the dense one.
  int dense_threshold = 48;
  bool force_dense = false;
  bool force_sparse = false;
  /// Sparse path: after convergence, check that no eigenvalue below the highest one found was
  /// missed. A single-vector Lanczos process can miss copies of a repeated eigenvalue
  /// (symmetric structures, identical legs). First a Sturm count (one L D L' factorisation of
  /// K - s M, s just above the highest eigenvalue found: see kSturmGap); only when it does not
  /// equal `modes` (a missed mode, a cluster at the top of the wanted range, or an unreliable
  /// count), Lanczos on the operator deflated by the modes found, adding any eigenvalue it
  /// finds among the wanted ones (about one short extra Lanczos run per missed copy). When the
  /// factorisation's flops exceed 100 nnz(L) (fill-heavy factors of large 3D models) the count
  /// is not made (its L D L' is simplicial: it would cost more than the pass it saves) and the
  /// deflated Lanczos runs directly.
  bool check_missing_modes = true;
  /// solve_modal(System&, ...) only: when K is positive definite and its factorisation accurate
  /// (System::stiffness_factor() ok, stiffness_solve_error() at most 1e-10), solve at
  /// shift 0 with that factor instead of factorising K - shift M: one numeric factorisation and
  /// one factor's memory fewer (the sweeps, which factorise K for the Cartesian stiffness
  /// anyway). The same eigenproblem: the eigenpairs differ from the given shift's at the
  /// Lanczos tolerance. Otherwise (a mechanism, or K so ill-conditioned that its solves lose
  /// more than about six digits: a very soft mode) the given shift is used.
  bool reuse_stiffness_factor = false;

  /// Throws InputError("<key>: <what is wrong> (got <value>)") for settings no problem can take:
  /// modes < 1, ncv neither 0 nor > modes, a shift that is not finite, a tolerance that is not
  /// positive and finite, max_iterations < 1, force_dense with force_sparse. The bounds that depend
  /// on the problem's size n (modes <= n, ncv <= n) are checked by solve_generalized_eigs.
  void validate() const;
};

/// Relative gap of the missing-mode check's Sturm shift above the highest eigenvalue found,
/// s = lambda_k + kSturmGap (lambda_k - shift): wide enough that lambda_k's own pivot has a
/// reliable sign, narrow enough that lambda_{k+1} rarely falls below s (then the deflation
/// passes run).
inline constexpr double kSturmGap = 1e-3;

struct EigenResult {
  /// ok; invalid_input (sizes, modes, options, a factor of the wrong kind, or more modes than M
  /// has massive directions); non_finite (an entry of K or M); not_positive_definite
  /// (K - sigma M); not_converged (Lanczos or the dense eigensolver); failed (CHOLMOD or
  /// Spectra threw); not_run.
  Status status = Status::not_run;
  std::string message;  ///< empty when ok, else why not
  bool ok() const { return status == Status::ok; }
  VecX eigenvalues;   ///< lambda = omega^2, ascending, rad^2/s^2
  MatX eigenvectors;  ///< n x k, mass-normalised: phi' M phi = I
  /// Per mode: ||K phi - lambda M phi|| / (||A phi|| + |lambda - sigma| ||M phi||), with
  /// A = K - sigma M: the relative residual of the shifted pencil that is solved. Equal to
  /// ||K phi - lambda M phi|| / (||K phi|| + |lambda| ||M phi||) up to O(|sigma| / lambda), and,
  /// unlike it, small for zero (rigid-body / mechanism) modes too.
  VecX residuals;
  int iterations = 0;        ///< Spectra restarts, all passes (0 for the dense path)
  int operator_solves = 0;   ///< applications of the shift-inverted operator (all passes)
  int deflation_passes = 0;  ///< Lanczos passes of the missing-mode check (sparse path)
  int recovered_modes = 0;   ///< modes found by those passes that the first pass had missed
  /// The missing-mode check's Sturm count (sparse path): the number of eigenvalues below
  /// sturm_shift (negative pivots of the L D L' factorisation of K - sturm_shift M); -1 when
  /// not made (check off, Lanczos not converged, the factorisation met a zero pivot, or the
  /// factor's flops exceed 100 nnz(L): a large 3D model, where the simplicial L D L' of the
  /// count would cost more than the deflation pass it saves, and that pass checks alone).
  /// Equal to the number of modes: no mode below the highest one returned was missed, and no
  /// deflation pass ran (deflation_passes = 0); otherwise the deflation passes ran.
  int sturm_count = -1;
  double sturm_shift = 0.0;  ///< s = lambda_k + kSturmGap (lambda_k - shift), rad^2/s^2
  bool dense = false;        ///< which path was used
};

/// Computes the `modes` lowest eigenpairs. K and M are n x n symmetric (full storage, or upper
/// triangle only: only the upper triangles are read). Never throws for numerical failure or
/// invalid input: returns a status other than ok with a message (sizes, modes, non-finite entries;
/// K - sigma M not positive definite, with the failed column; Lanczos not converged; fewer finite
/// eigenvalues than modes because M has too few massive directions). Massless directions have
/// infinite eigenvalues (nu = 0) and are never among the returned modes.
EigenResult solve_generalized_eigs(const SparseMat& K, const SparseMat& M,
                                   const EigenOptions& options);

class CholmodFactor;
/// Same, reusing `factor` (Kind::llt) across calls: its symbolic analysis is kept while the
/// stored pattern of K - sigma M (the union of K's and M's stored patterns, explicit zeros
/// included) is unchanged, so a new pose of the same structure costs one numeric
/// factorisation plus the Lanczos solves. The dense path does not touch `factor`.
EigenResult solve_generalized_eigs(const SparseMat& K, const SparseMat& M,
                                   const EigenOptions& options, CholmodFactor& factor);

/// Same, with `factor` (Kind::llt) already holding the factorisation of K - options.shift M
/// (the System's factor of K for shift 0): no factorisation is made and `factor`'s analysis is
/// not touched. `solve_error` is the caller's a-posteriori estimate of the relative error of
/// solves with it (above the limit the result is ill_conditioned, as when this solver makes
/// the estimate). The dense path ignores `factor`.
EigenResult solve_generalized_eigs_prefactored(const SparseMat& K, const SparseMat& M,
                                               const EigenOptions& options, CholmodFactor& factor,
                                               double solve_error);

}  // namespace pkmfe
