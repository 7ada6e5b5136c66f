#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <pkmfe/io/output/results_csv.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/output/vtk.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/version.hpp>
#include <set>

namespace pkmfe {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt(double v, const char* f = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string fmt3(const Vec3& v, const char* f = "%.4g") {
  return "[" + fmt(v.x(), f) + ", " + fmt(v.y(), f) + ", " + fmt(v.z(), f) + "]";
}

}  // namespace

ModelSummary summarize(const ModelFile& file, const System& sys, const MobilityResult& mob) {
  const Model& m = file.model;
  ModelSummary s;
  s.name = m.name;
  s.source = file.source;
  s.mobility_count = pkmfe::mobility_count(m);
  s.nodes = static_cast<int>(m.nodes().size());
  s.user_nodes = static_cast<int>(file.user_nodes.size());
  std::set<std::string> members;
  for (const auto& b : m.beams()) members.insert(b.member);
  s.members = static_cast<int>(members.size());
  s.beam_elements = static_cast<int>(m.beams().size());
  s.bodies = static_cast<int>(m.bodies().size());
  for (const auto& b : m.bodies()) s.fixed_bodies += b.fixed ? 1 : 0;
  s.joints = static_cast<int>(m.joints().size());
  s.springs = static_cast<int>(m.springs().size());
  s.supports = static_cast<int>(m.supports().size());
  s.point_masses = static_cast<int>(m.point_masses().size());
  s.load_cases = static_cast<int>(m.load_cases().size());
  s.full_dofs = sys.full_dofs();
  s.dofs = sys.reduced_dofs();
  s.constraint_rows = sys.constraints().rows;
  s.redundant_constraints = sys.constraints().redundant;
  s.mobility = mob.mobility;
  s.mobility_summary = mob.summary();
  for (const auto& fd : mob.free) {
    std::string line;
    for (const auto& c : fd.components) line += (line.empty() ? "" : ", ") + c;
    s.free_directions.push_back(line);
  }
  for (int j = 0; j < s.joints; ++j) {
    const Joint& jt = m.joints()[j];
    ModelSummary::JointLine jl;
    jl.name = jt.name;
    jl.type = to_string(jt.type);
    if (jt.type == JointType::flexure && jt.flexure_real) jl.type = "flexure (real)";
    jl.node_a = m.nodes()[jt.node_a].name;
    jl.node_b = m.nodes()[jt.node_b].name;
    const auto names = joint_coordinate_names(m.joint_matrix(j));
    for (std::size_t k = 0; k < names.size(); ++k) {
      const Actuation a = k < jt.actuation.size() ? jt.actuation[k] : Actuation::passive;
      std::string c = names[k] + " " + to_string(a);
      if (a == Actuation::elastic && k < jt.actuator_stiffness.size())
        c += " " + fmt(jt.actuator_stiffness[k]);
      jl.coordinates.push_back(c);
    }
    s.joint_lines.push_back(jl);
  }
  return s;
}

ModelSummary inspect_model(const ModelFile& file) {
  System sys(file.model, file.analysis.system);
  const MobilityResult mob = mobility_of(sys);
  return summarize(file, sys, mob);
}

SolveReport report_of(const ModelFile& file) {
  const AnalysisSettings& a = file.analysis;
  SolveReport rep;
  rep.version = version_string;
  rep.system = a.system;
  rep.sha256 = file.sha256;
  rep.parameters = file.parameters;
  rep.warnings = file.warnings;
  for (const auto& n : file.model.nodes()) rep.node_names.push_back(n.name);
  for (const auto& b : file.model.bodies()) rep.body_names.push_back(b.name);
  if (file.family && file.family->family)
    rep.kinematics = pose_kinematics(*file.family->family, file.family->pose, file.model);
  return rep;
}

ModeShape mode_shape(const System& sys, const Model& model, const VecX& x) {
  ModeShape s;
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    s.nodes.push_back(x.segment<6>(sys.dof(DofOwner::node(static_cast<int>(i)), 0)));
  for (std::size_t b = 0; b < model.bodies().size(); ++b)
    s.bodies.push_back(x.segment<6>(sys.dof(DofOwner::body(static_cast<int>(b)), 0)));
  return s;
}

namespace {

/// Throws InputError when a modal analysis asks for as many modes as independent dofs or more.
void check_mode_count(const ModelFile& file, const RunOptions& options, int modes,
                      const System& sys) {
  const AnalysisSettings& a = file.analysis;
  if (modes <= sys.reduced_dofs()) return;
  const std::string where = options.modes > 0 ? file.source + ": --modes" : a.modes_where;
  throw InputError(where + ": " + std::to_string(modes) +
                   " modes requested but the model has only " + std::to_string(sys.reduced_dofs()) +
                   " independent dofs (modes must be at most the number of independent dofs)");
}

/// Records a failed analysis in the report (its message prefixed with the file).
void record_failure(SolveReport& rep, std::string section, std::string load_case, Status status,
                    const std::string& message) {
  rep.failures.push_back({std::move(section), std::move(load_case), status, message});
}

/// The static load case `name`: displacements, reactions, joint coordinates and wrenches, and
/// the loaded nodes' displacements; a failed solve is recorded in rep.failures. Throws
/// InputError for an unknown case.
void static_case(const ModelFile& file, System& sys, const std::string& name, SolveReport& rep) {
  const Model& model = file.model;
  const auto idx = model.find_load_case(name);
  if (!idx)
    throw InputError(file.source + ": analysis.static.loads: unknown load case '" + name + "'");
  const LoadCase& lc = model.load_cases()[*idx];
  const StaticResult r = solve_static(sys, lc);
  if (!r.ok())
    return record_failure(rep, "static", name, r.status,
                          file.source + ": static load case '" + name + "': " + r.message);
  StaticCaseReport c;
  c.name = name;
  c.strain_energy = r.strain_energy;
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    c.displacements.push_back(
        {model.nodes()[i].name, r.displacement(sys, DofOwner::node(static_cast<int>(i)))});
  for (std::size_t b = 0; b < model.bodies().size(); ++b)
    c.bodies.push_back(
        {model.bodies()[b].name, r.displacement(sys, DofOwner::body(static_cast<int>(b)))});
  for (std::size_t k = 0; k < model.supports().size() && k < r.support_reactions.size(); ++k)
    c.reactions.push_back({model.nodes()[model.supports()[k].node].name, r.support_reactions[k]});
  for (std::size_t b = 0; b < model.bodies().size() && b < r.body_reactions.size(); ++b)
    if (model.bodies()[b].fixed)
      c.reactions.push_back({model.bodies()[b].name, r.body_reactions[b]});
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const VecX th = r.joint_coordinates(sys, static_cast<int>(j));
    c.joints.emplace_back(model.joints()[j].name,
                          std::vector<double>(th.data(), th.data() + th.size()));
    if (j < r.joint_wrenches.size())
      c.joint_wrenches.push_back({model.joints()[j].name, r.joint_wrenches[j]});
  }
  std::set<std::string> seen;
  for (const PointLoad& pl : lc.loads) {
    const std::string n = model.owner_name(pl.target);
    if (seen.insert(n).second) c.loaded.push_back({n, r.displacement(sys, pl.target)});
  }
  rep.statics.push_back(std::move(c));
}

/// The `modes` lowest modes (with their shapes when options.mode_shapes) into rep.modal; an
/// eigensolver failure is recorded in rep.failures.
void modal_analysis(const ModelFile& file, System& sys, int modes, const RunOptions& options,
                    SolveReport& rep) {
  const AnalysisSettings& a = file.analysis;
  EigenOptions eo = a.modal;
  eo.modes = modes;
  // A mechanism's K has no factor to share (the shift as given, without the failed attempt).
  eo.reuse_stiffness_factor = a.modal.reuse_stiffness_factor && rep.model.mobility == 0;
  const ModalResult mr = solve_modal(sys, eo);
  if (!mr.ok())
    return record_failure(rep, "modal", "", mr.status,
                          file.source + ": modal analysis: " + mr.message);
  ModalReport m;
  m.dense = mr.dense;
  for (int k = 0; k < mr.frequencies_hz.size(); ++k) {
    m.frequencies_hz.push_back(mr.frequencies_hz(k));
    m.eigenvalues.push_back(mr.eigenvalues(k));
    m.residuals.push_back(k < mr.residuals.size() ? mr.residuals(k) : 0.0);
  }
  if (options.mode_shapes)
    for (int k = 0; k < mr.modes.cols(); ++k)
      m.shapes.push_back(mode_shape(sys, file.model, mr.modes.col(k)));
  rep.modal = std::move(m);
}

/// The Cartesian stiffness and compliance at analysis.cartesian's target into rep.cartesian; a
/// failure is recorded in rep.failures.
void cartesian_analysis(const AnalysisSettings& a, System& sys, SolveReport& rep) {
  const CartesianStiffnessResult cr = cartesian_stiffness(sys, a.cartesian_owner);
  if (!cr.ok())
    return record_failure(rep, "cartesian_stiffness", "", cr.status,
                          a.cartesian_where + ": " + cr.message);
  CartesianReport c;
  c.target = a.cartesian_target;
  c.body = a.cartesian_owner.kind == DofOwner::Kind::body;
  c.K = cr.K;
  c.C = cr.C;
  rep.cartesian = c;
}

/// Throws InputError for too many modes, NumericalError for a mechanism asked for a static or
/// Cartesian analysis (nothing can be computed then but the modes).
void check_can_run(const ModelFile& file, const RunOptions& options, const System& sys,
                   const MobilityResult& mob) {
  const AnalysisSettings& a = file.analysis;
  if (a.run_modal || options.modes > 0)
    check_mode_count(file, options, options.modes > 0 ? options.modes : a.modal.modes, sys);
  if (mob.mobility > 0 && (a.run_static || a.run_cartesian))
    throw NumericalError(file.source + ": the model is a mechanism, " + mob.summary() +
                         " (lock, actuate or support these freedoms; static and Cartesian "
                         "stiffness analyses need a structure)");
}

/// The static cases, the modes and the Cartesian stiffness asked for, each timed; failures are
/// recorded in rep.failures, the later analyses run anyway.
void run_each_analysis(const ModelFile& file, const RunOptions& options, System& sys,
                       SolveReport& rep) {
  const AnalysisSettings& a = file.analysis;
  if (a.run_static) {
    const auto t = Clock::now();
    for (const std::string& name : a.static_loads) static_case(file, sys, name, rep);
    rep.timings_s.emplace_back("static", seconds_since(t));
  }
  if (a.run_modal || options.modes > 0) {
    const auto t = Clock::now();
    modal_analysis(file, sys, options.modes > 0 ? options.modes : a.modal.modes, options, rep);
    rep.timings_s.emplace_back("modal", seconds_since(t));
  }
  if (a.run_cartesian) {
    const auto t = Clock::now();
    cartesian_analysis(a, sys, rep);
    rep.timings_s.emplace_back("cartesian_stiffness", seconds_since(t));
  }
}

}  // namespace

