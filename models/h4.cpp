#include <array>
#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/h4.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ch.20 sec 3.2.1: A_i at q = 0 (cm) as printed, and the sign vectors of eq 13 (reproducing
// eq 26).
constexpr double kGuides[4][2] = {{-48, -48}, {-48, 48}, {6, 48}, {48, -6}};
constexpr double kE1[4] = {-1, -1, 1, 1};
constexpr double kE2[4] = {-1, 1, 1, -1};

std::string chain(int i) { return "chain" + std::to_string(i + 1); }

/// Inertia of a thin rod of mass m and length L along unit d, about its centre.
Mat3 rod_inertia(double m, double L, const Vec3& d) {
  return m * L * L / 12.0 * (Mat3::Identity() - d * d.transpose());
}

using Params = std::vector<FamilyParameter>;

/// Ch.20 eq 25 (cm read as 0.01 m) and the pose limits.
Params geometry_parameters() {
  const double Qz = 0.42;
  return {
      FamilyParameter::make("h", 0.06, "m", 0.0, 10.0,
                            "offset of each lateral bar's revolute from the centre B along the "
                            "central bar (Ch.20 eq 25: h = 6 cm)"),
      FamilyParameter::make("d", 0.06, "m", 0.0, 10.0,
                            "offset of each ball-joint centre B_i from its lateral bar's revolute "
                            "(Ch.20 eq 25: d = 6 cm)"),
      FamilyParameter::make("Qz", Qz, "m", 0.0, 10.0,
                            "depth of B below the base at the home pose (Ch.20 eq 25: 42 cm)"),
      FamilyParameter::make("rod_length_12", std::sqrt(3.0) * Qz, "m", 0.0, 10.0,
                            "rods of chains 1 and 2 (Ch.20 eq 25: M1 = M2 = sqrt(3) Qz)"),
      FamilyParameter::make("rod_length_34", std::sqrt(2.0) * Qz, "m", 0.0, 10.0,
                            "rods of chains 3 and 4 (Ch.20 eq 25: M3 = M4 = sqrt(2) Qz)"),
      FamilyParameter::make("rod_width", 0.08, "m", 0.0, 10.0,
                            "distance of the two rods of a parallelogram (horizontal, normal to "
                            "the chain's home direction; not given in Ch.20)"),
      FamilyParameter::make("stroke_min", -0.30, "m", -10.0, 10.0,
                            "lowest carriage position q (0: the guide origin P_i)", false),
      FamilyParameter::make("stroke_max", 0.30, "m", -10.0, 10.0, "highest carriage position q",
                            false),
      FamilyParameter::make("rod_margin", 10.0 * kDeg, "rad", 0.0, kPi / 2,
                            "smallest angle of the rods from the horizontal (the serial "
                            "singularity A_iB_i . z = 0)",
                            false),
      FamilyParameter::make("ball_joint_max_angle", 40.0 * kDeg, "rad", 0.0, kPi / 2,
                            "largest tilt of the rods towards their pair's width direction"),
      FamilyParameter::make(
          "guide_mode", 0, "-", 0, 1,
          "guide origins P_i: 0 fixed at Ch.20 sec 3.2.1's printed A_i (cm: "
          "(-48, -48), (-48, 48), (6, 48), (48, -6)); 1 following h, d and Qz as "
          "eq 25 places them: (-h-Qz, -d-Qz), (-h-Qz, d+Qz), (h, d+Qz), (h+Qz, -d)",
          false, true)};
}

