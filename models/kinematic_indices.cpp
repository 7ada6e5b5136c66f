#include <Eigen/SVD>
#include <cmath>
#include <exception>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/models/kinematic_indices.hpp>

namespace pkmfe {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Is task coordinate j rotational (its twist has no translation and some rotation)?
bool rotational_column(const MatX& task_basis, int j) {
  return task_basis.col(j).head<3>().squaredNorm() == 0.0 &&
         task_basis.col(j).tail<3>().squaredNorm() > 0.0;
}

/// Singular values, descending.
VecX singular_values(const MatX& a) { return Eigen::JacobiSVD<MatX>(a).singularValues(); }

/// Largest singular value (the 2-norm); 0 for an empty matrix.
double norm2(const MatX& a) { return a.size() == 0 ? 0.0 : singular_values(a)(0); }

/// The Gauss norm of each row.
VecX row_norms(const MatX& a) {
  VecX r(a.rows());
  for (int i = 0; i < a.rows(); ++i) r(i) = a.row(i).norm();
  return r;
}

/// Squared Frobenius norms of the four unit blocks of J_inv: rows linear / angular times
/// columns translational / rotational, and the counts of each.
struct UnitBlocks {
  double pt = 0, pr = 0, rt = 0, rr = 0;  ///< linear-trans, linear-rot, angular-trans, ...
  int n_t = 0, n_r = 0, m_l = 0, m_a = 0;
};

UnitBlocks unit_blocks(const MatX& J, const MatX& T, const std::vector<ActuatorKind>& kinds) {
  UnitBlocks b;
  for (int j = 0; j < J.cols(); ++j) (rotational_column(T, j) ? b.n_r : b.n_t) += 1;
  for (int i = 0; i < J.rows(); ++i) {
    const bool angular = kinds[i] == ActuatorKind::angular;
    (angular ? b.m_a : b.m_l) += 1;
    for (int j = 0; j < J.cols(); ++j) {
      const double a2 = J(i, j) * J(i, j);
      if (rotational_column(T, j))
        (angular ? b.rr : b.pr) += a2;
      else
        (angular ? b.rt : b.pt) += a2;
    }
  }
  return b;
}

void check_shapes(const MatX& J, const MatX& T, const std::vector<ActuatorKind>& kinds) {
  if (T.rows() != 6 || T.cols() != J.cols() || static_cast<int>(kinds.size()) != J.rows())
    throw InputError("kinematic indices: inverse Jacobian " + std::to_string(J.rows()) + "x" +
                     std::to_string(J.cols()) + ", task basis " + std::to_string(T.rows()) + "x" +
                     std::to_string(T.cols()) + " and " + std::to_string(kinds.size()) +
                     " actuator kinds do not match");
}

/// The positive root u = L^2 of the column balance, or NaN.
double column_balance(const UnitBlocks& b) {
  const double a = b.n_r * b.rt, bb = b.n_r * b.pt - b.n_t * b.rr, c = -b.n_t * b.pr;
  if (a > 0.0) return (-bb + std::sqrt(bb * bb - 4.0 * a * c)) / (2.0 * a);
  return bb > 0.0 ? -c / bb : kNan;
}

}  // namespace

void KinematicIndexOptions::validate() const {
  if (!(singular_tolerance >= 0.0 && singular_tolerance < 1.0))
    throw InputError("singular_tolerance: must be in [0, 1) (got " +
                     std::to_string(singular_tolerance) + ")");
}

std::vector<ActuatorKind> actuator_kinds(const Family& family, const Model& model) {
  std::vector<ActuatorKind> kinds;
  for (const int j : family.actuated_joints(model)) {
    const Joint& jt = model.joints()[j];
    const auto names = joint_coordinate_names(model.joint_matrix(j));
    ActuatorKind kind =
        jt.type == JointType::prismatic ? ActuatorKind::linear : ActuatorKind::angular;
    for (std::size_t k = 0; k < names.size() && k < jt.actuation.size(); ++k)
      if (jt.actuation[k] != Actuation::passive) {
        kind = names[k].rfind("trans", 0) == 0 ? ActuatorKind::linear : ActuatorKind::angular;
        break;
      }
    kinds.push_back(kind);
  }
  return kinds;
}

