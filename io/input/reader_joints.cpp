#include <algorithm>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/io/input/detail/reader.hpp>
#include <tuple>

namespace pkmfe::detail {

// ---- joints ---------------------------------------------------------------------------------
void Reader::read_joints(const YAML::Node& list) {
  expect_list(list, "joints", "a list of joints");
  Names type_names;
  for (JointType t :
       {JointType::fixed, JointType::revolute, JointType::prismatic, JointType::cylindrical,
        JointType::universal, JointType::spherical, JointType::planar, JointType::flexure})
    type_names.push_back(to_string(t));
  Names joint_names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node j = list[i];
    const std::string p = item("joints", i);
    Joint joint = joint_ends(j, p, type_names, joint_names);
    read_joint_axes(j, p, joint);
    const int m = static_cast<int>(guarded(j, p, [&] {
                                     return joint_matrix(joint.type, joint.axes, joint.flexure_real,
                                                         "joint '" + joint.name + "'");
                                   }).cols());
    const std::optional<MatX> K = joint_stiffness(j, p, joint, m);
    if (const YAML::Node a = j["actuation"]; a.IsDefined())
      read_joint_actuation(a, p + ".actuation", joint, m);
    if (K) joint.stiffness = *K;
    if (const YAML::Node ms = j["mass"]; ms.IsDefined())
      read_joint_mass(ms, p + ".mass", joint.mass_a, joint.mass_b);
    guarded(j, p, [&] { return model().add_joint(joint); });
    joint_names.push_back(joint.name);
  }
}

/// The joint's keys, name, type, `real` and its two coinciding nodes.
Joint Reader::joint_ends(const YAML::Node& j, const std::string& p, const Names& type_names,
                         const Names& joint_names) {
  expect_map(j, p, "a map {name, type, nodes, ...}");
  check_keys(j, p,
             {"name", "type", "nodes", "axis", "axes", "actuation", "stiffness", "real", "mass"});
  Joint joint;
  joint.name = defined_name(text(required(j, "name", p), p + ".name"));
  if (contains(joint_names, joint.name))
    fail(j["name"], p + ".name", "duplicate joint name '" + joint.name + "'");
  const YAML::Node tn = required(j, "type", p);
  joint.type = *parse_joint_type(choice(tn, p + ".type", type_names));
  if (const YAML::Node r = j["real"]; r.IsDefined()) {
    if (joint.type != JointType::flexure) fail(r, p + ".real", "only flexure joints take 'real'");
    joint.flexure_real = boolean(r, p + ".real");
    if (joint.flexure_real && rotated())
      fail(r, p + ".real",
           "a real flexure's stiffness is given in global axes and is not turned with the copy; "
           "write it outside the repeat");
  }
  const YAML::Node nn = required(j, "nodes", p);
  std::tie(joint.node_a, joint.node_b) = node_pair(nn, p + ".nodes");
  const Vec3 xa = model().nodes()[joint.node_a].x, xb = model().nodes()[joint.node_b].x;
  if ((xa - xb).norm() > 1e-9 * (1.0 + xa.norm()))
    fail(nn, p + ".nodes",
         "joint '" + joint.name + "' connects nodes that do not coincide (distance " +
             short_number((xa - xb).norm()) + " m)");
  return joint;
}

/// `axis: [x, y, z]` or `axes: [[x, y, z], ...]`, as many as the joint type takes.
void Reader::read_joint_axes(const YAML::Node& j, const std::string& p, Joint& joint) const {
  const YAML::Node axis = j["axis"], axes = j["axes"];
  if (axis.IsDefined() && axes.IsDefined()) fail(axes, p + ".axes", "give axis or axes");
  std::vector<YAML::Node> axis_nodes;
  std::vector<std::string> axis_keys;
  if (axis.IsDefined()) {
    axis_nodes.push_back(axis);
    axis_keys.push_back(p + ".axis");
  } else if (axes.IsDefined()) {
    expect_list(axes, p + ".axes", "a list of axes [[x, y, z], ...]");
    for (std::size_t k = 0; k < axes.size(); ++k) {
      axis_nodes.push_back(axes[k]);
      axis_keys.push_back(item(p + ".axes", k));
    }
  }
  const int need =
      joint.flexure_real ? static_cast<int>(axis_nodes.size()) : joint_axis_count(joint.type);
  if (joint.flexure_real && need > 1)
    fail(axes, p + ".axes", "a real flexure takes at most one axis");
  if (static_cast<int>(axis_nodes.size()) != need) {
    const std::string tname = to_string(joint.type);
    if (need == 0)
      fail(axis.IsDefined() ? axis : axes, axis.IsDefined() ? p + ".axis" : p + ".axes",
           "a " + tname + " joint takes no axis");
    fail(axes.IsDefined() ? axes : j, need == 1 ? p + ".axis" : p + ".axes",
         "a " + tname + " joint needs " +
             (need == 1 ? std::string("one axis ('axis: [x, y, z]')")
                        : std::to_string(need) + " axes ('axes: [[x, y, z], [x, y, z]]')") +
             ", got " + std::to_string(axis_nodes.size()));
  }
  for (std::size_t k = 0; k < axis_nodes.size(); ++k) {
    const Vec3 a = vec3(axis_nodes[k], axis_keys[k]);
    if (a.norm() < 1e-12) fail(axis_nodes[k], axis_keys[k], "joint axis has zero length");
    joint.axes.push_back(turn(a));
  }
  if (joint.type == JointType::universal &&
      joint.axes[0].normalized().cross(joint.axes[1].normalized()).norm() < 1e-6)
    fail(axes, p + ".axes", "universal joint axes are parallel");
}

