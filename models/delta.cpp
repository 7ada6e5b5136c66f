#include <array>
#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/delta.hpp>
#include <pkmfe/models/detail/family_parts.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string leg(int i) { return "leg" + std::to_string(i + 1); }

/// Radial unit vector of leg i (azimuth i * 120 deg).
Vec3 radial(int i) {
  const double g = i * 2.0 * kPi / 3.0;
  return Vec3(std::cos(g), std::sin(g), 0.0);
}

/// Inertia of a thin rod of mass m and length L along unit d, about its centre.
Mat3 rod_inertia(double m, double L, const Vec3& d) {
  return m * L * L / 12.0 * (Mat3::Identity() - d * d.transpose());
}

using Params = std::vector<FamilyParameter>;

/// Base, platform, arms and forearms (m), home pose.
Params geometry_parameters() {
  return {FamilyParameter::make("base_radius", 0.20, "m", 0.0, 10.0,
                                "base centre to each actuated axis (legs at 0, 120, 240 deg, axes "
                                "tangential)"),
          FamilyParameter::make("platform_radius", 0.05, "m", 0.0, 10.0,
                                "platform centre to the middle of each forearm's lower bar"),
          FamilyParameter::make("arm_length", 0.35, "m", 0.0, 10.0,
                                "upper arm, actuated axis to the middle of the elbow bar"),
          FamilyParameter::make("forearm_length", 0.80, "m", 0.0, 10.0,
                                "parallelogram rods, joint centre to joint centre"),
          FamilyParameter::make("forearm_width", 0.10, "m", 0.0, 10.0,
                                "parallelogram width: distance of the two rods (elbow bar and "
                                "platform bar length)"),
          FamilyParameter::make("home_z", -0.80, "m", -10.0, 0.0,
                                "height of the platform centre at the home pose (arms 25.4 deg "
                                "below horizontal with the defaults)")};
}

/// Tubes and their materials: aluminium upper arms, carbon-fibre rods.
Params section_parameters() {
  return {
      FamilyParameter::make("arm_diameter", 0.050, "m", 0.0, 1.0, "upper arm tube outer diameter"),
      FamilyParameter::make("arm_wall", 0.003, "m", 0.0, 1.0, "upper arm tube wall"),
      FamilyParameter::make("rod_diameter", 0.016, "m", 0.0, 1.0,
                            "forearm rod tube outer diameter"),
      FamilyParameter::make("rod_wall", 0.0015, "m", 0.0, 1.0, "forearm rod tube wall"),
      FamilyParameter::make("arm_youngs_modulus", 70e9, "Pa", 0.0, kInf,
                            "upper arms' Young's modulus (aluminium alloy 6061-T6)"),
      FamilyParameter::make("arm_density", 2700.0, "kg/m^3", 0.0, kInf, "upper arms' density"),
      FamilyParameter::make("rod_youngs_modulus", 110e9, "Pa", 0.0, kInf,
                            "rods' axial Young's modulus (pultruded carbon-fibre tube)"),
      FamilyParameter::make("rod_density", 1550.0, "kg/m^3", 0.0, kInf, "rods' density"),
      FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "Poisson's ratio of both tubes")};
}

/// Lumped masses, actuators, mesh.
Params mass_actuator_parameters() {
  return {
      FamilyParameter::make("elbow_mass", 0.15, "kg", 0.0, kInf,
                            "each elbow bar with its two ball-joint housings (rigid body)", false),
      FamilyParameter::make("platform_mass", 0.40, "kg", 0.0, kInf,
                            "moving platform with its ball studs (no payload)", false),
      FamilyParameter::make("platform_inertia_xx", 2.5e-4, "kg m^2", 0.0, kInf,
                            "platform inertia about x and y (disc of radius 0.05 m: m r^2 / 4)",
                            false),
      FamilyParameter::make("platform_inertia_zz", 5.0e-4, "kg m^2", 0.0, kInf,
                            "platform inertia about z (disc: m r^2 / 2)", false),
      FamilyParameter::make("actuator_stiffness", 1.0e5, "N m/rad", 0.0, kInf,
                            "torsional stiffness of each actuated revolute (servo motor, gearbox "
                            "and its output bearing)"),
      FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                            "actuated revolutes: 0 passive (mechanism), 1 locked, 2 elastic", false,
                            true),
      FamilyParameter::make("arm_elements", 3, "-", 1, 1000, "beam elements per upper arm", false,
                            true),
      FamilyParameter::make("rod_elements", 2, "-", 1, 1000, "beam elements per forearm rod", false,
                            true)};
}

