#include <pkmfe/io/input/detail/reader.hpp>
#include <pkmfe/io/input/trajectory_yaml.hpp>

namespace pkmfe::detail {

namespace {

/// "position [x, y, z] m, rotation_z a rad" (fewer than 6 dofs) or "..., rpy [r, p, y] rad".
std::string pose_text(const Pose& q, int dof) {
  const Vec3 x = q.position;
  std::string r = "position [" + short_number(x.x()) + ", " + short_number(x.y()) + ", " +
                  short_number(x.z()) + "] m, ";
  if (dof < 6) {
    r += "rotation_z " + short_number(q.rotation_z()) + " rad";
  } else {
    const Vec3 a = q.rpy();
    r += "rpy [" + short_number(a.x()) + ", " + short_number(a.y()) + ", " + short_number(a.z()) +
         "] rad";
  }
  return r;
}

}  // namespace

// ---- family files ---------------------------------------------------------------------------
/// `family: NAME`, `parameters: {name: value}`, `pose: {position, rotation_z | rpy}`,
/// `analysis` and `sweep: {x, y, z: [min, max, step], rotation_z: value or list}`.
void Reader::read_family_file(const YAML::Node& root) {
  check_keys(root, "",
             {"pkmfe", "name", "description", "family", "parameters", "variables", "pose",
              "analysis", "sweep", "trajectory", "optimize"});
  FamilySpec spec;
  const YAML::Node fn = root["family"];
  const std::string fname = text(fn, "family");
  spec.family = guarded(fn, "family", [&] { return std::shared_ptr<Family>(make_family(fname)); });
  read_family_parameters(root, *spec.family, fname);
  spec.pose = spec.family->home_pose();
  if (const YAML::Node pn = root["pose"]; pn.IsDefined()) spec.pose = read_pose(pn, spec.pose);
  build_family_model(root, spec, fname);
  if (const YAML::Node sw = root["sweep"]; sw.IsDefined()) {
    spec.sweep = read_sweep(sw, spec.pose);
    spec.has_sweep = true;
  }
  if (const YAML::Node tn = root["trajectory"]; tn.IsDefined()) read_trajectory_block(tn, spec);
  if (const YAML::Node n = root["analysis"]; n.IsDefined()) {
    read_analysis(n);
  } else if (!spec.has_sweep && !root["trajectory"].IsDefined()) {
    // A sweep computes its default modes and a trajectory its response: else nothing is asked.
    warn(root, "analysis",
         "nothing to solve: the family file has no analysis block and no sweep or trajectory "
         "(pkmfe solve computes nothing at the pose; add 'analysis: {modal: ...}' or a sweep "
         "block, or give pkmfe simulate --t-end)");
  }
  follow_trajectory(spec);
  out_.family = std::move(spec);
}

/// `variables: {name: value}` (free) and `parameters: {name: value}` (each a parameter of the
/// family), numbers or expressions over each other and the family's other parameters; resolved
/// with the --set overrides, then the family parameters written or set are set on it.
void Reader::read_family_parameters(const YAML::Node& root, Family& family,
                                    const std::string& fname) {
  if (const YAML::Node vs = root["variables"]; vs.IsDefined() && !vs.IsNull())
    collect_parameters(vs, "variables", false, {}, fname);
  Names known;
  for (const auto& q : family.parameters()) known.push_back(q.name);
  const YAML::Node ps = root["parameters"];
  if (ps.IsDefined() && !ps.IsNull()) {
    expect_map(ps, "parameters", "a map of parameter names to numbers");
    collect_parameters(ps, "parameters", true, known, fname);
  }
  add_family_defaults(family);
  apply_overrides();
  resolve_parameters();
  for (const ParameterEntry& e : params_)
    if (e.family && e.written)
      guarded(e.value, e.key, [&] { family.set_parameter(e.name, variables().at(e.name)); });
}

/// `pose: {position, rotation_z | rpy}`; what is not given stays as in `home`.
Pose Reader::read_pose(const YAML::Node& pn, const Pose& home) const {
  expect_map(pn, "pose", "a map {position: [x, y, z], rotation_z: rad} or {..., rpy: [...]}");
  check_keys(pn, "pose", {"position", "rotation_z", "rpy"});
  Pose pose = home;
  Vec3 pos = pose.position;
  if (const YAML::Node x = pn["position"]; x.IsDefined()) pos = vec3(x, "pose.position");
  if (pn["rotation_z"].IsDefined() && pn["rpy"].IsDefined())
    fail(pn, "pose.rpy", "give either rotation_z or rpy, not both");
  if (const YAML::Node r = pn["rotation_z"]; r.IsDefined()) {
    pose = Pose::from_rotation_z(pos, number(r, "pose.rotation_z"));
  } else if (const YAML::Node r = pn["rpy"]; r.IsDefined()) {
    const Vec3 a = vec3(r, "pose.rpy");
    pose = Pose::from_rpy(pos, a.x(), a.y(), a.z());
  } else {
    pose.position = pos;
  }
  return pose;
}

/// The Model of the family at spec.pose, its name, and the names of its load cases and bodies.
void Reader::build_family_model(const YAML::Node& root, const FamilySpec& spec,
                                const std::string& fname) {
  model() = guarded(root["pose"].IsDefined() ? root["pose"] : root["family"], "pose",
                    [&] { return spec.family->build(spec.pose); });
  if (const YAML::Node n = root["name"]; n.IsDefined()) model().name = text(n, "name");
  if (model().name.empty()) model().name = fname;
  for (const auto& lc : model().load_cases()) load_names_.push_back(lc.name);
  for (const auto& b : model().bodies()) body_names_.push_back(b.name);
}

/// `sweep: {x, y, z: [min, max, step], rotation_z: value or list}` around `pose`.
SweepGrid Reader::read_sweep(const YAML::Node& sw, const Pose& pose) const {
  expect_map(sw, "sweep", "a map {x, y, z: [min, max, step], rotation_z}");
  check_keys(sw, "sweep", {"x", "y", "z", "rotation_z"});
  auto range = [&](const char* k, double centre) {
    SweepRange r{centre, centre, 1.0};
    if (const YAML::Node v = sw[k]; v.IsDefined()) {
      const std::string kp = std::string("sweep.") + k;
      if (!v.IsSequence() || v.size() != 3)
        fail(v, kp, "expected [min, max, step], got " + describe(v));
      r = {number(v[0], item(kp, 0)), number(v[1], item(kp, 1)), number(v[2], item(kp, 2))};
    }
    return r;
  };
  SweepGrid grid;
  grid.x = range("x", pose.position.x());
  grid.y = range("y", pose.position.y());
  grid.z = range("z", pose.position.z());
  if (const YAML::Node r = sw["rotation_z"]; r.IsDefined()) {
    grid.rotations_z.clear();
    if (r.IsSequence()) {
      for (std::size_t k = 0; k < r.size(); ++k)
        grid.rotations_z.push_back(number(r[k], item("sweep.rotation_z", k)));
    } else {
      grid.rotations_z.push_back(number(r, "sweep.rotation_z"));
    }
  } else {
    grid.rotations_z = {pose.rotation_z()};
  }
  grid.orientation = Mat3::Identity();
  guarded(sw, "sweep", [&] { grid.validate(); });
  if (grid.size() > 1000000) fail(sw, "sweep", "more than 1,000,000 poses");
  return grid;
}

void Reader::follow_trajectory(const FamilySpec& spec) {
  if (!spec.trajectory) return;
  TransientSettings& ts = out_.analysis.transient;
  ts.trajectory = true;
  ts.move_duration = move_duration_;
  if (!out_.analysis.has_transient) {
    // No analysis.transient: `pkmfe simulate` follows the trajectory with the defaults.
    ts.where = spec.trajectory_where;
    ts.modes_where = ts.where;
    ts.integrator.t_end = move_duration_ + ts.settle_window;
  }
}

// ---- trajectory (family files) --------------------------------------------------------------
/// `trajectory: {type, to, ..., law, ...}` (docs/trajectories.md): the keys, names and
/// numbers are checked here (with suggestions), the rest by read_trajectory(); then every
/// pose on the way must be reachable.
void Reader::read_trajectory_block(const YAML::Node& n, FamilySpec& spec) {
  const std::string p = "trajectory";
  check_trajectory_keys(n, p);
  // Types are right: the spec, its consistency and the path (errors at the line of the key).
  std::unique_ptr<Trajectory> traj =
      read_trajectory(n, file(), spec.pose,
                      [this](const YAML::Node& x, const std::string& k) { return number(x, k); });
  check_trajectory_reachable(n, p, *traj, *spec.family);
  move_duration_ = traj->duration();
  has_trajectory_ = true;
  spec.trajectory = std::move(traj);
  spec.trajectory_where = where(n, p);
}

/// The keys, the names (type, law) and the types of the numbers and vectors of `trajectory`.
void Reader::check_trajectory_keys(const YAML::Node& n, const std::string& p) const {
  expect_map(n, p,
             "a map {type: line|circle|butterfly, law: trapezoid|scurve|kane|constant_speed, ...}");
  check_keys(n, p,
             {"type", "to", "radius", "normal", "start_angle", "turns", "size", "centre", "law",
              "duration", "vmax", "amax", "jmax"});
  if (const YAML::Node t = n["type"]; t.IsDefined())
    choice(t, p + ".type", {"line", "circle", "butterfly"});
  if (const YAML::Node l = n["law"]; l.IsDefined())
    choice(l, p + ".law", {"trapezoid", "scurve", "kane", "constant_speed"});
  if (const YAML::Node to = n["to"]; to.IsDefined()) {
    const std::string tp = p + ".to";
    expect_map(to, tp, "a map {position: [x, y, z], rotation_z: rad} or {..., rpy: [...]}");
    check_keys(to, tp, {"position", "rotation_z", "rpy"});
    if (const YAML::Node x = to["position"]; x.IsDefined()) vec3(x, tp + ".position");
    if (const YAML::Node x = to["rotation_z"]; x.IsDefined()) number(x, tp + ".rotation_z");
    if (const YAML::Node x = to["rpy"]; x.IsDefined()) vec3(x, tp + ".rpy");
  }
  for (const char* k :
       {"radius", "start_angle", "turns", "size", "duration", "vmax", "amax", "jmax"})
    if (const YAML::Node x = n[k]; x.IsDefined()) number(x, p + "." + k);
  for (const char* k : {"normal", "centre"})
    if (const YAML::Node x = n[k]; x.IsDefined()) vec3(x, p + "." + k);
}

/// The end pose first (the usual mistake), then 399 poses on the way must be reachable.
void Reader::check_trajectory_reachable(const YAML::Node& n, const std::string& p,
                                        const Trajectory& traj, const Family& fam) const {
  const double T = traj.duration();
  const Pose end = traj.at(T).pose;
  if (const IkResult ik = fam.inverse_kinematics(end); !ik.reachable) {
    const YAML::Node to = n["to"];
    fail(to.IsDefined() ? to : n, to.IsDefined() ? p + ".to" : p,
         "the end pose (t = " + short_number(T) + " s: " + pose_text(end, fam.dof()) +
             ") is unreachable: " + ik.reason);
  }
  const int samples = 400;
  for (int k = 1; k < samples && T > 0.0; ++k) {
    const double t = T * k / samples;
    const Pose q = traj.at(t).pose;
    if (const IkResult ik = fam.inverse_kinematics(q); !ik.reachable)
      fail(n, p,
           "the pose at t = " + short_number(t) + " s (" + pose_text(q, fam.dof()) +
               ") is unreachable: " + ik.reason);
  }
}

}  // namespace pkmfe::detail
