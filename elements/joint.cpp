#include <Eigen/Geometry>
#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>

namespace pkmfe {

namespace {

struct TypeName {
  JointType type;
  const char* name;
};
constexpr TypeName kNames[] = {
    {JointType::fixed, "fixed"},         {JointType::revolute, "revolute"},
    {JointType::prismatic, "prismatic"}, {JointType::cylindrical, "cylindrical"},
    {JointType::universal, "universal"}, {JointType::spherical, "spherical"},
    {JointType::planar, "planar"},       {JointType::flexure, "flexure"},
};

Vec3 unit_axis(const Vec3& a, const std::string& context) {
  const double n = a.norm();
  if (!std::isfinite(n) || !a.allFinite()) throw InputError(context + ": joint axis is not finite");
  if (n < 1e-12) throw InputError(context + ": joint axis has zero length");
  return a / n;
}

/// Two unit vectors completing n to a right-handed orthonormal basis (t1, t2, n).
void complete_basis(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 ref = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = (ref - ref.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

}  // namespace

const char* to_string(JointType type) {
  for (const auto& tn : kNames)
    if (tn.type == type) return tn.name;
  return "unknown";
}

std::optional<JointType> parse_joint_type(const std::string& name) {
  for (const auto& tn : kNames)
    if (name == tn.name) return tn.type;
  return std::nullopt;
}

int joint_axis_count(JointType type) {
  switch (type) {
    case JointType::fixed:
    case JointType::spherical:
      return 0;
    case JointType::universal:
      return 2;
    default:
      return 1;
  }
}

namespace {

/// Column of H for a rotation about unit n.
Vec6 rotation_column(const Vec3& n) {
  Vec6 c = Vec6::Zero();
  c.tail<3>() = n;
  return c;
}

/// Column of H for a translation along unit n.
Vec6 translation_column(const Vec3& n) {
  Vec6 c = Vec6::Zero();
  c.head<3>() = n;
  return c;
}

/// Throws InputError unless axes has joint_axis_count(type) entries.
void require_axis_count(JointType type, const std::vector<Vec3>& axes, const std::string& context) {
  const int need = joint_axis_count(type);
  if (static_cast<int>(axes.size()) != need)
    throw InputError(context + ": a " + to_string(type) + " joint needs " + std::to_string(need) +
                     (need == 1 ? " axis" : " axes") + ", got " + std::to_string(axes.size()));
}

/// Cylindrical: translation along and rotation about the axis (6 x 2).
Mat6X cylindrical_matrix(const std::vector<Vec3>& axes, const std::string& context) {
  const Vec3 n = unit_axis(axes[0], context);
  Mat6X H(6, 2);
  H.col(0) = translation_column(n);
  H.col(1) = rotation_column(n);
  return H;
}

/// Universal: rotations about two non-parallel axes (6 x 2).
Mat6X universal_matrix(const std::vector<Vec3>& axes, const std::string& context) {
  const Vec3 n1 = unit_axis(axes[0], context);
  const Vec3 n2 = unit_axis(axes[1], context);
  if (n1.cross(n2).norm() < 1e-6) throw InputError(context + ": universal joint axes are parallel");
  Mat6X H(6, 2);
  H.col(0) = rotation_column(n1);
  H.col(1) = rotation_column(n2);
  return H;
}

/// Spherical: the three rotations (6 x 3).
Mat6X spherical_matrix() {
  Mat6X H(6, 3);
  H.setZero();
  H.block<3, 3>(3, 0).setIdentity();
  return H;
}

/// Planar: two translations in the plane normal to the axis and the rotation about it (6 x 3).
Mat6X planar_matrix(const std::vector<Vec3>& axes, const std::string& context) {
  const Vec3 n = unit_axis(axes[0], context);
  Vec3 t1, t2;
  complete_basis(n, t1, t2);
  Mat6X H(6, 3);
  H.col(0) = translation_column(t1);
  H.col(1) = translation_column(t2);
  H.col(2) = rotation_column(n);
  return H;
}

}  // namespace

Mat6X joint_matrix(JointType type, const std::vector<Vec3>& axes, bool flexure_real,
                   const std::string& context) {
  if (type == JointType::flexure && flexure_real) {
    if (!axes.empty() && axes.size() != 1)
      throw InputError(context + ": a flexure joint takes one axis");
    return Mat6::Identity();
  }
  require_axis_count(type, axes, context);
  switch (type) {
    case JointType::fixed:
      return Mat6X(6, 0);
    case JointType::revolute:
    case JointType::flexure:
      return rotation_column(unit_axis(axes[0], context));
    case JointType::prismatic:
      return translation_column(unit_axis(axes[0], context));
    case JointType::cylindrical:
      return cylindrical_matrix(axes, context);
    case JointType::universal:
      return universal_matrix(axes, context);
    case JointType::spherical:
      return spherical_matrix();
    case JointType::planar:
      return planar_matrix(axes, context);
  }
  return Mat6X();
}

std::vector<std::string> joint_coordinate_names(const Mat6X& H) {
  std::vector<std::string> names;
  int nt = 0, nr = 0;
  for (int j = 0; j < H.cols(); ++j) {
    const bool translational = H.col(j).head<3>().squaredNorm() >= H.col(j).tail<3>().squaredNorm();
    names.push_back(translational ? "trans" + std::to_string(++nt) : "rot" + std::to_string(++nr));
  }
  if (H.cols() == 6 && H.isIdentity()) names = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return names;
}

}  // namespace pkmfe
