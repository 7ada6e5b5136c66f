/// Forward kinematics of the H4 (models/h4_forward.cpp) against Ch.20 of the source book
/// (M. Falahian, H.M. Daniali and S.M. Varedi, "Optimization of H4 Parallel Manipulator Using
/// Genetic Algorithm", in Kucuk (ed.), Serial and Parallel Robot Manipulators, InTech 2012,
/// CC BY 3.0), sec 3.2.1 eqs 25-27, and against the inverse kinematics.
///
/// The chapter's eq 27 roots are those of the polynomial of eq 26's PRINTED q (rounded to
/// 3-5 digits), not of the exact q of the pose x = (5, -5, -30 cm, pi/6): its T7 = 0.267957 is
/// the root of the printed q (0.2679575), while tan(pi/12) = 0.2679492 is 7.8e-6 away, and its
/// T12 = -0.61309 +- 0.56609i differs from the exact q's root by 1.8e-5. The test compares
/// with the printed q's roots, real and imaginary parts each within two units of the last
/// digit printed (the chapter mostly truncates: -0.6130957 is printed -0.61309, -2.8822773 is
/// printed -2.8822, and 0.0731738 is printed 0.073172).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/h4.hpp>
#include <random>
#include <unsupported/Eigen/Polynomials>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCm = 0.01;

Pose at(double x, double y, double z, double theta) {
  return Pose::from_rotation_z(Vec3(x, y, z), theta);
}

const Pose kChapterPose = at(5 * kCm, -5 * kCm, -30 * kCm, kPi / 6);

VecX printed_q() { return (VecX(4) << 13.021, -7.488, 9.679, 15.77).finished() * kCm; }

/// The roots of F (ascending coefficients, non-zero leading coefficient).
std::vector<std::complex<double>> roots_of(const VecX& F) {
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(F);
  const auto r = solver.roots();
  return std::vector<std::complex<double>>(r.data(), r.data() + r.size());
}

/// Distance of the nearest root to T.
double nearest(const std::vector<std::complex<double>>& roots, std::complex<double> T) {
  double best = INFINITY;
  for (const auto& r : roots) best = std::min(best, std::abs(r - T));
  return best;
}

/// Wider limits: the chapter's second solution and theta = pi become reachable.
H4 relaxed() {
  H4 f;
  f.set_parameter("stroke_min", -1.0);
  f.set_parameter("stroke_max", 1.0);
  f.set_parameter("ball_joint_max_angle", kPi / 2);
  f.set_parameter("rod_margin", 0.0);
  return f;
}

double pose_error(const Pose& a, const Pose& b) {
  return (a.position - b.position).norm() + (a.rotation - b.rotation).norm();
}

/// max_i | |B_i - A_i| - M_i | recomputed from the family's own chain geometry (m).
double sphere_residual(const H4& f, const VecX& q, const Pose& pose) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec3 A = f.guide_points()[i] + q(i) * Vec3::UnitZ();
    const double M = f.parameter(i < 2 ? "rod_length_12" : "rod_length_34");
    worst = std::max(worst, std::abs((f.solve_chain(i, pose).B - A).norm() - M));
  }
  return worst;
}

bool contains(const std::vector<H4::ForwardSolution>& all, const Pose& pose, double tol) {
  for (const auto& s : all)
    if (pose_error(s.pose, pose) < tol) return true;
  return false;
}

std::vector<Pose> random_poses(const H4& f, int n) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> xy(-0.1, 0.1), z(-0.5, -0.3), th(-0.6, 0.6);
  std::vector<Pose> out;
  while (static_cast<int>(out.size()) < n) {
    const Pose p = at(xy(gen), xy(gen), z(gen), th(gen));
    if (f.inverse_kinematics(p).reachable) out.push_back(p);
  }
  return out;
}

