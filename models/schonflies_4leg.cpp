#include <Eigen/LU>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/schonflies_4leg.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

std::string leg(int i) { return "leg" + std::to_string(i + 1); }

/// R_e(t) applied to the radial and vertical unit vectors of a leg frame (r, e, z).
Vec3 rot_r(double t, const Vec3& r) { return std::cos(t) * r - std::sin(t) * Vec3::UnitZ(); }
Vec3 rot_z(double t, const Vec3& r) { return std::cos(t) * Vec3::UnitZ() + std::sin(t) * r; }

/// Inertia of a thin rod of mass m and length L along unit d, about its centre.
Mat3 rod_inertia(double m, double L, const Vec3& d) {
  return m * L * L / 12.0 * (Mat3::Identity() - d * d.transpose());
}

constexpr double kInf = std::numeric_limits<double>::infinity();

using Params = std::vector<FamilyParameter>;

/// Leg and platform geometry, home pose (m).
Params geometry_parameters() {
  return {
      FamilyParameter::make(
          "base_radius", 0.30, "m", 0.0, 10.0,
          "distance from the base centre to each actuated axis (legs at 0, 90, 180, "
          "270 deg; axes tangential)"),
      FamilyParameter::make("platform_radius", 0.10, "m", 0.0, 10.0,
                            "distance from the platform reference point to each vertical revolute"),
      FamilyParameter::make(
          "leg_offset", 0.10, "m", 0.0, 10.0,
          "sideways offset of each leg along its axis direction e_i, alternating "
          "+, -, +, - (legs 1..4): the layout is symmetric about the base diagonals "
          "and the platform's rotation about z reaches the actuators",
          false),
      FamilyParameter::make("arm_length", 0.35, "m", 0.0, 10.0,
                            "first link, actuated axis to elbow axis"),
      FamilyParameter::make("coupler_length", 0.70, "m", 0.0, 10.0,
                            "parallelogram couplers, revolute to revolute"),
      FamilyParameter::make("pa_width", 0.15, "m", 0.0, 10.0,
                            "parallelogram width: length of the rigid input and output links"),
      FamilyParameter::make("link2_length", 0.08, "m", 0.0, 10.0,
                            "second link, horizontal radial, from the output link's axis to the "
                            "vertical revolute"),
      FamilyParameter::make(
          "home_z", -0.70, "m", -10.0, 10.0,
          "height of the platform reference point at the home pose (base plane z = 0)", false)};
}

/// Tube sections of the flexible links (m).
Params section_parameters() {
  return {
      FamilyParameter::make("arm_diameter", 0.060, "m", 0.0, 1.0, "first link tube outer diameter"),
      FamilyParameter::make("arm_wall", 0.003, "m", 0.0, 1.0, "first link tube wall"),
      FamilyParameter::make("coupler_diameter", 0.030, "m", 0.0, 1.0,
                            "coupler tube outer diameter"),
      FamilyParameter::make("coupler_wall", 0.002, "m", 0.0, 1.0, "coupler tube wall"),
      FamilyParameter::make("link2_diameter", 0.030, "m", 0.0, 1.0,
                            "second link tube outer diameter"),
      FamilyParameter::make("link2_wall", 0.003, "m", 0.0, 1.0, "second link tube wall")};
}

/// Links' material.
Params material_parameters() {
  return {FamilyParameter::make("youngs_modulus", 70e9, "Pa", 0.0, kInf,
                                "links' Young's modulus (aluminium alloy 6061-T6)"),
          FamilyParameter::make("poisson_ratio", 0.33, "-", -1.0, 0.5, "links' Poisson's ratio"),
          FamilyParameter::make("density", 2700.0, "kg/m^3", 0.0, kInf, "links' density")};
}