/// `stiffness`, m x m on the joint coordinates: flexure only (required there), a number, or
/// for a real flexure a 6x6 matrix or its diagonal; nothing for the other types.
std::optional<MatX> Reader::joint_stiffness(const YAML::Node& j, const std::string& p,
                                            const Joint& joint, int m) const {
  const bool flexure = joint.type == JointType::flexure;
  const YAML::Node s = j["stiffness"];
  if (!s.IsDefined()) {
    if (flexure)
      fail(j, p + ".stiffness",
           "missing required key 'stiffness' (a flexure's stiffness, N m/rad; 6x6 if real)");
    return std::nullopt;
  }
  if (!flexure)
    fail(s, p + ".stiffness",
         "only flexure joints take 'stiffness'; for an elastic actuator or transmission "
         "use 'actuation: {stiffness: k}'");
  MatX K = MatX::Zero(m, m);
  if (!joint.flexure_real) {
    K(0, 0) = non_negative(s, p + ".stiffness");
  } else if (s.IsSequence() && s.size() == 6 && s[0].IsScalar()) {
    const auto d = numbers(s, p + ".stiffness", 6);
    for (int k = 0; k < 6; ++k) {
      if (d[k] < 0.0) fail(s[k], item(p + ".stiffness", k), "must not be negative");
      K(k, k) = d[k];
    }
  } else if (s.IsSequence() && s.size() == 6) {
    for (int r = 0; r < 6; ++r) {
      const auto row = numbers(s[r], item(p + ".stiffness", r), 6);
      for (int c = 0; c < 6; ++c) K(r, c) = row[c];
    }
    if (!K.isApprox(K.transpose(), 1e-12) &&
        (K - K.transpose()).cwiseAbs().maxCoeff() > 1e-12 * K.cwiseAbs().maxCoeff())
      fail(s, p + ".stiffness", "the 6x6 stiffness must be symmetric");
    check_psd(K, s, p + ".stiffness", "the 6x6 stiffness");
  } else {
    fail(s, p + ".stiffness",
         "a real flexure takes a 6x6 stiffness (list of 6 rows) or its diagonal (6 "
         "numbers), got " +
             describe(s));
  }
  return K;
}

/// `actuation`: one value for all m joint coordinates, or a list of one per coordinate.
void Reader::read_joint_actuation(const YAML::Node& a, const std::string& ap, Joint& joint,
                                  int m) const {
  std::vector<Actuation> act;
  std::vector<double> ks;
  if (a.IsSequence()) {
    if (static_cast<int>(a.size()) != m)
      fail(a, ap,
           "a list of actuations needs one per joint coordinate (" + std::to_string(m) +
               " for this " + to_string(joint.type) + " joint), got " + std::to_string(a.size()));
    for (std::size_t k = 0; k < a.size(); ++k) {
      double kk = 0.0;
      act.push_back(actuation_value(a[k], item(ap, k), kk));
      ks.push_back(kk);
    }
  } else {
    double kk = 0.0;
    const Actuation v = actuation_value(a, ap, kk);
    if (m == 0 && v != Actuation::passive)
      fail(a, ap, "a fixed joint has no coordinate to actuate");
    act.assign(m, v);
    ks.assign(m, kk);
  }
  joint.actuation = act;
  if (std::find(act.begin(), act.end(), Actuation::elastic) != act.end())
    joint.actuator_stiffness = ks;
}

