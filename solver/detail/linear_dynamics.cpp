/// \file linear_dynamics.cpp
/// Frozen-configuration K, M, C and their factorisations (see linear_dynamics.hpp).
#include <algorithm>
#include <cmath>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/system.hpp>

namespace pkmfe {
namespace detail {

LinearDynamics::LinearDynamics(const SparseMat& K, const SparseMat& M, const Damping& d,
                               const MatX& modes, const VecX& omega)
    : K_(K), M_(M), damping_(d), uk_(K.rows()), um_(K.rows()) {
  if (d.kind == Damping::Kind::modal) {
    U_ = M * modes;
    dc_.resize(omega.size());
    for (int i = 0; i < omega.size(); ++i) dc_(i) = 2.0 * d.zeta(omega(i)) * omega(i);
  }
  // The union pattern of K and M (explicit zeros kept), K's and M's values on it.
  KM_pattern_ = K + 0.0 * M;
  const SparseMat m_on_union = M + 0.0 * K;
  const Eigen::Index nnz = KM_pattern_.nonZeros();
  const bool same =
      KM_pattern_.isCompressed() && m_on_union.isCompressed() && m_on_union.nonZeros() == nnz &&
      KM_pattern_.cols() == m_on_union.cols() &&
      std::equal(KM_pattern_.outerIndexPtr(), KM_pattern_.outerIndexPtr() + KM_pattern_.cols() + 1,
                 m_on_union.outerIndexPtr()) &&
      std::equal(KM_pattern_.innerIndexPtr(), KM_pattern_.innerIndexPtr() + nnz,
                 m_on_union.innerIndexPtr());
  if (same) m_values_.assign(m_on_union.valuePtr(), m_on_union.valuePtr() + nnz);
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

void LinearDynamics::fused(const VecX& uk, const VecX& um, const Eigen::Ref<const VecX>* v,
                           Eigen::Ref<VecX> out) const {
  if (m_values_.empty()) {
    out.noalias() = K_ * uk;
    out.noalias() += M_ * um;
  } else {
    // Column j of K and M scattered with the weights uk(j), um(j): one pass over the pattern.
    out.setZero();
    const int* outer = KM_pattern_.outerIndexPtr();
    const int* inner = KM_pattern_.innerIndexPtr();
    const double* kv = KM_pattern_.valuePtr();
    const double* mv = m_values_.data();
    double* o = out.data();
    const Eigen::Index n = KM_pattern_.cols();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double a = uk(j), b = um(j);
      for (int p = outer[j]; p < outer[j + 1]; ++p) o[inner[p]] += kv[p] * a + mv[p] * b;
    }
  }
  if (v != nullptr && damping_.kind == Damping::Kind::modal && U_.cols() > 0)
    out.noalias() += U_ * (dc_.asDiagonal() * (U_.transpose() * *v));
}

void LinearDynamics::apply_dynamic(const Eigen::Ref<const VecX>& z, const Eigen::Ref<const VecX>& v,
                                   const Eigen::Ref<const VecX>& a, Eigen::Ref<VecX> out) const {
  const bool rayleigh = damping_.kind == Damping::Kind::rayleigh;
  if (rayleigh) {
    uk_ = z + damping_.beta * v;
    um_ = a + damping_.alpha * v;
  } else {
    uk_ = z;
    um_ = a;
  }
  fused(uk_, um_, &v, out);
}

void LinearDynamics::apply_static(const Eigen::Ref<const VecX>& z, const Eigen::Ref<const VecX>& v,
                                  Eigen::Ref<VecX> out) const {
  const bool rayleigh = damping_.kind == Damping::Kind::rayleigh;
  if (rayleigh) {
    uk_ = z + damping_.beta * v;
    um_ = damping_.alpha * v;
  } else {
    uk_ = z;
    um_.setZero();
  }
  fused(uk_, um_, &v, out);
}

void LinearDynamics::apply_damped_mass(const Eigen::Ref<const VecX>& v, double c,
                                       Eigen::Ref<VecX> out) const {
  const bool rayleigh = damping_.kind == Damping::Kind::rayleigh;
  uk_ = (rayleigh ? damping_.beta : 0.0) * v;
  um_ = ((rayleigh ? damping_.alpha : 0.0) + c) * v;
  fused(uk_, um_, &v, out);
}

bool LinearDynamics::factor(double a, double b, double e) {
  double ak = a, bm = b;
  if (damping_.kind == Damping::Kind::rayleigh) {
    ak += e * damping_.beta;
    bm += e * damping_.alpha;
  }
  A_ = ak * K_ + bm * M_;
  ++setups_;
  factored_ = false;
  if (!Af_.compute(A_)) return false;
  factored_ = true;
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