/// Lumped masses and the platform inertia.
Params mass_parameters() {
  return {
      FamilyParameter::make("pa_link_mass", 0.10, "kg", 0.0, kInf,
                            "mass of each rigid input / output link of the parallelogram (with its "
                            "bearings)",
                            false),
      FamilyParameter::make("platform_mass", 1.5, "kg", 0.0, kInf, "moving platform mass", false),
      FamilyParameter::make("platform_inertia_xx", 0.00375, "kg m^2", 0.0, kInf,
                            "platform inertia about x and y through its centre of mass (disc of "
                            "radius 0.1 m: m r^2 / 4)",
                            false),
      FamilyParameter::make("platform_inertia_zz", 0.0075, "kg m^2", 0.0, kInf,
                            "platform inertia about z (disc: m r^2 / 2)", false)};
}

/// Actuated revolutes.
Params actuator_parameters() {
  return {FamilyParameter::make(
              "actuator_stiffness", 5.0e4, "N m/rad", 0.0, kInf,
              "torsional stiffness of each actuated revolute (servo motor and gearbox)"),
          FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                                "actuated revolutes: 0 passive (mechanism), 1 locked, 2 elastic",
                                false, true)};
}

/// Links as rigid bodies or beams, beam elements per link.
Params structure_parameters() {
  return {
      FamilyParameter::make("rigid_links", 0, "-", 0, 1,
                            "1: first link, couplers and second link are rigid bodies (a different "
                            "structure: for kinematic checks); 0: flexible beams",
                            false, true),
      FamilyParameter::make("arm_elements", 3, "-", 1, 1000, "beam elements per first link", false,
                            true),
      FamilyParameter::make("coupler_elements", 2, "-", 1, 1000, "beam elements per coupler", false,
                            true),
      FamilyParameter::make("link2_elements", 1, "-", 1, 1000, "beam elements per second link",
                            false, true)};
}

/// Inverse kinematics branch and workspace limits (rad).
Params limit_parameters() {
  return {
      FamilyParameter::make("branch", 1, "-", -1, 1,
                            "inverse kinematics branch of each leg's planar 2R: +1 elbow out (arm "
                            "below the line A-C's outer side), -1 elbow in",
                            false, true),
      FamilyParameter::make("arm_angle_min", -60.0 * kDeg, "rad", -kPi, kPi,
                            "lowest actuated angle (arm angle below horizontal)", false),
      FamilyParameter::make("arm_angle_max", 80.0 * kDeg, "rad", -kPi, kPi,
                            "highest actuated angle", false),
      FamilyParameter::make("pa_angle_max", 50.0 * kDeg, "rad", 0.0, kPi / 2,
                            "largest parallelogram angle |alpha| (coupler tilt towards e)"),
      FamilyParameter::make(
          "elbow_margin", 10.0 * kDeg, "rad", 0.0, kPi / 2,
          "smallest distance of the elbow from its stretched / folded singularity: "
          "|cos(q - phi)| >= sin(elbow_margin)",
          false)};
}

}  // namespace

