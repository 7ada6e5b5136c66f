#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/detail/ups_leg.hpp>
#include <pkmfe/models/ups_legged.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Params = std::vector<FamilyParameter>;

std::string leg(int i) { return "leg" + std::to_string(i + 1); }

/// A tube's reference direction: normal to the leg u, along the U's psi axis u x s.
Vec3 tube_up(const Vec3& u, const Vec3& s) { return u.cross(s).normalized(); }

/// Each leg's U and S centres, unit axis and node names at `pose` (ik: its solution).
std::vector<detail::UpsLegPoints> leg_points(const UpsLegged& f, const Pose& pose,
                                             const IkResult& ik) {
  const auto a = f.base_points();
  const auto b = f.platform_points();
  const int n = f.legs();
  std::vector<detail::UpsLegPoints> pts;
  for (int i = 0; i < n; ++i) {
    const Vec3 t = pose.position + pose.rotation * b[i];
    const std::string k1 = std::to_string(i + 1);
    pts.push_back({a[i], t, (t - a[i]) / ik.q(n + i), f.parameter("lower_tube_length"),
                   "base.A" + k1, "platform.B" + k1});
  }
  return pts;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// Radii (Ch.3 sec 6.1), home height and lower tube length (m).
Params geometry_parameters() {
  return {FamilyParameter::make("g", 1.0, "m", 0.0, 100.0,
                                "radius of the fixed platform: base points a_i = g (cos gamma_i, "
                                "sin gamma_i, 0) (Ch.3 sec 6.1: g = 1 m)"),
          FamilyParameter::make("h", 0.5, "m", 0.0, 100.0,
                                "radius of the moving platform: b_i = h (cos gamma_i, sin gamma_i, "
                                "0) in platform axes (Ch.3 sec 6.1: h = 0.5 m)"),
          FamilyParameter::make("home_height", 0.75, "m", 0.0, 100.0,
                                "height of the platform centre P at the home pose: the plane z = "
                                "0.75 m of Ch.3 Figs 7-10, centre of the 1 m cube of sec 6.1"),
          FamilyParameter::make("lower_tube_length", 0.25, "m", 0.0, 100.0,
                                "lower tube (linear actuator body), U centre to the P joint "
                                "(ours: the chapter gives none)")};
}

/// Workspace limits (the chapter gives none: ours).
Params limit_parameters() {
  return {
      FamilyParameter::make("leg_length_min", 0.30, "m", 0.0, 100.0,
                            "shortest leg |d_i| (U to S centre; ours)"),
      FamilyParameter::make("leg_length_max", 1.60, "m", 0.0, 100.0, "longest leg |d_i| (ours)"),
      FamilyParameter::make("u_joint_max_angle", 60.0 * kDeg, "rad", 0.0, 80.0 * kDeg,
                            "largest angle of a leg from the base normal z (ours; keeps cos "
                            "psi_i away from 0, the rotary actuator's singularity)"),
      FamilyParameter::make("s_joint_max_angle", 60.0 * kDeg, "rad", 0.0, 80.0 * kDeg,
                            "largest angle of a leg from the platform normal (ours)")};
}

/// Tube sections (m) and material (ours).
Params section_parameters() {
  return {FamilyParameter::make("lower_tube_diameter", 0.080, "m", 0.0, 10.0,
                                "outer diameter of the lower tube (steel tube 80 x 5 mm)"),
          FamilyParameter::make("lower_tube_wall", 0.005, "m", 0.0, 10.0,
                                "wall thickness of the lower tube"),
          FamilyParameter::make("upper_tube_diameter", 0.060, "m", 0.0, 10.0,
                                "outer diameter of the upper (sliding) tube (steel tube 60 x 6 mm; "
                                "the rotary actuators load the legs in bending)"),
          FamilyParameter::make("upper_tube_wall", 0.006, "m", 0.0, 10.0,
                                "wall thickness of the upper tube"),
          FamilyParameter::make("youngs_modulus", 210e9, "Pa", 0.0, kInf,
                                "tubes' Young's modulus (steel)"),
          FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "tubes' Poisson's ratio"),
          FamilyParameter::make("density", 7850.0, "kg/m^3", 0.0, kInf, "tubes' density")};
}

