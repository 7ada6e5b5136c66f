#include <pkmfe/models/detail/planar_rrr_leg.hpp>

namespace pkmfe::detail {

std::string planar_leg_name(int i) { return "leg" + std::to_string(i + 1); }

PlanarRrrLegNodes add_planar_rrr_leg_nodes(Model& m, int i, const PlanarRrrLegPoints& pts) {
  const std::string n = planar_leg_name(i) + ".";
  PlanarRrrLegNodes k;
  k.base = m.add_node(pts.base_node, pts.base);
  k.prox_a = m.add_node(n + "proximal_a", pts.base);
  k.prox_b = m.add_node(n + "proximal_b", pts.elbow);
  k.dist_a = m.add_node(n + "distal_a", pts.elbow);
  k.dist_b = m.add_node(n + "distal_b", pts.tip);
  k.plat = pts.platform_node.empty() ? -1 : m.add_node(pts.platform_node, pts.tip);
  return k;
}

PlanarRrrLegNodes planar_rrr_leg_nodes_at(int first, bool platform_node) {
  return {first, first + 1, first + 2, first + 3, first + 4, platform_node ? first + 5 : -1};
}

void update_planar_rrr_leg_nodes(Model& m, const PlanarRrrLegNodes& k, const Vec3& base,
                                 const Vec3& elbow, const Vec3& tip) {
  m.set_node_position(k.base, base);
  m.set_node_position(k.prox_a, base);
  m.set_node_position(k.prox_b, elbow);
  m.set_node_position(k.dist_a, elbow);
  m.set_node_position(k.dist_b, tip);
  if (k.plat >= 0) m.set_node_position(k.plat, tip);
}

void add_planar_rrr_leg_joints(Model& m, int i, const PlanarRrrLegNodes& k, Actuation act,
                               double k_act) {
  const std::string n = planar_leg_name(i) + ".";
  const int pairs[3][2] = {{k.prox_a, k.base}, {k.dist_a, k.prox_b}, {k.plat, k.dist_b}};
  for (int j = 0; j < (k.plat < 0 ? 2 : 3); ++j) {
    Joint R;
    R.name = n + "R" + std::to_string(j + 1);
    R.type = JointType::revolute;
    R.node_a = pairs[j][0];
    R.node_b = pairs[j][1];
    R.axes = {Vec3::UnitZ()};
    R.actuation = {j == 0 ? act : Actuation::passive};
    R.actuator_stiffness = {k_act};
    m.add_joint(R);
  }
}

void add_planar_fixed_base(Model& m, const std::vector<PlanarRrrLegNodes>& legs) {
  RigidBody base;
  base.name = "base";
  base.fixed = true;
  for (const auto& k : legs) base.nodes.push_back(k.base);
  m.add_rigid_body(base);
}

namespace {
/// The links' reference direction: the plane's normal.
BeamOrientation planar_link_orientation() {
  BeamOrientation o;
  o.up = Vec3::UnitZ();
  return o;
}
}  // namespace

void update_planar_rrr_links(Model& m, const PlanarRrrLegNodes* legs, int count, int elements) {
  const BeamOrientation o = planar_link_orientation();
  int element = 0;
  for (int i = 0; i < count; ++i) {
    element = update_beam_member(m, element, legs[i].prox_a, legs[i].prox_b, elements, o);
    element = update_beam_member(m, element, legs[i].dist_a, legs[i].dist_b, elements, o);
  }
}

void add_planar_rrr_links(Model& m, const std::vector<PlanarRrrLegNodes>& legs,
                          const Section& section, const Material& material, int elements) {
  const BeamOrientation o = planar_link_orientation();
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string n = planar_leg_name(static_cast<int>(i));
    m.add_beam(n + ".proximal", legs[i].prox_a, legs[i].prox_b, section, material, elements, o);
    m.add_beam(n + ".distal", legs[i].dist_a, legs[i].dist_b, section, material, elements, o);
  }
}

}  // namespace pkmfe::detail
