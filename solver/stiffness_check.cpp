#include <cmath>
#include <cstdio>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/detail/solve_accuracy.hpp>
#include <pkmfe/solver/detail/stiffness_check.hpp>
#include <pkmfe/solver/mobility.hpp>

namespace pkmfe {
namespace detail {

namespace {

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// Largest / smallest positive diagonal entry of K (1 without a positive entry).
double diagonal_ratio(const SparseMat& K) {
  double lo = 0.0, hi = 0.0;
  for (Eigen::Index j = 0; j < K.outerSize(); ++j) {
    const double d = K.coeff(j, j);
    if (!(d > 0.0)) continue;
    lo = lo == 0.0 ? d : std::min(lo, d);
    hi = std::max(hi, d);
  }
  return lo > 0.0 ? hi / lo : 1.0;
}

std::string likely_cause(const System& system) {
  return system.conditioning_hint().empty() ? std::string()
                                            : "; likely cause: " + system.conditioning_hint();
}

/// The failed factorisation of a K without zero modes: ill_conditioned when K's diagonal spans
/// more than double precision resolves, else not_positive_definite; both name the unknown.
StiffnessCheck not_positive_definite(const System& system, const CholmodFactor& F) {
  const std::string what = system.describe_reduced(F.failed_dof());
  const std::string where =
      "reduced column " + std::to_string(F.failed_column()) + (what.empty() ? "" : ", " + what);
  const double ratio = diagonal_ratio(system.K());
  if (ratio > 1e13)
    return {Status::ill_conditioned,
            "the stiffness matrix is ill-conditioned: its diagonal spans a ratio of " +
                fmt_g(ratio) +
                ", beyond double precision, and its Cholesky factorisation failed at " + where +
                likely_cause(system)};
  return {Status::not_positive_definite,
          "the stiffness matrix is not positive definite (failed at " + where + ")"};
}

}  // namespace

StiffnessCheck check_stiffness(System& system) {
  if (system.reduced_dofs() == 0)
    return {Status::invalid_input, "the model has no free unknowns (everything is fixed)"};
  CholmodFactor& F = system.stiffness_factor();
  const bool suspicious = !F.ok() || F.rcond() < 1e-13;
  if (suspicious) {
    const MobilityResult mob = analyse_mobility(system);
    if (mob.mobility > 0) return {Status::mechanism, "the model is a mechanism: " + mob.summary()};
    if (!F.ok()) return not_positive_definite(system, F);
  }
  const double err = system.stiffness_solve_error();
  if (!(err <= kSolveErrorLimit))
    return {Status::ill_conditioned,
            "the stiffness matrix is ill-conditioned: the estimated relative error of its "
            "solves is " +
                fmt_g(err) + " (limit " + fmt_g(kSolveErrorLimit) + ")" + likely_cause(system)};
  return {};
}

}  // namespace detail
}  // namespace pkmfe