/// Lumped masses and the platform inertia (ours).
Params mass_parameters() {
  return {
      FamilyParameter::make("lower_extra_mass", 2.0, "kg", 0.0, kInf,
                            "linear actuator's motor, lumped at the lower tube's U end", false),
      FamilyParameter::make("upper_extra_mass", 0.5, "kg", 0.0, kInf,
                            "rod end and S joint, lumped at the upper tube's S end", false),
      FamilyParameter::make("platform_mass", 10.0, "kg", 0.0, kInf, "moving platform mass", false),
      FamilyParameter::make("platform_inertia_xx", 0.625, "kg m^2", 0.0, kInf,
                            "platform inertia about P, platform x (a 10 kg disc of radius "
                            "0.5 m: m h^2 / 4)",
                            false),
      FamilyParameter::make("platform_inertia_yy", 0.625, "kg m^2", 0.0, kInf,
                            "platform inertia, platform y", false),
      FamilyParameter::make("platform_inertia_zz", 1.25, "kg m^2", 0.0, kInf,
                            "platform inertia, platform z (m h^2 / 2)", false)};
}

/// Actuators and mesh (ours).
Params actuator_parameters() {
  return {FamilyParameter::make("linear_actuator_stiffness", 5.0e7, "N/m", 0.0, kInf,
                                "axial stiffness of each linear actuator (ball screw, 50 N/um)"),
          FamilyParameter::make("rotary_actuator_stiffness", 2.0e6, "N m/rad", 0.0, kInf,
                                "stiffness of each rotary actuator about its shaft s_i (geared "
                                "motor)"),
          FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                                "both actuators of every leg: 0 passive (mechanism), 1 locked, 2 "
                                "elastic",
                                false, true),
          FamilyParameter::make("lower_elements", 2, "-", 1, 1000, "beam elements per lower tube",
                                false, true),
          FamilyParameter::make("upper_elements", 1, "-", 1, 1000, "beam elements per upper tube",
                                false, true)};
}

Vec3 planar_unit(double angle) { return Vec3(std::cos(angle), std::sin(angle), 0.0); }

}  // namespace

UpsLegged::UpsLegged(int legs) : legs_(legs) {
  for (const Params& group : {geometry_parameters(), limit_parameters(), section_parameters(),
                              mass_parameters(), actuator_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string UpsLegged::description() const {
  return std::string(legs_ == 4 ? "redundantly actuated 4-legged" : "non-redundant 3-legged") +
         " 6-dof UPS manipulator (U and P actuated), geometry of Ch.3 of Kucuk (ed.), Serial and "
         "Parallel Robot Manipulators, InTech 2012 (Abedinnasab, Yoon & Zohoor)";
}

void UpsLegged::validate_parameters() const {
  const std::string f = "family '" + name() + "': parameter ";
  if (!(p("leg_length_max") > p("leg_length_min")))
    throw InputError(f + "'leg_length_max' must exceed leg_length_min");
  if (!(p("leg_length_min") >= p("lower_tube_length") + 0.005))
    throw InputError(f +
                     "'leg_length_min' must exceed lower_tube_length by >= 5 mm (the upper "
                     "tube)");
  if (!(p("lower_tube_wall") <= p("lower_tube_diameter") / 2))
    throw InputError(f + "'lower_tube_wall' exceeds half the lower tube diameter");
  if (!(p("upper_tube_wall") <= p("upper_tube_diameter") / 2))
    throw InputError(f + "'upper_tube_wall' exceeds half the upper tube diameter");
}

std::vector<double> UpsLegged::leg_angles() const {
  if (legs_ == 4) return {-45.0 * kDeg, 45.0 * kDeg, 135.0 * kDeg, -135.0 * kDeg};
  return {0.0, 120.0 * kDeg, -120.0 * kDeg};
}

std::vector<Vec3> UpsLegged::base_points() const {
  std::vector<Vec3> out;
  for (double a : leg_angles()) out.push_back(p("g") * planar_unit(a));
  return out;
}

std::vector<Vec3> UpsLegged::platform_points() const {
  std::vector<Vec3> out;
  for (double a : leg_angles()) out.push_back(p("h") * planar_unit(a));
  return out;
}

std::vector<Vec3> UpsLegged::shaft_axes() const {
  std::vector<Vec3> out;
  for (double a : leg_angles()) out.push_back(planar_unit(a));
  return out;
}

Pose UpsLegged::home_pose() const { return Pose::from_rpy(Vec3(0, 0, p("home_height")), 0, 0, 0); }

std::vector<std::string> UpsLegged::task_coordinates() const {
  return {"vx", "vy", "vz", "wx", "wy", "wz"};
}

std::vector<std::string> UpsLegged::actuated_joint_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < legs_; ++i) out.push_back(leg(i) + ".U");
  for (int i = 0; i < legs_; ++i) out.push_back(leg(i) + ".P");
  return out;
}

IkResult UpsLegged::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q.resize(2 * legs_);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.q.setConstant(std::numeric_limits<double>::quiet_NaN());
    r.reason = "pose is not finite";
    return r;
  }
  const std::string rot = z_rotation_problem(pose.rotation, "");
  const auto a = base_points();
  const auto b = platform_points();
  const auto gam = leg_angles();
  const Vec3 n_plat = pose.rotation.col(2);
  collect_legs(r, legs_, [&](int i) {
    LegOutcome s;
    const Vec3 d = pose.position + pose.rotation * b[i] - a[i];
    const double len = d.norm();
    // d in the chapter's frame C_i (eq 10): x_i along the shaft s_i, z_i = z.
    const Vec3 dl = Eigen::AngleAxisd(-gam[i], Vec3::UnitZ()) * d;
    s.q = std::atan2(-dl.y(), dl.z());  // theta_i (eq 12)
    r.q(legs_ + i) = len;               // d_i (eq 6)
    const std::string n = leg(i);
    s.ok = false;
    if (!rot.empty())
      s.reason = rot;
    else if (len < p("leg_length_min"))
      s.reason = n + " length " + std::to_string(len) + " m below leg_length_min";
    else if (len > p("leg_length_max"))
      s.reason = n + " length " + std::to_string(len) + " m above leg_length_max";
    else if (angle_between(d, Vec3::UnitZ()) > p("u_joint_max_angle"))
      s.reason = n + " U joint beyond u_joint_max_angle from the base normal";
    else if (angle_between(d, n_plat) > p("s_joint_max_angle"))
      s.reason = n + " S joint beyond s_joint_max_angle from the platform normal";
    else
      s.ok = true;
    return s;
  });
  return r;
}

