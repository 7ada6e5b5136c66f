#pragma once
/// Small model builders shared by the tests (no stored results: geometry and properties only).
#include <pkmfe/models/model.hpp>
#include <string>

namespace pkmfe::testing {

constexpr double kPi = 3.14159265358979323846;

/// Steel, E = 210 GPa, nu = 0.3, rho = 7850.
inline Material steel() { return Material::from_nu(210e9, 0.3, 7850.0); }

/// An explicit section with distinct Iy, Iz and J so that swapped axes show.
inline Section test_section() {
  Section s;
  s.A = 3.0e-4;
  s.Iy = 4.0e-9;
  s.Iz = 9.0e-9;
  s.J = 6.0e-9;
  return s;
}

inline std::array<bool, 6> all_fixed() { return {true, true, true, true, true, true}; }
inline std::array<bool, 6> pinned() { return {true, true, true, false, false, false}; }

/// Cantilever along x from the origin, clamped at node "root", free at node "tip".
inline Model cantilever(double L, int elements, const Section& s = test_section(),
                        const Material& m = steel()) {
  Model model;
  const int a = model.add_node("root", Vec3::Zero());
  const int b = model.add_node("tip", Vec3(L, 0, 0));
  model.add_beam("beam", a, b, s, m, elements);
  model.add_support(a, all_fixed());
  return model;
}

inline LoadCase point_load(const std::string& name, int node, const Vec3& F,
                           const Vec3& M = Vec3::Zero()) {
  LoadCase lc;
  lc.name = name;
  lc.loads.push_back({DofOwner::node(node), F, M});
  return lc;
}

/// A 1 m cantilever (2 elements) with a beam hanging from its tip by a spherical joint "ball",
/// free at its lower end "q": a mechanism of mobility 3. Load case "push" along x at q.
inline Model pendulum_on_cantilever() {
  Model m = cantilever(1.0, 2);
  const int p = m.add_node("p", Vec3(1, 0, 0));
  const int q = m.add_node("q", Vec3(1, 0, -0.5));
  m.add_beam("pendulum", p, q, test_section(), steel(), 2);
  Joint j;
  j.name = "ball";
  j.type = JointType::spherical;
  j.node_a = *m.find_node("tip");
  j.node_b = p;
  m.add_joint(j);
  m.add_load_case(point_load("push", q, Vec3(1, 0, 0)));
  return m;
}

}  // namespace pkmfe::testing