SolveReport run_analyses(const ModelFile& file, const RunOptions& options) {
  const auto t_all = Clock::now();
  const AnalysisSettings& a = file.analysis;
  SolveReport rep = report_of(file);
  rep.threads = options.threads;

  auto t = Clock::now();
  System sys(file.model, a.system);
  rep.timings_s.emplace_back("build", seconds_since(t));
  for (const auto& w : sys.warnings()) rep.warnings.push_back(file.source + ": " + w);

  t = Clock::now();
  const MobilityResult mob = mobility_of(sys);
  rep.timings_s.emplace_back("mobility", seconds_since(t));
  rep.model = summarize(file, sys, mob);
  check_can_run(file, options, sys, mob);

  run_each_analysis(file, options, sys, rep);
  // Nothing to keep: the first failure is the error, as when it stopped the run.
  if (!rep.failures.empty() && rep.statics.empty() && !rep.modal && !rep.cartesian)
    throw NumericalError(rep.failures.front().message);
  rep.transient_skipped = a.has_transient || a.transient.trajectory;
  rep.timings_s.emplace_back("total", seconds_since(t_all));
  return rep;
}

namespace {

/// The summary line of a static case: the first loaded displacements and the largest |u|.
std::string static_line(const StaticCaseReport& c) {
  std::string s;
  s += "static '" + c.name + "':";
  for (std::size_t k = 0; k < c.loaded.size() && k < 3; ++k) {
    const Vec6& u = c.loaded[k].value;
    s += (k ? ";" : "") + std::string(" ") + c.loaded[k].name + " u = " + fmt3(u.head<3>()) +
         " m, r = " + fmt3(u.tail<3>()) + " rad";
  }
  if (c.loaded.size() > 3) s += "; ...";
  double umax = 0.0;
  std::string at;
  for (const auto& d : c.displacements) {
    if (d.value.head<3>().norm() > umax) {
      umax = d.value.head<3>().norm();
      at = d.name;
    }
  }
  s += (c.loaded.empty() ? " " : "; ") + std::string("max |u| ") + fmt(umax) + " m" +
       (at.empty() ? "" : " at " + at) + "\n";
  return s;
}

/// The summary lines of a transient analysis: counts, the first outputs' peaks, energies.
std::string transient_lines(const TransientReport& t) {
  std::string s;
  s += "transient (" + t.method + ", damping " + t.damping + ", from " + t.initial +
       "): " + std::to_string(t.time_s.size()) + " output times over " + fmt(t.t_end) + " s; " +
       std::to_string(t.stats.steps) + " steps, " + std::to_string(t.stats.setups) +
       " factorisations" +
       (t.stats.modes > 0 ? ", " + std::to_string(t.stats.modes) + " modes" : "") + "\n";
  for (std::size_t k = 0; k < t.outputs.size() && k < 3; ++k) {
    const auto& o = t.outputs[k];
    double peak = 0.0, at = 0.0;
    for (std::size_t i = 0; i < o.displacement.size(); ++i) {
      const double u = o.displacement[i].head<3>().norm();
      if (u > peak) {
        peak = u;
        at = i < t.time_s.size() ? t.time_s[i] : 0.0;
      }
    }
    const Vec6 last = o.displacement.empty() ? Vec6::Zero() : o.displacement.back();
    s += "  " + o.name + ": peak |u| " + fmt(peak) + " m at t = " + fmt(at) +
         " s; at t_end u = " + fmt3(last.head<3>()) + " m\n";
  }
  if (t.outputs.size() > 3)
    s += "  ... (" + std::to_string(t.outputs.size() - 3) + " more outputs)\n";
  if (!t.kinetic.empty())
    s += "  energy at t_end: kinetic " + fmt(t.kinetic.back()) + " J, strain " +
         fmt(t.strain.back()) + " J\n";
  return s;
}

/// The summary lines of a trajectory response: the move, the peak, the settling.
std::string trajectory_lines(const TrajectoryReport& t) {
  std::string s;
  s += "trajectory (" + t.method + ", damping " + t.damping + "): " + t.description + "\n";
  s += "  move " + fmt(t.move_end) + " s + settle window " + fmt(t.settle_window) +
       " s: " + std::to_string(t.time_s.size()) + " output times, " + std::to_string(t.updates) +
       " updates of K and M (" + std::to_string(t.rebuilds) + " rebuilds), " +
       std::to_string(t.stats.steps) + " steps, " + std::to_string(t.stats.setups) +
       " factorisations\n";
  s += "  platform: peak deviation " + fmt(t.peak_deviation) + " m at t = " + fmt(t.peak_time) +
       " s (during the move)\n";
  s += "  after the stop: residual amplitude " + fmt(t.residual_amplitude) +
       " m about the static deflection " + fmt3(t.end_static) + " m; settling time " +
       (t.settling_time ? fmt(*t.settling_time) + " s"
                        : std::string("not settled within ") + fmt(t.settle_window) + " s") +
       " (tolerance " + fmt(t.settle_tolerance) + " m)\n";
  return s;
}

}  // namespace