/// Tubes, masses, actuators and mesh: pkmfe's own realistic values.
Params structure_parameters() {
  return {
      FamilyParameter::make("rod_diameter", 0.016, "m", 0.0, 1.0, "rod tube outer diameter"),
      FamilyParameter::make("rod_wall", 0.0015, "m", 0.0, 1.0, "rod tube wall"),
      FamilyParameter::make("youngs_modulus", 110e9, "Pa", 0.0, kInf,
                            "rods' axial Young's modulus (pultruded carbon-fibre tube)"),
      FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "rods' Poisson's ratio"),
      FamilyParameter::make("density", 1550.0, "kg/m^3", 0.0, kInf, "rods' density"),
      FamilyParameter::make("carriage_mass", 0.8, "kg", 0.0, kInf,
                            "each linear actuator's carriage with its joint housings", false),
      FamilyParameter::make("lateral_bar_mass", 0.15, "kg", 0.0, kInf, "each lateral bar", false),
      FamilyParameter::make("platform_mass", 0.25, "kg", 0.0, kInf,
                            "central bar (the end effector) with its tool flange", false),
      FamilyParameter::make("platform_inertia_xx", 1.0e-4, "kg m^2", 0.0, kInf,
                            "central bar inertia about x and y through B", false),
      FamilyParameter::make("platform_inertia_zz", 3.0e-4, "kg m^2", 0.0, kInf,
                            "central bar inertia about z through B", false),
      FamilyParameter::make("actuator_stiffness", 2.0e7, "N/m", 0.0, kInf,
                            "axial stiffness of each linear actuator (ball screw or linear "
                            "motor with its guide: 20 N/um)"),
      FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                            "linear actuators: 0 passive (mechanism), 1 locked, 2 elastic", false,
                            true),
      FamilyParameter::make("rod_elements", 2, "-", 1, 1000, "beam elements per rod", false, true)};
}

}  // namespace

