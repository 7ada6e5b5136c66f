#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/planar_rrr_leg.hpp>
#include <pkmfe/models/planar_2dof_redundant.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string leg(int i) { return detail::planar_leg_name(i); }

using Params = std::vector<FamilyParameter>;

/// Ch.12 sec 2: base points and link lengths (m); the home point.
Params geometry_parameters() {
  const char* doc_x =
      "base point A_i, x (Ch.12 sec 2: A1 (0, 0.25), A2 (0.433, 0), A3 (0.433, 0.5))";
  const char* doc_y = "base point A_i, y (Ch.12 sec 2)";
  return {FamilyParameter::make("proximal_length", 0.244, "m", 0.0, 100.0,
                                "actuated (proximal) links (Ch.12 sec 2: all links l = 0.244 m)"),
          FamilyParameter::make("distal_length", 0.244, "m", 0.0, 100.0,
                                "passive (distal) links (Ch.12 sec 2: l = 0.244 m)"),
          FamilyParameter::make("base_x1", 0.0, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y1", 0.25, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("base_x2", 0.433, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y2", 0.0, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("base_x3", 0.433, "m", -100.0, 100.0, doc_x, false),
          FamilyParameter::make("base_y3", 0.5, "m", -100.0, 100.0, doc_y, false),
          FamilyParameter::make("home_x", 0.29, "m", -100.0, 100.0,
                                "home x of O: centre of the chapter's circles (Ch.12 sec 4.2: "
                                "(0.29, 0.25))",
                                false),
          FamilyParameter::make("home_y", 0.25, "m", -100.0, 100.0, "home y of O (Ch.12 sec 4.2)",
                                false)};
}

/// Links (aluminium bars, ours: the chapter gives no sections or masses), end-effector,
/// actuators, mesh.
Params structure_parameters() {
  return {
      FamilyParameter::make("link_width", 0.030, "m", 0.0, 1.0,
                            "links' solid rectangular section, depth in the plane (ours)"),
      FamilyParameter::make("link_thickness", 0.015, "m", 0.0, 1.0,
                            "links' section thickness normal to the plane: sets the out-of-plane "
                            "bending stiffness (ours)"),
      FamilyParameter::make("youngs_modulus", 69e9, "Pa", 0.0, kInf,
                            "links' Young's modulus (aluminium alloy)"),
      FamilyParameter::make("poisson_ratio", 0.33, "-", -1.0, 0.5, "links' Poisson's ratio"),
      FamilyParameter::make("density", 2700.0, "kg/m^3", 0.0, kInf, "links' density"),
      FamilyParameter::make("platform_mass", 0.5, "kg", 0.0, kInf,
                            "end-effector shaft and tool at O (ours)", false),
      FamilyParameter::make("platform_inertia", 2e-4, "kg m^2", 0.0, kInf,
                            "end-effector inertia about each axis through O (ours)", false),
      FamilyParameter::make("actuator_stiffness", 2.0e4, "N m/rad", 0.0, kInf,
                            "torsional stiffness of each servo motor with its drive (ours)"),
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
        "chain's elbow: +1 to the left of A_i -> O (counter-clockwise), -1 to the right", false,
        true));
  out.push_back(FamilyParameter::make("elbow_margin", 10.0 * kDeg, "rad", 0.0, kPi / 2,
                                      "smallest distance of each elbow from its stretched / "
                                      "folded singularity: |sin(q_bi - q_ai)| >= sin(margin)",
                                      false));
  return out;
}

}  // namespace

