#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/planar_rrr_leg.hpp>
#include <pkmfe/models/rrr3_planar.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string leg(int i) { return detail::planar_leg_name(i); }

using Params = std::vector<FamilyParameter>;

/// Ch.1 Table 1's lengths and base coordinates (its unit read as 0.1 m), the platform.
Params geometry_parameters() {
  const char* doc_x = "base point O_i, x (Ch.1 Table 1: o_xi = 0, 20, 10 units of 0.1 m)";
  const char* doc_y = "base point O_i, y (Ch.1 Table 1: o_yi = 0, 0, 32 units of 0.1 m)";
  return {FamilyParameter::make("proximal_length", 1.0, "m", 0.0, 100.0,
                                "actuated (proximal) links l1 = l3 = l5 (Ch.1 Table 1: 10)"),
          FamilyParameter::make("distal_length", 1.0, "m", 0.0, 100.0,
                                "passive (distal) links l2 = l4 = l6 (Ch.1 Table 1: 10)"),
          FamilyParameter::make("base_x1", 0.0, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y1", 0.0, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("base_x2", 2.0, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y2", 0.0, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("base_x3", 1.0, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y3", 3.2, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("platform_side", 1.0, "m", 0.0, 100.0,
                                "side of the equilateral platform M1 M2 M3; P at its centre "
                                "(Ch.1 sec 3: side 10, P = (5, 2.8868) in the platform frame)"),
          FamilyParameter::make("home_x", 1.5, "m", -100.0, 100.0,
                                "home x of P: the butterfly's centre (Ch.1 sec 3: 15)", false),
          FamilyParameter::make("home_y", 1.5, "m", -100.0, 100.0, "home y of P (Ch.1 sec 3: 15)",
                                false),
          FamilyParameter::make("home_rotation", 30.0 * kDeg, "rad", -kPi, kPi,
                                "home platform angle phi (Ch.1 sec 3: 30 deg)", false)};
}

/// Links (steel tubes: Table 1's 10 kg per 1 m link), platform, actuators, mesh.
Params structure_parameters() {
  return {
      FamilyParameter::make("link_diameter", 0.080, "m", 0.0, 1.0,
                            "links' tube outer diameter (80 x 5.5 mm steel: 10.1 kg per metre, "
                            "Table 1's m1..m6 = 10)"),
      FamilyParameter::make("link_wall", 0.0055, "m", 0.0, 1.0, "links' tube wall"),
      FamilyParameter::make("youngs_modulus", 210e9, "Pa", 0.0, kInf, "links' Young's modulus"),
      FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "links' Poisson's ratio"),
      FamilyParameter::make("density", 7850.0, "kg/m^3", 0.0, kInf, "links' density (steel)"),
      FamilyParameter::make("platform_mass", 10.0, "kg", 0.0, kInf,
                            "moving platform mass (Ch.1 Table 1: m_mp = 10)", false),
      FamilyParameter::make("platform_inertia_zz", 10.0, "kg m^2", 0.0, kInf,
                            "platform inertia about z through P (Ch.1 Table 1: I_mp = 10)", false),
      FamilyParameter::make("platform_inertia_xx", 5.0, "kg m^2", 0.0, kInf,
                            "platform inertia about x and y (a flat plate: I_zz / 2)", false),
      FamilyParameter::make("actuator_stiffness", 2.0e5, "N m/rad", 0.0, kInf,
                            "torsional stiffness of each actuated revolute (motor and gearbox)"),
      FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                            "actuated revolutes: 0 passive (mechanism), 1 locked, 2 elastic", false,
                            true),
      FamilyParameter::make("link_elements", 2, "-", 1, 1000, "beam elements per link", false,
                            true)};
}

