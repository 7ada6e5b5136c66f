#include <pkmfe/io/input/detail/reader.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>

namespace pkmfe::detail {

namespace {

Names body_names(const Model& m) {
  Names out;
  for (const auto& b : m.bodies()) out.push_back(b.name);
  return out;
}

Names joint_names(const Model& m) {
  Names out;
  for (const auto& j : m.joints()) out.push_back(j.name);
  return out;
}

Names node_names(const Model& m) {
  Names out;
  for (const auto& n : m.nodes()) out.push_back(n.name);
  return out;
}

}  // namespace

// ---- mechanism files ------------------------------------------------------------------------
/// `mechanism: {platform, point, task, actuated, limits}` of a structure file, then its
/// `pose`, `sweep` and `trajectory` (docs/model-format.md "Mechanism files"): the Model is
/// moved to the pose and the file becomes a family file of one MechanismFamily.
void Reader::read_mechanism_file(const YAML::Node& root) {
  guarded(root, "model", [&] { model().validate(); });
  const YAML::Node mn = root["mechanism"];
  const MechanismSpec ms = read_mechanism_spec(mn);
  FamilySpec spec;
  spec.family = guarded(mn, "mechanism", [&] {
    return std::shared_ptr<Family>(std::make_shared<MechanismFamily>(model(), ms));
  });
  spec.pose = spec.family->home_pose();
  if (const YAML::Node pn = root["pose"]; pn.IsDefined()) {
    spec.pose = read_pose(pn, spec.pose);
    const IkResult ik = spec.family->inverse_kinematics(spec.pose);
    if (!ik.reachable) fail(pn, "pose", "unreachable: " + ik.reason);
    const std::string name = model().name;
    model() = guarded(pn, "pose", [&] { return spec.family->build(spec.pose); });
    model().name = name;
  }
  if (const YAML::Node sw = root["sweep"]; sw.IsDefined()) {
    spec.sweep = read_sweep(sw, spec.pose);
    check_sweep_task(sw, spec.sweep, ms);
    spec.has_sweep = true;
  }
  if (const YAML::Node tn = root["trajectory"]; tn.IsDefined()) read_trajectory_block(tn, spec);
  out_.family = std::move(spec);
}

/// The keys of `mechanism`, each name checked against the model (with suggestions).
MechanismSpec Reader::read_mechanism_spec(const YAML::Node& mn) const {
  const std::string p = "mechanism";
  expect_map(mn, p, "a map {platform: BODY, task: [x, y, z, ...], actuated: [JOINT, ...]}");
  check_keys(mn, p, {"platform", "point", "task", "actuated", "limits"});
  MechanismSpec ms;
  const Names bodies = body_names(out_.model), joints = joint_names(out_.model);
  const YAML::Node pl = required(mn, "platform", p);
  ms.platform = text(pl, p + ".platform");
  if (!contains(bodies, ms.platform))
    fail(pl, p + ".platform",
         "no rigid body '" + ms.platform + "'" + suggestion(ms.platform, bodies));
  if (const YAML::Node pt = mn["point"]; pt.IsDefined()) {
    ms.point = text(pt, p + ".point");
    const Names nodes = node_names(out_.model);
    if (!contains(nodes, ms.point))
      fail(pt, p + ".point", "no node '" + ms.point + "'" + suggestion(ms.point, nodes));
  }
  const YAML::Node task = required(mn, "task", p);
  expect_list(task, p + ".task", "a list of x, y, z, rx, ry, rz");
  for (std::size_t k = 0; k < task.size(); ++k) {
    const std::string t = choice(task[k], item(p + ".task", k), {"x", "y", "z", "rx", "ry", "rz"});
    if (contains(ms.task, t)) fail(task[k], item(p + ".task", k), "'" + t + "' given twice");
    ms.task.push_back(t);
  }
  const YAML::Node act = required(mn, "actuated", p);
  expect_list(act, p + ".actuated", "a list of joint names");
  for (std::size_t k = 0; k < act.size(); ++k) {
    const std::string a = text(act[k], item(p + ".actuated", k));
    if (!contains(joints, a))
      fail(act[k], item(p + ".actuated", k), "no joint '" + a + "'" + suggestion(a, joints));
    ms.actuated.push_back(a);
  }
  if (const YAML::Node lim = mn["limits"]; lim.IsDefined()) {
    expect_map(lim, p + ".limits", "a map {JOINT: [min, max]}");
    for_each_named(lim, p + ".limits", "joint",
                   [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
                     const std::string kp = p + ".limits." + name;
                     if (!contains(joints, name))
                       fail(key, kp, "no joint '" + name + "'" + suggestion(name, joints));
                     const std::vector<double> r = numbers(v, kp, 2);
                     if (!(r[0] < r[1])) fail(v, kp, "expected [min, max] with min < max");
                     ms.limits[name] = {r[0], r[1]};
                   });
  }
  return ms;
}

/// A swept coordinate (more than one value) must be a task coordinate.
void Reader::check_sweep_task(const YAML::Node& sw, const SweepGrid& grid,
                              const MechanismSpec& ms) const {
  const std::pair<const char*, int> axes[] = {{"x", grid.nx()}, {"y", grid.ny()}, {"z", grid.nz()}};
  for (const auto& [k, count] : axes)
    if (count > 1 && !contains(ms.task, k))
      fail(sw[k], std::string("sweep.") + k,
           std::string("'") + k + "' is not a task coordinate of the mechanism (" +
               list_names(ms.task) + ")");
  if (grid.nr() > 1 && !contains(ms.task, "rz"))
    fail(sw["rotation_z"], "sweep.rotation_z",
         "'rz' is not a task coordinate of the mechanism (" + list_names(ms.task) + ")");
}

}  // namespace pkmfe::detail
