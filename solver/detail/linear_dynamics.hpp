#pragma once
/// \file linear_dynamics.hpp
/// K, M and C of a System at a frozen configuration with the CHOLMOD factorisations the
/// implicit integrators need (private).
#include <Eigen/Dense>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <vector>

namespace pkmfe {

class System;

namespace detail {

/// K, M, C (n x n over the reduced unknowns z) at a frozen configuration and the factorisations
/// the integrators need: M (consistent initial accelerations, CVODE's right-hand side) and
/// A = a K + b M + e C. Modal damping C = U diag(2 zeta_i w_i) U', U = M Phi, is low-rank and
/// solved with the Woodbury identity on the sparse factor of a K + b M. K and M are referenced
/// (and their values copied once onto a union pattern for the fused products): they must
/// outlive this object and keep their values while it is used (a System refill needs a new
/// LinearDynamics). The factorisation of A stays valid for the object's lifetime, so an
/// integrator that keeps the object across calls keeps its Newton matrix.
class LinearDynamics {
 public:
  /// `modes` (n x k, mass-normalised) and `omega` (k, rad/s) are used by modal damping only.
  LinearDynamics(const SparseMat& K, const SparseMat& M, const Damping& d, const MatX& modes,
                 const VecX& omega);

  /// Factorises M; false (the matrix is not positive definite) with a message naming the
  /// first massless unknown of `system`.
  bool factor_mass(std::string& message, const System& system);

  /// out = C v.
  void apply_C(const Eigen::Ref<const VecX>& v, Eigen::Ref<VecX> out) const;

  /// out = K z + C v + M a (the internal, damping and inertia forces of the residual), in one
  /// pass over the union pattern of K and M (Rayleigh C = alpha M + beta K folded in:
  /// K (z + beta v) + M (a + alpha v)); no allocation. All vectors of size n.
  void apply_dynamic(const Eigen::Ref<const VecX>& z, const Eigen::Ref<const VecX>& v,
                     const Eigen::Ref<const VecX>& a, Eigen::Ref<VecX> out) const;
  /// out = K z + C v (CVODE's right-hand side without the load), in one pass likewise.
  void apply_static(const Eigen::Ref<const VecX>& z, const Eigen::Ref<const VecX>& v,
                    Eigen::Ref<VecX> out) const;
  /// out = (C + c M) v (IDA's Newton right-hand side), in one pass likewise.
  void apply_damped_mass(const Eigen::Ref<const VecX>& v, double c, Eigen::Ref<VecX> out) const;

  /// Factorises A = a K + b M + e C; false if it is not positive definite.
  bool factor(double a, double b, double e);
  /// Whether the last factor() succeeded (false before the first one).
  bool factored() const { return factored_; }

  /// A^-1 r with the last factor().
  VecX solve_A(const VecX& r);
  /// M^-1 r with factor_mass().
  VecX solve_M(const VecX& r) const { return Mf_.solve(r); }

  const SparseMat& K() const { return K_; }
  const SparseMat& M() const { return M_; }
  long setups() const { return setups_; }  ///< factor() calls (numeric factorisations)
  long solves() const { return solves_; }  ///< solve_A() calls

 private:
  /// out = K uk + M um over the union pattern (one pass), plus the modal damping term U dc U' v
  /// when `v` is given.
  void fused(const VecX& uk, const VecX& um, const Eigen::Ref<const VecX>* v,
             Eigen::Ref<VecX> out) const;

  const SparseMat& K_;
  const SparseMat& M_;
  Damping damping_;
  SparseMat KM_pattern_;          ///< union pattern of K and M (values: K's)
  std::vector<double> m_values_;  ///< M's values on that pattern (empty: no union)
  mutable VecX uk_, um_;          ///< work vectors of the fused products
  bool factored_ = false;
  MatX U_;
  VecX dc_;
  SparseMat A_;
  CholmodFactor Mf_{CholmodFactor::Kind::llt}, Af_{CholmodFactor::Kind::llt};
  MatX W_;
  Eigen::PartialPivLU<MatX> S_lu_;
  double e_ = 0.0;
  long setups_ = 0, solves_ = 0;
};

}  // namespace detail
}  // namespace pkmfe
