/// The H4's guide points as design parameters (guide_mode): with the guides following the
/// design, Ch.20 eq 25's A_i at q = 0 of Falahian, Daniali & Varedi in Kucuk (ed.), Serial and
/// Parallel Robot Manipulators, InTech 2012 (CC BY 3.0): (-h-Qz, -d-Qz), (-h-Qz, d+Qz),
/// (h, d+Qz), (h+Qz, -d).
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/models/h4.hpp>

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCm = 0.01;

H4 following(double h, double d, double Qz) {
  H4 f;
  f.set_parameter("guide_mode", 1);
  f.set_parameter("h", h);
  f.set_parameter("d", d);
  f.set_parameter("Qz", Qz);
  f.set_parameter("rod_length_12", std::sqrt(3.0) * Qz);  // eq 25
  f.set_parameter("rod_length_34", std::sqrt(2.0) * Qz);
  return f;
}

// Sec 3.2.1 prints A_1..A_4 = (-48, -48), (-48, 48), (6, 48), (48, -6) cm for h = d = 6 cm,
// Qz = 42 cm, and eq 26's q = [13.021, -7.488, 9.679, 15.77] cm at x = [5, -5, -30 cm, pi/6].
TEST(H4Guides, FollowingTheChaptersDesignGivesThePrintedGuidesAndEq26) {
  const H4 f = following(6 * kCm, 6 * kCm, 42 * kCm);
  const double printed[4][2] = {{-48, -48}, {-48, 48}, {6, 48}, {48, -6}};
  const std::vector<Vec3> P = f.guide_points();
  ASSERT_EQ(P.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_LT((P[i] - kCm * Vec3(printed[i][0], printed[i][1], 0)).norm(), 1e-15) << i;
  const IkResult ik =
      f.inverse_kinematics(Pose::from_rotation_z(Vec3(5 * kCm, -5 * kCm, -30 * kCm), kPi / 6));
  ASSERT_TRUE(ik.reachable) << ik.reason;
  const double q[4] = {13.021, -7.488, 9.679, 15.77};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ik.q(i) / kCm, q[i], 5e-4) << i;
  EXPECT_NEAR(ik.q(3) / kCm, q[3], 5e-3);
}

// Eq 25's A_i: a change dQz of Qz moves A_1 by (-dQz, -dQz), A_2 by (-dQz, +dQz), A_3 by
// (0, +dQz) and A_4 by (+dQz, 0); h and d move them as their coefficients say. With eq 25's rods
// the home pose B = (0, 0, -Qz) has every q = 0 (|A_i - B_i| = M_i at q = 0) for any design,
// while fixed guides (the default) stay where they are.
TEST(H4Guides, ChangingTheDesignMovesTheGuidesAsEq25) {
  const H4 a = following(6 * kCm, 6 * kCm, 42 * kCm);
  const H4 b = following(6 * kCm, 6 * kCm, 35 * kCm);
  const double dQz = -7 * kCm;
  const Vec3 moved[4] = {{-dQz, -dQz, 0}, {-dQz, dQz, 0}, {0, dQz, 0}, {dQz, 0, 0}};
  for (int i = 0; i < 4; ++i)
    EXPECT_LT((b.guide_points()[i] - a.guide_points()[i] - moved[i]).norm(), 1e-15) << i;
  const H4 c = following(11 * kCm, 3 * kCm, 50 * kCm);
  const Vec3 expected[4] = {{-0.61, -0.53, 0}, {-0.61, 0.53, 0}, {0.11, 0.53, 0}, {0.61, -0.03, 0}};
  for (int i = 0; i < 4; ++i) EXPECT_LT((c.guide_points()[i] - expected[i]).norm(), 1e-15) << i;
  for (const H4* f : {&a, &b, &c}) {
    const IkResult home = f->inverse_kinematics(f->home_pose());
    ASSERT_TRUE(home.reachable) << home.reason;
    EXPECT_LT(home.q.norm(), 1e-14);
  }
  H4 fixed;
  const std::vector<Vec3> before = fixed.guide_points();
  fixed.set_parameter("Qz", 0.35);
  fixed.set_parameter("h", 0.11);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(fixed.guide_points()[i], before[i]) << i;
  EXPECT_EQ(before[0], Vec3(-0.48, -0.48, 0));
}

TEST(H4Guides, GuideModeIsZeroOrOne) {
  H4 f;
  EXPECT_EQ(f.parameter("guide_mode"), 0.0);
  EXPECT_ANY_THROW(f.set_parameter("guide_mode", 2));
  EXPECT_ANY_THROW(f.set_parameter("guide_mode", 0.5));
}

}  // namespace
}  // namespace pkmfe
