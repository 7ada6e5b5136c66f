#pragma once
/// \file sundials_callbacks.hpp
/// What SUNDIALS calls back (private): the residual (IDA) and right-hand side (CVODE) of
/// M z'' + C z' + K z = f(t) with y = [z; v], the error handler, and the matrix-embedded
/// SUNLinearSolver that solves the Newton systems on a CHOLMOD factor (see transient.hpp).
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

#include <pkmfe/elements/types.hpp>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <string>

namespace pkmfe {
namespace detail {

/// User data of the integrators and of the matrix-embedded linear solver.
struct Integration {
  enum class Which { ida, cvode } which = Which::ida;
  LinearDynamics* ld = nullptr;
  SegmentLoad* load = nullptr;
  void* mem = nullptr;   ///< the IDA or CVODE memory (for cj / gamma)
  int n = 0;             ///< reduced unknowns; y has 2 n entries
  VecX f, cv, tmp;       ///< work vectors of size n
  double c_fact = -1.0;  ///< cj (IDA) or gamma (CVODE) of ld's current factorisation
  long factor_failures = 0;
  double refactor = 0.3;   ///< TransientOptions::refactor_ratio
  std::string last_error;  ///< the integrator's own message of its last error

  /// Ensures a factorisation close enough to coefficient c; returns the ratio c / c_fact. The
  /// factorisation is ld's: kept while ld is (the same matrices), redone for a new one.
  bool prepare(double c, double& ratio);
};

/// IDA residual F(t, y, y') = [z' - v;  M v' + C v + K z - f(t)]; data is an Integration.
int ida_residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* data);

/// CVODE right-hand side y' = [v; M^-1 (f(t) - C v - K z)]; data is an Integration.
int cvode_rhs(realtype t, N_Vector yy, N_Vector ydot, void* data);

/// SUNDIALS' messages: warnings are dropped, errors kept in Integration::last_error.
void error_handler(int code, const char* module, const char* function, char* msg, void* data);

/// A matrix-embedded linear solver whose content is `I` (not owned).
SUNLinearSolver make_linear_solver(SUNContext ctx, Integration* I);

}  // namespace detail
}  // namespace pkmfe