/// Inverse kinematics branches and the singularity margin.
Params branch_parameters() {
  Params out;
  for (int i = 1; i <= 3; ++i)
    out.push_back(FamilyParameter::make(
        ("branch" + std::to_string(i)).c_str(), 1, "-", -1, 1,
        "leg's inverse kinematics branch: +1 elbow to the left of O_i -> M_i (counter-clockwise), "
        "-1 to the right (Ch.1 eq 7a's two signs)",
        false, true));
  out.push_back(FamilyParameter::make("elbow_margin", 10.0 * kDeg, "rad", 0.0, kPi / 2,
                                      "smallest distance of each elbow from its stretched / "
                                      "folded singularity: |sin(alpha_i)| >= sin(elbow_margin)",
                                      false));
  return out;
}

}  // namespace

Rrr3Planar::Rrr3Planar() {
  for (const Params& group : {geometry_parameters(), structure_parameters(), branch_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Rrr3Planar::description() const {
  return "planar 3-RRR with the data of Ch.1 Table 1 (Kucuk) of Kucuk (ed.), Serial and Parallel "
         "Robot Manipulators, InTech 2012 (unit read as 0.1 m)";
}

void Rrr3Planar::validate_parameters() const {
  const std::string f = "family 'rrr3_planar': parameter ";
  for (int i = 1; i <= 3; ++i)
    if (p("branch" + std::to_string(i)) == 0.0)
      throw InputError(f + "'branch" + std::to_string(i) + "' must be +1 or -1");
  if (!(p("link_wall") <= p("link_diameter") / 2))
    throw InputError(f + "'link_wall' exceeds half of link_diameter");
}

Pose Rrr3Planar::home_pose() const {
  return Pose::from_rotation_z(Vec3(p("home_x"), p("home_y"), 0.0), p("home_rotation"));
}

std::vector<std::string> Rrr3Planar::task_coordinates() const { return {"vx", "vy", "wz"}; }

MatX Rrr3Planar::task_basis() const {
  MatX S = MatX::Zero(6, 3);
  S(0, 0) = S(1, 1) = S(5, 2) = 1.0;
  return S;
}

std::vector<std::string> Rrr3Planar::actuated_joint_names() const {
  return {"leg1.R1", "leg2.R1", "leg3.R1"};
}

std::vector<Vec3> Rrr3Planar::base_points() const {
  return {Vec3(p("base_x1"), p("base_y1"), 0), Vec3(p("base_x2"), p("base_y2"), 0),
          Vec3(p("base_x3"), p("base_y3"), 0)};
}

std::vector<Vec3> Rrr3Planar::platform_points() const {
  // M1 at the origin of the platform frame, M2 on its x axis, P at the centroid (Ch.1 Fig. 2).
  const double a = p("platform_side"), h = a / (2.0 * std::sqrt(3.0));
  return {Vec3(-a / 2, -h, 0), Vec3(a / 2, -h, 0), Vec3(0, 2 * h, 0)};
}

Rrr3Planar::LegState Rrr3Planar::solve_leg(int i, const Pose& pose) const {
  LegState s;
  const double l1 = p("proximal_length"), l2 = p("distal_length");
  s.O = base_points()[i];
  s.M = pose.position + pose.rotation * platform_points()[i];
  const Vec3 d = s.M - s.O;
  const double dist = d.norm();
  const double c = (l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist);
  const std::string n = leg(i);
  if (!(dist > 0.0) || std::abs(c) > 1.0) {
    s.reason = n + ": the links cannot close (out of reach)";
    return s;
  }
  s.theta = std::atan2(d.y(), d.x()) + p("branch" + std::to_string(i + 1)) * std::acos(c);
  if (s.theta > kPi) s.theta -= 2 * kPi;
  if (s.theta < -kPi) s.theta += 2 * kPi;
  s.E = s.O + l1 * Vec3(std::cos(s.theta), std::sin(s.theta), 0);
  const Vec3 w = s.M - s.E;
  s.alpha = std::remainder(std::atan2(w.y(), w.x()) - s.theta, 2 * kPi);
  if (std::abs(std::sin(s.alpha)) < std::sin(p("elbow_margin"))) {
    s.reason = n + ": elbow too close to its singularity";
    return s;
  }
  s.ok = true;
  return s;
}

IkResult Rrr3Planar::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q = VecX::Zero(3);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  const Mat3& R = pose.rotation;
  if ((R.transpose() * R - Mat3::Identity()).norm() > 1e-9 || R.determinant() < 0.0) {
    r.reason = "rotation is not a rotation matrix";
    return r;
  }
  if (std::hypot(R(0, 2), R(1, 2)) > 1e-9 || std::abs(pose.position.z()) > 1e-9) {
    r.reason = "pose out of the plane: a planar 3-RRR moves in z = 0 and rotates about z only";
    return r;
  }
  collect_legs(r, 3, [&](int i) {
    const LegState s = solve_leg(i, pose);
    return LegOutcome{s.theta, s.ok, s.reason};
  });
  return r;
}

MatX Rrr3Planar::inverse_jacobian(const Pose& pose) const {
  require_reachable(pose);
  MatX J(3, 3);
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    const Vec3 w = s.M - s.E;
    const Vec3 t(-std::sin(s.theta), std::cos(s.theta), 0);
    const Vec3 arm = Vec3::UnitZ().cross(s.M - pose.position);  // velocity of M per unit wz
    const double den = p("proximal_length") * w.dot(t);
    J(i, 0) = w.x() / den;
    J(i, 1) = w.y() / den;
    J(i, 2) = w.dot(arm) / den;
  }
  return J;
}

Model Rrr3Planar::build(const Pose& pose) const {
  require_reachable(pose);
  const Material steel = Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density"));
  const Section tube = Section::tube(p("link_diameter"), p("link_wall"));
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));
  const int elements = static_cast<int>(p("link_elements"));

  Model m;
  m.name = "rrr3_planar";
  std::vector<detail::PlanarRrrLegNodes> ln;
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    const std::string k1 = std::to_string(i + 1);
    ln.push_back(
        detail::add_planar_rrr_leg_nodes(m, i, {s.O, s.E, s.M, "base.O" + k1, "platform.M" + k1}));
  }
  detail::add_planar_fixed_base(m, ln);
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  RigidBody plat = posed_platform("platform", pose, p("platform_mass"), inertia);
  for (const auto& k : ln) plat.nodes.push_back(k.plat);
  m.add_rigid_body(plat);
  // Round tubes bend in and out of the plane alike.
  detail::add_planar_rrr_links(m, ln, tube, steel, elements);
  for (int i = 0; i < 3; ++i)
    detail::add_planar_rrr_leg_joints(m, i, ln[i], act, p("actuator_stiffness"));
  detail::add_fx_1000N_load_case(m);
  return m;
}

