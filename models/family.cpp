#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/delta.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/h4.hpp>
#include <pkmfe/models/planar_2dof_redundant.hpp>
#include <pkmfe/models/pus6.hpp>
#include <pkmfe/models/rrr3_planar.hpp>
#include <pkmfe/models/schonflies_4leg.hpp>
#include <pkmfe/models/stewart_6ups.hpp>
#include <pkmfe/models/ups_legged.hpp>

namespace pkmfe {

namespace {
std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
}  // namespace

// ---- Pose ---------------------------------------------------------------------------------

Pose Pose::from_rpy(const Vec3& position, double roll, double pitch, double yaw) {
  Pose p;
  p.position = position;
  p.rotation = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                Eigen::AngleAxisd(roll, Vec3::UnitX()))
                   .toRotationMatrix();
  return p;
}

Pose Pose::from_rotation_z(const Vec3& position, double rotation_z) {
  Pose p;
  p.position = position;
  p.rotation = Eigen::AngleAxisd(rotation_z, Vec3::UnitZ()).toRotationMatrix();
  return p;
}

Vec3 Pose::rpy() const {
  const Mat3& R = rotation;
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return Vec3(roll, pitch, yaw);
}

double Pose::rotation_z() const { return std::atan2(rotation(1, 0), rotation(0, 0)); }

// ---- parameters -----------------------------------------------------------------------------

double Family::parameter(const std::string& n) const {
  for (const auto& q : params_)
    if (q.name == n) return q.value;
  throw InputError("family " + quoted(name()) + ": unknown parameter " + quoted(n));
}

void Family::set_parameter(const std::string& n, double value) {
  FamilyParameter* target = nullptr;
  for (auto& q : params_)
    if (q.name == n) target = &q;
  const std::string ctx = "family " + quoted(name()) + ": parameter " + quoted(n);
  if (!target) throw InputError("family " + quoted(name()) + ": unknown parameter " + quoted(n));
  if (!std::isfinite(value)) throw InputError(ctx + " is not finite");
  const bool below = target->min_open ? !(value > target->min) : !(value >= target->min);
  if (below || value > target->max)
    throw InputError(ctx + " = " + number(value) + " " + target->unit + " is outside " +
                     (target->min_open ? "(" : "[") + number(target->min) + ", " +
                     number(target->max) + "]");
  if (target->integer && value != std::round(value))
    throw InputError(ctx + " = " + number(value) + " must be an integer");
  const double old = target->value;
  target->value = value;
  try {
    validate_parameters();
  } catch (const InputError& err) {
    target->value = old;
    throw InputError(ctx + " = " + number(value) + " rejected: " + err.what());
  }
}

void Family::reset_parameters() {
  for (auto& q : params_) q.value = q.default_value;
}

void Family::add_parameter(const FamilyParameter& q) {
  FamilyParameter c = q;
  c.value = c.default_value;
  params_.push_back(c);
}

IkResult Family::require_reachable(const Pose& pose) const {
  IkResult ik = inverse_kinematics(pose);
  if (!ik.reachable)
    throw InputError("family " + quoted(name()) + ": pose unreachable: " + ik.reason);
  return ik;
}

// ---- kinematics -----------------------------------------------------------------------------

Pose Family::displaced(const Pose& pose, const VecX& dx) const {
  if (dx.size() != dof())
    throw InputError("family " + quoted(name()) + ": displaced() needs " + std::to_string(dof()) +
                     " task increments");
  const Vec6 t = task_basis() * dx;
  Pose out = pose;
  out.position += t.head<3>();
  const Vec3 w = t.tail<3>();
  const double angle = w.norm();
  if (angle > 0.0)
    out.rotation = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() * pose.rotation;
  return out;
}

MatX Family::inverse_jacobian_fd(const Pose& pose, double h) const {
  const int n = dof();
  MatX J;
  for (int k = 0; k < n; ++k) {
    VecX dx = VecX::Zero(n);
    dx(k) = h;
    const IkResult plus = require_reachable(displaced(pose, dx));
    const IkResult minus = require_reachable(displaced(pose, -dx));
    if (J.size() == 0) J = MatX::Zero(plus.q.size(), n);
    J.col(k) = (plus.q - minus.q) / (2.0 * h);
  }
  return J;
}

MatX Family::inverse_jacobian(const Pose& pose) const { return inverse_jacobian_fd(pose); }

MatX Family::jacobian(const Pose& pose) const {
  const MatX Ji = inverse_jacobian(pose);
  if (Ji.rows() != Ji.cols())
    throw InputError("family " + quoted(name()) + ": jacobian() needs as many actuators as dof");
  Eigen::JacobiSVD<MatX> svd(Ji);
  const VecX s = svd.singularValues();
  if (s.size() == 0 || s(s.size() - 1) <= 1e-12 * s(0))
    throw NumericalError("family " + quoted(name()) + ": singular pose (inverse Jacobian rank " +
                         "deficient)");
  return Ji.inverse();
}

std::optional<MatX> Family::constraint_wrenches(const Pose& /*pose*/) const {
  if (dof() == 6) return MatX(6, 0);
  return std::nullopt;
}

