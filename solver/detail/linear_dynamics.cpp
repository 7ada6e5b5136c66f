/// \file linear_dynamics.cpp
/// Frozen-configuration K, M, C and their factorisations (see linear_dynamics.hpp).
#include <cmath>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/system.hpp>

namespace pkmfe {
namespace detail {

LinearDynamics::LinearDynamics(const SparseMat& K, const SparseMat& M, const Damping& d,
                               const MatX& modes, const VecX& omega)
    : K_(K), M_(M), damping_(d) {
  if (d.kind == Damping::Kind::modal) {
    U_ = M * modes;
    dc_.resize(omega.size());
    for (int i = 0; i < omega.size(); ++i) dc_(i) = 2.0 * d.zeta(omega(i)) * omega(i);
  }
}

bool LinearDynamics::factor_mass(std::string& message, const System& system) {
  if (!Mf_.compute(M_)) {
    const int j = Mf_.failed_dof();
    std::string who = "unknown " + std::to_string(j);
    if (j >= 0) {
      // The reduced unknown's largest entry in T names it.
      const SparseMat& T = system.T();
      int best = -1;
      double bv = 0.0;
      for (SparseMat::InnerIterator it(T, j); it; ++it)
        if (std::abs(it.value()) > bv) {
          bv = std::abs(it.value());
          best = static_cast<int>(it.row());
        }
      if (best >= 0) who = system.describe(best);
    }
    message = "transient: the reduced mass matrix is not positive definite (" + who +
              " carries no mass); use mass: consistent or lumped (lumped_translational leaves "
              "rotations massless), or add mass to that unknown";
    return false;
  }
  return true;
}

void LinearDynamics::apply_C(const Eigen::Ref<const VecX>& v, Eigen::Ref<VecX> out) const {
  switch (damping_.kind) {
    case Damping::Kind::none:
      out.setZero();
      break;
    case Damping::Kind::rayleigh:
      out.noalias() = damping_.alpha * (M_ * v);
      out.noalias() += damping_.beta * (K_ * v);
      break;
    case Damping::Kind::modal:
      out.noalias() = U_ * (dc_.asDiagonal() * (U_.transpose() * v));
      break;
  }
}

bool LinearDynamics::factor(double a, double b, double e) {
  double ak = a, bm = b;
  if (damping_.kind == Damping::Kind::rayleigh) {
    ak += e * damping_.beta;
    bm += e * damping_.alpha;
  }
  A_ = ak * K_ + bm * M_;
  ++setups_;
  if (!Af_.compute(A_)) return false;
  e_ = e;
  if (damping_.kind == Damping::Kind::modal && U_.cols() > 0) {
    W_ = Af_.solve(MatX(U_));
    const int k = static_cast<int>(U_.cols());
    MatX S = MatX::Identity(k, k);
    S.noalias() += (e * dc_).asDiagonal() * (U_.transpose() * W_);
    S_lu_.compute(S);
  }
  return true;
}

VecX LinearDynamics::solve_A(const VecX& r) {
  ++solves_;
  VecX y = Af_.solve(r);
  if (damping_.kind == Damping::Kind::modal && U_.cols() > 0) {
    const VecX s = S_lu_.solve(((e_ * dc_).asDiagonal() * (U_.transpose() * y)).eval());
    y.noalias() -= W_ * s;
  }
  return y;
}

}  // namespace detail
}  // namespace pkmfe
