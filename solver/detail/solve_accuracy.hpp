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

/// ||A \ (A v) - v|| / ||v|| with `factor` (which must be ok() and factorise A). `A` is read as
/// stored when `upper_only` is false (full symmetric storage), else as the upper triangle of a
/// symmetric matrix. Returns +inf when the solve is not finite.
double probe_solve_error(const CholmodFactor& factor, const SparseMat& A, bool upper_only);

}  // namespace pkmfe::detail
