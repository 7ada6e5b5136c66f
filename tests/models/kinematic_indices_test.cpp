// Kinematic indices (models/kinematic_indices.hpp) against closed forms: a planar 2R serial
// arm (Yoshikawa's manipulability l1 l2 |sin q2|, the isotropic arm of Salisbury & Craig cited
// in Ch.3 sec 5 of the source book), a planar 5-bar (its type 1 and type 2 singularities),
// the orthogonal two-leg mechanism of Ch.6 (isotropic), and the Stewart family scaled by
// 1/1000 (the homogenised kappa is unit-invariant).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/kinematic_indices.hpp>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Planar kinematics with task coordinates vx, vy (a translating point) and two angular
/// actuators; no FE model.
class PlanarTestFamily : public Family {
 public:
  int dof() const override { return 2; }
  std::vector<std::string> task_coordinates() const override { return {"vx", "vy"}; }
  MatX task_basis() const override {
    MatX T = MatX::Zero(6, 2);
    T(0, 0) = T(1, 1) = 1.0;
    return T;
  }
  std::vector<std::string> actuated_joint_names() const override { return {"a1", "a2"}; }
  Model build(const Pose&) const override { throw InputError("test family: no model"); }
};

/// 2R serial arm from the origin, links l1, l2, elbow angle q2 in (0, pi) (one branch). Its
/// "inverse Jacobian" is the inverse of the arm's Jacobian.
class Arm2R : public PlanarTestFamily {
 public:
  Arm2R(double l1, double l2) {
    add_parameter(FamilyParameter::make("l1", l1, "m", 0.0, 1e9, "first link"));
    add_parameter(FamilyParameter::make("l2", l2, "m", 0.0, 1e9, "second link"));
  }
  std::string name() const override { return "arm2r"; }
  std::string description() const override { return "test 2R arm"; }
  Pose home_pose() const override { return at(0.3, 0.5 * kPi); }
  /// The tip at joint angles (q1, q2).
  Pose at(double q1, double q2) const {
    const double l1 = p("l1"), l2 = p("l2");
    Pose x;
    x.position = Vec3(l1 * std::cos(q1) + l2 * std::cos(q1 + q2),
                      l1 * std::sin(q1) + l2 * std::sin(q1 + q2), 0.0);
    return x;
  }
  IkResult inverse_kinematics(const Pose& pose) const override {
    const double l1 = p("l1"), l2 = p("l2"), x = pose.position.x(), y = pose.position.y();
    const double c2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2 * l1 * l2);
    IkResult r;
    r.reachable = std::abs(c2) <= 1.0;
    if (!r.reachable) r.reason = "out of reach";
    const double q2 = std::acos(std::max(-1.0, std::min(1.0, c2)));
    r.q = VecX(2);
    r.q << std::atan2(y, x) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2)), q2;
    return r;
  }
  /// J (tip velocity per joint rate) at (q1, q2).
  Eigen::Matrix2d arm_jacobian(double q1, double q2) const {
    const double l1 = p("l1"), l2 = p("l2");
    Eigen::Matrix2d J;
    J << -l1 * std::sin(q1) - l2 * std::sin(q1 + q2), -l2 * std::sin(q1 + q2),
        l1 * std::cos(q1) + l2 * std::cos(q1 + q2), l2 * std::cos(q1 + q2);
    return J;
  }
  MatX inverse_jacobian(const Pose& pose) const override {
    const VecX q = inverse_kinematics(pose).q;
    return arm_jacobian(q(0), q(1)).inverse();
  }
};