void Rrr3Planar::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const int el = static_cast<int>(p("link_elements"));
  // build()'s structure: six nodes per leg, then the links' internal nodes; bodies base,
  // platform; three revolutes per leg.
  detail::require_model_shape(
      m, "rrr3_planar",
      {static_cast<std::size_t>(18 + 6 * (el - 1)), 2, static_cast<std::size_t>(6 * el), 9, 0,
       "base.O1", 17, "platform.M3", 0, "leg1.R1", 1, "platform"});
  detail::PlanarRrrLegNodes ln[3];
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    ln[i] = detail::planar_rrr_leg_nodes_at(6 * i, true);
    detail::update_planar_rrr_leg_nodes(m, ln[i], s.O, s.E, s.M);
  }
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_xx"), p("platform_inertia_zz"));
  detail::update_posed_platform(m, 1, pose, p("platform_mass"), inertia);
  detail::update_planar_rrr_links(m, ln, 3, el);
}

std::optional<MatX> Rrr3Planar::constraint_wrenches(const Pose& /*pose*/) const {
  MatX W = MatX::Zero(6, 3);
  W(2, 0) = 1.0;  // f_z (through the reference point)
  W(3, 1) = 1.0;  // m_x
  W(4, 2) = 1.0;  // m_y
  return W;
}

}  // namespace pkmfe
