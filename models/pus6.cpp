#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/pus6.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Ch.18 sec 4's numeric example (chapter units): platform points r_i at the example's pose
// (platform centre (0, 0, 4), no rotation) and the points s_i = C_i on the sliders.
constexpr double kExampleR[6][3] = {{-1, 0, 4}, {-0.5, 1, 4}, {0.5, 1, 4},
                                    {1, 0, 4},  {0.5, -1, 4}, {-0.5, -1, 4}};
constexpr double kExampleS[6][3] = {{-1.5, 0, 0.866}, {-1, 1.5, 0.707}, {1, 1.5, 0.707},
                                    {1.5, 0, 0.866},  {1, -1.5, 0.707}, {-1, -1.5, 0.707}};
constexpr double kExampleHeight = 4.0;

std::string leg(int i) { return "leg" + std::to_string(i + 1); }

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Vec3 example_point(const double (&t)[6][3], int i) { return Vec3(t[i][0], t[i][1], t[i][2]); }

/// Point i of a hexagon of two equilateral triangles (odd legs at -psi/2, even at +psi/2 of the
/// directions 0, 120, 240 deg), radius r, at height 0.
Vec3 hexagon_point(int i, double r, double psi) {
  const double a = 2.0 * kPi / 3.0 * (i / 2) + (i % 2 == 0 ? -0.5 : 0.5) * psi;
  return Vec3(r * std::cos(a), r * std::sin(a), 0.0);
}

using Params = std::vector<FamilyParameter>;

Params geometry_parameters() {
  return {
      FamilyParameter::make("geometry", 0, "-", 0, 1,
                            "0: the parametric hexagons of Ch.18 sec 2 (the parameters below); "
                            "1: the numeric example of Ch.18 sec 4 (a singular pose at home)",
                            false, true),
      FamilyParameter::make("base_radius", 0.25, "m", 0.0, 10.0,
                            "R_b, radius of the circle through the sliders' base points"),
      FamilyParameter::make("base_pair_angle", 20.0 * kPi / 180.0, "rad", 0.0, 2.0 * kPi / 3.0,
                            "psi_b, angle between B_1 and B_2 seen from the base centre"),
      FamilyParameter::make("platform_radius", 0.15, "m", 0.0, 10.0,
                            "R_p, radius of the circle through the platform points"),
      FamilyParameter::make("platform_pair_angle", 90.0 * kPi / 180.0, "rad", 0.0, 2.0 * kPi / 3.0,
                            "psi_p, angle between A_1 and A_2 seen from the platform centre"),
      FamilyParameter::make("link_length", 0.30, "m", 0.0, 10.0, "l, the links C_i A_i"),
      FamilyParameter::make("home_height", 0.45, "m", 0.0, 10.0,
                            "height of the platform centre at the home pose"),
      FamilyParameter::make("example_unit", 0.1, "m", 0.0, 10.0,
                            "geometry 1: metres per unit of the chapter's example (it states "
                            "none)")};
}

Params limit_parameters() {
  return {
      FamilyParameter::make("slider_min", 0.0, "m", -10.0, 10.0, "lowest slider height", false),
      FamilyParameter::make("slider_max", 0.45, "m", -10.0, 10.0, "highest slider height", false),
      FamilyParameter::make("u_joint_max_angle", 50.0 * kPi / 180.0, "rad", 0.0, kPi / 2,
                            "largest angle of a link from its home direction at the U joint"),
      FamilyParameter::make("s_joint_max_angle", 50.0 * kPi / 180.0, "rad", 0.0, kPi / 2,
                            "largest angle of a link, in platform axes, from its home "
                            "direction at the S joint")};
}

