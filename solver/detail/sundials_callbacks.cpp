/// \file sundials_callbacks.cpp
/// The residual, right-hand side, error handler and linear solver SUNDIALS calls back (see
/// sundials_callbacks.hpp).
#include <cvode/cvode.h>
#include <ida/ida.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/detail/sundials_callbacks.hpp>
#include <pkmfe/solver/detail/sundials_handles.hpp>

namespace pkmfe {
namespace detail {

bool Integration::prepare(double c, double& ratio) {
  ratio = c_fact > 0.0 ? c / c_fact : 0.0;
  const bool fresh = !ld->factored() || std::abs(ratio - 1.0) > refactor;
  if (fresh) {
    const bool ok = which == Which::ida ? ld->factor(1.0, c * c, c) : ld->factor(c * c, 1.0, c);
    if (!ok) {
      ++factor_failures;
      return false;
    }
    c_fact = c;
    ratio = 1.0;
  }
  return true;
}

int ida_residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* data) {
  auto& I = *static_cast<Integration*>(data);
  const int n = I.n;
  const auto y = map(yy);
  const auto d = map(yp);
  auto r = map(rr);
  r.head(n) = d.head(n) - y.tail(n);
  I.load->f(t, I.f);
  I.ld->apply_dynamic(y.head(n), y.tail(n), d.tail(n), r.tail(n));
  r.tail(n) -= I.f;
  return 0;
}

int cvode_rhs(realtype t, N_Vector yy, N_Vector ydot, void* data) {
  auto& I = *static_cast<Integration*>(data);
  const int n = I.n;
  const auto y = map(yy);
  auto d = map(ydot);
  d.head(n) = y.tail(n);
  I.load->f(t, I.f);
  I.ld->apply_static(y.head(n), y.tail(n), I.cv);
  I.tmp = I.f - I.cv;
  d.tail(n) = I.ld->solve_M(I.tmp);
  return 0;
}

/// SUNDIALS' messages: warnings (e.g. idaLsPerf's convergence statistics) are not printed
/// (the counts are in TransientStats); errors are kept for the result's message.
void error_handler(int code, const char* module, const char* function, char* msg, void* data) {
  if (code > 0) return;  // warning
  auto& I = *static_cast<Integration*>(data);
  I.last_error = std::string(module ? module : "") + "/" + (function ? function : "") + ": " +
                 (msg ? msg : "");
}

namespace {

SUNLinearSolver_Type ls_type(SUNLinearSolver) { return SUNLINEARSOLVER_MATRIX_EMBEDDED; }
SUNLinearSolver_ID ls_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int ls_setup(SUNLinearSolver, SUNMatrix) { return 0; }
int ls_free(SUNLinearSolver S) {
  if (S) {
    S->content = nullptr;
    SUNLinSolFreeEmpty(S);
  }
  return 0;
}

/// Solves the Newton system by block elimination on the CHOLMOD factor (see transient.hpp),
/// refactorising when cj / gamma moved too far and scaling the correction like SUNDIALS' own
/// direct solvers do in between.
int ls_solve(SUNLinearSolver S, SUNMatrix, N_Vector xv, N_Vector bv, realtype) {
  auto& I = *static_cast<Integration*>(S->content);
  const int n = I.n;
  double c = 0.0;
  if (I.which == Integration::Which::ida)
    IDAGetCurrentCj(I.mem, &c);
  else
    CVodeGetCurrentGamma(I.mem, &c);
  double ratio = 1.0;
  if (!I.prepare(c, ratio)) return SUNLS_PACKAGE_FAIL_REC;
  const double cf = I.c_fact;
  const auto b = map(bv);
  auto x = map(xv);
  if (I.which == Integration::Which::ida) {
    // (K + cj C + cj^2 M) dz = b2 + (C + cj M) b1,  dv = cj dz - b1
    I.ld->apply_damped_mass(b.head(n), cf, I.cv);
    I.tmp = b.tail(n) + I.cv;
    const VecX dz = I.ld->solve_A(I.tmp);
    x.tail(n) = cf * dz - b.head(n);  // before x.head: x and b may be the same vector
    x.head(n) = dz;
  } else {
    // (M + g C + g^2 K) dv = M b2 - g K b1,  dz = b1 + g dv
    const VecX b1 = b.head(n);
    VecX rhs = I.ld->M() * b.tail(n);
    rhs.noalias() -= cf * (I.ld->K() * b1);
    const VecX dv = I.ld->solve_A(rhs);
    x.head(n) = b1 + cf * dv;
    x.tail(n) = dv;
  }
  if (ratio != 1.0) x *= 2.0 / (1.0 + ratio);
  return 0;
}

}  // namespace

SUNLinearSolver make_linear_solver(SUNContext ctx, Integration* I) {
  SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
  if (!S) throw NumericalError("SUNLinSolNewEmpty failed");
  S->content = I;
  S->ops->gettype = ls_type;
  S->ops->getid = ls_id;
  S->ops->setup = ls_setup;
  S->ops->solve = ls_solve;
  S->ops->free = ls_free;
  return S;
}

}  // namespace detail
}  // namespace pkmfe
