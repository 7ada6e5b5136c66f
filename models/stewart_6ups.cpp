#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/detail/ups_leg.hpp>
#include <pkmfe/models/stewart_6ups.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Ch.2 Table 1 (platform points GT_i, m, platform axes) and Table 2 (base points B_i, m).
constexpr double kPlatformTable[6][2] = {{0.0641, -0.0691}, {0.0641, 0.0691},   {0.0278, 0.0901},
                                         {-0.0919, 0.0209}, {-0.0919, -0.0209}, {0.0278, -0.0901}};
constexpr double kBaseTable[6][2] = {{0.1451, -0.0209}, {0.1451, 0.0209},   {-0.0544, 0.1361},
                                     {-0.0906, 0.1152}, {-0.0906, -0.1152}, {-0.0544, -0.1361}};

double mean_radius(const double (&t)[6][2]) {
  double s = 0.0;
  for (const auto& r : t) s += std::hypot(r[0], r[1]);
  return s / 6.0;
}

std::vector<Vec3> scaled_points(const double (&t)[6][2], double radius) {
  const double scale = radius / mean_radius(t);
  std::vector<Vec3> out;
  for (const auto& r : t) out.emplace_back(scale * r[0], scale * r[1], 0.0);
  return out;
}

std::string leg(int i) { return "leg" + std::to_string(i + 1); }

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

constexpr double kInf = std::numeric_limits<double>::infinity();

using Params = std::vector<FamilyParameter>;

/// Attachment circles, home pose and lower tube length (m).
Params geometry_parameters() {
  return {
      FamilyParameter::make(
          "base_radius", std::round(mean_radius(kBaseTable) * 1e6) / 1e6, "m", 0.0, 10.0,
          "radius of the base attachment circle; the six points keep the angles of "
          "Ch.2 Table 2 (default: Table 2's radius = Table 3's r_base / 2)"),
      FamilyParameter::make(
          "platform_radius", std::round(mean_radius(kPlatformTable) * 1e6) / 1e6, "m", 0.0, 10.0,
          "radius of the platform attachment circle; the points keep the angles of "
          "Ch.2 Table 1 (default: Table 1's radius = Table 3's r_p / 2)"),
      FamilyParameter::make(
          "home_height", 0.25, "m", 0.0, 10.0,
          "height of the platform reference point above the base plane at the home "
          "pose (Ch.2 eq 67: z = 0.25 m)"),
      FamilyParameter::make(
          "lower_tube_length", 0.22, "m", 0.0, 10.0,
          "lower (fixed) tube, U centre to the P joint (Ch.2 Table 3: l1 = 0.22 m)")};
}

/// Workspace limits: leg lengths (m) and joint cones (rad).
Params limit_parameters() {
  return {
      FamilyParameter::make("leg_length_min", 0.242, "m", 0.0, 10.0,
                            "shortest leg (U to S centre): home length 0.2672 m minus the 25 mm "
                            "stroke of Ch.2 sec 4"),
      FamilyParameter::make("leg_length_max", 0.292, "m", 0.0, 10.0,
                            "longest leg: home length plus the 25 mm stroke"),
      FamilyParameter::make("u_joint_max_angle", 35.0 * kPi / 180.0, "rad", 0.0, kPi / 2,
                            "largest angle of the leg from its home direction at the U joint"),
      FamilyParameter::make(
          "s_joint_max_angle", 35.0 * kPi / 180.0, "rad", 0.0, kPi / 2,
          "largest angle of the leg, seen in platform axes, from its home direction "
          "at the S joint")};
}

/// Tube sections (m).
Params section_parameters() {
  return {
      FamilyParameter::make("lower_tube_diameter", 0.030, "m", 0.0, 1.0,
                            "outer diameter of the lower tube (steel tube 30 x 2 mm)"),
      FamilyParameter::make("lower_tube_wall", 0.002, "m", 0.0, 1.0,
                            "wall thickness of the lower tube"),
      FamilyParameter::make("upper_tube_diameter", 0.016, "m", 0.0, 1.0,
                            "outer diameter of the upper (sliding) tube (steel tube 16 x 3 mm)"),
      FamilyParameter::make("upper_tube_wall", 0.003, "m", 0.0, 1.0,
                            "wall thickness of the upper tube")};
}

/// Tubes' material.
Params material_parameters() {
  return {FamilyParameter::make("youngs_modulus", 210e9, "Pa", 0.0, kInf,
                                "tubes' Young's modulus (steel)"),
          FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "tubes' Poisson's ratio"),
          FamilyParameter::make("density", 7850.0, "kg/m^3", 0.0, kInf, "tubes' density")};
}