MatX UpsLegged::inverse_jacobian(const Pose& pose) const {
  const auto a = base_points();
  const auto b = platform_points();
  const auto s = shaft_axes();
  MatX J(2 * legs_, 6);
  for (int i = 0; i < legs_; ++i) {
    const Vec3 arm = pose.rotation * b[i];
    const Vec3 d = pose.position + arm - a[i];
    const Vec3 w = s[i].cross(d);  // |w| = d_i cos psi_i
    const double w2 = w.squaredNorm();
    J.block<1, 3>(i, 0) = w.transpose() / w2;  // eq 21 with J_q of eq 23
    J.block<1, 3>(i, 3) = arm.cross(w).transpose() / w2;
    const Vec3 u = d.normalized();  // eq 20
    J.block<1, 3>(legs_ + i, 0) = u.transpose();
    J.block<1, 3>(legs_ + i, 3) = arm.cross(u).transpose();
  }
  return J;
}

void UpsLegged::update(Model& model, const Pose& pose) const {
  const IkResult ik = require_reachable(pose);
  const auto s = shaft_axes();
  const std::vector<detail::UpsLegPoints> pts = leg_points(*this, pose, ik);
  std::vector<Vec3> a1(s.begin(), s.end()), up;
  for (int i = 0; i < legs_; ++i) up.push_back(tube_up(pts[i].u, s[i]));
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz"));
  detail::update_ups_legs(model, name(), pts, a1, up, detail::ups_leg_tubes(*this), pose,
                          p("platform_mass"), inertia);
}

Model UpsLegged::build(const Pose& pose) const {
  const IkResult ik = require_reachable(pose);
  const auto s = shaft_axes();
  const detail::UpsLegTubes tubes = detail::ups_leg_tubes(*this);
  // The U's theta about the shaft s is actuated, psi about u x s passive; the P is actuated.
  const Actuation act = detail::actuation_from_mode(static_cast<int>(p("actuator_mode")));
  const detail::UpsLegActuators actuators{{act, Actuation::passive},
                                          {p("rotary_actuator_stiffness"), 0.0},
                                          act,
                                          p("linear_actuator_stiffness")};
  Model m;
  m.name = name();
  const std::vector<detail::UpsLegPoints> pts = leg_points(*this, pose, ik);
  std::vector<detail::UpsLegNodes> ln;
  for (int i = 0; i < legs_; ++i) ln.push_back(detail::add_ups_leg_nodes(m, leg(i), pts[i]));
  const Vec3 inertia(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz"));
  detail::add_ground_and_platform(m, pose, p("platform_mass"), inertia, ln);
  for (int i = 0; i < legs_; ++i)
    detail::add_ups_leg_tubes(m, leg(i), ln[i], tubes, tube_up(pts[i].u, s[i]));
  for (int i = 0; i < legs_; ++i)
    detail::add_ups_leg_joints(m, leg(i), ln[i], s[i], pts[i].u, actuators);
  detail::add_ups_leg_masses(m, ln, tubes);
  detail::add_fx_1000N_load_case(m);
  return m;
}

}  // namespace pkmfe