Planar2DofRedundant::Planar2DofRedundant() {
  for (const Params& group : {geometry_parameters(), structure_parameters(), branch_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Planar2DofRedundant::description() const {
  return "2-dof planar PKM with three actuated 2R chains (redundant), geometry of Ch.12 (Shang & "
         "Cong) of Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012";
}

void Planar2DofRedundant::validate_parameters() const {
  const std::string f = "family 'planar_2dof_redundant': parameter ";
  for (int i = 1; i <= 3; ++i)
    if (p("branch" + std::to_string(i)) == 0.0)
      throw InputError(f + "'branch" + std::to_string(i) + "' must be +1 or -1");
}

Pose Planar2DofRedundant::home_pose() const {
  return Pose::from_rotation_z(Vec3(p("home_x"), p("home_y"), 0.0), 0.0);
}

std::vector<std::string> Planar2DofRedundant::task_coordinates() const { return {"vx", "vy"}; }

MatX Planar2DofRedundant::task_basis() const {
  MatX S = MatX::Zero(6, 2);
  S(0, 0) = S(1, 1) = 1.0;
  return S;
}

std::vector<std::string> Planar2DofRedundant::actuated_joint_names() const {
  return {"leg1.R1", "leg2.R1", "leg3.R1"};
}

std::vector<Vec3> Planar2DofRedundant::base_points() const {
  return {Vec3(p("base_x1"), p("base_y1"), 0), Vec3(p("base_x2"), p("base_y2"), 0),
          Vec3(p("base_x3"), p("base_y3"), 0)};
}

Planar2DofRedundant::LegState Planar2DofRedundant::solve_leg(int i, const Pose& pose) const {
  LegState s;
  const double l1 = p("proximal_length"), l2 = p("distal_length");
  s.A = base_points()[i];
  s.O = pose.position;
  const Vec3 d = s.O - s.A;
  const double dist = d.norm();
  const double c = (l1 * l1 + dist * dist - l2 * l2) / (2.0 * l1 * dist);
  const std::string n = leg(i);
  if (!(dist > 0.0) || std::abs(c) > 1.0) {
    s.reason = n + ": the links cannot close (out of reach)";
    return s;
  }
  s.qa = std::remainder(
      std::atan2(d.y(), d.x()) + p("branch" + std::to_string(i + 1)) * std::acos(c), 2 * kPi);
  s.E = s.A + l1 * Vec3(std::cos(s.qa), std::sin(s.qa), 0);
  const Vec3 w = s.O - s.E;
  s.qb = std::atan2(w.y(), w.x());
  if (std::abs(std::sin(s.qb - s.qa)) < std::sin(p("elbow_margin"))) {
    s.reason = n + ": elbow too close to its singularity (elbow_margin)";
    return s;
  }
  s.ok = true;
  return s;
}

IkResult Planar2DofRedundant::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q = VecX::Zero(3);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  const std::string rot = z_rotation_problem(pose.rotation, "platform tilted");
  if (!rot.empty()) {
    r.reason = rot;
    return r;
  }
  if (std::abs(pose.rotation_z()) > 1e-9 || std::abs(pose.position.z()) > 1e-9) {
    r.reason = "pose out of the plane or rotated: O moves in z = 0 and only translates";
    return r;
  }
  collect_legs(r, 3, [&](int i) {
    const LegState s = solve_leg(i, pose);
    return LegOutcome{s.qa, s.ok, s.reason};
  });
  return r;
}

MatX Planar2DofRedundant::inverse_jacobian(const Pose& pose) const {
  require_reachable(pose);
  MatX J(3, 2);
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    const double den = p("proximal_length") * std::sin(s.qb - s.qa);
    J(i, 0) = std::cos(s.qb) / den;
    J(i, 1) = std::sin(s.qb) / den;
  }
  return J;
}

namespace {

/// Chain i's nodes; chain 1's distal end is on the platform body (no node, no R3 there).
detail::PlanarRrrLegNodes add_leg_nodes(Model& m, int i, const Planar2DofRedundant::LegState& s) {
  const std::string k1 = std::to_string(i + 1);
  return detail::add_planar_rrr_leg_nodes(
      m, i, {s.A, s.E, s.O, "base.A" + k1, i == 0 ? std::string() : "platform.O" + k1});
}

}  // namespace

Model Planar2DofRedundant::build(const Pose& pose) const {
  require_reachable(pose);
  const Material alu = Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density"));
  // b along local y (in the plane), h along local z = the plane's normal (up = z below).
  const Section bar = Section::rectangle(p("link_width"), p("link_thickness"));
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));
  const int elements = static_cast<int>(p("link_elements"));
  Model m;
  m.name = "planar_2dof_redundant";
  std::vector<detail::PlanarRrrLegNodes> ln;
  for (int i = 0; i < 3; ++i) ln.push_back(add_leg_nodes(m, i, solve_leg(i, pose)));
  detail::add_planar_fixed_base(m, ln);
  const double I = p("platform_inertia");
  RigidBody plat = posed_platform("platform", pose, p("platform_mass"), Vec3(I, I, I));
  plat.nodes.push_back(ln[0].dist_b);  // the shaft is carried by chain 1's distal link
  for (int i = 1; i < 3; ++i) plat.nodes.push_back(ln[i].plat);
  m.add_rigid_body(plat);
  detail::add_planar_rrr_links(m, ln, bar, alu, elements);
  for (int i = 0; i < 3; ++i)
    detail::add_planar_rrr_leg_joints(m, i, ln[i], act, p("actuator_stiffness"));
  detail::add_fx_1000N_load_case(m);
  return m;
}

void Planar2DofRedundant::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const int el = static_cast<int>(p("link_elements"));
  // build()'s structure: five nodes for chain 1 (its distal end is on the platform), six for
  // chains 2 and 3, then the links' internal nodes; bodies base, platform; 2 + 3 + 3 revolutes.
  detail::require_model_shape(
      m, "planar_2dof_redundant",
      {static_cast<std::size_t>(17 + 6 * (el - 1)), 2, static_cast<std::size_t>(6 * el), 8, 0,
       "base.A1", 16, "platform.O3", 0, "leg1.R1", 1, "platform"});
  detail::PlanarRrrLegNodes ln[3];
  for (int i = 0; i < 3; ++i) {
    const LegState s = solve_leg(i, pose);
    ln[i] = detail::planar_rrr_leg_nodes_at(i == 0 ? 0 : 6 * i - 1, i != 0);
    detail::update_planar_rrr_leg_nodes(m, ln[i], s.A, s.E, s.O);
  }
  const double I = p("platform_inertia");
  detail::update_posed_platform(m, 1, pose, p("platform_mass"), Vec3(I, I, I));
  detail::update_planar_rrr_links(m, ln, 3, el);
}

}  // namespace pkmfe