/// Planar 5-bar: cranks of length l1 at A1 = (-d, 0) and A2 = (d, 0) (actuated angles from
/// +x), distal links of length l2 meeting at the tip P; elbows C1 on the + branch, C2 on the -
/// branch (both outwards).
class FiveBar : public PlanarTestFamily {
 public:
  FiveBar(double d = 1.0, double l1 = 1.0, double l2 = 0.8) {
    add_parameter(FamilyParameter::make("d", d, "m", 0.0, 1e9, "half base"));
    add_parameter(FamilyParameter::make("l1", l1, "m", 0.0, 1e9, "crank"));
    add_parameter(FamilyParameter::make("l2", l2, "m", 0.0, 1e9, "distal link"));
  }
  std::string name() const override { return "five_bar"; }
  std::string description() const override { return "test 5-bar"; }
  Pose home_pose() const override {
    Pose x;
    x.position = Vec3(0.0, 1.2 * p("d"), 0.0);
    return x;
  }
  Vec3 base(int i) const { return Vec3(i == 0 ? -p("d") : p("d"), 0.0, 0.0); }
  Vec3 elbow(int i, double q) const {
    return base(i) + p("l1") * Vec3(std::cos(q), std::sin(q), 0.0);
  }
  IkResult inverse_kinematics(const Pose& pose) const override {
    const double l1 = p("l1"), l2 = p("l2");
    IkResult r;
    r.reachable = true;
    r.q = VecX(2);
    for (int i = 0; i < 2; ++i) {
      const Vec3 a = pose.position - base(i);
      const double c = (a.squaredNorm() + l1 * l1 - l2 * l2) / (2 * l1 * a.norm());
      if (std::abs(c) > 1.0) {
        r.reachable = false;
        r.reason = "leg " + std::to_string(i + 1) + " out of reach";
      }
      const double s = i == 0 ? 1.0 : -1.0;
      r.q(i) = std::atan2(a.y(), a.x()) + s * std::acos(std::max(-1.0, std::min(1.0, c)));
    }
    return r;
  }
  /// Row i: (P - C_i)^T / (l1 (P - C_i) . e_perp(q_i)).
  MatX inverse_jacobian(const Pose& pose) const override {
    const VecX q = inverse_kinematics(pose).q;
    MatX J(2, 2);
    for (int i = 0; i < 2; ++i) {
      const Vec3 u = pose.position - elbow(i, q(i));
      const Vec3 e_perp(-std::sin(q(i)), std::cos(q(i)), 0.0);
      J.row(i) = u.head<2>().transpose() / (p("l1") * u.dot(e_perp));
    }
    return J;
  }
  /// |sin| of the angle between crank i and distal link i.
  double sin_phi(const Pose& pose, int i) const {
    const double qi = inverse_kinematics(pose).q(i);
    const Vec3 u = (pose.position - elbow(i, qi)).normalized();
    return std::abs(Vec3(std::cos(qi), std::sin(qi), 0.0).cross(u).z());
  }
  /// Angle between the two distal links.
  double cos_gamma(const Pose& pose) const {
    const VecX q = inverse_kinematics(pose).q;
    return (pose.position - elbow(0, q(0)))
        .normalized()
        .dot((pose.position - elbow(1, q(1))).normalized());
  }
};

Pose point(double x, double y) {
  Pose p;
  p.position = Vec3(x, y, 0.0);
  return p;
}

const std::vector<ActuatorKind> kTwoAngles{ActuatorKind::angular, ActuatorKind::angular};

TEST(KinematicIndices, Arm2RClosedForms) {
  const double l1 = 0.7, l2 = 0.4;
  const Arm2R arm(l1, l2);
  const KinematicReference ref = kinematic_reference(arm, arm.home_pose(), kTwoAngles);
  ASSERT_TRUE(ref.ok()) << ref.message;
  EXPECT_TRUE(std::isnan(ref.length));  // translations and angles only: one unit (1/m)
  for (const double q2 : {0.4, 1.1, 2.0, 2.9}) {
    const KinematicIndices k = kinematic_indices(arm, arm.at(0.25, q2), ref);
    ASSERT_TRUE(k.ok()) << k.message;
    const KinematicMeasures& m = k.measures;
    // Yoshikawa: |det J| = l1 l2 |sin q2| (Ch.3 eq 31).
    const double d = l1 * l2 * std::abs(std::sin(q2));
    EXPECT_NEAR(m.manipulability, d, 1e-12 * d);
    // ||J||_F^2 = t = l1^2 + 2 l2^2 + 2 l1 l2 cos q2; sigma^2 = (t +- sqrt(t^2 - 4 d^2)) / 2.
    const double t = l1 * l1 + 2 * l2 * l2 + 2 * l1 * l2 * std::cos(q2);
    const double r = std::sqrt(t * t - 4 * d * d);
    EXPECT_NEAR(m.condition_number, std::sqrt((t + r) / (t - r)), 1e-9 * m.condition_number);
    EXPECT_NEAR(m.inverse_condition, 1.0 / m.condition_number, 1e-14);
    EXPECT_NEAR(m.dexterity, 2 * d / t, 1e-12);  // n / sqrt(sum s^2 sum s^-2), n = 2
    EXPECT_NEAR(m.displacement_sensitivity, std::sqrt((t + r) / 2), 1e-12);
    EXPECT_TRUE(std::isnan(m.rotation_sensitivity));  // the task has no rotation
    EXPECT_FALSE(m.singular());
  }
}