/// Lumped masses and the platform inertia.
Params mass_parameters() {
  return {FamilyParameter::make(
              "lower_extra_mass", 0.124, "kg", 0.0, kInf,
              "motor and screw, lumped at the lower tube's U end: with the 30 x 2 tube "
              "(0.304 kg) the lower part weighs Ch.2 Table 3's m1 = 0.4279 kg",
              false),
          FamilyParameter::make(
              "upper_extra_mass", 0.078, "kg", 0.0, kInf,
              "nut and rod end, lumped at the upper tube's S end: with the 16 x 3 tube at "
              "home (0.045 kg) the upper part weighs Table 3's m2 = 0.1228 kg",
              false),
          FamilyParameter::make("platform_mass", 1.1324, "kg", 0.0, kInf,
                                "moving platform mass (Ch.2 Table 3: m_up)", false),
          FamilyParameter::make(
              "platform_inertia_xx", 0.0025, "kg m^2", 0.0, kInf,
              "platform inertia about its centre of mass, platform x (Table 3: I_mf)", false),
          FamilyParameter::make("platform_inertia_yy", 0.0025, "kg m^2", 0.0, kInf,
                                "platform inertia, platform y (Table 3)", false),
          FamilyParameter::make("platform_inertia_zz", 0.005, "kg m^2", 0.0, kInf,
                                "platform inertia, platform z (Table 3)", false)};
}

/// Prismatic actuators.
Params actuator_parameters() {
  return {FamilyParameter::make(
              "actuator_stiffness", 2.0e7, "N/m", 0.0, kInf,
              "axial stiffness of each actuator (ball screw, nut and bearings: 20 N/um)"),
          FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                                "prismatic actuators: 0 passive (mechanism), 1 locked, 2 elastic",
                                false, true)};
}

/// Beam elements per tube.
Params mesh_parameters() {
  return {FamilyParameter::make("lower_elements", 2, "-", 1, 1000, "beam elements per lower tube",
                                false, true),
          FamilyParameter::make("upper_elements", 1, "-", 1, 1000, "beam elements per upper tube",
                                false, true)};
}

}  // namespace

Stewart6Ups::Stewart6Ups() {
  for (const Params& group :
       {geometry_parameters(), limit_parameters(), section_parameters(), material_parameters(),
        mass_parameters(), actuator_parameters(), mesh_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Stewart6Ups::description() const {
  return "6-UPS Gough-Stewart platform (6-6), geometry and masses from Ch.2 Tables 1-3 of "
         "Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012 (Bingul & Karahan)";
}

void Stewart6Ups::validate_parameters() const {
  const std::string f = "family 'stewart_6ups': parameter ";
  if (!(p("leg_length_max") > p("leg_length_min")))
    throw InputError(f + "'leg_length_max' must exceed leg_length_min");
  if (!(p("leg_length_min") >= p("lower_tube_length") + 0.005))
    throw InputError(f +
                     "'leg_length_min' must exceed lower_tube_length by >= 5 mm (the "
                     "upper tube)");
  if (!(p("lower_tube_wall") <= p("lower_tube_diameter") / 2))
    throw InputError(f + "'lower_tube_wall' exceeds half the lower tube diameter");
  if (!(p("upper_tube_wall") <= p("upper_tube_diameter") / 2))
    throw InputError(f + "'upper_tube_wall' exceeds half the upper tube diameter");
}

std::vector<Vec3> Stewart6Ups::base_points() const {
  return scaled_points(kBaseTable, p("base_radius"));
}
std::vector<Vec3> Stewart6Ups::platform_points() const {
  return scaled_points(kPlatformTable, p("platform_radius"));
}

Pose Stewart6Ups::home_pose() const {
  return Pose::from_rpy(Vec3(0, 0, p("home_height")), 0, 0, 0);
}

std::vector<std::string> Stewart6Ups::task_coordinates() const {
  return {"vx", "vy", "vz", "wx", "wy", "wz"};
}

std::vector<std::string> Stewart6Ups::actuated_joint_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < 6; ++i) out.push_back(leg(i) + ".P");
  return out;
}

IkResult Stewart6Ups::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q.resize(6);
  const auto B = base_points();
  const auto g = platform_points();
  const Pose home = home_pose();
  r.reachable = true;
  auto fail = [&r](const std::string& why) {
    if (r.reachable) r.reason = why;
    r.reachable = false;
  };
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reachable = false;
    r.reason = "pose is not finite";
    return r;
  }
  if ((pose.rotation.transpose() * pose.rotation - Mat3::Identity()).norm() > 1e-9 ||
      pose.rotation.determinant() < 0.0)
    fail("rotation is not a rotation matrix");
  for (int i = 0; i < 6; ++i) {
    const Vec3 L = pose.position + pose.rotation * g[i] - B[i];
    const Vec3 L0 = home.position + home.rotation * g[i] - B[i];
    r.q(i) = L.norm();
    const std::string n = leg(i);
    if (r.q(i) < p("leg_length_min"))
      fail(n + " length " + std::to_string(r.q(i)) + " m below leg_length_min");
    else if (r.q(i) > p("leg_length_max"))
      fail(n + " length " + std::to_string(r.q(i)) + " m above leg_length_max");
    if (angle_between(L, L0) > p("u_joint_max_angle")) fail(n + " U joint beyond its cone");
    if (angle_between(pose.rotation.transpose() * L, L0) > p("s_joint_max_angle"))
      fail(n + " S joint beyond its cone");
  }
  return r;
}