// Eq 27: the eight roots (degree eight, eq 24) of the printed q of eq 26.
TEST(H4Forward, ThePolynomialHasTheChaptersEightRoots) {
  H4 f;
  const VecX F = f.forward_polynomial(printed_q());
  ASSERT_EQ(F.size(), 9);
  EXPECT_GT(std::abs(F(8)), 1e-3);  // degree eight, theta = pi is no solution
  const std::vector<std::complex<double>> roots = roots_of(F);
  // Eq 27, with the unit of the last digit printed of the real and the imaginary part.
  const struct {
    double re, im, re_unit, im_unit;
  } eq27[] = {{-0.61309, 0.56609, 1e-5, 1e-5}, {-0.61309, -0.56609, 1e-5, 1e-5},
              {0.073172, 0.84245, 1e-6, 1e-5}, {0.073172, -0.84245, 1e-6, 1e-5},
              {0.028294, 0.88575, 1e-6, 1e-5}, {0.028294, -0.88575, 1e-6, 1e-5},
              {0.267957, 0.0, 1e-6, 1e-6},     {-2.8822, 0.0, 1e-4, 1e-4}};
  for (const auto& r : eq27) {
    int found = 0;
    for (const auto& T : roots)
      if (std::abs(T.real() - r.re) <= 2 * r.re_unit && std::abs(T.imag() - r.im) <= 2 * r.im_unit)
        ++found;
    EXPECT_EQ(found, 1) << r.re << " + " << r.im << "i";
  }
  // T7 is the printed q's root, not the exact pose's tan(pi / 12).
  const std::vector<std::complex<double>> exact =
      roots_of(f.forward_polynomial(f.inverse_kinematics(kChapterPose).q));
  EXPECT_LT(nearest(exact, std::tan(kPi / 12)), 1e-12);
  EXPECT_LT(nearest(roots, 0.267957), 1e-6);
  EXPECT_GT(nearest(exact, 0.267957), 5e-6);
}

// Eq 27's two real solutions: x = (5, -5, -30 cm, 0.524) and (3, -7.95, -14.58 cm, -2.47),
// the second one not reachable (the chapter: the parallelograms interfere; here chain 2's rods
// lie within rod_margin of the horizontal) but on the IK branch.
TEST(H4Forward, TheChaptersTwoRealSolutions) {
  H4 f;
  const VecX q = f.inverse_kinematics(kChapterPose).q;
  const std::vector<H4::ForwardSolution> all = f.forward_kinematics_all(q);
  ASSERT_EQ(all.size(), 2u);
  const Pose& second = all[0].pose;  // sorted by theta
  EXPECT_NEAR(second.position.x() / kCm, 3.0, 0.5);
  EXPECT_NEAR(second.position.y() / kCm, -7.95, 0.005);
  EXPECT_NEAR(second.position.z() / kCm, -14.58, 0.005);
  EXPECT_NEAR(second.rotation_z(), -2.47, 0.005);
  EXPECT_NEAR(std::tan(second.rotation_z() / 2), -2.8822, 1e-4);
  EXPECT_TRUE(all[0].on_branch);
  EXPECT_FALSE(all[0].reachable);
  EXPECT_NE(all[0].reason.find("chain2"), std::string::npos) << all[0].reason;
  EXPECT_LT(pose_error(all[1].pose, kChapterPose), 1e-12);
  EXPECT_NEAR(all[1].pose.rotation_z(), 0.524, 0.0005);
  EXPECT_TRUE(all[1].reachable) << all[1].reason;
  EXPECT_TRUE(all[1].reason.empty());
  const std::optional<Pose> pick = f.forward_kinematics(q, second);
  ASSERT_TRUE(pick.has_value());
  EXPECT_LT(pose_error(*pick, kChapterPose), 1e-12);  // the only reachable one
  // With wider limits both are reachable and the nearest one is picked.
  const H4 wide = relaxed();
  const std::optional<Pose> other = wide.forward_kinematics(q, second);
  ASSERT_TRUE(other.has_value());
  EXPECT_LT(pose_error(*other, second), 1e-12);
}