/// Workspace limits (rad).
Params limit_parameters() {
  return {FamilyParameter::make("arm_angle_min", -45.0 * kDeg, "rad", -kPi, kPi,
                                "lowest actuated angle (upper arm angle below horizontal)", false),
          FamilyParameter::make("arm_angle_max", 90.0 * kDeg, "rad", -kPi, kPi,
                                "highest actuated angle", false),
          FamilyParameter::make("ball_joint_max_angle", 40.0 * kDeg, "rad", 0.0, kPi / 2,
                                "largest sideways tilt of the rods out of the arm's plane "
                                "(|u . e| <= sin of it): the ball joints' cone"),
          FamilyParameter::make("elbow_margin", 10.0 * kDeg, "rad", 0.0, kPi / 2,
                                "smallest distance of the elbow from its stretched / folded "
                                "singularity: |u . dB/dq| / arm_length >= sin(elbow_margin)",
                                false)};
}

}  // namespace

Delta::Delta() {
  for (const Params& group : {geometry_parameters(), section_parameters(),
                              mass_actuator_parameters(), limit_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Delta::description() const {
  return "3-R(SS)2 Delta robot (Clavel 1988): translational, parallelogram forearms; geometry, "
         "tubes and masses of a pick-and-place design of pkmfe's own";
}

void Delta::validate_parameters() const {
  const std::string f = "family 'delta': parameter ";
  if (!(p("arm_angle_max") > p("arm_angle_min")))
    throw InputError(f + "'arm_angle_max' must exceed arm_angle_min");
  if (!(p("arm_wall") <= p("arm_diameter") / 2))
    throw InputError(f + "'arm_wall' exceeds half of arm_diameter");
  if (!(p("rod_wall") <= p("rod_diameter") / 2))
    throw InputError(f + "'rod_wall' exceeds half of rod_diameter");
}

Pose Delta::home_pose() const { return Pose::from_rotation_z(Vec3(0, 0, p("home_z")), 0.0); }

std::vector<std::string> Delta::task_coordinates() const { return {"vx", "vy", "vz"}; }

MatX Delta::task_basis() const {
  MatX S = MatX::Zero(6, 3);
  S(0, 0) = S(1, 1) = S(2, 2) = 1.0;
  return S;
}

std::vector<std::string> Delta::actuated_joint_names() const {
  return {"leg1.R1", "leg2.R1", "leg3.R1"};
}

Delta::LegState Delta::solve_leg(int i, const Pose& pose) const {
  LegState s;
  s.r = radial(i);
  s.e = Vec3::UnitZ().cross(s.r);
  const double L = p("arm_length"), l = p("forearm_length");
  s.A = p("base_radius") * s.r;
  s.C = pose.position + p("platform_radius") * s.r;
  const Vec3 d = s.C - s.A;
  const double X = d.dot(s.r), Z = d.z(), rho = std::hypot(X, Z);
  const double c = (L * L + d.squaredNorm() - l * l) / (2.0 * L * rho);
  const std::string n = leg(i);
  if (!(rho > 0.0) || std::abs(c) > 1.0) {
    s.reason = n + ": forearm cannot reach the arm circle (out of reach)";
    return s;
  }
  s.q = -std::atan2(Z, X) - std::acos(c);
  if (s.q > kPi) s.q -= 2 * kPi;
  if (s.q < -kPi) s.q += 2 * kPi;
  s.B = s.A + L * (std::cos(s.q) * s.r - std::sin(s.q) * Vec3::UnitZ());
  s.u = (s.C - s.B) / l;
  if (s.q < p("arm_angle_min") || s.q > p("arm_angle_max")) {
    s.reason = n + ": actuated angle " + std::to_string(s.q) + " rad outside its range";
    return s;
  }
  if (std::abs(s.u.dot(s.e)) > std::sin(p("ball_joint_max_angle"))) {
    s.reason = n + ": rods tilted sideways beyond ball_joint_max_angle";
    return s;
  }
  const Vec3 dB = -std::sin(s.q) * s.r - std::cos(s.q) * Vec3::UnitZ();
  if (std::abs(s.u.dot(dB)) < std::sin(p("elbow_margin"))) {
    s.reason = n + ": elbow too close to its singularity";
    return s;
  }
  s.ok = true;
  return s;
}

IkResult Delta::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q = VecX::Zero(3);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  if ((pose.rotation - Mat3::Identity()).norm() > 1e-9) {
    r.reason = "platform rotated: a Delta platform only translates";
    return r;
  }
  collect_legs(r, 3, [&](int i) {
    const LegState s = solve_leg(i, pose);
    return LegOutcome{s.q, s.ok, s.reason};
  });
  return r;
}

MatX Delta::inverse_jacobian(const Pose& pose) const {
  require_reachable(pose);
  MatX J(3, 3);
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    const Vec3 dB = p("arm_length") * (-std::sin(s.q) * s.r - std::cos(s.q) * Vec3::UnitZ());
    J.row(i) = s.u.transpose() / s.u.dot(dB);
  }
  return J;
}

std::optional<Pose> Delta::forward_kinematics(const VecX& q) const {
  if (q.size() != 3 || !q.allFinite()) return std::nullopt;
  const double L = p("arm_length"), l = p("forearm_length");
  Vec3 P[3];  // sphere centres: elbow minus the platform offset
  for (int i = 0; i < 3; ++i) {
    const Vec3 r = radial(i);
    P[i] = (p("base_radius") - p("platform_radius")) * r +
           L * (std::cos(q(i)) * r - std::sin(q(i)) * Vec3::UnitZ());
  }
  const double d = (P[1] - P[0]).norm();
  if (!(d > 0.0)) return std::nullopt;
  const Vec3 ex = (P[1] - P[0]) / d;
  const double a = ex.dot(P[2] - P[0]);
  const Vec3 w = P[2] - P[0] - a * ex;
  const double b = w.norm();
  if (!(b > 1e-12 * d)) return std::nullopt;
  const Vec3 ey = w / b;
  const Vec3 ez = ex.cross(ey);
  // Equal radii: x = d/2, y from |p - P2| = |p - P0|.
  const double x = 0.5 * d, y = (a * a + b * b - 2.0 * a * x) / (2.0 * b);
  const double h2 = l * l - x * x - y * y;
  if (h2 < 0.0) return std::nullopt;
  const Vec3 mid = P[0] + x * ex + y * ey;
  const double h = std::sqrt(h2);
  const Vec3 up = mid + h * ez, down = mid - h * ez;
  Pose out;
  out.position = up.z() < down.z() ? up : down;
  return out;
}

namespace {

using LegState = Delta::LegState;

/// Node indices of one leg, base to platform.
struct LegNodes {
  int base, arm_a, arm_b, bar1, bar2, rod1a, rod1b, rod2a, rod2b, plat1, plat2;
};

constexpr int kLegNodes = 11;  ///< nodes of a leg (LegNodes), before the beams' own
constexpr int kLegJoints = 5;  ///< R1, U1, S1, U2, S2
constexpr int kLegLinks = 3;   ///< the arm and the two rods, as beams

/// The positions of the eleven leg nodes (LegNodes order) at leg state s; w2 = forearm_width / 2.
std::array<Vec3, kLegNodes> leg_node_positions(const LegState& s, double w2) {
  const std::array<Vec3, 8> q = detail::parallelogram_node_positions(s.B, s.C, w2 * s.e);
  return {s.A, s.A, s.B, q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]};
}

/// The eleven nodes of leg i at its solved configuration s; w2 = forearm_width / 2 (m).
LegNodes add_leg_nodes(Model& m, int i, const LegState& s, double w2) {
  const std::string n = leg(i) + ".";
  const std::string k1 = std::to_string(i + 1);
  const std::array<Vec3, kLegNodes> x = leg_node_positions(s, w2);
  LegNodes k;
  k.base = m.add_node("base.A" + k1, x[0]);
  k.arm_a = m.add_node(n + "arm_a", x[1]);
  k.arm_b = m.add_node(n + "arm_b", x[2]);
  k.bar1 = m.add_node(n + "elbow1", x[3]);
  k.bar2 = m.add_node(n + "elbow2", x[4]);
  k.rod1a = m.add_node(n + "rod1_a", x[5]);
  k.rod1b = m.add_node(n + "rod1_b", x[6]);
  k.rod2a = m.add_node(n + "rod2_a", x[7]);
  k.rod2b = m.add_node(n + "rod2_b", x[8]);
  k.plat1 = m.add_node("platform.C" + k1 + "a", x[9]);
  k.plat2 = m.add_node("platform.C" + k1 + "b", x[10]);
  return k;
}

/// The direction normal to a rod that a universal joint's second axis follows (fixed in the
/// rod: it blocks the rod's idle spin).
Vec3 rod_swing(const LegState& s) { return s.u.cross(s.e).normalized(); }

/// Base (fixed), the three elbow bars (mass kg, length width m) and the platform.
void add_bodies(Model& m, const Pose& pose, const std::vector<LegState>& st,
                const std::vector<LegNodes>& ln, double elbow_mass, double width,
                double platform_mass, const Vec3& platform_inertia) {
  RigidBody base;
  base.name = "base";
  base.fixed = true;
  for (const auto& k : ln) base.nodes.push_back(k.base);
  m.add_rigid_body(base);
  for (std::size_t i = 0; i < ln.size(); ++i)
    m.add_rigid_body({leg(static_cast<int>(i)) + ".elbow",
                      elbow_mass,
                      st[i].B,
                      rod_inertia(elbow_mass, width, st[i].e),
                      {ln[i].arm_b, ln[i].bar1, ln[i].bar2}});
  RigidBody plat = posed_platform("platform", pose, platform_mass, platform_inertia);
  for (const auto& k : ln) {
    plat.nodes.push_back(k.plat1);
    plat.nodes.push_back(k.plat2);
  }
  m.add_rigid_body(plat);
}

/// Leg i's joints: the actuated revolute (act, k_act N m/rad), a universal at the elbow end
/// and a spherical at the platform end of each rod.
void add_leg_joints(Model& m, int i, const LegState& s, const LegNodes& k, Actuation act,
                    double k_act) {
  const std::string n = leg(i) + ".";
  Joint R;
  R.name = n + "R1";
  R.type = JointType::revolute;
  R.node_a = k.arm_a;
  R.node_b = k.base;
  R.axes = {s.e};
  R.actuation = {act};
  R.actuator_stiffness = {k_act};
  m.add_joint(R);
  const Vec3 swing = rod_swing(s);
  const int top[2][2] = {{k.rod1a, k.bar1}, {k.rod2a, k.bar2}};
  const int bottom[2][2] = {{k.plat1, k.rod1b}, {k.plat2, k.rod2b}};
  add_rod_pair_joints(m, n, top, bottom, s.e, swing);
}

}  // namespace

