#include <pkmfe/models/detail/ups_leg.hpp>

namespace pkmfe::detail {

UpsLegNodes add_ups_leg_nodes(Model& m, const std::string& name, const UpsLegPoints& pts) {
  const Vec3 slide = pts.base + pts.lower_length * pts.u;
  UpsLegNodes k;
  k.base = m.add_node(pts.base_node, pts.base);
  k.bottom = m.add_node(name + ".bottom", pts.base);
  k.slide_lo = m.add_node(name + ".slide_lower", slide);
  k.slide_hi = m.add_node(name + ".slide_upper", slide);
  k.top = m.add_node(name + ".top", pts.tip);
  k.plat = m.add_node(pts.platform_node, pts.tip);
  return k;
}

void add_ground_and_platform(Model& m, const Pose& pose, double mass, const Vec3& inertia,
                             const std::vector<UpsLegNodes>& legs) {
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  for (const auto& k : legs) ground.nodes.push_back(k.base);
  m.add_rigid_body(ground);
  RigidBody plat = posed_platform("platform", pose, mass, inertia);
  for (const auto& k : legs) plat.nodes.push_back(k.plat);
  m.add_rigid_body(plat);
}

void add_ups_leg_joints(Model& m, const std::string& name, const UpsLegNodes& k, const Vec3& a1,
                        const Vec3& u, const UpsLegActuators& act) {
  Joint U;
  U.name = name + ".U";
  U.type = JointType::universal;
  U.node_a = k.bottom;
  U.node_b = k.base;
  U.axes = {a1, u.cross(a1).normalized()};
  U.actuation = act.u_actuation;
  U.actuator_stiffness = act.u_stiffness;
  m.add_joint(U);
  Joint P;
  P.name = name + ".P";
  P.type = JointType::prismatic;
  P.node_a = k.slide_hi;
  P.node_b = k.slide_lo;
  P.axes = {u};
  P.actuation = {act.p_actuation};
  P.actuator_stiffness = {act.p_stiffness};
  m.add_joint(P);
  Joint S;
  S.name = name + ".S";
  S.type = JointType::spherical;
  S.node_a = k.plat;
  S.node_b = k.top;
  m.add_joint(S);
}

void add_ups_leg_tubes(Model& m, const std::string& name, const UpsLegNodes& k,
                       const UpsLegTubes& t, const Vec3& up) {
  BeamOrientation o;
  o.up = up;
  m.add_beam(name + ".lower", k.bottom, k.slide_lo, t.lower, t.material, t.lower_elements, o);
  m.add_beam(name + ".upper", k.slide_hi, k.top, t.upper, t.material, t.upper_elements, o);
}

void add_ups_leg_masses(Model& m, const std::vector<UpsLegNodes>& legs, const UpsLegTubes& t) {
  for (const auto& k : legs) {
    if (t.lower_extra_mass > 0.0) m.add_point_mass(k.bottom, t.lower_extra_mass);
    if (t.upper_extra_mass > 0.0) m.add_point_mass(k.top, t.upper_extra_mass);
  }
}

}  // namespace pkmfe::detail
