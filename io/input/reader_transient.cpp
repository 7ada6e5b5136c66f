#include <algorithm>
#include <cmath>
#include <pkmfe/io/input/detail/reader.hpp>
#include <pkmfe/io/input/detail/tables.hpp>

namespace pkmfe::detail {

// ---- analysis.transient ---------------------------------------------------------------------
void Reader::read_transient(const YAML::Node& t, const std::string& p) {
  AnalysisSettings& a = out_.analysis;
  TransientSettings& s = a.transient;
  a.has_transient = true;
  s.where = where(t, p);
  s.modes_where = s.where;
  check_transient_keys(t, p);
  read_transient_method(t, p, s);
  read_transient_times(t, p, s);
  read_transient_solver(t, p, s);
  validate_integrator(t, p, s);
  read_transient_loads(t, p, s);
  warn_about_histories(t, p, s);
  read_transient_outputs(t, p, s);
  check_recorded_values(t, p, s);
}

/// A map of known keys; along a trajectory the time span, the load and the output follow from
/// the move (their keys are errors), and the trajectory's keys are errors without one.
void Reader::check_transient_keys(const YAML::Node& t, const std::string& p) const {
  if (t.IsNull()) fail(t, p, "expected a map {method, t_end, dt_out, loads, ...}, got nothing");
  expect_map(t, p, "a map {method, t_end, dt_out, loads, ...}");
  check_keys(t, p,
             {"method", "t_end", "dt_out", "rtol", "atol", "max_step", "control_velocities",
              "modes", "damping", "initial", "loads", "outputs", "snapshot_every", "settle_window",
              "update_interval", "update_tolerance", "gravity", "settle_tolerance"});
  if (has_trajectory_) {
    if (const YAML::Node n = t["t_end"]; n.IsDefined())
      fail(n, p + ".t_end",
           "not allowed with a trajectory: the simulated time is the move (" +
               short_number(move_duration_) +
               " s) plus settle_window (default 0.5 s); set settle_window instead");
    for (const char* k : {"loads", "initial", "outputs", "snapshot_every", "control_velocities"})
      if (const YAML::Node n = t[k]; n.IsDefined())
        fail(n, p + "." + k,
             "not used along a trajectory (the load is the inertia of the rigid motion and "
             "gravity, the output the platform's deviation from the path)");
  } else {
    for (const char* k :
         {"settle_window", "update_interval", "update_tolerance", "gravity", "settle_tolerance"})
      if (const YAML::Node n = t[k]; n.IsDefined())
        fail(n, p + "." + k,
             "only along a trajectory (a family file's 'trajectory:', docs/model-format.md)");
  }
}

/// `method: ida | cvode | modal` (not modal along a trajectory).
void Reader::read_transient_method(const YAML::Node& t, const std::string& p,
                                   TransientSettings& s) const {
  const YAML::Node m = t["method"];
  if (!m.IsDefined()) return;
  s.integrator.method =
      *parse_transient_method(choice(m, p + ".method", {"ida", "cvode", "modal"}));
  if (has_trajectory_ && s.integrator.method == TransientMethod::modal)
    fail(m, p + ".method",
         "'modal' is not available along a trajectory (K and M change along the path): use "
         "ida or cvode");
}

/// Along a trajectory: settle_window (the time span is the move plus it), gravity and
/// settle_tolerance.
void Reader::read_trajectory_span(const YAML::Node& t, const std::string& p,
                                  TransientSettings& s) const {
  if (const YAML::Node n = t["settle_window"]; n.IsDefined())
    s.settle_window = non_negative(n, p + ".settle_window");
  s.integrator.t_end = move_duration_ + s.settle_window;
  if (!(s.integrator.t_end > 0.0))
    fail(t["settle_window"].IsDefined() ? t["settle_window"] : t, p + ".settle_window",
         "the move takes 0 s (its end is its start): settle_window must be positive");
  if (const YAML::Node n = t["gravity"]; n.IsDefined()) s.gravity = vec3(n, p + ".gravity");
  if (const YAML::Node n = t["settle_tolerance"]; n.IsDefined())
    s.settle_tolerance = positive(n, p + ".settle_tolerance");
}

/// The time span (t_end, or the move plus settle_window), dt_out, update_interval,
/// update_tolerance, and the trajectory's gravity and settle_tolerance; the number of output
/// times is bounded.
void Reader::read_transient_times(const YAML::Node& t, const std::string& p,
                                  TransientSettings& s) const {
  TransientOptions& o = s.integrator;
  if (has_trajectory_) read_trajectory_span(t, p, s);
  if (const YAML::Node n = t["t_end"]; n.IsDefined()) o.t_end = positive(n, p + ".t_end");
  const std::string t_end_name =
      has_trajectory_ ? "the move plus settle_window" : std::string("t_end");
  if (const YAML::Node n = t["dt_out"]; n.IsDefined()) {
    o.dt_out = positive(n, p + ".dt_out");
    if (o.t_end > 0.0 && o.dt_out > o.t_end)
      fail(n, p + ".dt_out",
           "must not exceed " + t_end_name + " (" + short_number(o.t_end) + " s), got " +
               n.Scalar());
  }
  if (const YAML::Node n = t["update_interval"]; n.IsDefined()) {
    s.update_interval = positive(n, p + ".update_interval");
    const double count = std::floor(o.t_end / s.update_interval) + 1.0;
    if (count > 1e6)
      fail(n, p + ".update_interval",
           "gives " + short_number(count) + " updates of K and M over " + short_number(o.t_end) +
               " s (at most 1,000,000)");
  }
  if (const YAML::Node n = t["update_tolerance"]; n.IsDefined())
    s.update_tolerance = non_negative(n, p + ".update_tolerance");
  if (o.t_end > 0.0) {
    const double dt = o.dt_out > 0.0 ? o.dt_out : o.t_end / 1000.0;
    const double count = transient_output_times(o.t_end, dt);
    if (!(count <= static_cast<double>(kMaxTransientOutputTimes)))
      fail(t["dt_out"].IsDefined() ? t["dt_out"] : t, p + ".dt_out",
           "t_end / dt_out = " + short_number(o.t_end) + " s / " + short_number(dt) + " s gives " +
               short_number(count) + " output times (at most " +
               std::to_string(kMaxTransientOutputTimes) + ")");
  }
  if (o.t_end > kMaxTransientEndTime) {
    const char* k = t["t_end"].IsDefined() ? "t_end" : "settle_window";
    fail(t[k].IsDefined() ? t[k] : t, p + "." + k,
         "the simulated time " + short_number(o.t_end) + " s is longer than the maximum of " +
             short_number(kMaxTransientEndTime) +
             " s (the integrator follows the structure's vibration periods; check the units: s)");
  }
}

/// The integrator's tolerances and step, the modes, snapshot_every and damping (their ranges
/// checked by validate_integrator()).
void Reader::read_transient_solver(const YAML::Node& t, const std::string& p,
                                   TransientSettings& s) const {
  TransientOptions& o = s.integrator;
  if (const YAML::Node n = t["rtol"]; n.IsDefined()) o.rtol = positive(n, p + ".rtol");
  if (const YAML::Node n = t["atol"]; n.IsDefined()) o.atol = positive(n, p + ".atol");
  if (const YAML::Node n = t["max_step"]; n.IsDefined())
    o.max_step = non_negative(n, p + ".max_step");
  if (const YAML::Node n = t["control_velocities"]; n.IsDefined())
    o.control_velocities = boolean(n, p + ".control_velocities");
  if (const YAML::Node n = t["modes"]; n.IsDefined()) {
    const long v = integer(n, p + ".modes");
    // modes: 0 is refused for every method (TransientOptions needs modes only for some).
    if (v < 1) fail(n, p + ".modes", "must be at least 1, got " + n.Scalar());
    o.modes = static_cast<int>(v);
    s.modes_given = true;
    s.modes_where = where(n, p + ".modes");
  }
  if (const YAML::Node n = t["snapshot_every"]; n.IsDefined()) {
    const long v = integer(n, p + ".snapshot_every");
    if (v < 1) fail(n, p + ".snapshot_every", "must be at least 1, got " + n.Scalar());
    o.snapshot_every = static_cast<int>(v);
  }
  if (const YAML::Node n = t["damping"]; n.IsDefined()) o.damping = damping(n, p + ".damping");
}

/// What moves the structure: `initial: rest | {static: case}` and `loads: [{load, history}]`
/// (one of them, unless along a trajectory).
void Reader::read_transient_loads(const YAML::Node& t, const std::string& p,
                                  TransientSettings& s) const {
  if (const YAML::Node n = t["initial"]; n.IsDefined()) {
    const std::string ip = p + ".initial";
    if (n.IsScalar()) {
      choice(n, ip, {"rest"});
    } else {
      expect_map(n, ip, "rest or {static: load case}");
      check_keys(n, ip, {"static"});
      const YAML::Node c = required(n, "static", ip);
      s.initial_static = load_case_ref(c, ip + ".static");
    }
  }
  if (const YAML::Node l = t["loads"]; l.IsDefined()) {
    const std::string lp = p + ".loads";
    expect_list(l, lp, "a list of {load, history}");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const YAML::Node e = l[i];
      const std::string ep = item(lp, i);
      expect_map(e, ep, "a map {load: case, history: ...}");
      check_keys(e, ep, {"load", "history"});
      TransientLoadSpec spec;
      spec.load = load_case_ref(required(e, "load", ep), ep + ".load");
      if (const YAML::Node h = e["history"]; h.IsDefined())
        spec.history = history(h, ep + ".history");
      s.loads.push_back(std::move(spec));
    }
  }
  if (s.loads.empty() && s.initial_static.empty() && !has_trajectory_)
    fail(t, p + ".loads",
         "nothing would move: give 'loads' (a list of {load, history}) or 'initial: {static: "
         "case}'");
}

