#include <cmath>
#include <cstdint>
#include <limits>
#include <pkmfe/solver/detail/solve_accuracy.hpp>

namespace pkmfe::detail {

VecX probe_vector(int n) {
  VecX v(n);
  std::uint64_t s = 0x9E3779B97F4A7C15ull;
  for (int i = 0; i < n; ++i) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;  // 64-bit LCG (Knuth MMIX)
    v(i) = static_cast<double>(s >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
  return v;
}

double probe_solve_error(const CholmodFactor& factor, const SparseMat& A, bool upper_only) {
  const auto times_A = [&](const VecX& v) {
    return upper_only ? VecX(A.selfadjointView<Eigen::Upper>() * v) : VecX(A * v);
  };
  // One inverse iteration from the pseudo-random vector weights the probe towards A's lowest
  // modes, where a solve's error concentrates and where displacement fields live: a raw random
  // vector underestimates the error of a smooth response by about sqrt(n).
  const VecX v = factor.solve(probe_vector(static_cast<int>(A.rows())));
  const VecX x = factor.solve(times_A(v));
  const double err = (x - v).norm() / v.norm();
  return std::isfinite(err) ? err : std::numeric_limits<double>::infinity();
}

namespace {

/// ||b - A x|| / ||b|| (0 for b = 0, +inf when not finite).
double relative_residual(const SparseMat& A, const VecX& b, const VecX& x) {
  const double nb = b.norm();
  if (nb == 0.0) return x.allFinite() ? 0.0 : std::numeric_limits<double>::infinity();
  const double r = (b - A * x).norm() / nb;
  return std::isfinite(r) ? r : std::numeric_limits<double>::infinity();
}

}  // namespace

Refinement refined_solve(const CholmodFactor& factor, const SparseMat& A, const VecX& b, VecX& x) {
  Refinement ref;
  x = factor.solve(b);
  const VecX r = b - A * x;
  ref.residual_before = relative_residual(A, b, x);
  const VecX dx = factor.solve(r);
  x += dx;
  ref.residual_after = relative_residual(A, b, x);
  const double nx = x.norm();
  ref.correction = nx > 0.0 ? dx.norm() / nx : 0.0;
  // The forward error of x: the residual cannot show it (rounding A x leaves about
  // cond(A) eps ||b|| however good x is), the next correction does.
  const double next = factor.solve(VecX(b - A * x)).norm();
  ref.error_after = nx > 0.0 ? next / nx : 0.0;
  if (!std::isfinite(ref.error_after)) ref.error_after = std::numeric_limits<double>::infinity();
  return ref;
}

}  // namespace pkmfe::detail