std::string format_summary(const SolveReport& r) {
  const ModelSummary& m = r.model;
  std::string s = "model '" + m.name + "' (" + m.source + "): " + std::to_string(m.nodes) +
                  " nodes, " + std::to_string(m.beam_elements) + " beam elements, " +
                  std::to_string(m.bodies) + " rigid bodies, " + std::to_string(m.joints) +
                  " joints\n";
  s += "dofs: " + std::to_string(m.dofs) + " independent (" + std::to_string(m.full_dofs) +
       " unknowns, " + std::to_string(m.constraint_rows) + " constraint rows, " +
       std::to_string(m.redundant_constraints) + " redundant); " + m.mobility_summary + "\n";
  for (const auto& c : r.statics) s += static_line(c);
  if (r.modal) {
    s += "modal: " + std::to_string(r.modal->frequencies_hz.size()) + " modes (Hz):";
    for (std::size_t k = 0; k < r.modal->frequencies_hz.size() && k < 10; ++k)
      s += " " + fmt(r.modal->frequencies_hz[k]);
    if (r.modal->frequencies_hz.size() > 10) s += " ...";
    s += "\n";
  }
  if (r.cartesian) {
    s += "cartesian stiffness at " + std::string(r.cartesian->body ? "body " : "node ") +
         r.cartesian->target + ": diag K = [";
    for (int i = 0; i < 6; ++i) s += (i ? ", " : "") + fmt(r.cartesian->K(i, i));
    s += "] (N/m, N m/rad)\n";
  }
  for (const auto& f : r.failures)
    s += (f.load_case.empty() ? f.section : f.section + " '" + f.load_case + "'") + ": failed (" +
         to_string(f.status) + "), see the error\n";
  if (r.transient) s += transient_lines(*r.transient);
  if (r.trajectory) s += trajectory_lines(*r.trajectory);
  if (r.transient_skipped)
    s += "transient: not run by 'pkmfe solve'; run 'pkmfe simulate " + m.source + "'\n";
  s += "timings:";
  for (const auto& [name, sec] : r.timings_s) s += " " + name + " " + fmt(sec, "%.3g") + " s,";
  if (!r.timings_s.empty()) s.pop_back();
  s += "\n";
  return s;
}

