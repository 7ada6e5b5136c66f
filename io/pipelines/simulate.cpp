#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <ostream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/output/transient_output.hpp>
#include <pkmfe/io/pipelines/simulate.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/studies/trajectory_response.hpp>
#include <pkmfe/version.hpp>

namespace pkmfe {

namespace {

using Clock = std::chrono::steady_clock;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// floor(t_end / dt_out) + 1, for settings that effective_transient() has checked (at most
/// kMaxTransientOutputTimes; the bound keeps the conversion defined).
long output_times(double t_end, double dt_out) {
  const double n = transient_output_times(t_end, dt_out);
  return n >= 1.0 ? static_cast<long>(std::min(n, static_cast<double>(kMaxTransientOutputTimes)))
                  : 1L;
}

}  // namespace

namespace {

/// Without analysis.transient (and with --t-end): every load case as a step at t = 0, the
/// loaded nodes and bodies as outputs (all named nodes and bodies when nothing is loaded).
TransientSettings every_load_case_as_step(const ModelFile& file, const SimulateOptions& o) {
  const Model& model = file.model;
  TransientSettings s;
  if (!(o.t_end > 0.0))
    throw InputError(file.source +
                     ": analysis.transient: the model has no transient analysis (add "
                     "'analysis: {transient: ...}' or give --t-end)");
  s.where = file.source + ": --t-end";
  s.modes_where = s.where;
  for (const auto& lc : model.load_cases()) s.loads.push_back({lc.name, LoadHistory{}});
  if (s.loads.empty())
    throw InputError(file.source + ": loads: the model has no load case to apply");
  for (const auto& lc : model.load_cases())
    for (const PointLoad& pl : lc.loads) {
      const std::string n = model.owner_name(pl.target);
      if (std::find(s.outputs.begin(), s.outputs.end(), n) == s.outputs.end()) {
        s.outputs.push_back(n);
        s.output_owners.push_back(pl.target);
      }
    }
  if (s.outputs.empty()) {
    for (const auto& n : file.user_nodes) {
      s.outputs.push_back(n);
      s.output_owners.push_back(DofOwner::node(*model.find_node(n)));
    }
    for (std::size_t b = 0; b < model.bodies().size(); ++b) {
      s.outputs.push_back(model.bodies()[b].name);
      s.output_owners.push_back(DofOwner::body(static_cast<int>(b)));
    }
  }
  return s;
}

/// The transient settings of the file before the command-line overrides: its
/// analysis.transient (a trajectory refuses --method modal and --t-end), or
/// every_load_case_as_step().
TransientSettings file_transient(const ModelFile& file, const SimulateOptions& o) {
  const AnalysisSettings& a = file.analysis;
  TransientSettings s;
  if (a.transient.trajectory) {
    // Along a trajectory: the time span is the move plus settle_window, no --t-end.
    s = a.transient;
    if (o.method && *o.method == TransientMethod::modal)
      throw InputError(file.source +
                       ": --method: 'modal' is not available along a trajectory (K and M change "
                       "along the path): use ida or cvode");
    if (o.t_end > 0.0)
      throw InputError(
          file.source +
          ": --t-end: not allowed with a trajectory: the simulated time is the move (" +
          num(s.move_duration) + " s) plus analysis.transient.settle_window (" +
          num(s.settle_window) + " s)");
  } else if (a.has_transient) {
    s = a.transient;
  } else {
    s = every_load_case_as_step(file, o);
  }
  return s;
}

/// The checks of the effective time span and output (those of analysis.transient, with the
/// command line's values): dt_out <= t_end, bounded output times, simulated time and recorded
/// values; max_step <= t_end. `t_where` and `dt_where` prefix the messages.
void check_times(const TransientSettings& s, const std::string& t_where,
                 const std::string& dt_where) {
  const TransientOptions& to = s.integrator;
  if (to.dt_out > to.t_end)
    throw InputError(dt_where + ": must not exceed t_end (" + num(to.t_end) + " s), got " +
                     num(to.dt_out));
  const double count = transient_output_times(to.t_end, to.dt_out);
  if (!(count <= static_cast<double>(kMaxTransientOutputTimes)))
    throw InputError(dt_where + ": t_end / dt_out = " + num(to.t_end) + " s / " + num(to.dt_out) +
                     " s gives " + num(count) + " output times (at most " +
                     std::to_string(kMaxTransientOutputTimes) + ")");
  if (!(to.t_end <= kMaxTransientEndTime))
    throw InputError(t_where + ": the simulated time " + num(to.t_end) +
                     " s is longer than the maximum of " + num(kMaxTransientEndTime) +
                     " s (the integrator follows the structure's vibration periods; check the "
                     "units: s)");
  const long times = output_times(to.t_end, to.dt_out);
  const double values = 6.0 * static_cast<double>(s.outputs.size()) * static_cast<double>(times);
  if (values > static_cast<double>(kMaxTransientRecordedValues))
    throw InputError(dt_where + ": " + std::to_string(s.outputs.size()) + " outputs at " +
                     std::to_string(times) + " output times are " + num(values) +
                     " recorded values (at most " + std::to_string(kMaxTransientRecordedValues) +
                     "; fewer outputs or a larger dt_out)");
  if (to.max_step > to.t_end)
    throw InputError(s.where + ".max_step: must not exceed t_end (" + num(to.t_end) + " s)");
}

}  // namespace

TransientSettings effective_transient(const ModelFile& file, const SimulateOptions& o) {
  TransientSettings s = file_transient(file, o);
  TransientOptions& to = s.integrator;
  if (o.method) to.method = *o.method;
  std::string t_where = s.where + ".t_end", dt_where = s.where + ".dt_out";
  if (o.t_end > 0.0) {
    to.t_end = o.t_end;
    t_where = file.source + ": --t-end";
  }
  if (o.dt_out > 0.0) {
    to.dt_out = o.dt_out;
    dt_where = file.source + ": --dt-out";
  }
  if (o.modes > 0) {
    to.modes = o.modes;
    s.modes_given = true;
    s.modes_where = file.source + ": --modes";
  }
  if (!(to.t_end > 0.0))
    throw InputError(t_where + ": missing: the end time t_end (s) is required (or --t-end)");
  if (!(to.dt_out > 0.0)) {
    to.dt_out = to.t_end / 1000.0;
    dt_where = t_where;
  }
  check_times(s, t_where, dt_where);
  // The integrator's own checks (one place); the reader has applied them to the file's values.
  try {
    to.validate();
  } catch (const InputError& e) {
    throw InputError(s.where + "." + e.what());
  }
  return s;
}

namespace {

/// End time of a trajectory response: the move plus the settling window.
double res_end_time(const FamilySpec& spec, const TransientSettings& ts) {
  return spec.trajectory->duration() + ts.settle_window;
}

/// The System of a model file for `pkmfe simulate`, with its build and mobility timings and
/// warnings in the report; a mechanism is a NumericalError ("the model is a mechanism<where>,
/// <free directions> (<hint>)").
System build_structure(const ModelFile& file, SolveReport& rep, const std::string& where,
                       const std::string& hint) {
  auto t = Clock::now();
  System sys(file.model, file.analysis.system);
  rep.timings_s.emplace_back("build", seconds_since(t));
  for (const auto& w : sys.warnings()) rep.warnings.push_back(file.source + ": " + w);
  t = Clock::now();
  const MobilityResult mob = mobility_of(sys);
  rep.timings_s.emplace_back("mobility", seconds_since(t));
  rep.model = summarize(file, sys, mob);
  if (mob.mobility > 0)
    throw NumericalError(file.source + ": the model is a mechanism" + where + ", " + mob.summary() +
                         " (" + hint + ")");
  return sys;
}

/// The modes the integrator uses: those asked for, or (when not given) as many as the model
/// allows; asking for as many as the model has independent dofs is an input error.
int usable_modes(const TransientSettings& ts, const System& sys, bool needs_modes) {
  if (!needs_modes || ts.integrator.modes < sys.reduced_dofs()) return ts.integrator.modes;
  if (ts.modes_given)
    throw InputError(ts.modes_where + ": " + std::to_string(ts.integrator.modes) +
                     " modes requested but the model has only " +
                     std::to_string(sys.reduced_dofs()) +
                     " independent dofs (modes must be less than that)");
  return std::max(1, sys.reduced_dofs() - 1);
}

/// The options of solve_trajectory_response() from the settings (and the modes usable on sys).
TrajectoryResponseOptions trajectory_options(const FamilySpec& spec, const TransientSettings& ts,
                                             const System& sys, const SimulateOptions& options) {
  TrajectoryResponseOptions o;
  o.integrator = ts.integrator;
  o.integrator.modes = usable_modes(ts, sys, ts.integrator.damping.kind == Damping::Kind::modal);
  o.integrator.progress = options.progress;
  o.integrator.snapshot_every = 0;
  o.settle_window = ts.settle_window;
  o.update_interval = ts.update_interval;
  o.update_tolerance = ts.update_tolerance;
  o.gravity = ts.gravity;
  o.settle_tolerance = ts.settle_tolerance;
  if (options.snapshots) {
    // About 100 frames unless analysis.transient.snapshot_every says otherwise.
    const double dt = ts.integrator.dt_out;
    const long times = output_times(dt > 0 ? res_end_time(spec, ts) : 0.0, dt);
    o.integrator.snapshot_every = ts.integrator.snapshot_every > 0
                                      ? ts.integrator.snapshot_every
                                      : static_cast<int>(std::max(1L, times / 100));
  }
  return o;
}

/// The report of a trajectory response: settings, histories, summary, and the posed model
/// and elastic deflection at each snapshot time.
TrajectoryReport trajectory_report(const ModelFile& file, const TransientSettings& ts,
                                   const System& sys, const TrajectoryResponseResult& res) {
  const FamilySpec& spec = *file.family;
  TrajectoryReport r;
  r.description = spec.trajectory->describe();
  r.method = to_string(ts.integrator.method);
  r.damping = ts.integrator.damping.describe();
  r.move_end = res.move_end;
  r.settle_window = ts.settle_window;
  r.t_end = res.move_end + ts.settle_window;
  r.dt_out = ts.integrator.dt_out;
  r.update_interval = ts.update_interval > 0.0 ? ts.update_interval : ts.integrator.dt_out;
  r.rtol = ts.integrator.rtol;
  r.atol = ts.integrator.atol;
  r.max_step = ts.integrator.max_step;
  r.gravity = ts.gravity;
  r.settle_tolerance = ts.settle_tolerance;
  const Eigen::Index nt = res.time.size();
  r.time_s.assign(res.time.data(), res.time.data() + nt);
  for (Eigen::Index k = 0; k < nt; ++k) {
    r.path.push_back(res.path.col(k));
    r.deviation.push_back(res.deviation.col(k));
  }
  r.kinetic.assign(res.kinetic.data(), res.kinetic.data() + res.kinetic.size());
  r.strain.assign(res.strain.data(), res.strain.data() + res.strain.size());
  r.peak_deviation = res.peak_deviation;
  r.peak_time = res.peak_time;
  r.residual_amplitude = res.residual_amplitude;
  if (res.settling_time >= 0.0) r.settling_time = res.settling_time;
  r.end_static = res.end_static;
  r.updates = res.updates;
  r.rebuilds = res.rebuilds;
  r.stats = res.stats;
  for (std::size_t k = 0; k < res.snapshots.size(); ++k) {
    const double tk = res.snapshot_time(static_cast<Eigen::Index>(k));
    Model posed = file.model;
    spec.family->update(posed, spec.trajectory->at(tk).pose);
    r.snapshots.push_back(mode_shape(sys, posed, res.snapshots[k]));
    r.snapshot_time.push_back(tk);
    r.snapshot_models.push_back(std::move(posed));
  }
  return r;
}

/// `pkmfe simulate` of a family file's trajectory: solve_trajectory_response() with the
/// settings of analysis.transient, the result by the report's names.
void run_trajectory(const ModelFile& file, const TransientSettings& ts,
                    const SimulateOptions& options, SolveReport& rep) {
  const FamilySpec& spec = *file.family;
  System sys =
      build_structure(file, rep, " at the start pose", "a trajectory response needs a structure");
  const TrajectoryResponseOptions o = trajectory_options(spec, ts, sys, options);

  auto t = Clock::now();
  TrajectoryResponseResult res;
  try {
    res = solve_trajectory_response(*spec.family, *spec.trajectory, file.analysis.system, o);
  } catch (const InputError& e) {
    // An unreachable pose on the way ("trajectory response: at t = ... s: ..."), bad options.
    throw InputError(spec.trajectory_where + ": " + e.what());
  }
  rep.timings_s.emplace_back("trajectory", seconds_since(t));
  if (!res.ok()) throw NumericalError(file.source + ": trajectory response: " + res.message);
  rep.trajectory = trajectory_report(file, ts, sys, res);
}

/// The integrator options of the settings (modes usable on sys; no record list and no
/// snapshots yet: record_outputs and choose_snapshots add them).
TransientOptions transient_options(const TransientSettings& ts, const System& sys,
                                   const SimulateOptions& options) {
  TransientOptions to = ts.integrator;
  // Modes: the modal method and modal damping need fewer modes than independent dofs.
  to.modes = usable_modes(
      ts, sys, to.method == TransientMethod::modal || to.damping.kind == Damping::Kind::modal);
  to.record.clear();
  to.snapshot_every = 0;
  to.progress = options.progress;
  return to;
}

/// The load patterns of the settings' loads, with their histories.
std::vector<TransientLoad> transient_loads(const TransientSettings& ts, const Model& model,
                                           const System& sys) {
  std::vector<TransientLoad> loads;
  for (const TransientLoadSpec& l : ts.loads) {
    const auto idx = model.find_load_case(l.load);
    if (!idx) throw InputError(ts.where + ".loads: unknown load case '" + l.load + "'");
    loads.push_back({l.load, sys.load_vector(model.load_cases()[*idx]), l.history});
  }
  return loads;
}

/// The initial state: rest, or the static deflection under analysis.transient.initial.static
/// (with its timing in the report).
TransientInitial initial_state(const ModelFile& file, const TransientSettings& ts, System& sys,
                               SolveReport& rep) {
  const Model& model = file.model;
  TransientInitial initial;
  if (ts.initial_static.empty()) return initial;
  const auto t = Clock::now();
  const auto idx = model.find_load_case(ts.initial_static);
  if (!idx)
    throw InputError(ts.where + ".initial.static: unknown load case '" + ts.initial_static + "'");
  // The static deflection z0 = K^-1 T' f on the cached factorisation of K.
  CholmodFactor& K = sys.stiffness_factor();
  if (!K.ok())
    throw NumericalError(file.source + ": initial static deflection under '" + ts.initial_static +
                         "': the stiffness matrix is not positive definite");
  initial.z = K.solve(sys.reduce(sys.load_vector(model.load_cases()[*idx])));
  rep.timings_s.emplace_back("initial_static", seconds_since(t));
  return initial;
}

/// Adds the six dofs of every output to the record list; the first record row of each output.
std::vector<int> record_outputs(const TransientSettings& ts, const System& sys,
                                TransientOptions& to) {
  std::vector<int> owner_first;
  for (const DofOwner& o : ts.output_owners) {
    owner_first.push_back(static_cast<int>(to.record.size()));
    for (int d = 0; d < 6; ++d) to.record.push_back(sys.dof(o, d));
  }
  return owner_first;
}

/// The snapshot interval for a VTK time series (about 100 frames unless snapshot_every says
/// otherwise); throws InputError when the frames would be too many or too large.
void choose_snapshots(const TransientSettings& ts, const System& sys,
                      const SimulateOptions& options, TransientOptions& to) {
  const long times = output_times(ts.integrator.t_end, ts.integrator.dt_out);
  if (options.snapshots)
    to.snapshot_every = ts.integrator.snapshot_every > 0
                            ? ts.integrator.snapshot_every
                            : static_cast<int>(std::max(1L, (times - 1 + 99) / 100));
  if (to.snapshot_every > 0) {
    const double frames = static_cast<double>((times - 1) / to.snapshot_every + 1);
    const double values = frames * sys.full_dofs();
    if (frames > 10000 || values > 5e7)
      throw InputError(ts.where + ".snapshot_every: " + std::to_string(to.snapshot_every) +
                       " keeps " + std::to_string(static_cast<long>(frames)) + " VTK frames of " +
                       std::to_string(sys.full_dofs()) +
                       " unknowns (at most 10000 frames and 5e7 values: a larger snapshot_every)");
  }
}

/// The history of one output (rows r0 .. r0 + 5 of the recorded values).
TransientReport::Output output_history(const std::string& name, bool body, int r0,
                                       const TransientResult& res, int nt) {
  TransientReport::Output out;
  out.name = name;
  out.body = body;
  for (int i = 0; i < nt; ++i) {
    Vec6 u = Vec6::Zero(), v = Vec6::Zero();
    for (int d = 0; d < 6; ++d) {
      if (r0 + d < res.recorded.rows() && i < res.recorded.cols()) u(d) = res.recorded(r0 + d, i);
      if (r0 + d < res.recorded_velocity.rows() && i < res.recorded_velocity.cols())
        v(d) = res.recorded_velocity(r0 + d, i);
    }
    out.displacement.push_back(u);
    out.velocity.push_back(v);
  }
  return out;
}

/// The report of a transient analysis: settings, histories by output name, energies,
/// snapshots, counters.
TransientReport transient_report(const TransientSettings& ts, const Model& model, const System& sys,
                                 const std::vector<int>& owner_first, const TransientResult& res) {
  TransientReport tr;
  tr.method = to_string(ts.integrator.method);
  tr.damping = ts.integrator.damping.describe();
  tr.initial = ts.initial_static.empty() ? "rest" : "static " + ts.initial_static;
  tr.t_end = ts.integrator.t_end;
  tr.dt_out = ts.integrator.dt_out;
  tr.rtol = ts.integrator.rtol;
  tr.atol = ts.integrator.atol;
  tr.max_step = ts.integrator.max_step;
  tr.control_velocities = ts.integrator.control_velocities;
  for (const auto& l : ts.loads) tr.loads.emplace_back(l.load, l.history.describe());
  const int nt = static_cast<int>(res.time.size());
  tr.time_s.assign(res.time.data(), res.time.data() + nt);
  for (std::size_t k = 0; k < ts.outputs.size(); ++k)
    tr.outputs.push_back(output_history(
        ts.outputs[k], ts.output_owners[k].kind == DofOwner::Kind::body, owner_first[k], res, nt));
  tr.kinetic.assign(res.kinetic.data(), res.kinetic.data() + res.kinetic.size());
  tr.strain.assign(res.strain.data(), res.strain.data() + res.strain.size());
  tr.load_power.assign(res.load_power.data(), res.load_power.data() + res.load_power.size());
  for (std::size_t k = 0; k < res.snapshots.size(); ++k) {
    tr.snapshots.push_back(mode_shape(sys, model, res.snapshots[k]));
    tr.snapshot_time.push_back(static_cast<Eigen::Index>(k) < res.snapshot_time.size()
                                   ? res.snapshot_time(static_cast<Eigen::Index>(k))
                                   : 0.0);
  }
  tr.stats = res.stats;
  return tr;
}

}  // namespace

SolveReport run_simulation(const ModelFile& file, const SimulateOptions& options) {
  const auto t_all = Clock::now();
  const Model& model = file.model;
  const TransientSettings ts = effective_transient(file, options);

  SolveReport rep = report_of(file);
  if (ts.trajectory && file.family && file.family->trajectory) {
    run_trajectory(file, ts, options, rep);
    rep.timings_s.emplace_back("total", seconds_since(t_all));
    return rep;
  }

  System sys = build_structure(file, rep, "",
                               "lock, actuate or support these freedoms; a transient analysis at "
                               "a frozen pose needs a structure");
  if (sys.reduced_dofs() == 0)
    throw NumericalError(file.source + ": the model has no free unknowns (everything is fixed)");
  TransientOptions to = transient_options(ts, sys, options);
  const std::vector<TransientLoad> loads = transient_loads(ts, model, sys);
  const TransientInitial initial = initial_state(file, ts, sys, rep);
  const std::vector<int> owner_first = record_outputs(ts, sys, to);
  choose_snapshots(ts, sys, options, to);

  const auto t = Clock::now();
  const TransientResult res = solve_transient(sys, loads, to, initial);
  rep.timings_s.emplace_back("transient", seconds_since(t));
  if (!res.ok()) throw NumericalError(file.source + ": transient analysis: " + res.message);
  rep.transient = transient_report(ts, model, sys, owner_first, res);
  rep.timings_s.emplace_back("total", seconds_since(t_all));
  return rep;
}

namespace {

/// The command-line overrides of analysis.transient.
SimulateOptions simulate_options(const SimulateCommand& a) {
  SimulateOptions so;
  if (a.method == "ida") so.method = TransientMethod::ida;
  if (a.method == "cvode") so.method = TransientMethod::cvode;
  if (a.method == "modal") so.method = TransientMethod::modal;
  so.t_end = a.t_end;
  so.dt_out = a.dt_out;
  so.modes = a.modes;
  so.snapshots = a.vtk;
  return so;
}

/// The --verbose line saying what will be simulated.
std::string simulating_note(const TransientSettings& ts) {
  if (ts.trajectory)
    return std::string("simulating ") + to_string(ts.integrator.method) +
           " along the trajectory: the move (" + std::to_string(ts.move_duration) + " s) and " +
           std::to_string(ts.settle_window) + " s after the stop";
  return std::string("simulating ") + to_string(ts.integrator.method) +
         " to t = " + std::to_string(ts.integrator.t_end) + " s, " +
         std::to_string(ts.loads.size()) + " loads, " + std::to_string(ts.outputs.size()) +
         " outputs";
}

/// The progress bar of `pkmfe simulate`: "\rpkmfe simulate [###...] t = T / END s".
class SimulateProgressBar {
 public:
  explicit SimulateProgressBar(std::ostream& err) : line_(err, "simulate") {}
  void update(double t, double t_end) {
    line_.draw(t, t_end, t >= t_end * (1.0 - 1e-12), [&] {
      char buf[64];
      std::snprintf(buf, sizeof buf, "] t = %-10.4g/ %.4g s", t, t_end);
      return std::string(buf);
    });
  }
  void finish() { line_.finish(); }