Params structure_parameters() {
  return {
      FamilyParameter::make("link_diameter", 0.020, "m", 0.0, 1.0, "links' tube outer diameter"),
      FamilyParameter::make("link_wall", 0.002, "m", 0.0, 1.0, "links' tube wall thickness"),
      FamilyParameter::make("youngs_modulus", 210e9, "Pa", 0.0, kInf, "links' Young's modulus"),
      FamilyParameter::make("poisson_ratio", 0.3, "-", -1.0, 0.5, "links' Poisson's ratio"),
      FamilyParameter::make("density", 7850.0, "kg/m^3", 0.0, kInf, "links' density"),
      FamilyParameter::make("carriage_mass", 0.5, "kg", 0.0, kInf,
                            "slider carriage with the U joint, lumped at C_i", false),
      FamilyParameter::make("platform_mass", 2.0, "kg", 0.0, kInf, "moving platform mass", false),
      FamilyParameter::make("platform_inertia_xx", 0.01, "kg m^2", 0.0, kInf,
                            "platform inertia about its centre, platform x", false),
      FamilyParameter::make("platform_inertia_yy", 0.01, "kg m^2", 0.0, kInf,
                            "platform inertia, platform y", false),
      FamilyParameter::make("platform_inertia_zz", 0.02, "kg m^2", 0.0, kInf,
                            "platform inertia, platform z", false),
      FamilyParameter::make("actuator_stiffness", 2.0e7, "N/m", 0.0, kInf,
                            "axial stiffness of each slider drive (screw, nut, bearings)"),
      FamilyParameter::make("actuator_mode", 2, "-", 0, 2,
                            "sliders: 0 passive (mechanism), 1 locked, 2 elastic", false, true),
      FamilyParameter::make("link_elements", 2, "-", 1, 1000, "beam elements per link", false,
                            true)};
}

}  // namespace

Pus6::Pus6() {
  for (const Params& group : {geometry_parameters(), limit_parameters(), structure_parameters()})
    for (const FamilyParameter& q : group) add_parameter(q);
  validate_parameters();
}

std::string Pus6::description() const {
  return "6-PUS parallel manipulator with vertical sliders on the base, after Ch.18 of Kucuk "
         "(ed.), Serial and Parallel Robot Manipulators, InTech 2012 (Thanh, Quoc & Glazunov)";
}

void Pus6::validate_parameters() const {
  const std::string f = "family 'pus6': parameter ";
  if (!(p("slider_max") > p("slider_min")))
    throw InputError(f + "'slider_max' must exceed slider_min");
  if (!(p("link_wall") <= p("link_diameter") / 2))
    throw InputError(f + "'link_wall' exceeds half the link diameter");
}

std::vector<Vec3> Pus6::base_points() const {
  std::vector<Vec3> out;
  for (int i = 0; i < 6; ++i)
    out.push_back(p("geometry") == 1
                      ? Vec3(kExampleS[i][0], kExampleS[i][1], 0.0) * p("example_unit")
                      : hexagon_point(i, p("base_radius"), p("base_pair_angle")));
  return out;
}

std::vector<Vec3> Pus6::platform_points() const {
  std::vector<Vec3> out;
  for (int i = 0; i < 6; ++i)
    out.push_back(p("geometry") == 1
                      ? (example_point(kExampleR, i) - Vec3(0, 0, kExampleHeight)) *
                            p("example_unit")
                      : hexagon_point(i, p("platform_radius"), p("platform_pair_angle")));
  return out;
}

std::vector<double> Pus6::link_lengths() const {
  std::vector<double> out;
  for (int i = 0; i < 6; ++i)
    out.push_back(p("geometry") == 1
                      ? (example_point(kExampleR, i) - example_point(kExampleS, i)).norm() *
                            p("example_unit")
                      : p("link_length"));
  return out;
}

Pose Pus6::home_pose() const {
  const double z = p("geometry") == 1 ? kExampleHeight * p("example_unit") : p("home_height");
  return Pose::from_rpy(Vec3(0, 0, z), 0, 0, 0);
}

std::vector<std::string> Pus6::task_coordinates() const {
  return {"vx", "vy", "vz", "wx", "wy", "wz"};
}

std::vector<std::string> Pus6::actuated_joint_names() const {
  std::vector<std::string> out;
  for (int i = 0; i < 6; ++i) out.push_back(leg(i) + ".P");
  return out;
}

namespace {

/// One leg at a pose: A (platform point, global), C (slider point), e = (A - C) / l.
struct LegPoints {
  bool reaches = false;  ///< g <= l (eq 3 has a root)
  double theta = 0.0;
  Vec3 A, C, e;
};

LegPoints leg_points(const Vec3& B, const Vec3& A, double l) {
  LegPoints s;
  s.A = A;
  const double g2 = (A - B).head<2>().squaredNorm();  // eq 2
  s.reaches = g2 <= l * l;
  const double h = std::sqrt(std::max(0.0, l * l - g2));  // eq 3
  s.theta = A.z() - h;                                    // eq 4
  s.C = Vec3(B.x(), B.y(), s.theta);
  s.e = (A - s.C) / l;
  return s;
}

}  // namespace