TEST(H4Forward, RoundTripsAndNearestPickAtRandomPoses) {
  H4 f;
  for (const Pose& pose : random_poses(f, 60)) {
    const VecX q = f.inverse_kinematics(pose).q;
    const std::vector<H4::ForwardSolution> all = f.forward_kinematics_all(q);
    EXPECT_TRUE(contains(all, pose, 1e-10));
    // The polynomial vanishes at the pose's T = tan(theta / 2), relative to its terms' size.
    const VecX F = f.forward_polynomial(q);
    const double T = std::tan(pose.rotation_z() / 2);
    double value = 0.0, size = 0.0;
    for (int k = 0; k < F.size(); ++k) {
      value += F(k) * std::pow(T, k);
      size += std::abs(F(k) * std::pow(T, k));
    }
    EXPECT_LT(std::abs(value), 1e-12 * size);
    for (const auto& s : all) {
      EXPECT_LT(s.residual, 1e-10);
      EXPECT_LT(sphere_residual(f, q, s.pose), 1e-10);
      EXPECT_EQ(s.reachable, s.on_branch && f.inverse_kinematics(s.pose).reachable);
    }
    const Pose start = f.displaced(pose, (VecX(4) << 0.005, -0.003, 0.004, 0.05).finished());
    const std::optional<Pose> back = f.forward_kinematics(q, start);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT(pose_error(*back, pose), 1e-10);
  }
}

/// Newton's method on the sphere residuals of sphere_residual's geometry (finite-difference
/// Jacobian in x, y, z, theta) from `start`; true when it converges to 1e-12 m.
bool newton_on_spheres(const H4& f, const VecX& q, Pose start, Pose& out) {
  auto residuals = [&](const Eigen::Vector4d& x) {
    const Pose pose = at(x(0), x(1), x(2), x(3));
    Eigen::Vector4d r;
    for (int i = 0; i < 4; ++i) {
      const Vec3 A = f.guide_points()[i] + q(i) * Vec3::UnitZ();
      r(i) = (f.solve_chain(i, pose).B - A).norm() -
             f.parameter(i < 2 ? "rod_length_12" : "rod_length_34");
    }
    return r;
  };
  Eigen::Vector4d x(start.position.x(), start.position.y(), start.position.z(), start.rotation_z());
  for (int it = 0; it < 60; ++it) {
    const Eigen::Vector4d r = residuals(x);
    if (r.cwiseAbs().maxCoeff() < 1e-12) {
      out = at(x(0), x(1), x(2), x(3));
      return true;
    }
    Eigen::Matrix4d J;
    for (int c = 0; c < 4; ++c) {
      Eigen::Vector4d e = Eigen::Vector4d::Zero();
      e(c) = 1e-7;
      J.col(c) = (residuals(x + e) - residuals(x - e)) / 2e-7;
    }
    const Eigen::Vector4d dx = J.fullPivLu().solve(-r);
    if (!dx.allFinite()) return false;
    x += dx.norm() > 0.1 ? Eigen::Vector4d(0.1 * dx / dx.norm()) : dx;  // damped
  }
  return false;
}

// Every real solution: Newton's method on the sphere equations (no polynomial) from 200 random
// starts converges only to solutions forward_kinematics_all reported, and finds both of them.
TEST(H4Forward, NewtonFromRandomStartsFindsNoOtherSolution) {
  H4 f;
  const VecX q = f.inverse_kinematics(kChapterPose).q;
  const std::vector<H4::ForwardSolution> all = f.forward_kinematics_all(q);
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> xy(-0.4, 0.4), z(-0.8, 0.8), th(-kPi, kPi);
  std::vector<bool> seen(all.size(), false);
  for (int k = 0; k < 200; ++k) {
    Pose out;
    if (!newton_on_spheres(f, q, at(xy(gen), xy(gen), z(gen), th(gen)), out)) continue;
    bool known = false;
    for (std::size_t j = 0; j < all.size(); ++j)
      if (pose_error(all[j].pose, out) < 1e-8) known = seen[j] = true;
    EXPECT_TRUE(known) << out.position.transpose() << " " << out.rotation_z();
  }
  for (std::size_t j = 0; j < all.size(); ++j) EXPECT_TRUE(seen[j]) << j;
}