// ---- models ---------------------------------------------------------------------------------

void Family::update(Model& model, const Pose& pose) const {
  const Model fresh = build(pose);
  const std::string ctx = "family " + quoted(name()) + ": update(): model structure differs";
  if (fresh.nodes().size() != model.nodes().size() ||
      fresh.joints().size() != model.joints().size() ||
      fresh.bodies().size() != model.bodies().size() ||
      fresh.beams().size() != model.beams().size())
    throw InputError(ctx + " (item counts)");
  for (std::size_t i = 0; i < fresh.nodes().size(); ++i) {
    if (fresh.nodes()[i].name != model.nodes()[i].name)
      throw InputError(ctx + " (node " + quoted(model.nodes()[i].name) + ")");
    model.set_node_position(static_cast<int>(i), fresh.nodes()[i].x);
  }
  for (std::size_t j = 0; j < fresh.joints().size(); ++j) {
    if (fresh.joints()[j].name != model.joints()[j].name ||
        fresh.joints()[j].type != model.joints()[j].type)
      throw InputError(ctx + " (joint " + quoted(model.joints()[j].name) + ")");
    model.set_joint_axes(static_cast<int>(j), fresh.joints()[j].axes);
  }
  for (std::size_t b = 0; b < fresh.bodies().size(); ++b) {
    const RigidBody& rb = fresh.bodies()[b];
    if (rb.name != model.bodies()[b].name)
      throw InputError(ctx + " (body " + quoted(model.bodies()[b].name) + ")");
    model.set_body_inertial(static_cast<int>(b), rb.mass, rb.com, rb.inertia);
  }
  // The beams' local axes turn with their links (a rectangular section's stiffness depends on it).
  for (std::size_t e = 0; e < fresh.beams().size(); ++e)
    model.set_beam_orientation(static_cast<int>(e), fresh.beams()[e].orientation);
}

int Family::platform_body(const Model& model) const {
  const auto b = model.find_body(platform_body_name());
  if (!b) throw InputError("family " + quoted(name()) + ": model has no platform body");
  return *b;
}

RigidBody posed_platform(const std::string& name, const Pose& pose, double mass,
                         const Vec3& inertia_diag) {
  RigidBody plat;
  plat.name = name;
  plat.mass = mass;
  plat.com = pose.position;
  const Mat3 I_local = inertia_diag.asDiagonal();
  plat.inertia = pose.rotation * I_local * pose.rotation.transpose();
  plat.inertia = 0.5 * (plat.inertia + plat.inertia.transpose());
  return plat;
}

std::vector<int> Family::actuated_joints(const Model& model) const {
  std::vector<int> out;
  for (const auto& n : actuated_joint_names()) {
    const auto j = model.find_joint(n);
    if (!j) throw InputError("family " + quoted(name()) + ": model has no joint " + quoted(n));
    out.push_back(*j);
  }
  return out;
}

// ---- registry -------------------------------------------------------------------------------

std::vector<std::string> family_names() {
  return {"stewart_6ups", "schonflies_4leg",       "delta", "rrr3_planar", "h4", "ups3",
          "ups4",         "planar_2dof_redundant", "pus6"};
}

std::unique_ptr<Family> make_family(const std::string& n) {
  if (n == "stewart_6ups") return std::make_unique<Stewart6Ups>();
  if (n == "schonflies_4leg") return std::make_unique<Schonflies4Leg>();
  if (n == "delta") return std::make_unique<Delta>();
  if (n == "rrr3_planar") return std::make_unique<Rrr3Planar>();
  if (n == "h4") return std::make_unique<H4>();
  if (n == "ups3") return std::make_unique<Ups3>();
  if (n == "ups4") return std::make_unique<Ups4>();
  if (n == "planar_2dof_redundant") return std::make_unique<Planar2DofRedundant>();
  if (n == "pus6") return std::make_unique<Pus6>();
  std::string known;
  for (const std::string& k : family_names()) known += (known.empty() ? "" : ", ") + k;
  throw InputError("unknown family " + quoted(n) + " (known: " + known + ")");
}

std::string Family::z_rotation_problem(const Mat3& R, const std::string& tilted) {
  if ((R.transpose() * R - Mat3::Identity()).norm() > 1e-9 || R.determinant() < 0.0)
    return "rotation is not a rotation matrix";
  if (std::hypot(R(0, 2), R(1, 2)) > 1e-9) return tilted;
  return "";
}

void add_rod_pair_joints(Model& m, const std::string& prefix, const int top[2][2],
                         const int bottom[2][2], const Vec3& bar_axis, const Vec3& swing) {
  for (int r = 0; r < 2; ++r) {
    Joint U;
    U.name = prefix + "U" + std::to_string(r + 1);
    U.type = JointType::universal;
    U.node_a = top[r][0];
    U.node_b = top[r][1];
    U.axes = {bar_axis, swing};
    m.add_joint(U);
    Joint S;
    S.name = prefix + "S" + std::to_string(r + 1);
    S.type = JointType::spherical;
    S.node_a = bottom[r][0];
    S.node_b = bottom[r][1];
    m.add_joint(S);
  }
}

}  // namespace pkmfe
