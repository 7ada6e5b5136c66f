#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <pkmfe/solver/cartesian_stiffness.hpp>
#include <pkmfe/solver/detail/stiffness_check.hpp>

namespace pkmfe {

CartesianStiffnessResult cartesian_stiffness(System& system, const DofOwner& target) {
  CartesianStiffnessResult res;
  res.target = target;
  const detail::StiffnessCheck check = detail::check_stiffness(system);
  if (check.status != Status::ok) {
    res.status = check.status;
    res.message = check.status == Status::ill_conditioned
                      ? "the Cartesian stiffness at " + system.model().owner_name(target) +
                            " is not reliable: " + check.message
                      : check.message;
    return res;
  }
  const int base = system.dof(target, 0);
  MatX F = MatX::Zero(system.full_dofs(), 6);
  for (int d = 0; d < 6; ++d) F(base + d, d) = 1.0;
  const MatX X = system.static_response(F);
  Mat6 C = X.middleRows<6>(base);
  C = 0.5 * (C + C.transpose()).eval();
  res.C = C;
  if (!C.allFinite()) {
    res.status = Status::non_finite;
    res.message = "the compliance at " + system.model().owner_name(target) + " is not finite";
    return res;
  }
  Eigen::SelfAdjointEigenSolver<Mat6> es(C);
  const double emax = es.eigenvalues().maxCoeff();
  if (!(emax > 0.0) || es.eigenvalues().minCoeff() <= 1e-12 * emax) {
    res.status = Status::invalid_input;
    res.message = "the compliance at " + system.model().owner_name(target) +
                  " is singular: some of its directions are restrained or rigidly constrained";
    return res;
  }
  res.K = C.inverse();
  res.K = 0.5 * (res.K + res.K.transpose()).eval();
  if (!res.K.allFinite()) {
    res.status = Status::non_finite;
    res.message =
        "the Cartesian stiffness at " + system.model().owner_name(target) + " is not finite";
    return res;
  }
  res.status = Status::ok;
  return res;
}

}  // namespace pkmfe
