#pragma once
/// Random closed-loop models for cross-checks (exact vs Lagrange multipliers, refill, seed).
#include <random>
#include <string>
#include <vector>

#include "test_models.hpp"

namespace pkmfe::testing {

/// A random closed-loop mechanism made stiff: a fixed ground body, three flexible legs joined
/// to the ground and to a rigid platform by random joints whose coordinates are randomly
/// passive, locked or elastic, plus a rigid parallelogram loop (redundant constraints) hung
/// from the platform with one elastic revolute. Returns false if the draw is a mechanism.
inline Model random_model(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rvec = [&]() { return Vec3(u(gen), u(gen), u(gen)); };
  const JointType types[] = {JointType::revolute,  JointType::universal, JointType::spherical,
                             JointType::cylindrical, JointType::prismatic, JointType::planar,
                             JointType::fixed};
  Model m;
  RigidBody ground;
  ground.name = "ground";
  ground.fixed = true;
  RigidBody plat;
  plat.name = "platform";
  plat.mass = 2.0;
  plat.com = Vec3(0, 0, 1.0) + 0.1 * rvec();
  plat.inertia = Vec3(0.05, 0.06, 0.08).asDiagonal();
  std::vector<Joint> joints;
  for (int leg = 0; leg < 3; ++leg) {
    const double ang = 2.0944 * leg + 0.3 * u(gen);
    const Vec3 base(std::cos(ang), std::sin(ang), 0.0);
    const Vec3 top = 0.4 * Vec3(std::cos(ang + 0.5), std::sin(ang + 0.5), 0) + Vec3(0, 0, 1);
    const std::string s = std::to_string(leg);
    const int g = m.add_node("g" + s, base);
    const int a = m.add_node("a" + s, base);
    const int b = m.add_node("b" + s, top);
    const int p = m.add_node("p" + s, top);
    m.add_beam("leg" + s, a, b, test_section(), steel(), 3);
    ground.nodes.push_back(g);
    plat.nodes.push_back(p);
    for (int side = 0; side < 2; ++side) {
      Joint j;
      j.name = "j" + s + (side ? "t" : "b");
      j.type = types[gen() % 7];
      for (int k = 0; k < joint_axis_count(j.type); ++k) j.axes.push_back(rvec());
      j.node_a = side ? b : g;
      j.node_b = side ? p : a;
      const int mcount = static_cast<int>(joint_matrix(j.type, j.axes, false, "").cols());
      for (int k = 0; k < mcount; ++k) {
        const unsigned r = gen() % 4;
        j.actuation.push_back(r < 2 ? Actuation::passive
                                    : (r == 2 ? Actuation::locked : Actuation::elastic));
        j.actuator_stiffness.push_back(r == 3 ? 1e4 * (1.5 + u(gen)) : 0.0);
      }
      joints.push_back(j);
    }
  }
  m.add_rigid_body(ground);
  m.add_rigid_body(plat);
  for (const auto& j : joints) m.add_joint(j);
  // Rigid parallelogram hanging under the platform (3 redundant rows), one revolute elastic.
  const Vec3 o = plat.com + Vec3(0, 0, 0.3);
  const Vec3 ex(0.3, 0, 0), ez(0, 0, 0.2);
  auto n = [&](const std::string& nm, const Vec3& x) { return m.add_node(nm, x); };
  const int h1 = n("h1", o), h2 = n("h2", o + ex);
  const int c1a = n("c1a", o), c1b = n("c1b", o + ez), c2a = n("c2a", o + ex),
            c2b = n("c2b", o + ex + ez), k1 = n("k1", o + ez), k2 = n("k2", o + ex + ez);
  RigidBody holder;
  holder.name = "holder";
  holder.mass = 0.5;
  holder.com = o + 0.5 * ex;
  holder.inertia = Mat3::Identity() * 1e-3;
  holder.nodes = {h1, h2};
  m.add_rigid_body(holder);
  m.add_beam("hanger", m.add_node("hp", plat.com), m.add_node("hh", holder.com), test_section(),
             steel(), 2);
  // Short beams tie the hanger to the platform and to the holder.
  m.add_beam("link", *m.find_node("hp"), plat.nodes[0], test_section(), steel(), 1);
  m.add_beam("link2", *m.find_node("hh"), h1, test_section(), steel(), 1);
  auto body = [&](const std::string& nm, std::vector<int> nodes, const Vec3& com) {
    RigidBody b;
    b.name = nm;
    b.mass = 0.2;
    b.com = com;
    b.inertia = Mat3::Identity() * 1e-3;
    b.nodes = std::move(nodes);
    m.add_rigid_body(b);
  };
  body("crank1", {c1a, c1b}, o + 0.5 * ez);
  body("crank2", {c2a, c2b}, o + ex + 0.5 * ez);
  body("coupler", {k1, k2}, o + 0.5 * ex + ez);
  const Vec3 axis = Vec3(0, 1, 0);
  auto rev = [&](const std::string& nm, int a, int b, bool elastic) {
    Joint j;
    j.name = nm;
    j.type = JointType::revolute;
    j.axes = {axis};
    j.node_a = a;
    j.node_b = b;
    if (elastic) {
      j.actuation = {Actuation::elastic};
      j.actuator_stiffness = {500.0};
    }
    m.add_joint(j);
  };
  rev("q1", h1, c1a, true);
  rev("q2", h2, c2a, false);
  rev("q3", c1b, k1, false);
  rev("q4", c2b, k2, false);
  LoadCase lc;
  lc.name = "random";
  lc.gravity = Vec3(0, 0, -9.81);
  lc.loads.push_back({DofOwner::body(1), 100 * rvec(), 10 * rvec()});
  lc.loads.push_back({DofOwner::node(*m.find_node("b1")), 50 * rvec(), Vec3::Zero()});
  m.add_load_case(lc);
  return m;
}

}  // namespace pkmfe::testing
