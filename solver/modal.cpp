#include <algorithm>
#include <cmath>
#include <pkmfe/solver/modal.hpp>

namespace pkmfe {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// K's factor serves the modes only while its solves keep about ten digits (the probe of
/// System::stiffness_solve_error). Above that, K is nearly singular (a very soft mode) and
/// K - sigma M with the given sigma < 0 is the better conditioned matrix: measured on
/// examples/optimize_h4.yaml (probe 5.9e-9, f1 = 0.287 Hz against 128 Hz), f1 from K's factor
/// was 1.2e-8 off the shift -1 result and 9e-9 off the dense solve's, where the normal examples
/// (probe 1e-12 to 3e-14) agree to 1e-11.
constexpr double kReuseSolveErrorLimit = 1e-10;
}  // namespace

ModalResult solve_modal(System& system, const EigenOptions& options) {
  ModalResult res;
  const int n = system.reduced_dofs();
  if (options.modes < 1 || options.modes > n) {
    res.status = Status::invalid_input;
    res.message = "modal: modes must be between 1 and " + std::to_string(n) +
                  " (the number of independent unknowns), got " + std::to_string(options.modes);
    return res;
  }
  // K positive definite with accurate solves: shift 0 on K's own factor (made once per refill;
  // a sweep's Cartesian stiffness or the statics made it already). stiffness_solve_error() is
  // +inf when K cannot be factorised.
  EigenResult er;
  if (options.reuse_stiffness_factor && system.stiffness_solve_error() <= kReuseSolveErrorLimit) {
    EigenOptions at_zero = options;
    at_zero.shift = 0.0;
    er = solve_generalized_eigs_prefactored(
        system.K(), system.M(), at_zero, system.stiffness_factor(), system.stiffness_solve_error());
  } else {
    er = solve_generalized_eigs(system.K(), system.M(), options, system.shifted_factor());
  }
  res.dense = er.dense;
  res.operator_solves = er.operator_solves;
  if (!er.ok()) {
    res.status = er.status;
    res.message = er.message;
    if (er.status == Status::ill_conditioned && !system.conditioning_hint().empty())
      res.message += "; likely cause: " + system.conditioning_hint();
    return res;
  }
  res.eigenvalues = er.eigenvalues;
  res.residuals = er.residuals;
  res.frequencies_hz.resize(er.eigenvalues.size());
  for (int k = 0; k < er.eigenvalues.size(); ++k)
    res.frequencies_hz(k) = std::sqrt(std::max(0.0, er.eigenvalues(k))) / (2.0 * kPi);
  res.modes = system.T() * er.eigenvectors;
  if (!res.eigenvalues.allFinite() || !res.modes.allFinite()) {
    res.status = Status::non_finite;
    res.message = "the modes are not finite";
    return res;
  }
  res.status = Status::ok;
  return res;
}

}  // namespace pkmfe
