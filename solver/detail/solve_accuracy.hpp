#pragma once
/// \file solve_accuracy.hpp
/// A-posteriori accuracy of a factorisation's solves (private to solver/).
///
/// The probe: for a fixed deterministic pseudo-random w (entries in [-1, 1]), v = A \ w (a
/// vector dominated by A's lowest modes, like a displacement field), b = A v, x = A \ b with the
/// factor of A; err = ||x - v|| / ||v|| estimates the relative forward error of a solve with this
/// factor (up to about cond(A) eps for a backward-stable Cholesky). Two solves and one product
/// with A.
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>

namespace pkmfe::detail {

/// Largest estimated relative forward error of a solve that a result may carry (above it the
/// result is ill_conditioned): six of the sixteen digits of double precision kept.
constexpr double kSolveErrorLimit = 1e-6;

/// The fixed probe vector of size n (same for every call).
VecX probe_vector(int n);

/// One step of iterative refinement of a solve x = A \ b with the same factor: what it did.
struct Refinement {
  double residual_before = 0.0;  ///< ||b - A x0|| / ||b|| of the first solve x0
  double residual_after = 0.0;   ///< ||b - A x1|| / ||b|| after x1 = x0 + A \ (b - A x0)
  double correction = 0.0;       ///< ||x1 - x0|| / ||x1||: the estimated error of x0
  /// ||A \ (b - A x1)|| / ||x1||: the estimated relative error of x1 (the next correction,
  /// not applied); +inf when not finite.
  double error_after = 0.0;
};

/// x = A \ b with `factor` (which must be ok() and factorise A, full symmetric storage), then
/// one step of iterative refinement: r = b - A x, x += A \ r, and the size of the next
/// correction as the estimated error of x (three solves, two products with A). The residuals
/// are +inf when not finite, 0 for b = 0.
Refinement refined_solve(const CholmodFactor& factor, const SparseMat& A, const VecX& b, VecX& x);

/// ||A \ (A v) - v|| / ||v|| with `factor` (which must be ok() and factorise A). `A` is read as
/// stored when `upper_only` is false (full symmetric storage), else as the upper triangle of a
/// symmetric matrix. Returns +inf when the solve is not finite.
double probe_solve_error(const CholmodFactor& factor, const SparseMat& A, bool upper_only);

}  // namespace pkmfe::detail