/// Warnings: a history that starts after t_end, a harmonic load sampled too coarsely.
void Reader::warn_about_histories(const YAML::Node& t, const std::string& p,
                                  const TransientSettings& s) {
  const TransientOptions& o = s.integrator;
  for (std::size_t i = 0; i < s.loads.size(); ++i) {
    const LoadHistory& h = s.loads[i].history;
    const bool late = h.kind != LoadHistory::Kind::constant && h.kind != LoadHistory::Kind::table &&
                      o.t_end > 0.0 && h.t0 >= o.t_end;
    if (late)
      warn(t["loads"][i], item(p + ".loads", i),
           "the history starts at t0 = " + short_number(h.t0) +
               " s, not before t_end = " + short_number(o.t_end) + " s: the load never acts");
    if (h.kind == LoadHistory::Kind::harmonic && o.t_end > 0.0) {
      const double dt = o.dt_out > 0.0 ? o.dt_out : o.t_end / 1000.0;
      if (h.frequency_hz * dt > 0.25)
        warn(t["loads"][i], item(p + ".loads", i),
             "dt_out = " + short_number(dt) + " s gives fewer than 4 output points per period of " +
                 short_number(h.frequency_hz) +
                 " Hz (the integration is accurate, the record "
                 "is coarse)");
    }
  }
}