Actuation Reader::actuation_value(const YAML::Node& n, const std::string& key, double& k) const {
  k = 0.0;
  if (n.IsMap()) {
    check_keys(n, key, {"stiffness"});
    k = positive(required(n, "stiffness", key), key + ".stiffness");
    return Actuation::elastic;
  }
  if (!n.IsScalar()) fail(n, key, "expected passive, locked or {stiffness: k}, got " + describe(n));
  return *parse_actuation(choice(n, key, {"passive", "locked"}));
}

/// `mass: {left: {m, J}, right: {m, J}}`: the masses of the joint's two halves.
void Reader::read_joint_mass(const YAML::Node& n, const std::string& p, JointMass& a,
                             JointMass& b) const {
  expect_map(n, p, "a map {left: {m, J}, right: {m, J}}");
  check_keys(n, p, {"left", "right"});
  auto side = [&](const char* k, JointMass& jm) {
    const YAML::Node s = n[k];
    if (!s.IsDefined()) return;
    const std::string sp = join(p, k);
    expect_map(s, sp, "a map {m, J}");
    check_keys(s, sp, {"m", "J"});
    jm.m = non_negative(required(s, "m", sp), sp + ".m");
    if (const YAML::Node J = s["J"]; J.IsDefined()) jm.J = turn(inertia(J, sp + ".J"));
  };
  side("left", a);
  side("right", b);
}

// ---- springs --------------------------------------------------------------------------------
void Reader::read_springs(const YAML::Node& list) {
  expect_list(list, "springs", "a list of springs");
  Names names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node s = list[i];
    const std::string p = item("springs", i);
    expect_map(s, p, "a map {name, nodes, stiffness, axis}");
    check_keys(s, p, {"name", "nodes", "stiffness", "axis"});
    Spring spring;
    spring.name = text(required(s, "name", p), p + ".name");
    if (contains(names, spring.name))
      fail(s["name"], p + ".name", "duplicate spring name '" + spring.name + "'");
    const YAML::Node nn = required(s, "nodes", p);
    if (!nn.IsSequence() || nn.size() < 1 || nn.size() > 2)
      fail(nn, p + ".nodes",
           "expected [node] (to ground) or [node_a, node_b], got " + describe(nn));
    spring.node_a = node_ref(nn[0], p + ".nodes[0]");
    if (nn.size() == 2) {
      spring.node_b = node_ref(nn[1], p + ".nodes[1]");
      if (spring.node_b == spring.node_a) fail(nn, p + ".nodes", "the two nodes must differ");
    }
    spring.k = spring_stiffness(s, p);
    guarded(s, p, [&] { return model().add_spring(spring); });
    names.push_back(spring.name);
  }
}

/// A spring's 6x6 stiffness: a number along `axis`, 6 numbers (diagonal) or a 6x6 matrix.
Mat6 Reader::spring_stiffness(const YAML::Node& s, const std::string& p) const {
  Mat6 K = Mat6::Zero();
  const YAML::Node k = required(s, "stiffness", p);
  const std::string kp = p + ".stiffness";
  if (const YAML::Node ax = s["axis"]; ax.IsDefined()) {
    Vec3 n = vec3(ax, p + ".axis");
    if (n.norm() < 1e-12) fail(ax, p + ".axis", "spring axis has zero length");
    n.normalize();
    K.block<3, 3>(0, 0) = positive(k, kp) * n * n.transpose();
  } else if (k.IsSequence() && k.size() == 6 && k[0].IsScalar()) {
    const auto d = numbers(k, kp, 6);
    for (int c = 0; c < 6; ++c) {
      if (d[c] < 0.0) fail(k[c], item(kp, c), "must not be negative");
      K(c, c) = d[c];
    }
  } else if (k.IsSequence() && k.size() == 6) {
    for (int r = 0; r < 6; ++r) {
      const auto row = numbers(k[r], item(kp, r), 6);
      for (int c = 0; c < 6; ++c) K(r, c) = row[c];
    }
    if ((K - K.transpose()).cwiseAbs().maxCoeff() > 1e-12 * K.cwiseAbs().maxCoeff())
      fail(k, kp, "the 6x6 stiffness must be symmetric");
    check_psd(K, k, kp, "the 6x6 stiffness");
  } else {
    fail(
        k, kp,
        "expected 6 numbers (diagonal), a 6x6 matrix, or a number with 'axis', got " + describe(k));
  }
  return K;
}

}  // namespace pkmfe::detail