MatX Stewart6Ups::inverse_jacobian(const Pose& pose) const {
  const auto B = base_points();
  const auto g = platform_points();
  MatX J(6, 6);
  for (int i = 0; i < 6; ++i) {
    const Vec3 arm = pose.rotation * g[i];
    const Vec3 u = (pose.position + arm - B[i]).normalized();
    J.block<1, 3>(i, 0) = u.transpose();
    J.block<1, 3>(i, 3) = arm.cross(u).transpose();
  }
  return J;
}

namespace {

/// The legs at a pose: U and S centres, unit axes and node names, and the U's first axes
/// (fixed in the base: normal to z and to the home leg).
struct LegGeometry {
  std::vector<detail::UpsLegPoints> points;
  std::vector<Vec3> a1;
};

LegGeometry leg_geometry(const Stewart6Ups& f, const Pose& pose, const IkResult& ik) {
  const auto B = f.base_points();
  const auto g = f.platform_points();
  const Pose home = f.home_pose();
  LegGeometry lg;
  for (int i = 0; i < 6; ++i) {
    const Vec3 T = pose.position + pose.rotation * g[i];
    const Vec3 u0 = (home.position + home.rotation * g[i] - B[i]).normalized();
    lg.a1.push_back(Vec3::UnitZ().cross(u0).normalized());
    const std::string k1 = std::to_string(i + 1);
    lg.points.push_back({B[i], T, (T - B[i]) / ik.q(i), f.parameter("lower_tube_length"),
                         "base.B" + k1, "platform.T" + k1});
  }
  return lg;
}

}  // namespace

void Stewart6Ups::update(Model& model, const Pose& pose) const {
  const IkResult ik = require_reachable(pose);
  const LegGeometry lg = leg_geometry(*this, pose, ik);
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz"));
  detail::update_ups_legs(model, name(), lg.points, lg.a1, lg.a1, detail::ups_leg_tubes(*this),
                          pose, p("platform_mass"), inertia);
}

Model Stewart6Ups::build(const Pose& pose) const {
  const IkResult ik = require_reachable(pose);
  const detail::UpsLegTubes tubes = detail::ups_leg_tubes(*this);
  const detail::UpsLegActuators act{
      {},
      {},
      detail::actuation_from_mode(static_cast<int>(p("actuator_mode"))),
      p("actuator_stiffness")};

  Model m;
  m.name = "stewart_6ups";
  const LegGeometry lg = leg_geometry(*this, pose, ik);
  std::vector<detail::UpsLegNodes> ln;
  for (int i = 0; i < 6; ++i) ln.push_back(detail::add_ups_leg_nodes(m, leg(i), lg.points[i]));
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz"));
  detail::add_ground_and_platform(m, pose, p("platform_mass"), inertia, ln);
  // Up normal to the home leg; the leg stays within the U cone (< 90 deg).
  for (int i = 0; i < 6; ++i) detail::add_ups_leg_tubes(m, leg(i), ln[i], tubes, lg.a1[i]);
  for (int i = 0; i < 6; ++i)
    detail::add_ups_leg_joints(m, leg(i), ln[i], lg.a1[i], lg.points[i].u, act);
  detail::add_ups_leg_masses(m, ln, tubes);
  detail::add_fx_1000N_load_case(m);
  return m;
}

}  // namespace pkmfe