IkResult Pus6::inverse_kinematics(const Pose& pose) const {
  IkResult r;
  r.q.resize(6);
  if (!pose.position.allFinite() || !pose.rotation.allFinite()) {
    r.reason = "pose is not finite";
    return r;
  }
  const auto B = base_points();
  const auto a = platform_points();
  const auto l = link_lengths();
  const Pose home = home_pose();
  const std::string rot =
      (pose.rotation.transpose() * pose.rotation - Mat3::Identity()).norm() > 1e-9 ||
              pose.rotation.determinant() < 0.0
          ? "rotation is not a rotation matrix"
          : "";
  collect_legs(r, 6, [&](int i) {
    LegOutcome out;
    const LegPoints s = leg_points(B[i], pose.position + pose.rotation * a[i], l[i]);
    const LegPoints s0 = leg_points(B[i], home.position + home.rotation * a[i], l[i]);
    out.q = s.theta;
    const std::string n = leg(i);
    if (!rot.empty())
      out.reason = rot;
    else if (!s.reaches)
      out.reason = n + " link too short for its horizontal offset (eq 3 has no root)";
    else if (s.theta < p("slider_min"))
      out.reason = n + " slider " + std::to_string(s.theta) + " m below slider_min";
    else if (s.theta > p("slider_max"))
      out.reason = n + " slider " + std::to_string(s.theta) + " m above slider_max";
    else if (angle_between(s.e, s0.e) > p("u_joint_max_angle"))
      out.reason = n + " U joint beyond its cone";
    else if (angle_between(pose.rotation.transpose() * s.e, s0.e) > p("s_joint_max_angle"))
      out.reason = n + " S joint beyond its cone";
    out.ok = out.reason.empty();
    return out;
  });
  return r;
}

MatX Pus6::inverse_jacobian(const Pose& pose) const {
  const auto B = base_points();
  const auto a = platform_points();
  const auto l = link_lengths();
  MatX J(6, 6);
  for (int i = 0; i < 6; ++i) {
    const Vec3 arm = pose.rotation * a[i];
    const LegPoints s = leg_points(B[i], pose.position + arm, l[i]);
    J.block<1, 3>(i, 0) = s.e.transpose() / s.e.z();
    J.block<1, 3>(i, 3) = arm.cross(s.e).transpose() / s.e.z();
  }
  return J;
}

Mat6 Pus6::wrench_matrix(const Pose& pose) const {
  const auto B = base_points();
  const auto a = platform_points();
  const auto l = link_lengths();
  Mat6 E;
  for (int i = 0; i < 6; ++i) {
    const LegPoints s = leg_points(B[i], pose.position + pose.rotation * a[i], l[i]);
    if (!s.reaches)
      throw InputError("family 'pus6': wrench_matrix(): " + leg(i) + " link does not reach");
    E.block<1, 3>(i, 0) = s.e.transpose();
    E.block<1, 3>(i, 3) = s.C.cross(s.e).transpose();
  }
  return E;
}

VecX Pus6::pressure_angles(const Pose& pose) const {
  const Mat6 E = wrench_matrix(pose);
  const auto a = platform_points();
  VecX alpha(6);
  for (int i = 0; i < 6; ++i) {
    MatX others(5, 6);
    for (int j = 0, k = 0; j < 6; ++j)
      if (j != i) others.row(k++) = E.row(j);
    // Omega_i = [v0; w] (v0 the velocity of the point at the origin) with others * Omega = 0:
    // the wrench rows [f, c x f] pair with the twist [v0; w] as f . v0 + (c x f) . w.
    Eigen::JacobiSVD<MatX> svd(others, Eigen::ComputeFullV);
    const Vec6 omega = svd.matrixV().col(5);
    const Vec3 A = pose.position + pose.rotation * a[i];
    const Vec3 vA = omega.head<3>() + omega.tail<3>().cross(A);  // eq 19
    const Vec3 e = E.row(i).head<3>().transpose();
    const double c = vA.norm() > 0.0 ? std::abs(vA.dot(e)) / vA.norm() : 0.0;  // eq 20
    alpha(i) = std::acos(std::min(1.0, c));
  }
  return alpha;
}

namespace {

/// Node indices of one leg.
struct LegNodes {
  int rail, carriage, bottom, top, plat;
};

/// Leg i's P joint (carriage on the rail, axis z; act with stiffness k_act in N/m), U joint
/// (link on the carriage: axes a1 fixed in the carriage, e x a1 fixed in the link) and S joint
/// (platform on the link).
void add_leg_joints(Model& m, int i, const LegNodes& k, const Vec3& e, const Vec3& a1,
                    Actuation act, double k_act) {
  const std::string n = leg(i);
  detail::add_prismatic_joint(m, n + ".P", k.carriage, k.rail, Vec3::UnitZ(), act, k_act);
  detail::add_universal_joint(m, n + ".U", k.bottom, k.carriage, a1, e);
  detail::add_spherical_joint(m, n + ".S", k.plat, k.top);
}

}  // namespace