H4::H4() {
  for (const Params& group : {geometry_parameters(), structure_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string H4::description() const {
  return "H4 3T1R PKM with four vertical linear actuators, data of Ch.20 eq 25 (Falahian, Daniali "
         "& Varedi) of Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012";
}

void H4::validate_parameters() const {
  const std::string f = "family 'h4': parameter ";
  if (!(p("stroke_max") > p("stroke_min")))
    throw InputError(f + "'stroke_max' must exceed stroke_min");
  if (!(p("rod_wall") <= p("rod_diameter") / 2))
    throw InputError(f + "'rod_wall' exceeds half of rod_diameter");
}

Pose H4::home_pose() const { return Pose::from_rotation_z(Vec3(0, 0, -p("Qz")), 0.0); }

std::vector<std::string> H4::task_coordinates() const { return {"vx", "vy", "vz", "wz"}; }

MatX H4::task_basis() const {
  MatX S = MatX::Zero(6, 4);
  S(0, 0) = S(1, 1) = S(2, 2) = S(5, 3) = 1.0;
  return S;
}

std::vector<std::string> H4::actuated_joint_names() const {
  return {"chain1.P", "chain2.P", "chain3.P", "chain4.P"};
}

std::vector<Vec3> H4::guide_points() const {
  std::vector<Vec3> out;
  if (p("guide_mode") == 1) {
    const double h = p("h"), d = p("d"), Qz = p("Qz");
    return {Vec3(-h - Qz, -d - Qz, 0), Vec3(-h - Qz, d + Qz, 0), Vec3(h, d + Qz, 0),
            Vec3(h + Qz, -d, 0)};
  }
  for (const auto& g : kGuides) out.emplace_back(0.01 * g[0], 0.01 * g[1], 0.0);
  return out;
}

H4::ChainState H4::solve_chain(int i, const Pose& pose) const {
  ChainState s;
  const double M = i < 2 ? p("rod_length_12") : p("rod_length_34");
  const Vec3 P = guide_points()[i];
  s.C = pose.position + pose.rotation * Vec3(p("h") * kE1[i], 0, 0);
  s.B = s.C + Vec3(0, p("d") * kE2[i], 0);
  // Width: horizontal, normal to the chain's home direction (fixed in the base).
  const Vec3 B0 = home_pose().position + Vec3(p("h") * kE1[i], p("d") * kE2[i], 0);
  s.w = Vec3::UnitZ().cross(B0 - P).normalized();
  const Vec3 dv = s.B - P;
  const double disc = dv.z() * dv.z() + M * M - dv.squaredNorm();
  const std::string n = chain(i);
  if (!(disc >= 0.0)) {
    s.reason = n + ": the rods cannot reach the guide (out of reach)";
    return s;
  }
  s.q = dv.z() + std::sqrt(disc);
  s.A = P + s.q * Vec3::UnitZ();
  s.u = (s.B - s.A) / M;
  if (s.q < p("stroke_min") || s.q > p("stroke_max")) {
    s.reason = n + ": carriage position " + std::to_string(s.q) + " m outside its stroke";
    return s;
  }
  if (std::abs(s.u.z()) < std::sin(p("rod_margin"))) {
    s.reason = n + ": rods too close to the horizontal (singularity)";
    return s;
  }
  if (std::abs(s.u.dot(s.w)) > std::sin(p("ball_joint_max_angle"))) {
    s.reason = n + ": rods tilted beyond ball_joint_max_angle";
    return s;
  }
  s.ok = true;
  return s;
}

IkResult H4::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q = VecX::Zero(4);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  const Mat3& R = pose.rotation;
  if (const std::string why =
          z_rotation_problem(R, "platform tilted: an H4 pose rotates about z only");
      !why.empty()) {
    r.reason = why;
    return r;
  }
  collect_legs(r, 4, [&](int i) {
    const ChainState s = solve_chain(i, pose);
    return LegOutcome{s.q, s.ok, s.reason};
  });
  return r;
}

MatX H4::inverse_jacobian(const Pose& pose) const {
  require_reachable(pose);
  MatX J(4, 4);
  for (int i = 0; i < 4; ++i) {
    const ChainState s = solve_chain(i, pose);
    const Vec3 AB = s.B - s.A;
    const Vec3 arm = Vec3::UnitZ().cross(s.C - pose.position);  // v of the lateral bar per wz
    J.block<1, 3>(i, 0) = AB.transpose() / AB.z();
    J(i, 3) = AB.dot(arm) / AB.z();
  }
  return J;
}

namespace {

using ChainState = H4::ChainState;

/// Node indices of one chain, base to lateral bar.
struct ChainNodes {
  int guide, carriage, top1, top2, rod1a, rod1b, rod2a, rod2b, bar1, bar2;
};

constexpr int kChainNodes = 10;  ///< nodes of a chain (ChainNodes), before the beams' own
constexpr int kChainJoints = 5;  ///< P, U1, S1, U2, S2

/// The positions of the ten chain nodes (ChainNodes order) at chain state s; w2 = rod_width / 2.
std::array<Vec3, kChainNodes> chain_node_positions(const ChainState& s, double w2) {
  const std::array<Vec3, 8> q = detail::parallelogram_node_positions(s.A, s.B, w2 * s.w);
  return {s.A, s.A, q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]};
}

/// The ten nodes of chain i; w2 = rod_width / 2 (m).
ChainNodes add_chain_nodes(Model& m, int i, const ChainState& s, double w2) {
  const std::string n = chain(i) + ".";
  const std::array<Vec3, kChainNodes> x = chain_node_positions(s, w2);
  ChainNodes k;
  k.guide = m.add_node("base.P" + std::to_string(i + 1), x[0]);
  k.carriage = m.add_node(n + "carriage", x[1]);
  k.top1 = m.add_node(n + "carriage1", x[2]);
  k.top2 = m.add_node(n + "carriage2", x[3]);
  k.rod1a = m.add_node(n + "rod1_a", x[4]);
  k.rod1b = m.add_node(n + "rod1_b", x[5]);
  k.rod2a = m.add_node(n + "rod2_a", x[6]);
  k.rod2b = m.add_node(n + "rod2_b", x[7]);
  k.bar1 = m.add_node(n + "bar1", x[8]);
  k.bar2 = m.add_node(n + "bar2", x[9]);
  return k;
}

/// The second axis of a carriage's universal joints: normal to the rods, fixed in them.
Vec3 rod_swing(const ChainState& s) { return s.u.cross(s.w).normalized(); }

/// Carriage inertia: a 0.1 m block, m (0.1)^2 / 10.
Mat3 carriage_inertia(double carriage_mass) { return carriage_mass * 1e-3 * Mat3::Identity(); }

/// Lateral bar j (0, 1): its mass centre and inertia (a rod between the bars' ends of chains
/// 2j and 2j + 1, along y); st: the four chains' states.
RigidBody lateral_bar(const ChainState* st, int j, double bar_mass) {
  RigidBody b;
  b.name = "lateral" + std::to_string(j + 1);
  b.mass = bar_mass;
  b.com = st[2 * j].C;
  const double len = (st[2 * j].B - st[2 * j + 1].B).norm();
  b.inertia = rod_inertia(bar_mass, len, Vec3::UnitY());
  return b;
}

/// Chain i's joints: the actuated prismatic (act, k_act N/m), a universal at the carriage and
/// a spherical at the lateral bar on each rod.
void add_chain_joints(Model& m, int i, const ChainState& s, const ChainNodes& k, Actuation act,
                      double k_act) {
  const std::string n = chain(i) + ".";
  Joint P;
  P.name = n + "P";
  P.type = JointType::prismatic;
  P.node_a = k.carriage;
  P.node_b = k.guide;
  P.axes = {Vec3::UnitZ()};
  P.actuation = {act};
  P.actuator_stiffness = {k_act};
  m.add_joint(P);
  const Vec3 swing = rod_swing(s);
  const int top[2][2] = {{k.rod1a, k.top1}, {k.rod2a, k.top2}};
  const int bottom[2][2] = {{k.bar1, k.rod1b}, {k.bar2, k.rod2b}};
  add_rod_pair_joints(m, n, top, bottom, s.w, swing);
}

/// Base, carriages, the two lateral bars (with their revolute nodes lat[0..1]) and the central
/// bar (platform, with its revolute nodes cen[0..1]).
void add_bodies(Model& m, const Pose& pose, const std::vector<ChainState>& st,
                const std::vector<ChainNodes>& cn, const int lat[2], const int cen[2],
                double carriage_mass, double bar_mass, double platform_mass,
                const Vec3& platform_inertia) {
  RigidBody base;
  base.name = "base";
  base.fixed = true;
  for (const auto& k : cn) base.nodes.push_back(k.guide);
  m.add_rigid_body(base);
  const Mat3 Jc = carriage_inertia(carriage_mass);
  for (int i = 0; i < 4; ++i)
    m.add_rigid_body({chain(i) + ".carriage",
                      carriage_mass,
                      st[i].A,
                      Jc,
                      {cn[i].carriage, cn[i].top1, cn[i].top2}});
  for (int j = 0; j < 2; ++j) {
    RigidBody bar = lateral_bar(st.data(), j, bar_mass);
    bar.nodes = {lat[j], cn[2 * j].bar1, cn[2 * j].bar2, cn[2 * j + 1].bar1, cn[2 * j + 1].bar2};
    m.add_rigid_body(bar);
  }
  RigidBody plat = posed_platform("platform", pose, platform_mass, platform_inertia);
  plat.nodes = {cen[0], cen[1]};
  m.add_rigid_body(plat);
}

}  // namespace

Model H4::build(const Pose& pose) const {
  require_reachable(pose);
  const Material mat = Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density"));
  const Section rod = Section::tube(p("rod_diameter"), p("rod_wall"));
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));

  Model m;
  m.name = "h4";
  std::vector<ChainState> st;
  std::vector<ChainNodes> cn;
  for (int i = 0; i < 4; ++i) {
    st.push_back(solve_chain(i, pose));
    cn.push_back(add_chain_nodes(m, i, st.back(), 0.5 * p("rod_width")));
  }
  int lat[2], cen[2];
  for (int j = 0; j < 2; ++j) {
    lat[j] = m.add_node("lateral" + std::to_string(j + 1) + ".C", st[2 * j].C);
    cen[j] = m.add_node("platform.C" + std::to_string(j + 1), st[2 * j].C);
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  add_bodies(m, pose, st, cn, lat, cen, p("carriage_mass"), p("lateral_bar_mass"),
             p("platform_mass"), inertia);
  for (int i = 0; i < 4; ++i) {
    BeamOrientation o;
    o.up = st[i].w;  // the rods stay within ball_joint_max_angle of normal to it
    const std::string n = chain(i) + ".";
    const int el = static_cast<int>(p("rod_elements"));
    m.add_beam(n + "rod1", cn[i].rod1a, cn[i].rod1b, rod, mat, el, o);
    m.add_beam(n + "rod2", cn[i].rod2a, cn[i].rod2b, rod, mat, el, o);
  }
  for (int i = 0; i < 4; ++i) add_chain_joints(m, i, st[i], cn[i], act, p("actuator_stiffness"));
  for (int j = 0; j < 2; ++j) {
    Joint R;
    R.name = "platform.R" + std::to_string(j + 1);
    R.type = JointType::revolute;
    R.node_a = cen[j];
    R.node_b = lat[j];
    R.axes = {Vec3::UnitZ()};
    m.add_joint(R);
  }
  detail::add_fx_1000N_load_case(m);
  return m;
}