TEST(KinematicIndices, IsotropicArmHasKappaOne) {
  // l1 = sqrt(2) l2 at q2 = 3 pi / 4: J J^T = l2^2 I (Salisbury & Craig 1982, Ch.3 sec 5).
  const Arm2R arm(std::sqrt(2.0), 1.0);
  const KinematicReference ref = kinematic_reference(arm, arm.home_pose(), kTwoAngles);
  const KinematicIndices k = kinematic_indices(arm, arm.at(-0.6, 0.75 * kPi), ref);
  ASSERT_TRUE(k.ok()) << k.message;
  EXPECT_NEAR(k.measures.condition_number, 1.0, 1e-12);
  EXPECT_NEAR(k.measures.dexterity, 1.0, 1e-12);
  EXPECT_NEAR(k.measures.direct_distance, 1.0, 1e-12);
  // Away from it, kappa > 1.
  EXPECT_GT(kinematic_indices(arm, arm.at(-0.6, 0.5 * kPi), ref).measures.condition_number, 1.1);
}

TEST(KinematicIndices, StretchedArmIsAnInverseSingularity) {
  // At q2 -> 0 the arm's J loses rank: J_inv is unbounded (type 1 in this convention).
  const Arm2R arm(0.7, 0.4);
  const KinematicReference ref = kinematic_reference(arm, arm.home_pose(), kTwoAngles);
  const KinematicIndices k = kinematic_indices(arm, arm.at(0.2, 1e-4), ref);
  ASSERT_TRUE(k.ok()) << k.message;
  EXPECT_LT(k.measures.inverse_distance, 1e-3);
  EXPECT_TRUE(k.measures.inverse_singular);
  EXPECT_NEAR(k.measures.manipulability, 0.7 * 0.4 * std::sin(1e-4), 1e-9);
  EXPECT_GT(k.measures.condition_number, 1e3);
}

TEST(KinematicIndices, OrthogonalLegsOfCh6AreIsotropic) {
  // Two prismatic legs orthogonal at the centre of the workspace (Ch.6 sec 4, "the two legs
  // are orthogonal ... the isotropic configuration"): rows of J_inv = the legs' unit vectors.
  KinematicReference ref;
  ref.status = Status::ok;
  ref.kinds = {ActuatorKind::linear, ActuatorKind::linear};
  ref.row_norms = VecX::Ones(2);
  MatX T = MatX::Zero(6, 2);
  T(0, 0) = T(2, 1) = 1.0;  // x-z plane
  MatX J(2, 2);
  const double a = 0.3;
  J << std::cos(a), std::sin(a), -std::sin(a), std::cos(a);
  KinematicMeasures m = kinematic_measures(J, T, ref);
  EXPECT_NEAR(m.condition_number, 1.0, 1e-14);
  EXPECT_NEAR(m.dexterity, 1.0, 1e-14);
  EXPECT_NEAR(m.manipulability, 1.0, 1e-14);
  EXPECT_NEAR(m.direct_distance, 1.0, 1e-14);
  EXPECT_NEAR(m.inverse_distance, 1.0, 1e-14);
  // Legs at angle g apart: kappa = cot(g / 2) for unit rows (sigma^2 = 1 +- cos g).
  const double g = 0.5;
  J << 1.0, 0.0, std::cos(g), std::sin(g);
  m = kinematic_measures(J, T, ref);
  EXPECT_NEAR(m.condition_number, 1.0 / std::tan(g / 2), 1e-12);
  EXPECT_NEAR(m.direct_distance, std::tan(g / 2), 1e-12);
  EXPECT_NEAR(m.manipulability, 1.0 / std::sin(g), 1e-12);
}