Model Pus6::build(const Pose& pose) const {
  require_reachable(pose);
  const auto B = base_points();
  const auto a = platform_points();
  const auto l = link_lengths();
  const Pose home = home_pose();
  const Material steel = Material::from_nu(p("youngs_modulus"), p("poisson_ratio"), p("density"));
  const Section tube = Section::tube(p("link_diameter"), p("link_wall"));
  Model m;
  m.name = "pus6";
  std::vector<LegNodes> ln(6);
  std::vector<LegPoints> legs(6);
  std::vector<int> ground, plat;
  for (int i = 0; i < 6; ++i) {
    legs[i] = leg_points(B[i], pose.position + pose.rotation * a[i], l[i]);
    const std::string n = leg(i);
    ln[i] = {m.add_node("base.rail" + std::to_string(i + 1), legs[i].C),
             m.add_node(n + ".carriage", legs[i].C), m.add_node(n + ".bottom", legs[i].C),
             m.add_node(n + ".top", legs[i].A),
             m.add_node("platform.A" + std::to_string(i + 1), legs[i].A)};
    ground.push_back(ln[i].rail);
    plat.push_back(ln[i].plat);
  }
  detail::add_ground_and_platform(
      m, pose, p("platform_mass"),
      Vec3(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz")), ground,
      plat);
  for (int i = 0; i < 6; ++i) {
    const LegPoints s0 = leg_points(B[i], home.position + home.rotation * a[i], l[i]);
    const Vec3 a1 = Vec3::UnitZ().cross(s0.e).normalized();  // horizontal, fixed in the carriage
    BeamOrientation o;
    o.up = a1;  // normal to the home link; the link stays within the U cone (< 90 deg)
    m.add_beam(leg(i) + ".link", ln[i].bottom, ln[i].top, tube, steel,
               static_cast<int>(p("link_elements")), o);
    add_leg_joints(m, i, ln[i], legs[i].e, a1,
                   detail::actuation_from_mode(static_cast<int>(p("actuator_mode"))),
                   p("actuator_stiffness"));
    if (p("carriage_mass") > 0.0) m.add_point_mass(ln[i].carriage, p("carriage_mass"));
  }
  detail::add_fx_1000N_load_case(m);
  return m;
}

void Pus6::update(Model& m, const Pose& pose) const {
  require_reachable(pose);
  const int el = static_cast<int>(p("link_elements"));
  // The structure build() makes with these parameters: five nodes per leg (LegNodes order),
  // then the links' internal nodes; bodies ground, platform; joints P, U, S per leg.
  detail::require_model_shape(
      m, "pus6",
      {static_cast<std::size_t>(6 * (5 + el - 1)), 2, static_cast<std::size_t>(6 * el), 18, 0,
       "base.rail1", 29, "platform.A6", -1, "", 1, "platform"});
  const auto B = base_points();
  const auto a = platform_points();
  const auto l = link_lengths();
  const Pose home = home_pose();
  detail::update_posed_platform(
      m, 1, pose, p("platform_mass"),
      Vec3(p("platform_inertia_xx"), p("platform_inertia_yy"), p("platform_inertia_zz")));
  std::vector<Vec3> axes;
  int element = 0;
  for (int i = 0; i < 6; ++i) {
    const LegPoints s = leg_points(B[i], pose.position + pose.rotation * a[i], l[i]);
    const Vec3 x[5] = {s.C, s.C, s.C, s.A, s.A};
    for (int k = 0; k < 5; ++k) m.set_node_position(5 * i + k, x[k]);
    const LegPoints s0 = leg_points(B[i], home.position + home.rotation * a[i], l[i]);
    const Vec3 a1 = Vec3::UnitZ().cross(s0.e).normalized();
    BeamOrientation o;
    o.up = a1;
    element = detail::update_beam_member(m, element, 5 * i + 2, 5 * i + 3, el, o);
    axes.assign({a1, s.e.cross(a1).normalized()});
    m.set_joint_axes(3 * i + 1, axes);  // U (P keeps z, S has none)
  }
}

}  // namespace pkmfe