std::string format_info(const ModelSummary& m, const AnalysisSettings& a) {
  std::string s = "model '" + m.name + "' (" + m.source + ")\n";
  s += "  nodes " + std::to_string(m.nodes) + " (" + std::to_string(m.user_nodes) + " named, " +
       std::to_string(m.nodes - m.user_nodes) + " internal), beams " + std::to_string(m.members) +
       " (" + std::to_string(m.beam_elements) + " elements), rigid bodies " +
       std::to_string(m.bodies) + " (" + std::to_string(m.fixed_bodies) + " fixed), joints " +
       std::to_string(m.joints) + ", springs " + std::to_string(m.springs) + ", supports " +
       std::to_string(m.supports) + ", point masses " + std::to_string(m.point_masses) +
       ", load cases " + std::to_string(m.load_cases) + "\n";
  s += "  dofs: " + std::to_string(m.dofs) + " independent of " + std::to_string(m.full_dofs) +
       " unknowns; " + std::to_string(m.constraint_rows) + " constraint rows (" +
       std::to_string(m.redundant_constraints) + " redundant)\n";
  s += "  " + m.mobility_summary + "\n";
  if (!m.joint_lines.empty()) s += "  joints (free coordinates):\n";
  for (const auto& j : m.joint_lines) {
    s += "    " + j.name + ": " + j.type + " " + j.node_a + " - " + j.node_b + ":";
    if (j.coordinates.empty()) s += " none";
    for (std::size_t k = 0; k < j.coordinates.size(); ++k) s += (k ? ", " : " ") + j.coordinates[k];
    s += "\n";
  }
  s += "  analyses: formulation " + std::string(to_string(a.system.formulation)) + ", mass " +
       to_string(a.system.mass) + ", beam " + to_string(a.system.beam);
  if (a.run_static) {
    s += "; static [";
    for (std::size_t k = 0; k < a.static_loads.size(); ++k)
      s += (k ? ", " : "") + a.static_loads[k];
    s += "]";
  }
  if (a.run_modal) s += "; modal " + std::to_string(a.modal.modes) + " modes";
  if (a.run_cartesian) s += "; cartesian stiffness at " + a.cartesian_target;
  if (a.transient.trajectory) {
    const TransientSettings& t = a.transient;
    s += "; trajectory " + std::string(to_string(t.integrator.method)) + ", move " +
         fmt(t.move_duration) + " s + settle window " + fmt(t.settle_window) +
         " s (pkmfe simulate)";
  } else if (a.has_transient) {
    const TransientSettings& t = a.transient;
    s += "; transient " + std::string(to_string(t.integrator.method)) +
         (t.integrator.t_end > 0.0 ? " to " + fmt(t.integrator.t_end) + " s, "
                                   : " (t_end: --t-end), ") +
         std::to_string(t.loads.size()) + " loads, " + std::to_string(t.outputs.size()) +
         " outputs (pkmfe simulate)";
  }
  s += "\n";
  return s;
}