double characteristic_length(const MatX& J, const MatX& T, const std::vector<ActuatorKind>& kinds) {
  check_shapes(J, T, kinds);
  const UnitBlocks b = unit_blocks(J, T, kinds);
  // One unit throughout: linear actuators on translations only or angular on rotations only
  // (J dimensionless), or a single block of length unit (m or 1/m): L cannot change kappa.
  const bool mixed_cols = b.n_t > 0 && b.n_r > 0, mixed_rows = b.m_l > 0 && b.m_a > 0;
  if (!mixed_cols && !mixed_rows) return kNan;
  double u = kNan;
  if (mixed_cols)
    u = column_balance(b);
  else if (b.n_r == 0)  // translations only, both actuator kinds: balance the rows
    u = b.rt > 0.0 ? b.pt * b.m_a / (b.rt * b.m_l) : kNan;
  else  // rotations only
    u = b.rr > 0.0 ? b.pr * b.m_a / (b.rr * b.m_l) : kNan;
  return std::isfinite(u) && u > 0.0 ? std::sqrt(u) : kNan;
}

double constraint_distance(const MatX& W, int dof, double length) {
  if (W.rows() != 6)
    throw InputError("constraint wrenches: " + std::to_string(W.rows()) + " rows (need 6)");
  const int r = 6 - dof;
  if (r <= 0) return 1.0;
  if (W.cols() < r) return 0.0;
  MatX H = W;
  H.bottomRows(3) /= std::isfinite(length) ? length : 1.0;
  for (int c = 0; c < H.cols(); ++c) {
    const double n = H.col(c).norm();
    H.col(c) = n > 0.0 ? (H.col(c) / n).eval() : VecX::Zero(6);
  }
  const VecX s = singular_values(H);
  return s(0) > 0.0 ? s(r - 1) / s(0) : 0.0;
}

MatX homogenised_jacobian(const MatX& J, const MatX& T, const std::vector<ActuatorKind>& kinds,
                          double length) {
  check_shapes(J, T, kinds);
  const double L = std::isfinite(length) ? length : 1.0;
  MatX H = J;
  for (int j = 0; j < H.cols(); ++j)
    if (rotational_column(T, j)) H.col(j) /= L;
  for (int i = 0; i < H.rows(); ++i)
    if (kinds[i] == ActuatorKind::angular) H.row(i) *= L;
  return H;
}

KinematicReference kinematic_reference(const Family& family, const Pose& pose,
                                       const std::vector<ActuatorKind>& kinds) {
  KinematicReference ref;
  ref.pose = pose;
  ref.kinds = kinds;
  ref.status = Status::failed;
  try {
    const IkResult ik = family.inverse_kinematics(pose);
    if (!ik.reachable) {
      ref.message = "reference pose unreachable: " + ik.reason;
      return ref;
    }
    const MatX J = family.inverse_jacobian(pose);
    const MatX T = family.task_basis();
    if (!J.allFinite()) {
      ref.message = "inverse Jacobian not finite at the reference pose";
      return ref;
    }
    ref.length = characteristic_length(J, T, kinds);
    ref.row_norms = row_norms(homogenised_jacobian(J, T, kinds, ref.length));
    if (ref.row_norms.size() == 0 || ref.row_norms.minCoeff() <= 0.0) {
      ref.message = "an actuator does not move at the reference pose (zero row of J_inv)";
      return ref;
    }
  } catch (const std::exception& e) {
    ref.message = e.what();
    return ref;
  }
  ref.status = Status::ok;
  return ref;
}

namespace {

/// Manipulability and the sensitivities, from the raw J_inv (full column rank assumed).
void forward_measures(const MatX& J, const MatX& T, KinematicMeasures& m) {
  Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const VecX s = svd.singularValues();
  const bool has_v = T.topRows<3>().squaredNorm() > 0.0;
  const bool has_w = T.bottomRows<3>().squaredNorm() > 0.0;
  if (s(s.size() - 1) <= 0.0) {  // type 2: the forward Jacobian is unbounded
    m.manipulability = kInf;
    m.displacement_sensitivity = has_v ? kInf : kNan;
    m.rotation_sensitivity = has_w ? kInf : kNan;
    return;
  }
  m.manipulability = 1.0;
  for (int i = 0; i < s.size(); ++i) m.manipulability /= s(i);
  // J = J_inv^+ = V S^-1 U^T: the twist per actuator rate is T J (6 x actuators).
  const MatX Jf = svd.matrixV() * s.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  const MatX twist = T * Jf;
  m.displacement_sensitivity = has_v ? norm2(twist.topRows(3)) : kNan;
  m.rotation_sensitivity = has_w ? norm2(twist.bottomRows(3)) : kNan;
}

/// kappa, 1/kappa and the dexterity from the singular values of J_h (descending).
void conditioning(const VecX& s, KinematicMeasures& m) {
  const double smax = s(0), smin = s(s.size() - 1);
  m.condition_number = smin > 0.0 ? smax / smin : kInf;
  m.inverse_condition = smax > 0.0 ? smin / smax : kNan;
  if (smin > 0.0) {
    const double n = static_cast<double>(s.size());
    m.dexterity = n / std::sqrt(s.squaredNorm() * s.cwiseInverse().squaredNorm());
  } else {
    m.dexterity = 0.0;
  }
}

}  // namespace

