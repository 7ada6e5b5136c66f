#include <Eigen/Eigenvalues>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/model.hpp>

namespace pkmfe {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

void check_finite(const Vec3& v, const std::string& context) {
  if (!v.allFinite()) throw InputError(context + " is not finite");
}

void check_inertia(double m, const Mat3& J, const std::string& context) {
  if (!std::isfinite(m) || m < 0.0) throw InputError(context + ": mass must be >= 0 and finite");
  if (!J.allFinite()) throw InputError(context + ": inertia is not finite");
  if ((J - J.transpose()).norm() > 1e-12 * (1.0 + J.norm()))
    throw InputError(context + ": inertia tensor is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> es(J, Eigen::EigenvaluesOnly);
  if (es.eigenvalues().minCoeff() < -1e-12 * (1.0 + J.norm()))
    throw InputError(context + ": inertia tensor is not positive semi-definite");
}

/// Runs check(context) with an empty context; when it throws, runs it again with name(), the
/// context that names the item, so that this is the message thrown.
template <class Check, class Name>
void check_named(const Check& check, const Name& name) {
  try {
    check(std::string());
  } catch (const InputError&) {
    check(name());
    throw;
  }
}

bool coincident(const Vec3& a, const Vec3& b) { return (a - b).norm() <= 1e-9 * (1.0 + a.norm()); }

}  // namespace

int Model::add_node(const std::string& node_name, const Vec3& x) {
  if (node_name.empty()) throw InputError("node with an empty name");
  if (node_index_.count(node_name)) throw InputError("duplicate node name " + quoted(node_name));
  check_finite(x, "position of node " + quoted(node_name));
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({node_name, x});
  node_body_.push_back(-1);
  node_index_[node_name] = id;
  return id;
}

int Model::add_beam(const std::string& beam_name, int node_a, int node_b, const Section& section,
                    const Material& material, int elements, const BeamOrientation& orientation) {
  const std::string ctx = "beam " + quoted(beam_name);
  if (beam_member_.count(beam_name)) throw InputError("duplicate beam name " + quoted(beam_name));
  const int n_nodes = static_cast<int>(nodes_.size());
  if (node_a < 0 || node_a >= n_nodes || node_b < 0 || node_b >= n_nodes)
    throw InputError(ctx + ": node index out of range");
  if (node_a == node_b) throw InputError(ctx + ": both ends are the same node");
  if (elements < 1) throw InputError(ctx + ": elements must be >= 1");
  section.validate(ctx);
  material.validate(ctx);
  check_finite(orientation.up, ctx + ": up");
  if (!std::isfinite(orientation.roll)) throw InputError(ctx + ": roll is not finite");
  const Vec3 xa = nodes_[node_a].x, xb = nodes_[node_b].x;
  try {
    beam_frame(xa, xb, orientation);  // zero length, bad up
  } catch (const InputError& err) {
    throw InputError(ctx + ": " + err.what());
  }
  const int first = static_cast<int>(beams_.size());
  int prev = node_a;
  for (int k = 1; k <= elements; ++k) {
    int next = node_b;
    if (k < elements) {
      const double t = static_cast<double>(k) / elements;
      next = add_node(beam_name + "." + std::to_string(k), xa + t * (xb - xa));
    }
    BeamElement e;
    e.member = beam_name;
    e.index_in_member = k - 1;
    e.node_a = prev;
    e.node_b = next;
    e.section = section;
    e.material = material;
    e.orientation = orientation;
    beams_.push_back(e);
    prev = next;
  }
  beam_member_[beam_name] = first;
  return first;
}

int Model::add_rigid_body(const RigidBody& body) {
  const std::string ctx = "rigid body " + quoted(body.name);
  if (body.name.empty()) throw InputError("rigid body with an empty name");
  if (body_index_.count(body.name))
    throw InputError("duplicate rigid body name " + quoted(body.name));
  check_finite(body.com, ctx + ": com");
  check_inertia(body.mass, body.inertia, ctx);
  const int id = static_cast<int>(bodies_.size());
  for (int n : body.nodes) {
    if (n < 0 || n >= static_cast<int>(nodes_.size()))
      throw InputError(ctx + ": attached node index out of range");
    if (node_body_[n] >= 0)
      throw InputError(ctx + ": node " + quoted(nodes_[n].name) + " is already attached to body " +
                       quoted(bodies_[node_body_[n]].name));
  }
  for (int n : body.nodes) node_body_[n] = id;
  bodies_.push_back(body);
  body_index_[body.name] = id;
  return id;
}

namespace {

/// Both sides of a joint are distinct existing nodes at the same place.
void check_joint_nodes(const Joint& joint, const std::vector<Node>& nodes, const std::string& ctx) {
  const int n_nodes = static_cast<int>(nodes.size());
  if (joint.node_a < 0 || joint.node_a >= n_nodes || joint.node_b < 0 || joint.node_b >= n_nodes)
    throw InputError(ctx + ": node index out of range");
  if (joint.node_a == joint.node_b) throw InputError(ctx + ": both sides are the same node");
  const Vec3& xa = nodes[joint.node_a].x;
  const Vec3& xb = nodes[joint.node_b].x;
  if (!coincident(xa, xb))
    throw InputError(ctx + ": nodes " + quoted(nodes[joint.node_a].name) + " and " +
                     quoted(nodes[joint.node_b].name) + " do not coincide (distance " +
                     std::to_string((xa - xb).norm()) + " m)");
}

/// Actuation and actuator stiffness sized for the m joint coordinates; elastic ones stiff.
void check_joint_actuation(const Joint& joint, int m, const std::string& ctx) {
  if (!joint.actuation.empty() && static_cast<int>(joint.actuation.size()) != m)
    throw InputError(ctx + ": " + std::to_string(joint.actuation.size()) +
                     " actuation entries for " + std::to_string(m) + " joint coordinates");
  if (!joint.actuator_stiffness.empty()) {
    if (static_cast<int>(joint.actuator_stiffness.size()) != m)
      throw InputError(ctx + ": " + std::to_string(joint.actuator_stiffness.size()) +
                       " actuator stiffness entries for " + std::to_string(m) +
                       " joint coordinates");
    for (double k : joint.actuator_stiffness)
      if (!std::isfinite(k) || k < 0.0)
        throw InputError(ctx + ": actuator stiffness must be >= 0 and finite");
  }
  for (int k = 0; k < static_cast<int>(joint.actuation.size()); ++k)
    if (joint.actuation[k] == Actuation::elastic &&
        (joint.actuator_stiffness.empty() || !(joint.actuator_stiffness[k] > 0.0)))
      throw InputError(ctx + ": elastic actuation of coordinate " + std::to_string(k + 1) +
                       " needs a positive actuator stiffness");
}

/// The joint's stiffness (if given) is m x m, finite, symmetric and positive semi-definite.
void check_joint_stiffness(const Joint& joint, int m, const std::string& ctx) {
  if (joint.stiffness.size() == 0) return;
  if (joint.stiffness.rows() != m || joint.stiffness.cols() != m)
    throw InputError(ctx + ": stiffness must be " + std::to_string(m) + " x " + std::to_string(m));
  if (!joint.stiffness.allFinite()) throw InputError(ctx + ": stiffness is not finite");
  if ((joint.stiffness - joint.stiffness.transpose()).norm() >
      1e-12 * (1.0 + joint.stiffness.norm()))
    throw InputError(ctx + ": stiffness is not symmetric");
  if (m > 0) {
    Eigen::SelfAdjointEigenSolver<MatX> es(joint.stiffness, Eigen::EigenvaluesOnly);
    if (es.eigenvalues().minCoeff() < -1e-12 * (1.0 + joint.stiffness.norm()))
      throw InputError(ctx + ": stiffness is not positive semi-definite");
  }
}

}  // namespace

int Model::add_joint(const Joint& joint) {
  const std::string ctx = "joint " + quoted(joint.name);
  if (joint.name.empty()) throw InputError("joint with an empty name");
  if (joint_index_.count(joint.name))
    throw InputError("duplicate joint name " + quoted(joint.name));
  check_joint_nodes(joint, nodes_, ctx);
  const Mat6X H = pkmfe::joint_matrix(joint.type, joint.axes, joint.flexure_real, ctx);
  const int m = static_cast<int>(H.cols());
  check_joint_actuation(joint, m, ctx);
  check_joint_stiffness(joint, m, ctx);
  check_inertia(joint.mass_a.m, joint.mass_a.J, ctx + " mass (side a)");
  check_inertia(joint.mass_b.m, joint.mass_b.J, ctx + " mass (side b)");
  const int id = static_cast<int>(joints_.size());
  joints_.push_back(joint);
  joint_index_[joint.name] = id;
  return id;
}

int Model::add_spring(const Spring& spring) {
  const std::string ctx = "spring " + quoted(spring.name);
  if (spring_index_.count(spring.name))
    throw InputError("duplicate spring name " + quoted(spring.name));
  const int n_nodes = static_cast<int>(nodes_.size());
  if (spring.node_a < 0 || spring.node_a >= n_nodes || spring.node_b < -1 ||
      spring.node_b >= n_nodes || spring.node_a == spring.node_b)
    throw InputError(ctx + ": bad node index");
  if (!spring.k.allFinite()) throw InputError(ctx + ": stiffness is not finite");
  if ((spring.k - spring.k.transpose()).norm() > 1e-12 * (1.0 + spring.k.norm()))
    throw InputError(ctx + ": stiffness is not symmetric");
  const int id = static_cast<int>(springs_.size());
  springs_.push_back(spring);
  spring_index_[spring.name] = id;
  return id;
}

void Model::add_support(int node, const std::array<bool, 6>& fixed) {
  if (node < 0 || node >= static_cast<int>(nodes_.size()))
    throw InputError("support: node index out of range");
  for (const auto& s : supports_)
    if (s.node == node) throw InputError("duplicate support on node " + quoted(nodes_[node].name));
  supports_.push_back({node, fixed});
}

void Model::add_point_mass(int node, double m, const Mat3& J) {
  if (node < 0 || node >= static_cast<int>(nodes_.size()))
    throw InputError("point mass: node index out of range");
  check_inertia(m, J, "point mass at node " + quoted(nodes_[node].name));
  point_masses_.push_back({node, m, J});
}

int Model::add_load_case(const LoadCase& load_case) {
  const std::string ctx = "load case " + quoted(load_case.name);
  if (load_index_.count(load_case.name))
    throw InputError("duplicate load case name " + quoted(load_case.name));
  check_finite(load_case.gravity, ctx + ": gravity");
  for (const auto& l : load_case.loads) {
    const int n = l.target.kind == DofOwner::Kind::node ? static_cast<int>(nodes_.size())
                                                        : static_cast<int>(bodies_.size());
    if (l.target.index < 0 || l.target.index >= n)
      throw InputError(ctx + ": load target out of range");
    check_finite(l.F, ctx + ": force");
    check_finite(l.M, ctx + ": moment");
  }
  const int id = static_cast<int>(load_cases_.size());
  load_cases_.push_back(load_case);
  load_index_[load_case.name] = id;
  return id;
}

namespace {
std::optional<int> lookup(const std::unordered_map<std::string, int>& map, const std::string& k) {
  auto it = map.find(k);
  if (it == map.end()) return std::nullopt;
  return it->second;
}
}  // namespace

std::optional<int> Model::find_node(const std::string& n) const { return lookup(node_index_, n); }
std::optional<int> Model::find_body(const std::string& n) const { return lookup(body_index_, n); }
std::optional<int> Model::find_joint(const std::string& n) const { return lookup(joint_index_, n); }
std::optional<int> Model::find_load_case(const std::string& n) const {
  return lookup(load_index_, n);
}

std::optional<DofOwner> Model::find_owner(const std::string& n) const {
  if (auto i = find_node(n)) return DofOwner::node(*i);
  if (auto i = find_body(n)) return DofOwner::body(*i);
  return std::nullopt;
}

std::string Model::owner_name(const DofOwner& owner) const {
  if (owner.kind == DofOwner::Kind::node) return nodes_.at(owner.index).name;
  return bodies_.at(owner.index).name;
}

int Model::body_of_node(int node) const { return node_body_.at(node); }

Mat6X Model::joint_matrix(int j) const {
  const Joint& jt = joints_.at(j);
  return pkmfe::joint_matrix(jt.type, jt.axes, jt.flexure_real, "joint " + quoted(jt.name));
}

// The set_* functions run once per item and pose in sweeps and trajectories: their checks build
// the message (which names the item) only when they fail (check_named).

void Model::set_node_position(int node, const Vec3& x) {
  Node& nd = nodes_.at(node);
  if (!x.allFinite()) check_finite(x, "position of node " + quoted(nd.name));
  nd.x = x;
}

void Model::set_joint_axes(int joint, const std::vector<Vec3>& axes) {
  Joint& jt = joints_.at(joint);
  check_named(
      [&](const std::string& ctx) { pkmfe::joint_matrix(jt.type, axes, jt.flexure_real, ctx); },
      [&] { return "joint " + quoted(jt.name); });
  jt.axes = axes;
}

void Model::set_body_inertial(int body, double mass, const Vec3& com, const Mat3& inertia) {
  RigidBody& b = bodies_.at(body);
  if (!com.allFinite()) check_finite(com, "rigid body " + quoted(b.name) + ": com");
  check_named([&](const std::string& ctx) { check_inertia(mass, inertia, ctx); },
              [&] { return "rigid body " + quoted(b.name); });
  b.mass = mass;
  b.com = com;
  b.inertia = inertia;
}

void Model::set_beam_orientation(int element, const BeamOrientation& orientation) {
  BeamElement& e = beams_.at(element);
  if (!orientation.up.allFinite() || !std::isfinite(orientation.roll)) {
    const std::string ctx = "beam " + quoted(e.member) + " element " +
                            std::to_string(e.index_in_member + 1) + ": orientation";
    check_finite(orientation.up, ctx + ": up");
    throw InputError(ctx + ": roll is not finite");
  }
  e.orientation = orientation;
}

void Model::validate() const {
  for (const auto& e : beams_) {
    try {
      beam_frame(nodes_[e.node_a].x, nodes_[e.node_b].x, e.orientation);
    } catch (const InputError& err) {
      throw InputError("beam " + quoted(e.member) + " element " +
                       std::to_string(e.index_in_member + 1) + ": " + err.what());
    }
  }
  for (const auto& j : joints_) {
    if (!coincident(nodes_[j.node_a].x, nodes_[j.node_b].x))
      throw InputError("joint " + quoted(j.name) + ": nodes " + quoted(nodes_[j.node_a].name) +
                       " and " + quoted(nodes_[j.node_b].name) + " do not coincide");
  }
}

const char* to_string(Actuation actuation) {
  switch (actuation) {
    case Actuation::passive:
      return "passive";
    case Actuation::locked:
      return "locked";
    case Actuation::elastic:
      return "elastic";
  }
  return "?";
}

std::optional<Actuation> parse_actuation(const std::string& name) {
  for (const Actuation a : {Actuation::passive, Actuation::locked, Actuation::elastic})
    if (name == to_string(a)) return a;
  return std::nullopt;
}

}  // namespace pkmfe