/// `outputs: [node or body, ...]`, or the default ones (none along a trajectory).
void Reader::read_transient_outputs(const YAML::Node& t, const std::string& p,
                                    TransientSettings& s) {
  if (const YAML::Node o = t["outputs"]; o.IsDefined()) {
    const std::string op = p + ".outputs";
    expect_list(o, op, "a list of node or rigid body names");
    if (o.size() == 0) fail(o, op, "give at least one node or rigid body");
    for (std::size_t i = 0; i < o.size(); ++i) {
      const std::string kp = item(op, i);
      const DofOwner owner = owner_ref(o[i], kp, false);
      const std::string name = o[i].Scalar();
      if (contains(s.outputs, name)) fail(o[i], kp, "'" + name + "' listed twice");
      s.outputs.push_back(name);
      s.output_owners.push_back(owner);
    }
  } else if (!has_trajectory_) {
    default_outputs(s);
  }
}

/// At most kMaxTransientRecordedValues values (6 x outputs x output times).
void Reader::check_recorded_values(const YAML::Node& t, const std::string& p,
                                   const TransientSettings& s) const {
  const TransientOptions& o = s.integrator;
  if (!(o.t_end > 0.0)) return;
  const double dt = o.dt_out > 0.0 ? o.dt_out : o.t_end / 1000.0;
  const double times = transient_output_times(o.t_end, dt);
  const double values = 6.0 * static_cast<double>(s.outputs.size()) * times;
  if (values > static_cast<double>(kMaxTransientRecordedValues))
    fail(t["outputs"].IsDefined() ? t["outputs"] : t, p + ".outputs",
         std::to_string(s.outputs.size()) + " outputs at " +
             std::to_string(static_cast<long long>(
                 std::min(times, static_cast<double>(kMaxTransientOutputTimes)))) +
             " output times are " + short_number(values) + " recorded values (at most " +
             std::to_string(kMaxTransientRecordedValues) + "; fewer outputs or a larger dt_out)");
}

