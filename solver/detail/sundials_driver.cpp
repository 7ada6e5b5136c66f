/// \file sundials_driver.cpp
/// IDA and CVODE (SUNDIALS 6.4) set up on the callbacks of sundials_callbacks.hpp, run segment
/// by segment through the output times (see sundials_driver.hpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <pkmfe/solver/detail/fast_nvector.hpp>
#include <pkmfe/solver/detail/sundials_callbacks.hpp>
#include <pkmfe/solver/detail/sundials_driver.hpp>
#include <pkmfe/solver/detail/sundials_handles.hpp>
#include <sstream>
#include <string>

namespace pkmfe {
namespace detail {

namespace {

std::string flag_message(const char* who, int flag, double t) {
  std::ostringstream s;
  s << "transient: " << who << " failed at t = " << t << " s (flag " << flag << ")";
  if (flag == -1) s << ": too many internal steps between outputs (raise max_steps)";
  if (flag == -2 || flag == -3) s << ": tolerances too tight or the system is ill-conditioned";
  if (flag == -4 || flag == -5) s << ": Newton iterations did not converge";
  if (flag == -6 || flag == -7 || flag == -8)
    s << ": the linear solver failed (K + c M not positive definite?)";
  return s.str();
}

}  // namespace

struct SundialsDriver::Impl {
  TransientMethod method;
  int n;
  const TransientOptions& o;
  SunContext sc;
  Integration I;
  NVec y, yp, id;
  LinSol ls;
  std::unique_ptr<IdaMem> ida;
  std::unique_ptr<CvodeMem> cv;
  long base_nst = 0, base_nre = 0, base_netf = 0, base_nncf = 0;
  VecX f;  ///< the load (reduced) at the current output time, for the recorder

  Impl(TransientMethod m, int n_, const TransientOptions& o_)
      : method(m), n(n_), o(o_), y(2 * n_, sc.ctx), yp(2 * n_, sc.ctx), id(2 * n_, sc.ctx) {
    I.which = m == TransientMethod::ida ? Integration::Which::ida : Integration::Which::cvode;
    I.n = n;
    I.f = VecX::Zero(n);
    I.cv = VecX::Zero(n);
    I.tmp = VecX::Zero(n);
    I.refactor = o.refactor_ratio;
    // Compiled kernels for the vector operations (clones copy them): the same results, faster.
    for (N_Vector v : {y.v, yp.v, id.v}) use_fast_serial_ops(v);
    ls.S = make_linear_solver(sc.ctx, &I);
  }

  /// Adds what SUNDIALS counted since the last call (its counters restart at every ReInit).
  void collect(TransientResult& res, bool reinit) {
    long nst = 0, nre = 0, netf = 0, nncf = 0;
    if (ida) {
      IDAGetNumSteps(ida->mem, &nst);
      IDAGetNumResEvals(ida->mem, &nre);
      IDAGetNumErrTestFails(ida->mem, &netf);
      IDAGetNumNonlinSolvConvFails(ida->mem, &nncf);
    } else if (cv) {
      CVodeGetNumSteps(cv->mem, &nst);
      CVodeGetNumRhsEvals(cv->mem, &nre);
      CVodeGetNumErrTestFails(cv->mem, &netf);
      CVodeGetNumNonlinSolvConvFails(cv->mem, &nncf);
    }
    res.stats.steps += nst - base_nst;
    res.stats.rhs_evals += nre - base_nre;
    res.stats.error_test_fails += netf - base_netf;
    res.stats.nonlinear_fails += nncf - base_nncf;
    base_nst = reinit ? 0 : nst;
    base_nre = reinit ? 0 : nre;
    base_netf = reinit ? 0 : netf;
    base_nncf = reinit ? 0 : nncf;
  }

  /// Integrates from the state (z, v) at bounds.front() through the output times, restarting
  /// at every bound. Returns false (result status and message set) on failure.
  bool run(LinearDynamics& ld, SegmentLoad& load, const std::vector<double>& bounds,
           const std::vector<double>& outs, VecX& z, VecX& v, Recorder& rec, TransientResult& res,
           bool record_start, bool carry_on);