Schonflies4Leg::Schonflies4Leg() {
  for (const Params& group :
       {geometry_parameters(), section_parameters(), material_parameters(), mass_parameters(),
        actuator_parameters(), structure_parameters(), limit_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Schonflies4Leg::description() const {
  return "4-leg R-R-Pa-R-R 3T1R (Schoenflies) PKM after the case study of Ch.5 sec 7 (Cammarata) "
         "of Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012; geometry ours";
}

void Schonflies4Leg::validate_parameters() const {
  const std::string f = "family 'schonflies_4leg': parameter ";
  if (p("branch") == 0.0) throw InputError(f + "'branch' must be +1 or -1");
  if (!(p("arm_angle_max") > p("arm_angle_min")))
    throw InputError(f + "'arm_angle_max' must exceed arm_angle_min");
  const char* tubes[3][2] = {{"arm_wall", "arm_diameter"},
                             {"coupler_wall", "coupler_diameter"},
                             {"link2_wall", "link2_diameter"}};
  for (const auto& t : tubes)
    if (!(p(t[0]) <= p(t[1]) / 2)) throw InputError(f + "'" + t[0] + "' exceeds half of " + t[1]);
}

Pose Schonflies4Leg::home_pose() const {
  return Pose::from_rotation_z(Vec3(0, 0, p("home_z")), 0.0);
}

std::vector<std::string> Schonflies4Leg::task_coordinates() const {
  return {"vx", "vy", "vz", "wz"};
}

MatX Schonflies4Leg::task_basis() const {
  MatX S = MatX::Zero(6, 4);
  S(0, 0) = S(1, 1) = S(2, 2) = S(5, 3) = 1.0;
  return S;
}

std::vector<std::string> Schonflies4Leg::actuated_joint_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < 4; ++i) out.push_back(leg(i) + ".R1");
  return out;
}

Schonflies4Leg::LegState Schonflies4Leg::solve_leg(int i, const Pose& pose) const {
  LegState s;
  const double g = i * kPi / 2;
  s.r = Vec3(std::cos(g), std::sin(g), 0.0);
  s.e = Vec3::UnitZ().cross(s.r);
  const double l1 = p("arm_length"), l2 = p("coupler_length");
  const double side = (i % 2 == 0 ? 1.0 : -1.0) * p("leg_offset");
  s.A = p("base_radius") * s.r + side * s.e;
  s.D = pose.position + pose.rotation * (p("platform_radius") * s.r + side * s.e);
  s.C = s.D + p("link2_length") * s.r;
  const Vec3 d = s.C - s.A;
  const double X = d.dot(s.r), Y = d.dot(s.e), Z = d.z();
  const std::string n = leg(i);
  if (std::abs(Y) > l2) {
    s.reason = n + ": parallelogram cannot reach (|Y| > coupler_length)";
    return s;
  }
  s.alpha = std::asin(Y / l2);
  const double rho = l2 * std::cos(s.alpha);
  const double x = X, y = -Z, dist = std::hypot(x, y);
  const double c = (dist * dist + l1 * l1 - rho * rho) / (2.0 * l1 * dist);
  if (!(dist > 0.0) || std::abs(c) > 1.0) {
    s.reason = n + ": arm and parallelogram cannot close (out of reach)";
    return s;
  }
  s.q = std::atan2(y, x) - p("branch") * std::acos(c);
  if (s.q > kPi) s.q -= 2 * kPi;
  if (s.q < -kPi) s.q += 2 * kPi;
  s.phi = std::atan2(-(x - l1 * std::cos(s.q)), y - l1 * std::sin(s.q));
  s.B = s.A + l1 * rot_r(s.q, s.r);
  if (s.q < p("arm_angle_min") || s.q > p("arm_angle_max")) {
    s.reason = n + ": actuated angle " + std::to_string(s.q) + " rad outside its range";
    return s;
  }
  if (std::abs(s.alpha) > p("pa_angle_max")) {
    s.reason = n + ": parallelogram angle beyond pa_angle_max";
    return s;
  }
  if (std::abs(std::cos(s.q - s.phi)) < std::sin(p("elbow_margin"))) {
    s.reason = n + ": elbow too close to its singularity";
    return s;
  }
  const Vec3 sdir = -std::cos(s.alpha) * rot_z(s.phi, s.r) + std::sin(s.alpha) * s.e;
  if (std::abs(sdir.dot(s.r)) > std::cos(5.0 * kDeg)) {
    s.reason = n + ": coupler within 5 deg of the radial direction (its beam reference)";
    return s;
  }
  s.ok = true;
  return s;
}

IkResult Schonflies4Leg::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q = VecX::Zero(4);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  const Mat3& R = pose.rotation;
  if (const std::string why =
          z_rotation_problem(R, "platform tilted: a Schoenflies pose rotates about z only");
      !why.empty()) {
    r.reason = why;
    return r;
  }
  collect_legs(r, 4, [&](int i) {
    const LegState s = solve_leg(i, pose);
    return LegOutcome{s.q, s.ok, s.reason};
  });
  return r;
}