namespace {

/// The result files of a solve asked for by the command, their paths in writing order.
std::vector<std::string> write_solve_files(const SolveCommand& a, const ModelFile& file,
                                           const SolveReport& report) {
  std::vector<std::string> formats = a.formats;
  if (formats.empty()) formats = {"json", "csv"};
  std::vector<std::string> written;
  for (const auto& f : formats) {
    if (f == "json") {
      written.push_back(write_results_json(report, a.out, a.mode_shapes));
    } else if (f == "csv") {
      for (const auto& p : write_csv(report, a.out)) written.push_back(p);
    }
  }
  if (a.vtk)
    for (const auto& p : write_vtk(file.model, report, a.out)) written.push_back(p);
  return written;
}

}  // namespace

CommandOutcome solve_command(const SolveCommand& a, const Console& c) {
  const CommandStart start = start_command(a.model, a.read, a.out, c);
  const ModelFile& file = start.file;
  const double read_s = start.read_s;
  c.note("read " + std::to_string(file.model.nodes().size()) + " nodes, " +
         std::to_string(file.model.beams().size()) + " beam elements in " + std::to_string(read_s) +
         " s");

  RunOptions ro;
  ro.modes = a.modes;
  ro.threads = a.threads;
  ro.mode_shapes = a.vtk || a.mode_shapes;
  if (a.threads > 1)
    c.note("--threads " + std::to_string(a.threads) +
           " recorded; the solve is single-threaded for now");
  c.note("solving");
  SolveReport report = run_analyses(file, ro);
  std::function<std::vector<std::string>()> write;
  if (!a.out.empty()) write = [&] { return write_solve_files(a, file, report); };
  const CommandOutcome outcome = finish_command(c, file, report, read_s, write);
  // What succeeded is written; each failure is an error line, and the exit code is 1.
  for (const auto& f : report.failures) c.err << "pkmfe: error: " << f.message << "\n";
  return report.failures.empty() ? outcome : CommandOutcome::failed;
}

}  // namespace pkmfe