TEST(KinematicIndices, FiveBarJacobianMatchesFiniteDifferences) {
  const FiveBar fb;
  for (const Pose& x : {fb.home_pose(), point(0.3, 1.1), point(-0.4, 0.9)})
    EXPECT_LT(testing::rel_diff(fb.inverse_jacobian(x), fb.inverse_jacobian_fd(x)), 1e-7);
}

TEST(KinematicIndices, FiveBarDistancesHaveTheirClosedForms) {
  const FiveBar fb;
  const KinematicReference ref = kinematic_reference(fb, fb.home_pose(), kTwoAngles);
  ASSERT_TRUE(ref.ok()) << ref.message;
  const Pose x = point(0.3, 1.1);
  const KinematicIndices k = kinematic_indices(fb, x, ref);
  ASSERT_TRUE(k.ok()) << k.message;
  // |row i| = 1 / (l1 |sin phi_i|): the type 1 distance is min_i sin phi_i / sin phi_i(home).
  const double d1 = std::min(fb.sin_phi(x, 0) / fb.sin_phi(fb.home_pose(), 0),
                             fb.sin_phi(x, 1) / fb.sin_phi(fb.home_pose(), 1));
  EXPECT_NEAR(k.measures.inverse_distance, d1, 1e-12);
  // Unit rows at angle gamma: sigma^2 = 1 +- |cos gamma|.
  const double c = std::abs(fb.cos_gamma(x));
  EXPECT_NEAR(k.measures.direct_distance, std::sqrt((1 - c) / (1 + c)), 1e-12);
}

TEST(KinematicIndices, FiveBarSingularitiesAreFoundAndTold) {
  const FiveBar fb;
  const KinematicReference ref = kinematic_reference(fb, fb.home_pose(), kTwoAngles);
  // Type 1: leg 1 stretched (|P - A1| = l1 + l2), leg 2 regular.
  const double r = 1.8 - 1e-7, a = kPi / 4;
  const KinematicIndices t1 =
      kinematic_indices(fb, point(-1.0 + r * std::cos(a), r * std::sin(a)), ref);
  ASSERT_TRUE(t1.ok()) << t1.message;
  EXPECT_TRUE(t1.measures.inverse_singular);
  EXPECT_LT(t1.measures.inverse_distance, 1e-2);
  EXPECT_FALSE(t1.measures.direct_singular) << t1.measures.direct_distance;
  // Type 2: the distal links collinear, P = (0, l1 sin q) with cos q = (d - l2) / l1.
  const double q = std::acos(0.2);
  const KinematicIndices t2 = kinematic_indices(fb, point(0.0, std::sin(q) + 1e-9), ref);
  ASSERT_TRUE(t2.ok()) << t2.message;
  EXPECT_TRUE(t2.measures.direct_singular);
  EXPECT_LT(t2.measures.direct_distance, 1e-6);
  EXPECT_FALSE(t2.measures.inverse_singular) << t2.measures.inverse_distance;
  EXPECT_GT(t2.measures.condition_number, 1e5);
  // Unreachable: reported, not thrown.
  const KinematicIndices out = kinematic_indices(fb, point(0.0, 5.0), ref);
  EXPECT_EQ(out.status, Status::failed);
  EXPECT_NE(out.message.find("unreachable"), std::string::npos);
}