MatX Schonflies4Leg::inverse_jacobian(const Pose& pose) const {
  require_reachable(pose);
  const double l1 = p("arm_length"), l2 = p("coupler_length");
  MatX J(4, 4);
  for (int i = 0; i < 4; ++i) {
    const LegState s = solve_leg(i, pose);
    const double ca = std::cos(s.alpha), sa = std::sin(s.alpha);
    const double cp = std::cos(s.phi), sp = std::sin(s.phi);
    const double cq = std::cos(s.q), sq = std::sin(s.q);
    Mat3 Jl;                                      // rows X, Y, Z; columns q, phi, alpha
    Jl << -l1 * sq, -l2 * ca * cp, l2 * sa * sp,  //
        0.0, 0.0, l2 * ca,                        //
        -l1 * cq, l2 * ca * sp, l2 * sa * cp;
    Mat3 F;  // rows: leg-frame axes in global coordinates
    F.row(0) = s.r.transpose();
    F.row(1) = s.e.transpose();
    F.row(2) = Vec3::UnitZ().transpose();
    const Eigen::RowVector3d row = Jl.inverse().row(0) * F;
    // v_C = v + wz z x (D - p): the second link translates.
    const Vec3 arm = Vec3::UnitZ().cross(s.D - pose.position);
    J.block<1, 3>(i, 0) = row;
    J(i, 3) = (row * arm)(0);
  }
  return J;
}

namespace {

using LegState = Schonflies4Leg::LegState;

/// Node indices of one leg, base to platform.
struct LegNodes {
  int base, arm_a, arm_b, in_B, in_P1, in_P2, c1a, c1b, c2a, c2b, out_Q1, out_Q2, out_C, l2a, l2b,
      plat;
};

/// Cross-sections, material and mesh of the flexible links (or their rigid stand-ins).
struct LinkSpec {
  Material mat;
  Section arm, coupler, link2;
  int arm_elements, coupler_elements, link2_elements;
  bool rigid;      ///< links as rigid bodies of the tube's mass
  double density;  ///< kg/m^3, for the rigid links' masses
};

/// Nodes per leg (LegNodes), joints per leg (add_leg_joints) and links per leg (add_leg_links).
constexpr int kLegNodes = 16;
constexpr int kLegJoints = 8;
constexpr int kLegLinks = 4;

/// Positions of the sixteen nodes of leg i at its solved configuration s, in LegNodes order;
/// w2 = pa_width / 2 (m).
std::array<Vec3, kLegNodes> leg_node_positions(const LegState& s, double w2) {
  const std::array<Vec3, 8> q = detail::parallelogram_node_positions(s.B, s.C, w2 * s.e);
  return {s.A, s.A, s.B, s.B, q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], s.C, s.C, s.D, s.D};
}

/// The sixteen nodes of leg i at its solved configuration s; w2 = pa_width / 2 (m).
LegNodes add_leg_nodes(Model& m, int i, const LegState& s, double w2) {
  const std::string n = leg(i) + ".";
  const std::array<Vec3, kLegNodes> x = leg_node_positions(s, w2);
  LegNodes k;
  k.base = m.add_node("base.A" + std::to_string(i + 1), x[0]);
  k.arm_a = m.add_node(n + "arm_a", x[1]);
  k.arm_b = m.add_node(n + "arm_b", x[2]);
  k.in_B = m.add_node(n + "in_B", x[3]);
  k.in_P1 = m.add_node(n + "in_P1", x[4]);
  k.in_P2 = m.add_node(n + "in_P2", x[5]);
  k.c1a = m.add_node(n + "cpl1_a", x[6]);
  k.c1b = m.add_node(n + "cpl1_b", x[7]);
  k.c2a = m.add_node(n + "cpl2_a", x[8]);
  k.c2b = m.add_node(n + "cpl2_b", x[9]);
  k.out_Q1 = m.add_node(n + "out_Q1", x[10]);
  k.out_Q2 = m.add_node(n + "out_Q2", x[11]);
  k.out_C = m.add_node(n + "out_C", x[12]);
  k.l2a = m.add_node(n + "link2_a", x[13]);
  k.l2b = m.add_node(n + "link2_b", x[14]);
  k.plat = m.add_node("platform.D" + std::to_string(i + 1), x[15]);
  return k;
}

