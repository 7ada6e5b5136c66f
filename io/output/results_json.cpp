#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/results_json.hpp>

namespace pkmfe {

namespace {

using nlohmann::json;
// Keys in insertion order, so that results.json reads in the order of the contract.
using ojson = nlohmann::ordered_json;

ojson vec(const Vec6& v) {
  ojson a = ojson::array();
  for (int i = 0; i < 6; ++i) a.push_back(v(i));
  return a;
}

/// The integrator counters of a transient or trajectory run.
ojson stats_json(const TransientStats& t) {
  ojson stats;
  stats["steps"] = t.steps;
  stats["rhs_evals"] = t.rhs_evals;
  stats["setups"] = t.setups;
  stats["solves"] = t.solves;
  stats["error_test_fails"] = t.error_test_fails;
  stats["nonlinear_fails"] = t.nonlinear_fails;
  stats["modes"] = t.modes;
  stats["wall_s"] = t.wall_s;
  return stats;
}

ojson mat(const Mat6& m) {
  ojson a = ojson::array();
  for (int r = 0; r < 6; ++r) {
    ojson row = ojson::array();
    for (int c = 0; c < 6; ++c) row.push_back(m(r, c));
    a.push_back(row);
  }
  return a;
}

ojson named(const std::vector<NamedVec6>& items) {
  ojson o = ojson::object();
  for (const auto& it : items) o[it.name] = vec(it.value);
  return o;
}

/// "model": the counts and mobility.
ojson model_json(const ModelSummary& m) {
  ojson model;
  model["name"] = m.name;
  model["nodes"] = m.nodes;
  model["dofs"] = m.dofs;
  model["mobility"] = m.mobility;
  model["full_dofs"] = m.full_dofs;
  model["user_nodes"] = m.user_nodes;
  model["beams"] = m.members;
  model["beam_elements"] = m.beam_elements;
  model["rigid_bodies"] = m.bodies;
  model["joints"] = m.joints;
  model["constraint_rows"] = m.constraint_rows;
  model["redundant_constraints"] = m.redundant_constraints;
  model["free_directions"] = m.free_directions;
  const MobilityCount& c = m.mobility_count;
  if (c.ok()) {
    ojson count{{"links", c.links},
                {"joints", c.joints},
                {"joint_freedoms", c.joint_freedoms},
                {"grubler_kutzbach", c.grubler_kutzbach},
                {"planar", c.planar},
                {"constraint_rows", c.constraint_rows},
                {"rank", c.rank},
                {"mobility", c.mobility},
                {"redundant", c.redundant()},
                {"redundant_rows", c.redundant_rows},
                {"redundant_joints", c.redundant_joints}};
    if (c.planar) count["grubler_kutzbach_planar"] = c.grubler_kutzbach_planar;
    model["mobility_count"] = count;
  } else {
    model["mobility_count"] = {{"status", to_string(c.status)}, {"message", c.message}};
  }
  return model;
}

/// "static": per load case, displacements, reactions, joint coordinates and wrenches.
ojson statics_json(const std::vector<StaticCaseReport>& statics) {
  ojson st = ojson::object();
  for (const auto& c : statics) {
    ojson lc;
    lc["displacements"] = named(c.displacements);
    lc["bodies"] = named(c.bodies);
    lc["reactions"] = named(c.reactions);
    ojson joints = ojson::object();
    for (const auto& [name, theta] : c.joints) joints[name] = theta;
    lc["joints"] = joints;
    lc["joint_wrenches"] = named(c.joint_wrenches);
    lc["strain_energy_J"] = c.strain_energy;
    st[c.name] = lc;
  }
  return st;
}

/// {"status": ..., "message": ...}: an analysis that failed, in place of its results.
ojson failure_json(const FailedAnalysis& f) {
  ojson o;
  o["status"] = to_string(f.status);
  o["message"] = f.message;
  return o;
}

/// "modal": frequencies, eigenvalues, residuals, and the mode shapes when asked for.
ojson modal_json(const SolveReport& r, bool include_modes) {
  ojson mo;
  mo["frequencies_hz"] = r.modal->frequencies_hz;
  mo["eigenvalues_rad2_s2"] = r.modal->eigenvalues;
  mo["residuals"] = r.modal->residuals;
  mo["dense"] = r.modal->dense;
  if (include_modes && !r.modal->shapes.empty()) {
    ojson modes = ojson::array();
    for (std::size_t k = 0; k < r.modal->shapes.size(); ++k) {
      const ModeShape& s = r.modal->shapes[k];
      ojson md;
      md["frequency_hz"] = k < r.modal->frequencies_hz.size() ? r.modal->frequencies_hz[k] : 0.0;
      ojson nodes = ojson::object(), bodies = ojson::object();
      const std::size_t nn = std::min(s.nodes.size(), r.node_names.size());
      for (std::size_t i = 0; i < nn; ++i) nodes[r.node_names[i]] = vec(s.nodes[i]);
      const std::size_t nb = std::min(s.bodies.size(), r.body_names.size());
      for (std::size_t b = 0; b < nb; ++b) bodies[r.body_names[b]] = vec(s.bodies[b]);
      md["displacements"] = nodes;
      md["bodies"] = bodies;
      modes.push_back(md);
    }
    mo["modes"] = modes;
  }
  return mo;
}

/// "cartesian_stiffness": the target, K and C.
ojson cartesian_json(const CartesianReport& c) {
  ojson cs;
  cs[c.body ? "body" : "node"] = c.target;
  cs["K"] = mat(c.K);
  cs["C"] = mat(c.C);
  return cs;
}

/// "transient": the histories by output name, the energies, the settings and the counters.
ojson transient_json(const TransientReport& t) {
  ojson tr;
  tr["time_s"] = t.time_s;
  ojson disp = ojson::object(), vel = ojson::object();
  for (const auto& o : t.outputs) {
    ojson d = ojson::array(), v = ojson::array();
    for (const Vec6& u : o.displacement) d.push_back(vec(u));
    for (const Vec6& u : o.velocity) v.push_back(vec(u));
    disp[o.name] = std::move(d);
    vel[o.name] = std::move(v);
  }
  tr["displacements"] = std::move(disp);
  tr["velocities"] = std::move(vel);
  ojson energy;
  energy["kinetic"] = t.kinetic;
  energy["strain"] = t.strain;
  energy["load_power"] = t.load_power;
  tr["energy"] = std::move(energy);
  tr["method"] = t.method;
  tr["damping"] = t.damping;
  tr["initial"] = t.initial;
  tr["t_end"] = t.t_end;
  tr["dt_out"] = t.dt_out;
  tr["rtol"] = t.rtol;
  tr["atol"] = t.atol;
  tr["max_step"] = t.max_step;
  tr["control_velocities"] = t.control_velocities;
  ojson loads = ojson::array();
  for (const auto& [name, history] : t.loads) {
    ojson l;
    l["load"] = name;
    l["history"] = history;
    loads.push_back(l);
  }
  tr["loads"] = std::move(loads);
  ojson outputs = ojson::array();
  for (const auto& o : t.outputs) {
    ojson e;
    e[o.body ? "body" : "node"] = o.name;
    outputs.push_back(e);
  }
  tr["outputs"] = std::move(outputs);
  tr["stats"] = stats_json(t.stats);
  return tr;
}

/// "trajectory": the path, the deviation, the energies, the summary, settings and counters.
ojson trajectory_json(const TrajectoryReport& t) {
  ojson tr;
  tr["description"] = t.description;
  tr["time_s"] = t.time_s;
  ojson path = ojson::array(), dev = ojson::array();
  for (const Vec3& p : t.path) path.push_back(ojson::array({p.x(), p.y(), p.z()}));
  for (const Vec6& u : t.deviation) dev.push_back(vec(u));
  tr["path"] = std::move(path);
  tr["deviation"] = std::move(dev);
  ojson energy;
  energy["kinetic"] = t.kinetic;
  energy["strain"] = t.strain;
  tr["energy"] = std::move(energy);
  ojson sum;
  sum["move_end_s"] = t.move_end;
  sum["peak_deviation_m"] = t.peak_deviation;
  sum["peak_time_s"] = t.peak_time;
  sum["residual_amplitude_m"] = t.residual_amplitude;
  sum["settling_time_s"] = t.settling_time ? ojson(*t.settling_time) : ojson(nullptr);
  sum["end_static_m"] = ojson::array({t.end_static.x(), t.end_static.y(), t.end_static.z()});
  sum["updates"] = t.updates;
  sum["rebuilds"] = t.rebuilds;
  tr["summary"] = std::move(sum);
  ojson set;
  set["method"] = t.method;
  set["damping"] = t.damping;
  set["settle_window"] = t.settle_window;
  set["t_end"] = t.t_end;
  set["dt_out"] = t.dt_out;
  set["update_interval"] = t.update_interval;
  set["rtol"] = t.rtol;
  set["atol"] = t.atol;
  set["max_step"] = t.max_step;
  set["gravity"] = ojson::array({t.gravity.x(), t.gravity.y(), t.gravity.z()});
  set["settle_tolerance"] = t.settle_tolerance;
  tr["settings"] = std::move(set);
  tr["stats"] = stats_json(t.stats);
  return tr;
}

/// "meta": version, models, input and its hash, threads, timings, warnings.
/// A number, or null when not finite.
ojson number_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

/// The kinematics of a family file's pose (docs/indices.md): the pose, the actuator values,
/// J_inv, kappa, the indices and the singularity distances.
ojson kinematics_json(const KinematicIndices& k) {
  ojson rotation = ojson::array();
  for (int i = 0; i < 3; ++i)
    rotation.push_back({k.pose.rotation(i, 0), k.pose.rotation(i, 1), k.pose.rotation(i, 2)});
  const Vec3& x = k.pose.position;
  ojson j{{"status", to_string(k.status)},
          {"message", k.message},
          {"pose", {{"position", {x.x(), x.y(), x.z()}}, {"rotation", rotation}}}};
  ojson act = ojson::object();
  for (std::size_t i = 0; i < k.actuator_names.size(); ++i)
    act[k.actuator_names[i]] =
        static_cast<int>(i) < k.actuators.size() ? number_or_null(k.actuators(i)) : ojson();
  j["actuators"] = act;
  j["task"] = k.task;
  if (!k.ok()) return j;
  ojson jinv = ojson::array();
  for (int i = 0; i < k.inverse_jacobian.rows(); ++i) {
    ojson row = ojson::array();
    for (int c = 0; c < k.inverse_jacobian.cols(); ++c)
      row.push_back(number_or_null(k.inverse_jacobian(i, c)));
    jinv.push_back(row);
  }
  const KinematicMeasures& m = k.measures;
  j["inverse_jacobian"] = jinv;
  j["homogenising_length"] = number_or_null(k.homogenising_length);
  j["singular_values"] = std::vector<double>(k.singular_values.data(),
                                             k.singular_values.data() + k.singular_values.size());
  j["condition_number"] = number_or_null(m.condition_number);
  j["indices"] = {{"manipulability", number_or_null(m.manipulability)},
                  {"inverse_condition", number_or_null(m.inverse_condition)},
                  {"dexterity", number_or_null(m.dexterity)},
                  {"displacement_sensitivity", number_or_null(m.displacement_sensitivity)},
                  {"rotation_sensitivity", number_or_null(m.rotation_sensitivity)}};
  j["singularity"] = {
      {"direct",
       {{"distance", number_or_null(m.direct_distance)}, {"singular", m.direct_singular}}},
      {"inverse",
       {{"distance", number_or_null(m.inverse_distance)}, {"singular", m.inverse_singular}}},
      {"constraint", k.constraint_available
                         ? ojson{{"distance", number_or_null(m.constraint_distance)},
                                 {"singular", m.constraint_singular}}
                         : ojson("not available")}};
  return j;
}

ojson meta_json(const SolveReport& r) {
  ojson meta;
  meta["version"] = r.version;
  meta["formulation"] = to_string(r.system.formulation);
  meta["mass"] = to_string(r.system.mass);
  meta["beam"] = to_string(r.system.beam);
  meta["input"] = r.model.source;
  meta["input_sha256"] = r.sha256;
  ojson parameters = ojson::object();  // the resolved values used, SI units
  for (const auto& [name, value] : r.parameters) parameters[name] = value;
  meta["parameters"] = parameters;
  meta["threads"] = r.threads;
  ojson timings = ojson::object();
  for (const auto& [name, sec] : r.timings_s) timings[name] = sec;
  meta["timings_s"] = timings;
  meta["warnings"] = r.warnings;
  return meta;
}

}  // namespace

std::string results_json(const SolveReport& r, bool include_modes) {
  // Each analysis: its results, or {"status", "message"} when it failed (a static load case
  // that failed: that entry under "static").
  const auto failure = [&r](const std::string& section) -> const FailedAnalysis* {
    for (const auto& f : r.failures)
      if (f.section == section) return &f;
    return nullptr;
  };
  ojson root;
  root["model"] = model_json(r.model);
  if (!r.statics.empty() || failure("static")) {
    ojson st = statics_json(r.statics);
    for (const auto& f : r.failures)
      if (f.section == "static") st[f.load_case] = failure_json(f);
    root["static"] = std::move(st);
  }
  if (const FailedAnalysis* f = failure("modal")) root["modal"] = failure_json(*f);
  if (r.modal) root["modal"] = modal_json(r, include_modes);
  if (const FailedAnalysis* f = failure("cartesian_stiffness"))
    root["cartesian_stiffness"] = failure_json(*f);
  if (r.cartesian) root["cartesian_stiffness"] = cartesian_json(*r.cartesian);
  if (r.transient) root["transient"] = transient_json(*r.transient);
  if (r.trajectory) root["trajectory"] = trajectory_json(*r.trajectory);
  if (r.kinematics) root["kinematics"] = kinematics_json(*r.kinematics);
  root["meta"] = meta_json(r);
  return root.dump(2, ' ', false, ojson::error_handler_t::replace) + "\n";
}

std::string write_results_json(const SolveReport& report, const std::string& dir,
                               bool include_modes) {
  const std::string path = (std::filesystem::path(dir) / "results.json").string();
  write_file_atomic(path, results_json(report, include_modes));
  return path;
}

}  // namespace pkmfe