 private:
  ProgressLine line_;
};

/// The result files of a simulation asked for by the command, their paths in writing order.
std::vector<std::string> write_simulate_files(const SimulateCommand& a, const ModelFile& file,
                                              const SolveReport& report) {
  std::vector<std::string> formats = a.formats;
  if (formats.empty()) formats = {"json", "csv", "svg"};
  auto has = [&](const char* f) {
    return std::find(formats.begin(), formats.end(), f) != formats.end();
  };
  std::vector<std::string> written;
  if (has("json")) written.push_back(write_results_json(report, a.out));
  for (const auto& p : write_transient(file.model, report, a.out, has("csv"), has("svg"), a.vtk))
    written.push_back(p);
  return written;
}

}  // namespace

CommandOutcome simulate_command(const SimulateCommand& a, const Console& c) {
  const CommandStart start = start_command(a.model, a.read, a.out, c);
  const ModelFile& file = start.file;
  const double read_s = start.read_s;

  SimulateOptions so = simulate_options(a);
  // Fails early (before building anything) for a missing t_end or a bad --dt-out.
  c.note(simulating_note(effective_transient(file, so)));
  SimulateProgressBar bar(c.err);
  if (!c.quiet) so.progress = [&bar](double t, double t_end) { bar.update(t, t_end); };
  SolveReport report;
  try {
    report = run_simulation(file, so);
  } catch (...) {
    bar.finish();
    throw;
  }
  bar.finish();
  std::function<std::vector<std::string>()> write;
  if (!a.out.empty()) write = [&] { return write_simulate_files(a, file, report); };
  return finish_command(c, file, report, read_s, write);
}

}  // namespace pkmfe
