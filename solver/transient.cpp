/// \file transient.cpp
/// Time integration of M z'' + C z' + K z = f(t): IDA and CVODE (SUNDIALS 6.4) with a
/// matrix-embedded SUNLinearSolver on CHOLMOD, and modal superposition with exact oscillator
/// steps. See transient.hpp for the formulation.
#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/detail/transient_detail.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <sstream>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

// ---- load histories --------------------------------------------------------------------------

LoadHistory LoadHistory::make_constant() {
  LoadHistory h;
  h.kind = Kind::constant;
  return h;
}
LoadHistory LoadHistory::make_step(double t0) {
  LoadHistory h;
  h.kind = Kind::step;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_ramp(double duration, double t0) {
  LoadHistory h;
  h.kind = Kind::ramp;
  h.duration = duration;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_harmonic(double frequency_hz, double phase, double t0) {
  LoadHistory h;
  h.kind = Kind::harmonic;
  h.frequency_hz = frequency_hz;
  h.phase = phase;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_impulse(double duration, double t0) {
  LoadHistory h;
  h.kind = Kind::impulse;
  h.duration = duration;
  h.t0 = t0;
  return h;
}
LoadHistory LoadHistory::make_table(std::vector<double> t, std::vector<double> g,
                                    std::string source) {
  LoadHistory h;
  h.kind = Kind::table;
  h.table_t = std::move(t);
  h.table_g = std::move(g);
  h.source = std::move(source);
  return h;
}

double LoadHistory::value(double t) const {
  switch (kind) {
    case Kind::constant:
      return 1.0;
    case Kind::step:
      return t >= t0 ? 1.0 : 0.0;
    case Kind::ramp:
      if (t < t0) return 0.0;
      if (t >= t0 + duration) return 1.0;
      return (t - t0) / duration;
    case Kind::harmonic:
      return t >= t0 ? std::sin(2.0 * kPi * frequency_hz * (t - t0) + phase) : 0.0;
    case Kind::impulse:
      return (t >= t0 && t < t0 + duration) ? 1.0 : 0.0;
    case Kind::table: {
      if (table_t.empty()) return 0.0;
      if (t <= table_t.front()) return table_g.front();
      if (t >= table_t.back()) return table_g.back();
      const auto it = std::upper_bound(table_t.begin(), table_t.end(), t);
      const std::size_t i = static_cast<std::size_t>(it - table_t.begin());
      const double s = (t - table_t[i - 1]) / (table_t[i] - table_t[i - 1]);
      return table_g[i - 1] + s * (table_g[i] - table_g[i - 1]);
    }
  }
  return 0.0;
}

void LoadHistory::validate(const std::string& where) const {
  auto bad = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (!std::isfinite(t0)) bad("t0 must be finite");
  switch (kind) {
    case Kind::constant:
    case Kind::step:
      break;
    case Kind::ramp:
      if (!(duration > 0.0) || !std::isfinite(duration))
        bad("ramp duration must be > 0 s, got " + fmt(duration));
      break;
    case Kind::impulse:
      if (!(duration > 0.0) || !std::isfinite(duration))
        bad("impulse duration must be > 0 s, got " + fmt(duration));
      break;
    case Kind::harmonic:
      if (!(frequency_hz > 0.0) || !std::isfinite(frequency_hz))
        bad("harmonic f_hz must be > 0, got " + fmt(frequency_hz));
      if (!std::isfinite(phase)) bad("harmonic phase must be finite");
      break;
    case Kind::table:
      if (table_t.empty()) bad("table has no rows");
      if (table_t.size() != table_g.size()) bad("table columns differ in length");
      for (std::size_t i = 0; i < table_t.size(); ++i) {
        if (!std::isfinite(table_t[i]) || !std::isfinite(table_g[i]))
          bad("table row " + std::to_string(i + 1) + " is not finite");
        if (i > 0 && !(table_t[i] > table_t[i - 1]))
          bad("table times must increase strictly (row " + std::to_string(i + 1) + ": " +
              fmt(table_t[i]) + " after " + fmt(table_t[i - 1]) + ")");
      }
      break;
  }
}

std::vector<double> LoadHistory::breakpoints(double t_begin, double t_end) const {
  std::vector<double> b;
  auto add = [&](double t) {
    if (t > t_begin && t < t_end) b.push_back(t);
  };
  switch (kind) {
    case Kind::constant:
      break;
    case Kind::step:
    case Kind::harmonic:
      add(t0);
      break;
    case Kind::ramp:
    case Kind::impulse:
      add(t0);
      add(t0 + duration);
      break;
    case Kind::table:
      for (double t : table_t) add(t);
      break;
  }
  return b;
}

std::string LoadHistory::describe() const {
  switch (kind) {
    case Kind::constant:
      return "constant";
    case Kind::step:
      return "step at " + fmt(t0) + " s";
    case Kind::ramp:
      return "ramp over " + fmt(duration) + " s from " + fmt(t0) + " s";
    case Kind::harmonic:
      return "harmonic " + fmt(frequency_hz) + " Hz, phase " + fmt(phase) + " rad";
    case Kind::impulse:
      return "pulse of " + fmt(duration) + " s at " + fmt(t0) + " s";
    case Kind::table:
      return "table " + source + " (" + std::to_string(table_t.size()) + " rows)";
  }
  return "";
}

double Damping::zeta(double omega) const {
  switch (kind) {
    case Kind::none:
      return 0.0;
    case Kind::rayleigh:
      return omega > 0.0 ? alpha / (2.0 * omega) + beta * omega / 2.0 : 0.0;
    case Kind::modal:
      return ratio;
  }
  return 0.0;
}

std::string Damping::describe() const {
  switch (kind) {
    case Kind::none:
      return "none";
    case Kind::rayleigh:
      return "rayleigh alpha " + fmt(alpha) + " 1/s, beta " + fmt(beta) + " s";
    case Kind::modal:
      return "modal ratio " + fmt(ratio);
  }
  return "";
}

const char* to_string(TransientMethod m) {
  switch (m) {
    case TransientMethod::ida:
      return "ida";
    case TransientMethod::cvode:
      return "cvode";
    case TransientMethod::modal:
      return "modal";
  }
  return "?";
}

namespace {

using detail::LinearDynamics;
using detail::Recorder;
using detail::SegmentLoad;
using Clock = std::chrono::steady_clock;

/// Segment boundaries: 0, every breakpoint, t_end (sorted, unique).
std::vector<double> segment_bounds(const std::vector<TransientLoad>& loads, double t_end) {
  std::vector<double> b{0.0, t_end};
  for (const auto& l : loads) {
    const auto p = l.history.breakpoints(0.0, t_end);
    b.insert(b.end(), p.begin(), p.end());
  }
  std::sort(b.begin(), b.end());
  std::vector<double> u;
  for (double t : b)
    if (u.empty() || t - u.back() > 1e-12 * std::max(1.0, t_end)) u.push_back(t);
  u.back() = t_end;
  return u;
}

// ---- SUNDIALS glue ---------------------------------------------------------------------------

struct SunContext {
  SUNContext ctx = nullptr;
  SunContext() {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw NumericalError("SUNContext_Create failed");
  }
  ~SunContext() { SUNContext_Free(&ctx); }
};

struct NVec {
  N_Vector v = nullptr;
  NVec(long n, SUNContext ctx) : v(N_VNew_Serial(n, ctx)) {
    if (!v) throw NumericalError("N_VNew_Serial failed");
  }
  ~NVec() { N_VDestroy(v); }
  Eigen::Map<VecX> map() { return Eigen::Map<VecX>(N_VGetArrayPointer(v), N_VGetLength(v)); }
};

Eigen::Map<VecX> map(N_Vector v) {
  return Eigen::Map<VecX>(N_VGetArrayPointer(v), N_VGetLength(v));
}

/// User data of the integrators and of the matrix-embedded linear solver.
struct Integration {
  enum class Which { ida, cvode } which = Which::ida;
  LinearDynamics* ld = nullptr;
  SegmentLoad* load = nullptr;
  void* mem = nullptr;
  int n = 0;
  VecX f, cv, tmp;
  double c_fact = -1.0;  ///< cj (IDA) or gamma (CVODE) of the current factorisation
  bool factor_ok = false;
  long factor_failures = 0;
  double refactor = 0.3;   ///< TransientOptions::refactor_ratio
  std::string last_error;  ///< the integrator's own message of its last error

  /// Ensures a factorisation close enough to coefficient c; returns the ratio c / c_fact.
  bool prepare(double c, double& ratio) {
    ratio = c_fact > 0.0 ? c / c_fact : 0.0;
    const bool fresh = !factor_ok || std::abs(ratio - 1.0) > refactor;
    if (fresh) {
      factor_ok = which == Which::ida ? ld->factor(1.0, c * c, c) : ld->factor(c * c, 1.0, c);
      if (!factor_ok) {
        ++factor_failures;
        return false;
      }
      c_fact = c;
      ratio = 1.0;
    }
    return true;
  }
};

int ida_residual(realtype t, N_Vector yy, N_Vector yp, N_Vector rr, void* data) {
  auto& I = *static_cast<Integration*>(data);
  const int n = I.n;
  const auto y = map(yy);
  const auto d = map(yp);
  auto r = map(rr);
  r.head(n) = d.head(n) - y.tail(n);
  I.load->f(t, I.f);
  I.ld->apply_C(y.tail(n), I.cv);
  r.tail(n).noalias() = I.ld->M() * d.tail(n);
  r.tail(n).noalias() += I.ld->K() * y.head(n);
  r.tail(n) += I.cv - I.f;
  return 0;
}

int cvode_rhs(realtype t, N_Vector yy, N_Vector ydot, void* data) {
  auto& I = *static_cast<Integration*>(data);
  const int n = I.n;
  const auto y = map(yy);
  auto d = map(ydot);
  d.head(n) = y.tail(n);
  I.load->f(t, I.f);
  I.ld->apply_C(y.tail(n), I.cv);
  I.tmp.noalias() = I.f - I.cv;
  I.tmp.noalias() -= I.ld->K() * y.head(n);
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
  const VecX b1 = b.head(n), b2 = b.tail(n);
  if (I.which == Integration::Which::ida) {
    // (K + cj C + cj^2 M) dz = b2 + (C + cj M) b1,  dv = cj dz - b1
    VecX rhs = b2;
    I.ld->apply_C(b1, I.cv);
    rhs += I.cv;
    rhs.noalias() += cf * (I.ld->M() * b1);
    const VecX dz = I.ld->solve_A(rhs);
    x.head(n) = dz;
    x.tail(n) = cf * dz - b1;
  } else {
    // (M + g C + g^2 K) dv = M b2 - g K b1,  dz = b1 + g dv
    VecX rhs = I.ld->M() * b2;
    rhs.noalias() -= cf * (I.ld->K() * b1);
    const VecX dv = I.ld->solve_A(rhs);
    x.head(n) = b1 + cf * dv;
    x.tail(n) = dv;
  }
  if (ratio != 1.0) x *= 2.0 / (1.0 + ratio);
  return 0;
}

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

struct IdaMem {
  void* mem = nullptr;
  explicit IdaMem(SUNContext ctx) : mem(IDACreate(ctx)) {
    if (!mem) throw NumericalError("IDACreate failed");
  }
  ~IdaMem() { IDAFree(&mem); }
};
struct CvodeMem {
  void* mem = nullptr;
  explicit CvodeMem(SUNContext ctx) : mem(CVodeCreate(CV_BDF, ctx)) {
    if (!mem) throw NumericalError("CVodeCreate failed");
  }
  ~CvodeMem() { CVodeFree(&mem); }
};
struct LinSol {
  SUNLinearSolver S = nullptr;
  ~LinSol() {
    if (S) SUNLinSolFree(S);
  }
};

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

// ---- the integrators on one frozen configuration ---------------------------------------------

namespace detail {

std::vector<double> output_times(double t_end, double dt_out) {
  std::vector<double> t;
  const long steps = static_cast<long>(std::floor(t_end / dt_out + 1e-9));
  for (long k = 0; k <= steps; ++k) t.push_back(std::min(t_end, k * dt_out));
  if (t_end - t.back() > 1e-9 * dt_out) t.push_back(t_end);
  return t;
}

/// Integrates from the state (z, v) at segments.front() through the output times, restarting
/// at every segment boundary. Returns false (result message set) on failure.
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

  Impl(TransientMethod m, int n_, const TransientOptions& o_)
      : method(m), n(n_), o(o_), y(2 * n_, sc.ctx), yp(2 * n_, sc.ctx), id(2 * n_, sc.ctx) {
    I.which = m == TransientMethod::ida ? Integration::Which::ida : Integration::Which::cvode;
    I.n = n;
    I.f = VecX::Zero(n);
    I.cv = VecX::Zero(n);
    I.tmp = VecX::Zero(n);
    I.refactor = o.refactor_ratio;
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

  bool run(LinearDynamics& ld, SegmentLoad& load, const std::vector<double>& bounds,
           const std::vector<double>& outs, VecX& z, VecX& v, Recorder& rec, TransientResult& res,
           bool record_start, bool carry_on);
};

bool SundialsDriver::Impl::run(LinearDynamics& ld, SegmentLoad& load,
                               const std::vector<double>& bounds, const std::vector<double>& outs,
                               VecX& z, VecX& v, Recorder& rec, TransientResult& res,
                               bool record_start, bool carry_on) {
  I.ld = &ld;
  I.load = &load;
  I.factor_ok = false;  // new matrices
  VecX f = VecX::Zero(n);
  auto set_state = [&](double t) {
    y.map().head(n) = z;
    y.map().tail(n) = v;
    load.f(t, f);
    VecX rhs = f;
    ld.apply_C(v, I.cv);
    rhs -= I.cv;
    rhs.noalias() -= ld.K() * z;
    yp.map().head(n) = v;
    yp.map().tail(n) = ld.solve_M(rhs);
  };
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
      set_state(a);
      if (I.which == Integration::Which::ida) {
        if (!ida) {
          ida = std::make_unique<IdaMem>(sc.ctx);
          flag = IDAInit(ida->mem, ida_residual, a, y.v, yp.v);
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
        } else {
          collect(res, true);
          flag = IDAReInit(ida->mem, a, y.v, yp.v);
        }
        if (flag == 0) flag = IDASetStopTime(ida->mem, b);
      } else {
        if (!cv) {
          cv = std::make_unique<CvodeMem>(sc.ctx);
          flag = CVodeInit(cv->mem, cvode_rhs, a, y.v);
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
        } else {
          collect(res, true);
          flag = CVodeReInit(cv->mem, a, y.v);
        }
        if (flag == 0) flag = CVodeSetStopTime(cv->mem, b);
      }
    }
    if (flag != 0) {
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
    double tret = a;
    auto advance = [&](double tout) {
      if (tout - tret <= eps) return true;
      if (I.which == Integration::Which::ida)
        flag = IDASolve(ida->mem, tout, &tret, y.v, yp.v, IDA_NORMAL);
      else
        flag = CVode(cv->mem, tout, y.v, &tret, CV_NORMAL);
      if (flag < 0) {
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
    };
    while (next_out < outs.size() && outs[next_out] <= b + eps) {
      const double tout = std::min(outs[next_out], b);
      if (!advance(tout)) return false;
      load.f(tout, f);
      rec.record(outs[next_out], z, v, f);
      ++next_out;
    }
    if (!advance(b)) return false;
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

// ---- modal superposition ---------------------------------------------------------------------

namespace {

/// Exact step of q'' + 2 zeta w q' + w^2 q = p0 + s tau over [0, h] (load linear in tau).
struct Oscillator {
  double w = 0.0, zeta = 0.0;
  double h = -1.0;
  double H11 = 1, H12 = 0, H21 = 0, H22 = 1;

  void set_step(double hh) {
    if (hh == h) return;
    h = hh;
    const double zw = zeta * w;
    const double d = zeta * zeta - 1.0;
    double E_C, E_S;  // e^{-zw h} C(h) and e^{-zw h} S(h)
    const double beta = w * std::sqrt(std::abs(d));
    const double bh = beta * h;
    if (bh < 1e-4) {
      // C = 1 -/+ (bh)^2/2, S = h (1 -/+ (bh)^2 / 6): under- (d < 0) or over-damped
      const double sg = d < 0 ? -1.0 : 1.0;
      const double e = std::exp(-zw * h);
      E_C = e * (1.0 + sg * bh * bh / 2.0);
      E_S = e * h * (1.0 + sg * bh * bh / 6.0);
    } else if (d < 0) {
      const double e = std::exp(-zw * h);
      E_C = e * std::cos(bh);
      E_S = e * std::sin(bh) / beta;
    } else {
      const double e1 = std::exp((-zw + beta) * h), e2 = std::exp((-zw - beta) * h);
      E_C = 0.5 * (e1 + e2);
      E_S = 0.5 * (e1 - e2) / beta;
    }
    H11 = E_C + zw * E_S;
    H12 = E_S;
    H21 = -w * w * E_S;
    H22 = E_C - zw * E_S;
  }
  /// Advances (q, qd) over the current h under p(tau) = p0 + (p1 - p0) tau / h.
  void advance(double& q, double& qd, double p0, double p1) const {
    const double w2 = w * w;
    const double s = (p1 - p0) / h;
    const double qp0 = p0 / w2 - 2.0 * zeta * s / (w2 * w);
    const double vp = s / w2;
    const double x0 = q - qp0, v0 = qd - vp;
    q = qp0 + s * h / w2 + H11 * x0 + H12 * v0;
    qd = vp + H21 * x0 + H22 * v0;
  }
};

}  // namespace

namespace detail {

bool reduced_modes(System& system, const SparseMat& K, const SparseMat& M, int k, MatX& Phi,
                   VecX& omega, std::string& message) {
  const int n = static_cast<int>(K.rows());
  if (k >= n) {
    const MatX Kd(K), Md(M);
    Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(Kd, Md);
    if (es.info() != Eigen::Success) {
      message = "transient: dense eigen solve failed (is M positive definite?)";
      return false;
    }
    Phi = es.eigenvectors();
    omega = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  } else {
    EigenOptions eo;
    eo.modes = k;
    const EigenResult er = solve_generalized_eigs(K, M, eo, system.shifted_factor());
    if (!er.ok()) {
      message = "transient: modes: " + er.message;
      return false;
    }
    Phi = er.eigenvectors;
    omega = er.eigenvalues.cwiseMax(0.0).cwiseSqrt();
  }
  return true;
}

}  // namespace detail

namespace {

bool integrate_modal(System& system, const MatX& Phi, const VecX& omega, SegmentLoad& load,
                     const std::vector<double>& bounds, const std::vector<double>& outs,
                     const VecX& z0, const VecX& v0, const TransientOptions& o, Recorder& rec,
                     TransientResult& res) {
  const SparseMat& K = system.K();
  const SparseMat& M = system.M();
  const int k = static_cast<int>(Phi.cols());
  if (omega(0) < 1e-6 * std::max(1.0, omega(k - 1))) {
    res.message =
        "transient: modal: mode 1 has zero frequency (a mechanism or a free body): use "
        "method ida or cvode";
    return false;
  }
  std::vector<Oscillator> osc(k);
  for (int i = 0; i < k; ++i) {
    osc[i].w = omega(i);
    osc[i].zeta = o.damping.zeta(omega(i));
  }
  const MatX PhiT_F = Phi.transpose() * load.F();  // modal load patterns, k x L
  // Static correction of the truncated modes: R F = (K^-1 - Phi W^-2 Phi') F.
  MatX RF;
  const bool correct = o.static_correction && k < K.rows() && load.F().cols() > 0;
  if (correct) {
    CholmodFactor& kf = system.stiffness_factor();
    if (!kf.ok() && !kf.compute(K)) {
      res.message = "transient: modal: K is not positive definite (static correction)";
      return false;
    }
    RF = kf.solve(load.F());
    RF.noalias() -= Phi * (omega.array().square().inverse().matrix().asDiagonal() * PhiT_F);
  }
  VecX q = Phi.transpose() * (M * z0), qd = Phi.transpose() * (M * v0);
  VecX z(K.rows()), v(K.rows()), f(K.rows());
  auto physical = [&](double t) {
    z.noalias() = Phi * q;
    v.noalias() = Phi * qd;
    if (correct) {
      z.noalias() += RF * load.g(t);
      v.noalias() += RF * load.dg(t);
    }
    load.f(t, f);
  };
  // Sample times: outputs and segment bounds; harmonic loads sampled at least 32 per period.
  const double hmax = load.has_harmonic() ? 1.0 / (32.0 * load.max_harmonic_hz()) : 0.0;
  std::size_t next_out = 0;
  for (std::size_t s = 0; s + 1 < bounds.size(); ++s) {
    const double a = bounds[s], b = bounds[s + 1];
    load.set_segment(a, b);
    double t = a;
    physical(t);
    while (next_out < outs.size() && outs[next_out] <= a + 1e-12 * std::max(1.0, b)) {
      if (rec.count <= static_cast<int>(next_out)) rec.record(outs[next_out], z, v, f);
      ++next_out;
    }
    VecX p0 = PhiT_F * load.g(t);
    while (t < b) {
      double tn = b;
      bool is_out = false;
      if (next_out < outs.size() && outs[next_out] < b - 1e-12 * std::max(1.0, b)) {
        tn = outs[next_out];
        is_out = true;
      }
      if (hmax > 0.0 && tn - t > hmax) {
        tn = t + hmax;
        is_out = false;
      }
      const double h = tn - t;
      const VecX p1 = PhiT_F * load.g(tn);
      for (int i = 0; i < k; ++i) {
        osc[i].set_step(h);
        osc[i].advance(q(i), qd(i), p0(i), p1(i));
      }
      ++res.stats.steps;
      p0 = p1;
      t = tn;
      if (is_out) {
        physical(t);
        rec.record(t, z, v, f);
        ++next_out;
      }
    }
    if (s + 2 == bounds.size()) {
      physical(b);
      while (next_out < outs.size()) {
        rec.record(outs[next_out], z, v, f);
        ++next_out;
      }
    }
  }
  res.z_end = z;
  res.v_end = v;
  return true;
}

}  // namespace

TransientResult solve_transient(System& system, const std::vector<TransientLoad>& loads,
                                const TransientOptions& o, const TransientInitial& initial) {
  const auto t_start = Clock::now();
  auto bad = [](const std::string& what) { throw InputError("transient: " + what); };
  if (!(o.t_end > 0.0) || !std::isfinite(o.t_end)) bad("t_end must be > 0 s");
  if (!(o.dt_out > 0.0) || !(o.dt_out <= o.t_end * (1.0 + 1e-12)))
    bad("dt_out must be > 0 and <= t_end (" + fmt(o.t_end) + " s), got " + fmt(o.dt_out));
  if (o.t_end / o.dt_out > 1e7) bad("more than 10 million output times: raise dt_out");
  if (!(o.rtol > 0.0) || !(o.atol > 0.0)) bad("rtol and atol must be > 0");
  if (o.max_step < 0.0) bad("max_step must be >= 0");
  if (o.max_steps < 1) bad("max_steps must be >= 1");
  if (o.snapshot_every < 0) bad("snapshot_every must be >= 0");
  if (!(o.refactor_ratio >= 0.0)) bad("refactor_ratio must be >= 0");
  const Damping& d = o.damping;
  if (d.kind == Damping::Kind::rayleigh &&
      (!(d.alpha >= 0.0) || !(d.beta >= 0.0) || !std::isfinite(d.alpha + d.beta)))
    bad("rayleigh alpha and beta must be >= 0");
  if (d.kind == Damping::Kind::modal && (!(d.ratio >= 0.0) || !std::isfinite(d.ratio)))
    bad("modal damping ratio must be >= 0");
  const bool need_modes = o.method == TransientMethod::modal || d.kind == Damping::Kind::modal;
  if (need_modes && o.modes < 1) bad("modes must be >= 1");
  const int nfull = system.full_dofs();
  const int n = system.reduced_dofs();
  for (const int r : o.record)
    if (r < 0 || r >= nfull) bad("record index " + std::to_string(r) + " out of range");
  for (const auto& l : loads) {
    if (l.f_full.size() != nfull)
      bad("load '" + l.name + "' has " + std::to_string(l.f_full.size()) +
          " entries, the model has " + std::to_string(nfull) + " unknowns");
    if (!l.f_full.allFinite()) bad("load '" + l.name + "' is not finite");
    l.history.validate("transient: load '" + l.name + "'");
  }
  if ((initial.z.size() != 0 && initial.z.size() != n) ||
      (initial.v.size() != 0 && initial.v.size() != n))
    bad("initial state must have " + std::to_string(n) + " reduced unknowns");

  TransientResult res;
  res.stats.modes = 0;
  const SparseMat& K = system.K();
  const SparseMat& M = system.M();
  MatX F(n, static_cast<int>(loads.size()));
  std::vector<LoadHistory> hist;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    F.col(static_cast<int>(i)) = system.reduce(loads[i].f_full);
    hist.push_back(loads[i].history);
  }
  SegmentLoad load(F, hist);
  const auto outs = detail::output_times(o.t_end, o.dt_out);
  const auto bounds = segment_bounds(loads, o.t_end);
  Recorder rec(o, res, static_cast<int>(outs.size()));
  rec.set_matrices(system.T(), K, M);
  VecX z = initial.z.size() ? initial.z : VecX::Zero(n);
  VecX v = initial.v.size() ? initial.v : VecX::Zero(n);

  MatX Phi;
  VecX omega;
  if (need_modes) {
    if (!detail::reduced_modes(system, K, M, std::min(o.modes, n), Phi, omega, res.message))
      return res;
    res.stats.modes = static_cast<int>(Phi.cols());
  }
  bool ok = false;
  if (o.method == TransientMethod::modal) {
    ok = integrate_modal(system, Phi, omega, load, bounds, outs, z, v, o, rec, res);
  } else {
    LinearDynamics ld(K, M, d, Phi, omega);
    if (!ld.factor_mass(res.message, system)) return res;
    try {
      ok = detail::integrate_sundials(o.method, ld, load, bounds, outs, z, v, o, rec, res, true);
    } catch (const NumericalError& e) {
      res.message = std::string("transient: ") + e.what();
      ok = false;
    }
    res.stats.setups = ld.setups();
    res.stats.solves = ld.solves();
    res.z_end = z;
    res.v_end = v;
  }
  res.ok = ok && rec.count == static_cast<int>(outs.size());
  if (ok && !res.ok) res.message = "transient: internal error: missing output times";
  res.stats.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return res;
}

}  // namespace pkmfe