Model Delta::build(const Pose& pose) const {
  require_reachable(pose);
  const double nu = p("poisson_ratio");
  const Material arm_mat = Material::from_nu(p("arm_youngs_modulus"), nu, p("arm_density"));
  const Material rod_mat = Material::from_nu(p("rod_youngs_modulus"), nu, p("rod_density"));
  const Section arm = Section::tube(p("arm_diameter"), p("arm_wall"));
  const Section rod = Section::tube(p("rod_diameter"), p("rod_wall"));
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));
  const int arm_el = static_cast<int>(p("arm_elements"));
  const int rod_el = static_cast<int>(p("rod_elements"));

  Model m;
  m.name = "delta";
  std::vector<LegState> st;
  std::vector<LegNodes> ln;
  for (int i = 0; i < 3; ++i) {
    st.push_back(solve_leg(i, pose));
    ln.push_back(add_leg_nodes(m, i, st.back(), 0.5 * p("forearm_width")));
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  add_bodies(m, pose, st, ln, p("elbow_mass"), p("forearm_width"), p("platform_mass"), inertia);
  for (int i = 0; i < 3; ++i) {
    BeamOrientation o;
    o.up = st[i].e;  // normal to the arm; the rods stay within ball_joint_max_angle of it
    const std::string n = leg(i) + ".";
    m.add_beam(n + "arm", ln[i].arm_a, ln[i].arm_b, arm, arm_mat, arm_el, o);
    m.add_beam(n + "rod1", ln[i].rod1a, ln[i].rod1b, rod, rod_mat, rod_el, o);
    m.add_beam(n + "rod2", ln[i].rod2a, ln[i].rod2b, rod, rod_mat, rod_el, o);
  }
  for (int i = 0; i < 3; ++i) add_leg_joints(m, i, st[i], ln[i], act, p("actuator_stiffness"));
  detail::add_fx_1000N_load_case(m);
  return m;
}