/// The fixed base body holding the four actuated axes' base nodes.
void add_base(Model& m, const std::vector<LegNodes>& ln) {
  RigidBody base;
  base.name = "base";
  base.fixed = true;
  for (const auto& k : ln) base.nodes.push_back(k.base);
  m.add_rigid_body(base);
}

/// Rigid input and output links of leg i's parallelogram: bars of mass (kg) and length
/// width (m) along e.
void add_parallelogram_links(Model& m, int i, const LegState& s, const LegNodes& k, double mass,
                             double width) {
  const Mat3 J = rod_inertia(mass, width, s.e);
  m.add_rigid_body({leg(i) + ".input", mass, s.B, J, {k.in_B, k.in_P1, k.in_P2}});
  m.add_rigid_body({leg(i) + ".output", mass, s.C, J, {k.out_Q1, k.out_Q2, k.out_C}});
}

/// The platform body at the pose: mass (kg), principal inertia (kg m^2, platform axes, turned
/// to global), attached at the legs' platform nodes.
void add_platform(Model& m, const Pose& pose, double mass, const Vec3& inertia_diag,
                  const std::vector<LegNodes>& ln) {
  RigidBody plat = posed_platform("platform", pose, mass, inertia_diag);
  for (const auto& k : ln) plat.nodes.push_back(k.plat);
  m.add_rigid_body(plat);
}

/// The rigid stand-in of a link from xa to xb: a rod of the section's mass, nodes not set.
RigidBody rigid_link(const LinkSpec& spec, const std::string& name, const Vec3& xa, const Vec3& xb,
                     const Section& sec) {
  const double L = (xb - xa).norm();
  const double mass = sec.A * L * spec.density;
  return {name, mass, 0.5 * (xa + xb), rod_inertia(mass, L, (xb - xa) / L), {}};
}

/// One link from node a to node b: a beam (up: its reference direction) or a rigid rod.
void add_link(Model& m, const LinkSpec& spec, const std::string& name, int a, int b,
              const Section& sec, int elements, const Vec3& up) {
  const Vec3 xa = m.nodes()[a].x, xb = m.nodes()[b].x;
  if (spec.rigid) {
    RigidBody rod = rigid_link(spec, name, xa, xb, sec);
    rod.nodes = {a, b};
    m.add_rigid_body(rod);
  } else {
    BeamOrientation o;
    o.up = up;
    m.add_beam(name, a, b, sec, spec.mat, elements, o);
  }
}

/// The reference directions (beam `up`) of leg i's four links, in add_leg_links order.
std::array<Vec3, kLegLinks> leg_link_ups(const LegState& s) {
  return {s.e, s.r, s.r, Vec3::UnitZ()};
}

/// One of a leg's four links (add_leg_links order): its name in the leg, end nodes, section
/// and mesh.
struct LegLink {
  const char* name;
  int a, b;
  const Section* section;
  int elements;
};

/// Leg's four links on nodes k: the first link, two couplers, the second link.
std::array<LegLink, kLegLinks> leg_links(const LinkSpec& spec, const LegNodes& k) {
  return {LegLink{"arm", k.arm_a, k.arm_b, &spec.arm, spec.arm_elements},
          LegLink{"coupler1", k.c1a, k.c1b, &spec.coupler, spec.coupler_elements},
          LegLink{"coupler2", k.c2a, k.c2b, &spec.coupler, spec.coupler_elements},
          LegLink{"link2", k.l2a, k.l2b, &spec.link2, spec.link2_elements}};
}