TEST(KinematicIndices, CharacteristicLengthBalancesTheColumns) {
  // Linear actuators, one translation (column norm^2 1) and one rotation (4 m^2): L = 2 m.
  MatX T = MatX::Zero(6, 2);
  T(0, 0) = T(5, 1) = 1.0;
  MatX J(2, 2);
  J << 0.6, 1.2, 0.8, -1.6;  // rows: |t col|^2 = 1, |r col|^2 = 4
  EXPECT_NEAR(characteristic_length(J, T, {ActuatorKind::linear, ActuatorKind::linear}), 2.0,
              1e-14);
  // Angular actuators: rows are 1/m and dimensionless: u rt = rr -> L = |r col| / |t col|.
  EXPECT_NEAR(characteristic_length(J, T, kTwoAngles), 2.0, 1e-14);
  // Mixed: a quadratic; the homogenised columns come out equal.
  const std::vector<ActuatorKind> mixed{ActuatorKind::linear, ActuatorKind::angular};
  const double L = characteristic_length(J, T, mixed);
  const MatX H = homogenised_jacobian(J, T, mixed, L);
  EXPECT_NEAR(H.col(0).squaredNorm(), H.col(1).squaredNorm(), 1e-12);
}

/// A Stewart family with every length (unit "m") scaled by `factor` (in passes: a parameter
/// refused for its consistency with one not yet scaled is set in the next pass).
std::unique_ptr<Family> scaled_stewart(double factor) {
  auto f = make_family("stewart_6ups");
  std::vector<FamilyParameter> todo;
  for (const FamilyParameter& p : f->parameters())
    if (p.unit == "m") todo.push_back(p);
  for (int pass = 0; pass < 4 && !todo.empty(); ++pass) {
    std::vector<FamilyParameter> refused;
    for (const FamilyParameter& p : todo) try {
        f->set_parameter(p.name, p.value * factor);
      } catch (const InputError&) {
        refused.push_back(p);
      }
    todo = refused;
  }
  EXPECT_TRUE(todo.empty()) << todo.front().name;
  return f;
}

const std::vector<ActuatorKind> kSixLinear(6, ActuatorKind::linear);

/// kappa of the raw J_inv.
double raw_kappa(const MatX& J) {
  const VecX s = Eigen::JacobiSVD<MatX>(J).singularValues();
  return s(0) / s(s.size() - 1);
}

TEST(KinematicIndices, StewartKappaIsInvariantToTheLengthUnit) {
  // The whole family scaled by 10 (its parameter bounds allow no more): same kappa.
  const auto metres = make_family("stewart_6ups");
  const auto big = scaled_stewart(10.0);
  const KinematicReference r1 = kinematic_reference(*metres, metres->home_pose(), kSixLinear);
  const KinematicReference r2 = kinematic_reference(*big, big->home_pose(), kSixLinear);
  ASSERT_TRUE(r1.ok()) << r1.message;
  ASSERT_TRUE(r2.ok()) << r2.message;
  EXPECT_NEAR(r2.length, 10.0 * r1.length, 1e-12 * r2.length);
  const Pose x =
      Pose::from_rpy(metres->home_pose().position + Vec3(0.01, -0.005, 0.004), 0.05, -0.03, 0.1);
  Pose xs = x;
  xs.position *= 10.0;
  const KinematicIndices k1 = kinematic_indices(*metres, x, r1);
  const KinematicIndices k2 = kinematic_indices(*big, xs, r2);
  ASSERT_TRUE(k1.ok()) << k1.message;
  ASSERT_TRUE(k2.ok()) << k2.message;
  const KinematicMeasures &a = k1.measures, &b = k2.measures;
  EXPECT_GT(a.condition_number, 1.0);
  EXPECT_NEAR(b.condition_number, a.condition_number, 1e-9 * a.condition_number);
  EXPECT_NEAR(b.dexterity, a.dexterity, 1e-9);
  EXPECT_NEAR(b.direct_distance, a.direct_distance, 1e-9);
  EXPECT_NEAR(b.inverse_distance, a.inverse_distance, 1e-9);
  // The raw kappa is not invariant: the homogenisation matters.
  EXPECT_GT(std::abs(raw_kappa(k2.inverse_jacobian) / raw_kappa(k1.inverse_jacobian) - 1), 0.1);
  // Displacement sensitivity is m/m: invariant; rotation sensitivity is rad/m: / 10.
  EXPECT_NEAR(b.displacement_sensitivity, a.displacement_sensitivity, 1e-9);
  EXPECT_NEAR(b.rotation_sensitivity, 0.1 * a.rotation_sensitivity, 1e-9 * a.rotation_sensitivity);
}

