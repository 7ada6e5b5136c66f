#include <array>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/detail/ups_leg.hpp>
#include <pkmfe/models/family.hpp>

namespace pkmfe::detail {

namespace {

constexpr int kLegNodes = 6;  ///< UpsLegNodes

/// The positions of a leg's nodes in UpsLegNodes order.
std::array<Vec3, kLegNodes> leg_node_positions(const UpsLegPoints& pts) {
  const Vec3 slide = pts.base + pts.lower_length * pts.u;
  return {pts.base, pts.base, slide, slide, pts.tip, pts.tip};
}

}  // namespace

UpsLegNodes add_ups_leg_nodes(Model& m, const std::string& name, const UpsLegPoints& pts) {
  const std::array<Vec3, kLegNodes> x = leg_node_positions(pts);
  UpsLegNodes k;
  k.base = m.add_node(pts.base_node, x[0]);
  k.bottom = m.add_node(name + ".bottom", x[1]);
  k.slide_lo = m.add_node(name + ".slide_lower", x[2]);
  k.slide_hi = m.add_node(name + ".slide_upper", x[3]);
  k.top = m.add_node(name + ".top", x[4]);
  k.plat = m.add_node(pts.platform_node, x[5]);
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

void update_ups_legs(Model& m, const std::string& family, const std::vector<UpsLegPoints>& legs,
                     const std::vector<Vec3>& a1, const std::vector<Vec3>& up, const UpsLegTubes& t,
                     const Pose& pose, double platform_mass, const Vec3& platform_inertia) {
  const std::size_t L = legs.size();
  const std::size_t per_leg_beams = static_cast<std::size_t>(t.lower_elements + t.upper_elements);
  if (L == 0) throw InputError("family '" + family + "': update(): model structure differs");
  require_model_shape(m, family,
                      {L * (kLegNodes + per_leg_beams - 2), 2, L * per_leg_beams, 3 * L, 0,
                       legs.front().base_node.c_str(), static_cast<int>(kLegNodes * L - 1),
                       legs.back().platform_node.c_str(), -1, "", 1, "platform"});
  for (std::size_t i = 0; i < L; ++i) {
    const std::array<Vec3, kLegNodes> x = leg_node_positions(legs[i]);
    for (int k = 0; k < kLegNodes; ++k)
      m.set_node_position(static_cast<int>(kLegNodes * i) + k, x[k]);
  }
  update_posed_platform(m, 1, pose, platform_mass, platform_inertia);
  // The tubes, leg by leg (lower: bottom to slide_lower, upper: slide_upper to top): internal
  // nodes on the chord, as Model::add_beam places them, and the reference direction.
  int element = 0;
  for (std::size_t i = 0; i < L; ++i) {
    const int b = static_cast<int>(kLegNodes * i);
    const int ends[2][2] = {{b + 1, b + 2}, {b + 3, b + 4}};
    const int elements[2] = {t.lower_elements, t.upper_elements};
    BeamOrientation o;
    o.up = up[i];
    for (int l = 0; l < 2; ++l)
      element = update_beam_member(m, element, ends[l][0], ends[l][1], elements[l], o);
  }
  // The joints U (axes a1 and u x a1), P (u), S (none), leg by leg.
  std::vector<Vec3> axes;
  for (std::size_t i = 0; i < L; ++i) {
    const Vec3& u = legs[i].u;
    axes.assign({a1[i], u.cross(a1[i]).normalized()});
    m.set_joint_axes(static_cast<int>(3 * i), axes);
    axes.assign({u});
    m.set_joint_axes(static_cast<int>(3 * i + 1), axes);
  }
}

}  // namespace pkmfe::detail