void Delta::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const int arm_el = static_cast<int>(p("arm_elements"));
  const int rod_el = static_cast<int>(p("rod_elements"));
  const int per_leg_beams = arm_el + 2 * rod_el;
  // The structure build() makes with these parameters: the legs' nodes (LegNodes order), then
  // the beams' internal nodes; bodies base, the three elbows, platform; kLegJoints per leg.
  const std::size_t nodes = 3 * kLegNodes + 3 * (per_leg_beams - kLegLinks);
  detail::require_model_shape(
      m, "delta",
      {nodes, 5, static_cast<std::size_t>(3 * per_leg_beams), 3 * kLegJoints, 0, "base.A1",
       3 * kLegNodes - 1, "platform.C3b", 0, "leg1.R1", 4, "platform"});

  const double w2 = 0.5 * p("forearm_width"), elbow_mass = p("elbow_mass");
  std::array<LegState, 3> st;
  std::vector<Vec3> axes(1);
  for (int i = 0; i < 3; ++i) {
    st[i] = solve_leg(i, pose);
    const std::array<Vec3, kLegNodes> x = leg_node_positions(st[i], w2);
    for (int k = 0; k < kLegNodes; ++k) m.set_node_position(kLegNodes * i + k, x[k]);
    m.set_body_inertial(1 + i, elbow_mass, st[i].B,
                        rod_inertia(elbow_mass, p("forearm_width"), st[i].e));
    axes.assign({st[i].e});
    m.set_joint_axes(kLegJoints * i, axes);  // R1
    axes.assign({st[i].e, rod_swing(st[i])});
    m.set_joint_axes(kLegJoints * i + 1, axes);  // U1
    m.set_joint_axes(kLegJoints * i + 3, axes);  // U2 (the spherical joints have no axes)
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  detail::update_posed_platform(m, 4, pose, p("platform_mass"), inertia);

  // The beams in build()'s order (per leg: arm, rod1, rod2): internal nodes on the chord, as
  // Model::add_beam places them, and the elements' reference direction.
  int element = 0;
  for (int i = 0; i < 3; ++i) {
    const int b = kLegNodes * i;
    const int ends[kLegLinks][2] = {{b + 1, b + 2}, {b + 5, b + 6}, {b + 7, b + 8}};
    const int elements[kLegLinks] = {arm_el, rod_el, rod_el};
    BeamOrientation o;
    o.up = st[i].e;
    for (int l = 0; l < kLegLinks; ++l)
      element = detail::update_beam_member(m, element, ends[l][0], ends[l][1], elements[l], o);
  }
}

std::optional<MatX> Delta::constraint_wrenches(const Pose& pose) const {
  MatX W = MatX::Zero(6, 3);
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    if (!s.ok) return std::nullopt;
    W.block<3, 1>(3, i) = s.e.cross(s.u).normalized();
  }
  return W;
}

}  // namespace pkmfe
