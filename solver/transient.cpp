/// \file transient.cpp
/// solve_transient: checks the inputs, reduces the loads and runs the method (the SUNDIALS
/// driver or the modal superposition of solver/detail/); damping and method names. See
/// transient.hpp for the formulation.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/detail/modal_superposition.hpp>
#include <pkmfe/solver/detail/recorder.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <pkmfe/solver/detail/sundials_driver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <sstream>

namespace pkmfe {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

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

/// Throws InputError("transient: ...") for invalid options, loads or initial state sizes.
void check_inputs(const System& system, const std::vector<TransientLoad>& loads,
                  const TransientOptions& o, const TransientInitial& initial) {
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
}

/// The loads over the reduced unknowns: F = [T' f_1 ... T' f_L] with their histories.
SegmentLoad reduced_loads(System& system, const std::vector<TransientLoad>& loads) {
  MatX F(system.reduced_dofs(), static_cast<int>(loads.size()));
  std::vector<LoadHistory> hist;
  for (std::size_t i = 0; i < loads.size(); ++i) {
    F.col(static_cast<int>(i)) = system.reduce(loads[i].f_full);
    hist.push_back(loads[i].history);
  }
  return SegmentLoad(F, hist);
}

/// The ida / cvode run: factorises M and integrates; false with the result's status set.
bool run_sundials(System& system, const MatX& Phi, const VecX& omega, SegmentLoad& load,
                  const std::vector<double>& bounds, const std::vector<double>& outs, VecX& z,
                  VecX& v, const TransientOptions& o, Recorder& rec, TransientResult& res) {
  LinearDynamics ld(system.K(), system.M(), o.damping, Phi, omega);
  if (!ld.factor_mass(res.message, system)) {
    res.status = Status::not_positive_definite;
    return false;
  }
  bool ok = false;
  try {
    ok = detail::integrate_sundials(o.method, ld, load, bounds, outs, z, v, o, rec, res, true);
  } catch (const NumericalError& e) {
    res.status = Status::failed;
    res.message = std::string("transient: ") + e.what();
    ok = false;
  }
  res.stats.setups = ld.setups();
  res.stats.solves = ld.solves();
  res.z_end = z;
  res.v_end = v;
  return ok;
}

/// The status of a run that returned `ok`: every output time recorded, everything finite.
void finish(bool ok, const Recorder& rec, std::size_t n_out, TransientResult& res) {
  if (!ok) return;
  if (rec.count != static_cast<int>(n_out)) {
    res.status = Status::failed;
    res.message = "transient: internal error: missing output times";
    return;
  }
  const int bad = rec.first_non_finite();
  if (bad >= 0 || !res.z_end.allFinite() || !res.v_end.allFinite()) {
    res.status = Status::non_finite;
    res.message = "transient: the response is not finite" +
                  (bad >= 0 ? " from t = " + fmt(res.time(bad)) + " s" : std::string());
    return;
  }
  res.status = Status::ok;
}

}  // namespace

TransientResult solve_transient(System& system, const std::vector<TransientLoad>& loads,
                                const TransientOptions& o, const TransientInitial& initial) {
  const auto t_start = Clock::now();
  check_inputs(system, loads, o, initial);
  const int n = system.reduced_dofs();
  TransientResult res;
  res.stats.modes = 0;
  SegmentLoad load = reduced_loads(system, loads);
  const auto outs = detail::output_times(o.t_end, o.dt_out);
  const auto bounds = detail::segment_bounds(loads, o.t_end);
  Recorder rec(o, res, static_cast<int>(outs.size()));
  rec.set_matrices(system.T(), system.K(), system.M());
  VecX z = initial.z.size() ? initial.z : VecX::Zero(n);
  VecX v = initial.v.size() ? initial.v : VecX::Zero(n);
  if (!z.allFinite() || !v.allFinite()) {
    res.status = Status::non_finite;
    res.message = "transient: the initial state is not finite";
    return res;
  }

  MatX Phi;
  VecX omega;
  const bool need_modes =
      o.method == TransientMethod::modal || o.damping.kind == Damping::Kind::modal;
  if (need_modes) {
    const Status modes = detail::reduced_modes(system, system.K(), system.M(), std::min(o.modes, n),
                                               Phi, omega, res.message);
    if (modes != Status::ok) {
      res.status = modes;
      return res;
    }
    res.stats.modes = static_cast<int>(Phi.cols());
  }
  const bool ok =
      o.method == TransientMethod::modal
          ? detail::integrate_modal(system, Phi, omega, load, bounds, outs, z, v, o, rec, res)
          : run_sundials(system, Phi, omega, load, bounds, outs, z, v, o, rec, res);
  finish(ok, rec, outs.size(), res);
  res.stats.wall_s = std::chrono::duration<double>(Clock::now() - t_start).count();
  return res;
}

}  // namespace pkmfe