KinematicMeasures kinematic_measures(const MatX& J, const MatX& T, const KinematicReference& ref,
                                     const KinematicIndexOptions& options) {
  check_shapes(J, T, ref.kinds);
  if (J.rows() < J.cols())
    throw InputError("kinematic indices: fewer actuators (" + std::to_string(J.rows()) +
                     ") than task coordinates (" + std::to_string(J.cols()) + ")");
  KinematicMeasures m;
  if (!J.allFinite()) {  // an actuator rate unbounded: the inverse (type 1) singularity
    m.inverse_distance = 0.0;
    m.inverse_singular = true;
    return m;
  }
  const MatX H = homogenised_jacobian(J, T, ref.kinds, ref.length);
  conditioning(singular_values(H), m);
  forward_measures(J, T, m);

  const VecX r = row_norms(H);
  m.inverse_distance = kInf;
  for (int i = 0; i < r.size(); ++i)
    m.inverse_distance = std::min(m.inverse_distance, r(i) > 0.0 ? ref.row_norms(i) / r(i) : kInf);
  if (r.minCoeff() > 0.0) {
    const VecX s = singular_values(r.cwiseInverse().asDiagonal() * H);
    m.direct_distance = s(0) > 0.0 ? s(s.size() - 1) / s(0) : 0.0;
  } else {
    m.direct_distance = 0.0;  // an actuator that no task motion moves: rank deficient
  }
  m.direct_singular = m.direct_distance < options.singular_tolerance;
  m.inverse_singular = m.inverse_distance < options.singular_tolerance;
  return m;
}

KinematicIndices kinematic_indices(const Family& family, const Pose& pose,
                                   const KinematicReference& ref,
                                   const KinematicIndexOptions& options) {
  KinematicIndices out;
  out.pose = pose;
  out.actuator_names = family.actuated_joint_names();
  out.task = family.task_coordinates();
  out.homogenising_length = ref.length;
  out.status = Status::failed;
  try {
    const IkResult ik = family.inverse_kinematics(pose);
    out.actuators = ik.q;
    if (!ik.reachable) {
      out.message = "pose unreachable: " + (ik.reason.empty() ? "unreachable" : ik.reason);
      return out;
    }
    if (!ref.ok()) {
      out.message = "kinematic reference: " + ref.message;
      return out;
    }
    out.inverse_jacobian = family.inverse_jacobian(pose);
    const MatX T = family.task_basis();
    if (out.inverse_jacobian.rows() < out.inverse_jacobian.cols()) {
      out.status = Status::invalid_input;
      out.message = "fewer actuators than task coordinates: no kinematic indices";
      return out;
    }
    out.measures = kinematic_measures(out.inverse_jacobian, T, ref, options);
    if (const auto W = family.constraint_wrenches(pose)) {
      out.constraint_available = true;
      out.constraint_wrenches = *W;
      out.measures.constraint_distance = constraint_distance(*W, family.dof(), ref.length);
      out.measures.constraint_singular =
          out.measures.constraint_distance < options.singular_tolerance;
    }
    if (out.inverse_jacobian.allFinite())
      out.singular_values =
          singular_values(homogenised_jacobian(out.inverse_jacobian, T, ref.kinds, ref.length));
  } catch (const std::exception& e) {
    out.message = e.what();
    return out;
  }
  out.status = Status::ok;
  return out;
}

KinematicIndices pose_kinematics(const Family& family, const Pose& pose, const Model& model,
                                 const KinematicIndexOptions& options) {
  std::vector<ActuatorKind> kinds;
  try {
    kinds = actuator_kinds(family, model);
  } catch (const std::exception& e) {
    KinematicIndices out;
    out.pose = pose;
    out.status = Status::failed;
    out.message = e.what();
    return out;
  }
  Pose reference_pose = family.home_pose();
  if (!family.inverse_kinematics(reference_pose).reachable) reference_pose = pose;
  return kinematic_indices(family, pose, kinematic_reference(family, reference_pose, kinds),
                           options);
}

}  // namespace pkmfe