void Reader::validate_integrator(const YAML::Node& t, const std::string& p,
                                 const TransientSettings& s) const {
  TransientOptions o = s.integrator;
  // Not given: --t-end supplies it (and effective_transient checks the times then).
  if (!(o.t_end > 0.0)) o.t_end = o.dt_out > 0.0 ? o.dt_out : 1.0;
  if (!(o.dt_out > 0.0)) o.dt_out = o.t_end / 1000.0;
  validated(t, p, [&] { o.validate(); });
}

void Reader::default_outputs(TransientSettings& s) {
  auto add = [&](const std::string& case_name) {
    const auto idx = model().find_load_case(case_name);
    if (!idx) return;
    for (const PointLoad& pl : model().load_cases()[*idx].loads) {
      const std::string n = model().owner_name(pl.target);
      if (!contains(s.outputs, n)) {
        s.outputs.push_back(n);
        s.output_owners.push_back(pl.target);
      }
    }
  };
  if (!s.initial_static.empty()) add(s.initial_static);
  for (const auto& l : s.loads) add(l.load);
  if (s.outputs.empty()) {
    for (const auto& n : out_.user_nodes) {
      s.outputs.push_back(n);
      s.output_owners.push_back(DofOwner::node(*model().find_node(n)));
    }
    for (const auto& b : body_names_) {
      s.outputs.push_back(b);
      s.output_owners.push_back(DofOwner::body(*model().find_body(b)));
    }
  }
}

std::string Reader::load_case_ref(const YAML::Node& n, const std::string& key) const {
  const std::string name = text(n, key);
  if (!contains(load_names_, name)) {
    std::string hint = suggestion(name, load_names_);
    if (hint.empty())
      hint = load_names_.empty() ? " (the model has no load cases: add them under 'loads')"
                                 : " (load cases: " + list_names(load_names_) + ")";
    fail(n, key, "unknown load case '" + name + "'" + hint);
  }
  return name;
}