void H4::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const int el = static_cast<int>(p("rod_elements"));
  // The structure build() makes with these parameters: the chains' nodes (ChainNodes order),
  // then lateral j's and the platform's revolute nodes, then the rods' internal nodes; bodies
  // base, four carriages, two lateral bars, platform; kChainJoints per chain, then the
  // platform's two revolutes.
  const std::size_t nodes = 4 * kChainNodes + 4 + 8 * static_cast<std::size_t>(el - 1);
  detail::require_model_shape(
      m, "h4",
      {nodes, 8, 8 * static_cast<std::size_t>(el), 4 * kChainJoints + 2, 0, "base.P1",
       4 * kChainNodes, "lateral1.C", 0, "chain1.P", 7, "platform"});

  const double w2 = 0.5 * p("rod_width"), carriage_mass = p("carriage_mass");
  const Mat3 Jc = carriage_inertia(carriage_mass);
  std::array<ChainState, 4> st;
  std::vector<Vec3> axes;
  for (int i = 0; i < 4; ++i) {
    st[i] = solve_chain(i, pose);
    const std::array<Vec3, kChainNodes> x = chain_node_positions(st[i], w2);
    for (int k = 0; k < kChainNodes; ++k) m.set_node_position(kChainNodes * i + k, x[k]);
    m.set_body_inertial(1 + i, carriage_mass, st[i].A, Jc);
    axes.assign({st[i].w, rod_swing(st[i])});
    m.set_joint_axes(kChainJoints * i + 1, axes);  // U1 (P keeps z; the spherical ones: none)
    m.set_joint_axes(kChainJoints * i + 3, axes);  // U2
  }
  for (int j = 0; j < 2; ++j) {
    m.set_node_position(4 * kChainNodes + 2 * j, st[2 * j].C);      // lateral j's revolute
    m.set_node_position(4 * kChainNodes + 2 * j + 1, st[2 * j].C);  // the platform's
    const RigidBody bar = lateral_bar(st.data(), j, p("lateral_bar_mass"));
    m.set_body_inertial(5 + j, bar.mass, bar.com, bar.inertia);
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  detail::update_posed_platform(m, 7, pose, p("platform_mass"), inertia);

  // The rods in build()'s order (per chain: rod1, rod2): internal nodes on the chord, as
  // Model::add_beam places them, and the elements' reference direction.
  int element = 0;
  for (int i = 0; i < 4; ++i) {
    const int b = kChainNodes * i;
    const int ends[2][2] = {{b + 4, b + 5}, {b + 6, b + 7}};
    BeamOrientation o;
    o.up = st[i].w;
    for (const auto& end : ends)
      element = detail::update_beam_member(m, element, end[0], end[1], el, o);
  }
}

}  // namespace pkmfe
