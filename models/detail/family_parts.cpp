#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>

namespace pkmfe::detail {

Actuation actuation_from_mode(int mode) {
  return mode == 0 ? Actuation::passive : (mode == 1 ? Actuation::locked : Actuation::elastic);
}

void add_fx_1000N_load_case(Model& m) {
  LoadCase lc;
  lc.name = "fx_1000N";
  lc.loads.push_back({DofOwner::body(*m.find_body("platform")), Vec3(1000.0, 0, 0), Vec3::Zero()});
  m.add_load_case(lc);
}

void add_ground_and_platform(Model& m, const Pose& pose, double mass, const Vec3& inertia,
                             const std::vector<int>& ground_nodes,
                             const std::vector<int>& platform_nodes) {
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  ground.nodes = ground_nodes;
  m.add_rigid_body(ground);
  RigidBody plat = posed_platform("platform", pose, mass, inertia);
  plat.nodes.insert(plat.nodes.end(), platform_nodes.begin(), platform_nodes.end());
  m.add_rigid_body(plat);
}

void add_universal_joint(Model& m, const std::string& name, int node_a, int node_b, const Vec3& a1,
                         const Vec3& along, const std::vector<Actuation>& actuation,
                         const std::vector<double>& stiffness) {
  Joint U;
  U.name = name;
  U.type = JointType::universal;
  U.node_a = node_a;
  U.node_b = node_b;
  U.axes = {a1, along.cross(a1).normalized()};
  U.actuation = actuation;
  U.actuator_stiffness = stiffness;
  m.add_joint(U);
}

void add_prismatic_joint(Model& m, const std::string& name, int node_a, int node_b,
                         const Vec3& axis, Actuation act, double stiffness) {
  Joint P;
  P.name = name;
  P.type = JointType::prismatic;
  P.node_a = node_a;
  P.node_b = node_b;
  P.axes = {axis};
  P.actuation = {act};
  P.actuator_stiffness = {stiffness};
  m.add_joint(P);
}

void add_spherical_joint(Model& m, const std::string& name, int node_a, int node_b) {
  Joint S;
  S.name = name;
  S.type = JointType::spherical;
  S.node_a = node_a;
  S.node_b = node_b;
  m.add_joint(S);
}

void update_posed_platform(Model& m, int body, const Pose& pose, double mass, const Vec3& inertia) {
  const RigidBody plat = posed_platform("platform", pose, mass, inertia);
  m.set_body_inertial(body, plat.mass, plat.com, plat.inertia);
}

std::array<Vec3, 8> parallelogram_node_positions(const Vec3& near, const Vec3& far, const Vec3& h) {
  return {near + h, near - h, near + h, far + h, near - h, far - h, far + h, far - h};
}

namespace {
/// Whether items[index] is named `name` (true for a negative index: nothing to check).
template <class Items>
bool named_at(const Items& items, int index, const char* name) {
  return index < 0 || (static_cast<std::size_t>(index) < items.size() && items[index].name == name);
}
}  // namespace

void require_model_shape(const Model& m, const std::string& family, const ModelShape& shape) {
  if (m.nodes().size() != shape.nodes || m.bodies().size() != shape.bodies ||
      m.beams().size() != shape.beams || m.joints().size() != shape.joints ||
      !named_at(m.nodes(), shape.node, shape.node_name) ||
      !named_at(m.nodes(), shape.last_node, shape.last_node_name) ||
      !named_at(m.joints(), shape.joint, shape.joint_name) ||
      !named_at(m.bodies(), shape.body, shape.body_name))
    throw InputError("family '" + family + "': update(): model structure differs");
}

int update_beam_member(Model& m, int element, int node_a, int node_b, int elements,
                       const BeamOrientation& o) {
  const Vec3 xa = m.nodes()[node_a].x, xb = m.nodes()[node_b].x;
  for (int k = 1; k <= elements; ++k, ++element) {
    if (k < elements) {
      const double t = static_cast<double>(k) / elements;
      m.set_node_position(m.beams()[element].node_b, xa + t * (xb - xa));
    }
    m.set_beam_orientation(element, o);
  }
  return element;
}

}  // namespace pkmfe::detail
