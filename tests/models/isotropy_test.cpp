/// The isotropic pose of the symmetric planar 3-RRR (docs/indices.md, "Isotropy of the
/// symmetric 3-RRR"): kappa = 1 at every three-fold symmetric configuration for the length
/// L = sqrt(2) d (d the distance from P to the distal links' lines), which the column balance
/// of characteristic_length() finds by itself; and the indices' invariance to the length unit.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/models/rrr3_planar.hpp>

namespace pkmfe {
namespace {

/// The symmetric 3-RRR: base an equilateral triangle of side 2 s (O1 at the origin, centroid
/// (s, s / sqrt 3)), platform side s, both links s, home at the base's centroid with the
/// platform turned by phi (rad): M_i - P and O_i - P point the same way at phi = 0.
Rrr3Planar symmetric(double s, double phi) {
  Rrr3Planar f;
  const double r3 = std::sqrt(3.0);
  const std::pair<const char*, double> values[] = {
      {"base_x1", 0.0},     {"base_y1", 0.0},    {"base_x2", 2 * s},     {"base_y2", 0.0},
      {"base_x3", s},       {"base_y3", r3 * s}, {"proximal_length", s}, {"distal_length", s},
      {"platform_side", s}, {"home_x", s},       {"home_y", s / r3},     {"home_rotation", phi}};
  for (const auto& [name, v] : values) f.set_parameter(name, v);
  return f;
}

const std::vector<ActuatorKind> kAngular(3, ActuatorKind::angular);

double kappa_at(const Family& f, const Pose& pose, double length) {
  const MatX H = homogenised_jacobian(f.inverse_jacobian(pose), f.task_basis(), kAngular, length);
  const VecX sv = Eigen::JacobiSVD<MatX>(H).singularValues();
  return sv(0) / sv(sv.size() - 1);
}

// At phi = 0 the elbow of leg i is sqrt(1 - d^2 / 4) s off the line O_i M_i (d = |M_i - O_i| =
// s / sqrt 3, links s) and P lies on that line s / sqrt 3 beyond M_i, so its distance to the
// distal link's line is (s / sqrt 3) sqrt(11 / 12): L = sqrt(2) of that = s sqrt(22) / 6. The
// three legs are rotated copies: J_h^T J_h = c^2 diag(3/2 L^2 |w|^2, 3/2 L^2 |w|^2, 3 m^2) with
// m = z . ((M - P) x w) (the cross terms sum three vectors 120 deg apart), isotropic for
// L = sqrt(2) |m| / |w|, which is also the column balance.
TEST(Isotropy, SymmetricRrr3HasKappaOneAtTheCentre) {
  const Rrr3Planar f = symmetric(1.0, 0.0);
  const Pose home = f.home_pose();
  ASSERT_TRUE(f.inverse_kinematics(home).reachable) << f.inverse_kinematics(home).reason;
  const KinematicReference ref = kinematic_reference(f, home, kAngular);
  ASSERT_TRUE(ref.ok()) << ref.message;
  EXPECT_NEAR(ref.length, std::sqrt(22.0) / 6.0, 1e-12);
  const KinematicIndices k = kinematic_indices(f, home, ref);
  ASSERT_TRUE(k.ok()) << k.message;
  EXPECT_NEAR(k.measures.condition_number, 1.0, 1e-12);
  EXPECT_NEAR(k.measures.dexterity, 1.0, 1e-12);
  // A wrong length breaks the isotropy: kappa = ratio of the two singular values.
  EXPECT_NEAR(kappa_at(f, home, 2.0 * ref.length), 2.0, 1e-12);
  // Off the centre the symmetry is lost: kappa > 1.
  EXPECT_GT(kappa_at(f, f.displaced(home, Vec3(0.05, 0.02, 0.0)), ref.length), 1.01);
}

// Any three-fold symmetric pose (P at the centre, any platform turn phi) is isotropic for its
// own L = sqrt(2) d, d from the legs' solved points.
TEST(Isotropy, EveryTurnAtTheCentreIsIsotropicForItsOwnLength) {
  for (double phi : {-0.3, 0.2, 0.45}) {
    const Rrr3Planar f = symmetric(1.0, phi);
    const Pose pose = f.home_pose();
    ASSERT_TRUE(f.inverse_kinematics(pose).reachable) << phi;
    const Rrr3Planar::LegState s = f.solve_leg(0, pose);
    const Vec3 w = s.M - s.E;
    const double L = std::sqrt(2.0) * std::abs((s.M - pose.position).cross(w).z()) / w.norm();
    EXPECT_NEAR(characteristic_length(f.inverse_jacobian(pose), f.task_basis(), kAngular), L,
                1e-12);
    EXPECT_NEAR(kappa_at(f, pose, L), 1.0, 1e-12) << phi;
  }
}

// The whole family scaled by 1000 (links 0.01 m -> 10 m) with its characteristic length:
// the same kappa, dexterity and distances at a non-isotropic pose, L 1000 times larger.
TEST(Isotropy, Rrr3IndicesAreInvariantToTheLengthUnit) {
  const Rrr3Planar small = symmetric(0.01, 0.1), big = symmetric(10.0, 0.1);
  const KinematicReference rs = kinematic_reference(small, small.home_pose(), kAngular);
  const KinematicReference rb = kinematic_reference(big, big.home_pose(), kAngular);
  ASSERT_TRUE(rs.ok() && rb.ok()) << rs.message << rb.message;
  EXPECT_NEAR(rb.length, 1000.0 * rs.length, 1e-12 * rb.length);
  Pose ps = small.displaced(small.home_pose(), Vec3(0.0006, -0.0004, 0.15));
  Pose pb = ps;
  pb.position *= 1000.0;
  const KinematicIndices a = kinematic_indices(small, ps, rs), b = kinematic_indices(big, pb, rb);
  ASSERT_TRUE(a.ok() && b.ok()) << a.message << b.message;
  EXPECT_GT(a.measures.condition_number, 1.01);
  EXPECT_NEAR(b.measures.condition_number, a.measures.condition_number,
              1e-12 * a.measures.condition_number);
  EXPECT_NEAR(b.measures.dexterity, a.measures.dexterity, 1e-12);
  EXPECT_NEAR(b.measures.direct_distance, a.measures.direct_distance, 1e-12);
  EXPECT_NEAR(b.measures.inverse_distance, a.measures.inverse_distance, 1e-12);
}

}  // namespace
}  // namespace pkmfe