Damping Reader::damping(const YAML::Node& n, const std::string& key) const {
  Damping d;
  if (n.IsScalar()) {
    choice(n, key, {"none"});
    return d;
  }
  expect_map(n, key, "none, {rayleigh: [alpha, beta]} or {modal: ratio}");
  check_keys(n, key, {"rayleigh", "modal"});
  if (n.size() != 1) fail(n, key, "give one of 'rayleigh' or 'modal'");
  if (const YAML::Node r = n["rayleigh"]; r.IsDefined()) {
    const std::string rp = key + ".rayleigh";
    const auto v = numbers(r, rp, 2);
    if (v[0] < 0.0) fail(r[0], item(rp, 0), "alpha (1/s) must not be negative");
    if (v[1] < 0.0) fail(r[1], item(rp, 1), "beta (s) must not be negative");
    d.kind = Damping::Kind::rayleigh;
    d.alpha = v[0];
    d.beta = v[1];
  } else {
    const YAML::Node m = n["modal"];
    d.kind = Damping::Kind::modal;
    d.ratio = number(m, key + ".modal");  // in [0, 10): TransientOptions::validate
  }
  return d;
}

/// A start time t0 >= 0.
double Reader::start_time(const YAML::Node& n, const std::string& key) const {
  const double v = non_negative(n, key);
  return v;
}

/// `history`: step | constant, or a map of one kind {step|ramp|harmonic|impulse|table: ...}.
LoadHistory Reader::history(const YAML::Node& n, const std::string& key) const {
  LoadHistory h;
  const Names kinds = {"step", "constant", "ramp", "harmonic", "impulse", "table"};
  if (n.IsScalar()) {
    if (contains({"ramp", "harmonic", "impulse", "table"}, n.Scalar()))
      fail(n, key,
           "'" + n.Scalar() +
               "' needs its parameters: {ramp: duration}, {harmonic: {f_hz, "
               "phase, t0}}, {impulse: duration}, {table: file.csv}");
    const std::string v = choice(n, key, {"step", "constant"});
    h.kind = v == "constant" ? LoadHistory::Kind::constant : LoadHistory::Kind::step;
    return h;
  }
  expect_map(n, key, "step, constant, or a map {step|ramp|harmonic|impulse|table: ...}");
  check_keys(n, key, kinds);
  if (n.size() != 1)
    fail(n, key, "give one history kind (step, constant, ramp, harmonic, impulse or table)");
  const std::string kind = n.begin()->first.Scalar();
  history_parameters(n.begin()->second, kind, join(key, kind), h);
  return h;
}

/// The parameters of a history of the given kind (the value of its one key `kp`).
void Reader::history_parameters(const YAML::Node& v, const std::string& kind, const std::string& kp,
                                LoadHistory& h) const {
  if (kind == "constant") {
    fail(v, kp, "'constant' takes no value: write 'history: constant'");
  } else if (kind == "step") {
    h.kind = LoadHistory::Kind::step;
    h.t0 = start_time(v, kp);
  } else if (kind == "ramp" || kind == "impulse") {
    h.kind = kind == "ramp" ? LoadHistory::Kind::ramp : LoadHistory::Kind::impulse;
    const std::string what = kind == "ramp" ? "the rise time" : "the pulse length";
    if (v.IsMap()) {
      check_keys(v, kp, {"duration", "t0"});
      h.duration = positive(required(v, "duration", kp), kp + ".duration");
      if (const YAML::Node t0 = v["t0"]; t0.IsDefined()) h.t0 = start_time(t0, kp + ".t0");
    } else {
      if (!v.IsScalar())
        fail(v, kp, "expected " + what + " in s, or {duration, t0}, got " + describe(v));
      h.duration = positive(v, kp);
    }
  } else if (kind == "harmonic") {
    h.kind = LoadHistory::Kind::harmonic;
    expect_map(v, kp, "a map {f_hz, phase, t0}");
    check_keys(v, kp, {"f_hz", "phase", "t0"});
    h.frequency_hz = positive(required(v, "f_hz", kp), kp + ".f_hz");
    if (const YAML::Node ph = v["phase"]; ph.IsDefined()) h.phase = number(ph, kp + ".phase");
    if (const YAML::Node t0 = v["t0"]; t0.IsDefined()) h.t0 = start_time(t0, kp + ".t0");
  } else {
    h.kind = LoadHistory::Kind::table;
    const std::string name = text(v, kp);
    read_history_table(*this, v, kp, name, h);
  }
}

}  // namespace pkmfe::detail