/// The node indices of a leg whose sixteen nodes were added consecutively from `first`
/// (add_leg_nodes' order).
LegNodes consecutive_leg_nodes(int first) {
  LegNodes k;
  int* f[kLegNodes] = {&k.base,  &k.arm_a, &k.arm_b, &k.in_B, &k.in_P1,  &k.in_P2,
                       &k.c1a,   &k.c1b,   &k.c2a,   &k.c2b,  &k.out_Q1, &k.out_Q2,
                       &k.out_C, &k.l2a,   &k.l2b,   &k.plat};
  for (int j = 0; j < kLegNodes; ++j) *f[j] = first + j;
  return k;
}

/// Leg i's first link, two couplers and second link.
void add_leg_links(Model& m, const LinkSpec& spec, int i, const LegState& s, const LegNodes& k) {
  const std::string n = leg(i) + ".";
  const std::array<Vec3, kLegLinks> up = leg_link_ups(s);
  const std::array<LegLink, kLegLinks> links = leg_links(spec, k);
  for (int l = 0; l < kLegLinks; ++l)
    add_link(m, spec, n + links[l].name, links[l].a, links[l].b, *links[l].section,
             links[l].elements, up[l]);
}

/// The axes of leg i's eight revolutes at s, in add_leg_joints order.
std::array<Vec3, kLegJoints> leg_joint_axes(const LegState& s) {
  const Vec3 f = -rot_r(s.phi, s.r);  // parallelogram revolutes, normal to its plane
  return {s.e, s.e, f, f, f, f, s.e, Vec3::UnitZ()};
}

/// Leg i's eight revolutes; the first (R1) is actuated with act and stiffness k_act (N m/rad).
void add_leg_joints(Model& m, int i, const LegState& s, const LegNodes& k, Actuation act,
                    double k_act) {
  const std::string n = leg(i) + ".";
  const std::array<Vec3, kLegJoints> ax = leg_joint_axes(s);
  auto revolute = [&](const std::string& name, int a, int b, const Vec3& axis,
                      Actuation actuation) {
    Joint j;
    j.name = name;
    j.type = JointType::revolute;
    j.node_a = a;
    j.node_b = b;
    j.axes = {axis};
    j.actuation = {actuation};
    j.actuator_stiffness = {k_act};
    m.add_joint(j);
  };
  revolute(n + "R1", k.arm_a, k.base, ax[0], act);
  revolute(n + "R2", k.in_B, k.arm_b, ax[1], Actuation::passive);
  revolute(n + "Pa1", k.c1a, k.in_P1, ax[2], Actuation::passive);
  revolute(n + "Pa2", k.c2a, k.in_P2, ax[3], Actuation::passive);
  revolute(n + "Pa3", k.out_Q1, k.c1b, ax[4], Actuation::passive);
  revolute(n + "Pa4", k.out_Q2, k.c2b, ax[5], Actuation::passive);
  revolute(n + "R3", k.l2a, k.out_C, ax[6], Actuation::passive);
  revolute(n + "R4", k.plat, k.l2b, ax[7], Actuation::passive);
}

LinkSpec link_spec(const std::function<double(const char*)>& p) {
  return {Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density")),
          Section::tube(p("arm_diameter"), p("arm_wall")),
          Section::tube(p("coupler_diameter"), p("coupler_wall")),
          Section::tube(p("link2_diameter"), p("link2_wall")),
          static_cast<int>(p("arm_elements")),
          static_cast<int>(p("coupler_elements")),
          static_cast<int>(p("link2_elements")),
          p("rigid_links") != 0.0,
          p("density")};
}

}  // namespace

Model Schonflies4Leg::build(const Pose& pose) const {
  require_reachable(pose);
  const LinkSpec links = link_spec([this](const char* name) { return p(name); });
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));

  Model m;
  m.name = "schonflies_4leg";
  std::vector<LegState> st;
  std::vector<LegNodes> ln;
  for (int i = 0; i < 4; ++i) {
    st.push_back(solve_leg(i, pose));
    ln.push_back(add_leg_nodes(m, i, st.back(), 0.5 * p("pa_width")));
  }
  add_base(m, ln);
  for (int i = 0; i < 4; ++i)
    add_parallelogram_links(m, i, st[i], ln[i], p("pa_link_mass"), p("pa_width"));
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  add_platform(m, pose, p("platform_mass"), inertia, ln);
  for (int i = 0; i < 4; ++i) add_leg_links(m, links, i, st[i], ln[i]);
  for (int i = 0; i < 4; ++i) add_leg_joints(m, i, st[i], ln[i], act, p("actuator_stiffness"));
  detail::add_fx_1000N_load_case(m);
  return m;
}

