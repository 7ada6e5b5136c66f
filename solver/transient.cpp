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

std::optional<TransientMethod> parse_transient_method(const std::string& name) {
  for (const TransientMethod m :
       {TransientMethod::ida, TransientMethod::cvode, TransientMethod::modal})
    if (name == to_string(m)) return m;
  return std::nullopt;
}

const char* to_string(Damping::Kind kind) {
  switch (kind) {
    case Damping::Kind::none:
      return "none";
    case Damping::Kind::rayleigh:
      return "rayleigh";
    case Damping::Kind::modal:
      return "modal";
  }
  return "?";
}

std::optional<Damping::Kind> parse_damping_kind(const std::string& name) {
  for (const Damping::Kind k : {Damping::Kind::none, Damping::Kind::rayleigh, Damping::Kind::modal})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

namespace {

[[noreturn]] void reject(const std::string& key, const std::string& what,
                         const std::string& value) {
  throw InputError(key + ": " + what + " (got " + value + ")");
}

}  // namespace

void TransientOptions::validate() const {
  if (!(t_end > 0.0) || !std::isfinite(t_end)) reject("t_end", "must be > 0 s", fmt(t_end));
  if (!(dt_out > 0.0) || !(dt_out <= t_end * (1.0 + 1e-12)))
    reject("dt_out", "must be > 0 and <= t_end (" + fmt(t_end) + " s)", fmt(dt_out));
  if (t_end / dt_out > 1e7)
    reject("dt_out", "more than 10 million output times: raise dt_out", fmt(dt_out));
  if (!(rtol > 0.0)) reject("rtol", "must be > 0", fmt(rtol));
  if (!(rtol < 1.0)) reject("rtol", "must be below 1", fmt(rtol));
  if (!(atol > 0.0)) reject("atol", "must be > 0", fmt(atol));
  if (max_step < 0.0) reject("max_step", "must be >= 0", fmt(max_step));
  if (max_steps < 1) reject("max_steps", "must be >= 1", std::to_string(max_steps));
  if (snapshot_every < 0) reject("snapshot_every", "must be >= 0", std::to_string(snapshot_every));
  if (!(refactor_ratio >= 0.0)) reject("refactor_ratio", "must be >= 0", fmt(refactor_ratio));
  const Damping& d = damping;
  if (d.kind == Damping::Kind::rayleigh &&
      (!(d.alpha >= 0.0) || !(d.beta >= 0.0) || !std::isfinite(d.alpha + d.beta)))
    reject("damping.rayleigh", "alpha and beta must be >= 0",
           "[" + fmt(d.alpha) + ", " + fmt(d.beta) + "]");
  if (d.kind == Damping::Kind::modal && !(d.ratio >= 0.0 && d.ratio < 10.0))
    reject("damping.modal", "the damping ratio must be in [0, 10)", fmt(d.ratio));
  const bool need_modes = method == TransientMethod::modal || d.kind == Damping::Kind::modal;
  if (need_modes && modes < 1) reject("modes", "must be at least 1", std::to_string(modes));
}

namespace {

using detail::LinearDynamics;
using detail::Recorder;
using detail::SegmentLoad;
using Clock = std::chrono::steady_clock;

/// Throws InputError("transient: ...") for invalid options (TransientOptions::validate), loads
/// or initial state sizes.
void check_inputs(const System& system, const std::vector<TransientLoad>& loads,
                  const TransientOptions& o, const TransientInitial& initial) {
  auto bad = [](const std::string& what) { throw InputError("transient: " + what); };
  try {
    o.validate();
  } catch (const InputError& e) {
    bad(e.what());
  }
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