 private:
  void set_state(double t, const VecX& z, const VecX& v);
  int init_ida(double a);
  int init_cvode(double a);
  int restart(double a, double b, const VecX& z, const VecX& v, TransientResult& res);
  bool integrate_segment(double a, double b, double eps, const std::vector<double>& outs,
                         std::size_t& next_out, VecX& z, VecX& v, Recorder& rec,
                         TransientResult& res);
  bool advance(double tout, double eps, double& tret, VecX& z, VecX& v, TransientResult& res);
};

/// y = [z; v] and y' = [v; M^-1 (f - C v - K z)] at time t (consistent initial values).
void SundialsDriver::Impl::set_state(double t, const VecX& z, const VecX& v) {
  LinearDynamics& ld = *I.ld;
  y.map().head(n) = z;
  y.map().tail(n) = v;
  I.load->f(t, f);
  ld.apply_static(z, v, I.cv);
  const VecX rhs = f - I.cv;
  yp.map().head(n) = v;
  yp.map().tail(n) = ld.solve_M(rhs);
}

/// Creates and configures IDA at time a from y, y'; returns its first non-zero flag.
int SundialsDriver::Impl::init_ida(double a) {
  ida = std::make_unique<IdaMem>(sc.ctx);
  int flag = IDAInit(ida->mem, ida_residual, a, y.v, yp.v);
  if (flag == 0) flag = IDASetUserData(ida->mem, &I);
  if (flag == 0) flag = IDASetErrHandlerFn(ida->mem, error_handler, &I);
  if (flag == 0) flag = IDASStolerances(ida->mem, o.rtol, o.atol);
  if (flag == 0) flag = IDASetLinearSolver(ida->mem, ls.S, nullptr);
  if (flag == 0) flag = IDASetMaxNumSteps(ida->mem, o.max_steps);
  if (flag == 0 && o.max_step > 0) flag = IDASetMaxStep(ida->mem, o.max_step);
  if (flag == 0 && !o.control_velocities) {
    // The velocities are excluded from the error test (IDA's "algebraic" suppression).
    N_VConst(1.0, id.v);
    for (int i = n; i < 2 * n; ++i) NV_Ith_S(id.v, i) = 0.0;
    flag = IDASetId(ida->mem, id.v);
    if (flag == 0) flag = IDASetSuppressAlg(ida->mem, SUNTRUE);
  }
  I.mem = ida->mem;
  return flag;
}

/// Creates and configures CVODE at time a from y; returns its first non-zero flag.
int SundialsDriver::Impl::init_cvode(double a) {
  cv = std::make_unique<CvodeMem>(sc.ctx);
  int flag = CVodeInit(cv->mem, cvode_rhs, a, y.v);
  if (flag == 0) flag = CVodeSetUserData(cv->mem, &I);
  if (flag == 0) flag = CVodeSetErrHandlerFn(cv->mem, error_handler, &I);
  if (o.control_velocities) {
    if (flag == 0) flag = CVodeSStolerances(cv->mem, o.rtol, o.atol);
  } else {
    // Velocities out of the error test: an absolute tolerance so large their weight is 0.
    N_VConst(o.atol, id.v);
    for (int i = n; i < 2 * n; ++i) NV_Ith_S(id.v, i) = 1e300;
    if (flag == 0) flag = CVodeSVtolerances(cv->mem, o.rtol, id.v);
  }
  if (flag == 0) flag = CVodeSetLinearSolver(cv->mem, ls.S, nullptr);
  if (flag == 0) flag = CVodeSetMaxNumSteps(cv->mem, o.max_steps);
  if (flag == 0 && o.max_step > 0) flag = CVodeSetMaxStep(cv->mem, o.max_step);
  if (flag == 0) flag = CVodeSetStabLimDet(cv->mem, SUNTRUE);
  I.mem = cv->mem;
  return flag;
}

/// (Re)starts the integrator at order 1 from the state (z, v) at a, to stop at b.
int SundialsDriver::Impl::restart(double a, double b, const VecX& z, const VecX& v,
                                  TransientResult& res) {
  set_state(a, z, v);
  int flag = 0;
  if (I.which == Integration::Which::ida) {
    if (!ida) {
      flag = init_ida(a);
    } else {
      collect(res, true);
      flag = IDAReInit(ida->mem, a, y.v, yp.v);
    }
    if (flag == 0) flag = IDASetStopTime(ida->mem, b);
  } else {
    if (!cv) {
      flag = init_cvode(a);
    } else {
      collect(res, true);
      flag = CVodeReInit(cv->mem, a, y.v);
    }
    if (flag == 0) flag = CVodeSetStopTime(cv->mem, b);
  }
  return flag;
}

/// Advances from tret to tout (nothing if within eps), then (z, v) = y(tout).
bool SundialsDriver::Impl::advance(double tout, double eps, double& tret, VecX& z, VecX& v,
                                   TransientResult& res) {
  if (tout - tret <= eps) return true;
  int flag = 0;
  if (I.which == Integration::Which::ida)
    flag = IDASolve(ida->mem, tout, &tret, y.v, yp.v, IDA_NORMAL);
  else
    flag = CVode(cv->mem, tout, y.v, &tret, CV_NORMAL);
  if (flag < 0) {
    res.status = Status::not_converged;
    res.message = flag_message(to_string(method), flag, tret);
    if (!I.last_error.empty()) res.message += " [" + I.last_error + "]";
    if (I.factor_failures > 0)
      res.message += "; the Newton matrix K + c C + c^2 M could not be factorised";
    return false;
  }
  tret = tout;
  z = y.map().head(n);
  v = y.map().tail(n);
  return true;
}

/// Integrates over (a, b], recording the output times in it from outs[next_out] on.
bool SundialsDriver::Impl::integrate_segment(double a, double b, double eps,
                                             const std::vector<double>& outs, std::size_t& next_out,
                                             VecX& z, VecX& v, Recorder& rec,
                                             TransientResult& res) {
  double tret = a;
  while (next_out < outs.size() && outs[next_out] <= b + eps) {
    const double tout = std::min(outs[next_out], b);
    if (!advance(tout, eps, tret, z, v, res)) return false;
    I.load->f(tout, f);
    rec.record(outs[next_out], z, v, f);
    ++next_out;
  }
  return advance(b, eps, tret, z, v, res);
}

bool SundialsDriver::Impl::run(LinearDynamics& ld, SegmentLoad& load,
                               const std::vector<double>& bounds, const std::vector<double>& outs,
                               VecX& z, VecX& v, Recorder& rec, TransientResult& res,
                               bool record_start, bool carry_on) {
  I.ld = &ld;
  I.load = &load;
  // A new ld (new matrices) is unfactorised; the same one keeps its Newton matrix.
  f = VecX::Zero(n);
  const bool keep_history = carry_on && (ida || cv);

  std::size_t next_out = 0;
  while (next_out < outs.size() && outs[next_out] < bounds.front() - 1e-15) ++next_out;
  for (std::size_t s = 0; s + 1 < bounds.size(); ++s) {
    const double a = bounds[s], b = bounds[s + 1];
    load.set_segment(a, b);
    int flag = 0;
    if (s == 0 && keep_history) {
      // Continue with the integrator's history: the state at a is the one it stopped at.
      load.f(a, f);
      flag = I.which == Integration::Which::ida ? IDASetStopTime(ida->mem, b)
                                                : CVodeSetStopTime(cv->mem, b);
    } else {
      flag = restart(a, b, z, v, res);
    }
    if (flag != 0) {
      res.status = Status::failed;
      res.message = flag_message(to_string(method), flag, a);
      return false;
    }
    // Output times in (a, b], and a itself at the very start.
    const double eps = 1e-12 * std::max(1.0, std::abs(b));
    if (s == 0 && record_start)
      while (next_out < outs.size() && outs[next_out] <= a + eps) {
        rec.record(outs[next_out], z, v, f);
        ++next_out;
      }
    while (next_out < outs.size() && outs[next_out] <= a + eps) ++next_out;
    if (!integrate_segment(a, b, eps, outs, next_out, z, v, rec, res)) return false;
  }
  collect(res, false);
  return true;
}

SundialsDriver::SundialsDriver(TransientMethod method, int n, const TransientOptions& o)
    : impl_(std::make_unique<Impl>(method, n, o)) {}
SundialsDriver::~SundialsDriver() = default;

bool SundialsDriver::run(LinearDynamics& ld, SegmentLoad& load, const std::vector<double>& bounds,
                         const std::vector<double>& outs, VecX& z, VecX& v, Recorder& rec,
                         TransientResult& res, bool record_start, bool carry_on) {
  return impl_->run(ld, load, bounds, outs, z, v, rec, res, record_start, carry_on);
}

bool integrate_sundials(TransientMethod method, LinearDynamics& ld, SegmentLoad& load,
                        const std::vector<double>& bounds, const std::vector<double>& outs, VecX& z,
                        VecX& v, const TransientOptions& o, Recorder& rec, TransientResult& res,
                        bool record_start) {
  SundialsDriver d(method, load.n(), o);
  return d.run(ld, load, bounds, outs, z, v, rec, res, record_start, false);
}

}  // namespace detail
}  // namespace pkmfe