void Schonflies4Leg::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const LinkSpec spec = link_spec([this](const char* name) { return p(name); });
  const int per_leg_beams = spec.arm_elements + 2 * spec.coupler_elements + spec.link2_elements;
  // The structure build() makes with these parameters: legs' nodes first (LegNodes order),
  // then the beams' internal nodes; bodies base, (input, output) per leg, platform, then the
  // rigid links; joints kLegJoints per leg.
  const std::size_t nodes = 4 * kLegNodes + (spec.rigid ? 0 : 4 * (per_leg_beams - kLegLinks));
  const std::size_t bodies = 1 + 2 * 4 + 1 + (spec.rigid ? 4 * kLegLinks : 0);
  const std::size_t beams = spec.rigid ? 0 : 4 * per_leg_beams;
  // (The model's name may be the file's: the structure is checked by counts and names.)
  detail::require_model_shape(m, "schonflies_4leg",
                              {nodes, bodies, beams, 4 * kLegJoints, 0, "base.A1",
                               4 * kLegNodes - 1, "platform.D4", 0, "leg1.R1", 9, "platform"});

  const double pa_mass = p("pa_link_mass"), pa_width = p("pa_width"), w2 = 0.5 * pa_width;
  std::array<LegState, 4> st;
  std::vector<Vec3> axis(1);
  for (int i = 0; i < 4; ++i) {
    st[i] = solve_leg(i, pose);
    const std::array<Vec3, kLegNodes> x = leg_node_positions(st[i], w2);
    for (int k = 0; k < kLegNodes; ++k) m.set_node_position(kLegNodes * i + k, x[k]);
    const Mat3 J = rod_inertia(pa_mass, pa_width, st[i].e);
    m.set_body_inertial(1 + 2 * i, pa_mass, st[i].B, J);
    m.set_body_inertial(2 + 2 * i, pa_mass, st[i].C, J);
    const std::array<Vec3, kLegJoints> ax = leg_joint_axes(st[i]);
    for (int j = 0; j < kLegJoints; ++j) {
      axis[0] = ax[j];
      m.set_joint_axes(kLegJoints * i + j, axis);
    }
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  detail::update_posed_platform(m, 9, pose, p("platform_mass"), inertia);

  // The links, in add_leg_links order: a rigid rod's inertial, or a beam's internal nodes
  // (on the chord, as Model::add_beam places them) and its elements' reference direction.
  int body = 10, element = 0;
  for (int i = 0; i < 4; ++i) {
    const std::array<Vec3, kLegLinks> up = leg_link_ups(st[i]);
    const std::array<LegLink, kLegLinks> links =
        leg_links(spec, consecutive_leg_nodes(kLegNodes * i));
    for (int l = 0; l < kLegLinks; ++l) {
      if (spec.rigid) {
        const RigidBody rod = rigid_link(spec, "", m.nodes()[links[l].a].x, m.nodes()[links[l].b].x,
                                         *links[l].section);
        m.set_body_inertial(body++, rod.mass, rod.com, rod.inertia);
        continue;
      }
      BeamOrientation o;
      o.up = up[l];
      element =
          detail::update_beam_member(m, element, links[l].a, links[l].b, links[l].elements, o);
    }
  }
}

std::optional<MatX> Schonflies4Leg::constraint_wrenches(const Pose& pose) const {
  MatX W = MatX::Zero(6, 4);
  for (int i = 0; i < 4; ++i) W.block<3, 1>(3, i) = solve_leg(i, pose).e.cross(Vec3::UnitZ());
  return W;
}

}  // namespace pkmfe