TEST(KinematicIndices, ThousandfoldLengthsLeaveTheHomogenisedKappa) {
  // Lengths x 1000 (m -> mm): the rotational columns of J_inv (m per rad) grow 1000 times, the
  // translational ones (m/m) stay; L grows 1000 times and J_h, kappa and the distances stay.
  const auto f = make_family("stewart_6ups");
  const Pose home = f->home_pose();
  const Pose x = Pose::from_rpy(home.position + Vec3(-0.012, 0.008, -0.01), -0.04, 0.06, -0.2);
  const MatX T = f->task_basis();
  const VecX scale = (VecX(6) << 1, 1, 1, 1e3, 1e3, 1e3).finished();
  const MatX J0 = f->inverse_jacobian(home), J = f->inverse_jacobian(x);
  const MatX J0s = J0 * scale.asDiagonal(), Js = J * scale.asDiagonal();
  KinematicReference r, rs;
  r.status = rs.status = Status::ok;
  r.kinds = rs.kinds = kSixLinear;
  r.length = characteristic_length(J0, T, kSixLinear);
  rs.length = characteristic_length(J0s, T, kSixLinear);
  EXPECT_NEAR(rs.length, 1e3 * r.length, 1e-9 * rs.length);
  r.row_norms = homogenised_jacobian(J0, T, kSixLinear, r.length).rowwise().norm();
  rs.row_norms = homogenised_jacobian(J0s, T, kSixLinear, rs.length).rowwise().norm();
  const KinematicMeasures a = kinematic_measures(J, T, r), b = kinematic_measures(Js, T, rs);
  EXPECT_GT(a.condition_number, 1.0);
  EXPECT_NEAR(b.condition_number, a.condition_number, 1e-9 * a.condition_number);
  EXPECT_NEAR(b.dexterity, a.dexterity, 1e-12);
  EXPECT_NEAR(b.direct_distance, a.direct_distance, 1e-12);
  EXPECT_NEAR(b.inverse_distance, a.inverse_distance, 1e-12);
  EXPECT_GT(raw_kappa(Js) / raw_kappa(J), 2.0);  // unhomogenised: meaningless
}

TEST(KinematicIndices, StewartSensitivitiesMatchFiniteMotions) {
  // tau_p = max |v| over unit |qdot|: the largest singular value of the translational rows
  // of J = J_inv^-1 (Ch.3 eq 39), checked against the forward Jacobian of the family.
  auto f = make_family("stewart_6ups");
  const Pose x = f->home_pose();
  const KinematicReference ref = kinematic_reference(*f, x, kSixLinear);
  const KinematicIndices k = kinematic_indices(*f, x, ref);
  ASSERT_TRUE(k.ok()) << k.message;
  const MatX J = f->jacobian(x);
  const VecX sp = Eigen::JacobiSVD<MatX>(J.topRows(3)).singularValues();
  const VecX sr = Eigen::JacobiSVD<MatX>(J.bottomRows(3)).singularValues();
  EXPECT_NEAR(k.measures.displacement_sensitivity, sp(0), 1e-12 * sp(0));
  EXPECT_NEAR(k.measures.rotation_sensitivity, sr(0), 1e-12 * sr(0));
  EXPECT_NEAR(k.measures.manipulability, std::abs(J.determinant()),
              1e-10 * std::abs(J.determinant()));
  EXPECT_NEAR(k.measures.inverse_distance, 1.0, 1e-14);  // the reference pose itself
}

TEST(KinematicIndices, OptionsAreValidated) {
  KinematicIndexOptions o;
  o.singular_tolerance = 1.0;
  EXPECT_THROW(o.validate(), InputError);
  o.singular_tolerance = 0.05;
  EXPECT_NO_THROW(o.validate());
}

}  // namespace
}  // namespace pkmfe
