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

Mat6X joint_matrix(JointType type, const std::vector<Vec3>& axes, bool flexure_real,
                   const std::string& context) {
  if (type == JointType::flexure && flexure_real) {
    if (!axes.empty() && axes.size() != 1)
      throw InputError(context + ": a flexure joint takes one axis");
    return Mat6::Identity();
  }
  const int need = joint_axis_count(type);
  if (static_cast<int>(axes.size()) != need)
    throw InputError(context + ": a " + to_string(type) + " joint needs " + std::to_string(need) +
                     (need == 1 ? " axis" : " axes") + ", got " + std::to_string(axes.size()));
  Mat6X H;
  auto rot = [](const Vec3& n) {
    Vec6 c = Vec6::Zero();
    c.tail<3>() = n;
    return c;
  };
  auto trans = [](const Vec3& n) {
    Vec6 c = Vec6::Zero();
    c.head<3>() = n;
    return c;
  };
  switch (type) {
    case JointType::fixed:
      H.resize(6, 0);
      break;
    case JointType::revolute:
    case JointType::flexure:
      H.resize(6, 1);
      H.col(0) = rot(unit_axis(axes[0], context));
      break;
    case JointType::prismatic:
      H.resize(6, 1);
      H.col(0) = trans(unit_axis(axes[0], context));
      break;
    case JointType::cylindrical: {
      const Vec3 n = unit_axis(axes[0], context);
      H.resize(6, 2);
      H.col(0) = trans(n);
      H.col(1) = rot(n);
      break;
    }
    case JointType::universal: {
      const Vec3 n1 = unit_axis(axes[0], context);
      const Vec3 n2 = unit_axis(axes[1], context);
      if (n1.cross(n2).norm() < 1e-6)
        throw InputError(context + ": universal joint axes are parallel");
      H.resize(6, 2);
      H.col(0) = rot(n1);
      H.col(1) = rot(n2);
      break;
    }
    case JointType::spherical:
      H.resize(6, 3);
      H.setZero();
      H.block<3, 3>(3, 0).setIdentity();
      break;
    case JointType::planar: {
      const Vec3 n = unit_axis(axes[0], context);
      Vec3 t1, t2;
      complete_basis(n, t1, t2);
      H.resize(6, 3);
      H.col(0) = trans(t1);
      H.col(1) = trans(t2);
      H.col(2) = rot(n);
      break;
    }
  }
  return H;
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
