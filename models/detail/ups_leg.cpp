#include <pkmfe/models/detail/family_parts.hpp>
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
  std::vector<int> ground, plat;
  for (const auto& k : legs) {
    ground.push_back(k.base);
    plat.push_back(k.plat);
  }
  add_ground_and_platform(m, pose, mass, inertia, ground, plat);
}

void add_ups_leg_joints(Model& m, const std::string& name, const UpsLegNodes& k, const Vec3& a1,
                        const Vec3& u, const UpsLegActuators& act) {
  add_universal_joint(m, name + ".U", k.bottom, k.base, a1, u, act.u_actuation, act.u_stiffness);
  add_prismatic_joint(m, name + ".P", k.slide_hi, k.slide_lo, u, act.p_actuation, act.p_stiffness);
  add_spherical_joint(m, name + ".S", k.plat, k.top);
}

UpsLegTubes ups_leg_tubes(const Family& f) {
  const auto p = [&f](const char* name) { return f.parameter(name); };
  return {Section::tube(p("lower_tube_diameter"), p("lower_tube_wall")),
          Section::tube(p("upper_tube_diameter"), p("upper_tube_wall")),
          Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density")),
          static_cast<int>(p("lower_elements")),
          static_cast<int>(p("upper_elements")),
          p("lower_extra_mass"),
          p("upper_extra_mass")};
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