// Assembly-mode continuity along a straight line of 50 poses, with both modes of the chapter's
// q reachable (wide limits): starting from either mode, each step's pick stays on that mode.
TEST(H4Forward, ThePickFollowsAPathInEitherMode) {
  const H4 f = relaxed();
  const Pose a = kChapterPose, b = at(-0.02, 0.03, -0.34, 0.35);
  std::vector<Pose> path;
  for (int k = 0; k < 50; ++k) {
    const double t = k / 49.0;
    path.push_back(at((1 - t) * a.position.x() + t * b.position.x(),
                      (1 - t) * a.position.y() + t * b.position.y(),
                      (1 - t) * a.position.z() + t * b.position.z(),
                      (1 - t) * a.rotation_z() + t * b.rotation_z()));
  }
  const VecX q0 = f.inverse_kinematics(a).q;
  Pose other = f.forward_kinematics_all(q0)[0].pose;  // eq 27's second solution
  Pose previous = a;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const IkResult ik = f.inverse_kinematics(path[k]);
    ASSERT_TRUE(ik.reachable) << ik.reason;
    const std::optional<Pose> next = f.forward_kinematics(ik.q, previous);
    ASSERT_TRUE(next.has_value());
    EXPECT_LT(pose_error(*next, path[k]), 1e-10) << "step " << k;
    previous = *next;
    const std::optional<Pose> next_other = f.forward_kinematics(ik.q, other);
    ASSERT_TRUE(next_other.has_value()) << "step " << k;
    EXPECT_GT(pose_error(*next_other, path[k]), 0.1) << "step " << k;  // not the path's mode
    EXPECT_LT((next_other->position - other.position).norm(), 0.02) << "step " << k;  // small
    EXPECT_LT(std::abs(next_other->rotation_z() - other.rotation_z()), 0.1) << "step " << k;
    other = *next_other;
  }
}

// All carriages at the same height (here the home pose, q = 0): the linear equations leave z
// free; both points of the null line are found, the home pose and its mirror above the base.
TEST(H4Forward, EqualCarriageHeightsGiveBothMirrorSolutions) {
  H4 f;
  const VecX q = VecX::Zero(4);
  const std::vector<H4::ForwardSolution> all = f.forward_kinematics_all(q);
  EXPECT_TRUE(contains(all, f.home_pose(), 1e-10));
  EXPECT_TRUE(contains(all, at(0, 0, 0.42, 0), 1e-10));
  for (const auto& s : all) {
    EXPECT_LT(sphere_residual(f, q, s.pose), 1e-10);
    EXPECT_EQ(s.on_branch, s.pose.position.z() < 0.0);
  }
  const std::optional<Pose> pick = f.forward_kinematics(q, at(0.003, 0, -0.4, 0.02));
  ASSERT_TRUE(pick.has_value());
  EXPECT_LT(pose_error(*pick, f.home_pose()), 1e-10);
}

// theta = pi is T = infinity: the polynomial's leading coefficient vanishes and the solution
// is found all the same.
TEST(H4Forward, ThetaPiIsFound) {
  const H4 f = relaxed();
  const Pose pose = at(0.01, -0.02, -0.40, kPi);
  const IkResult ik = f.inverse_kinematics(pose);
  ASSERT_TRUE(ik.reachable) << ik.reason;
  EXPECT_LT(std::abs(f.forward_polynomial(ik.q)(8)), 1e-12);
  const std::vector<H4::ForwardSolution> all = f.forward_kinematics_all(ik.q);
  EXPECT_TRUE(contains(all, pose, 1e-10));
  for (const auto& s : all) EXPECT_LT(sphere_residual(f, ik.q, s.pose), 1e-10);
  const std::optional<Pose> pick = f.forward_kinematics(ik.q, at(0.01, -0.02, -0.40, -3.1));
  ASSERT_TRUE(pick.has_value());
  EXPECT_LT(pose_error(*pick, pose), 1e-10);
}

TEST(H4Forward, RodsTooShortGiveNoSolutionAndBadQIsRefused) {
  H4 f;
  const VecX q = (VecX(4) << 1.0, -1.0, 1.0, -1.0).finished();  // A1, A2 2.2 m apart
  EXPECT_TRUE(f.forward_kinematics_all(q).empty());
  EXPECT_FALSE(f.forward_kinematics(q, f.home_pose()).has_value());
  EXPECT_THROW(f.forward_kinematics_all(VecX::Zero(3)), InputError);
  EXPECT_THROW(f.forward_polynomial((VecX(4) << 0, NAN, 0, 0).finished()), InputError);
}

}  // namespace
}  // namespace pkmfe
