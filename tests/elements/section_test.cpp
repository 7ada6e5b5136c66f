/// Tests of the cross-section helpers (elements/section.hpp) against closed forms, published
/// values and an independent finite-difference solution of Saint-Venant torsion.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/elements/types.hpp>
#include <vector>

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Section, CircleClosedForms) {
  const double d = 0.03, r = d / 2;
  const Section s = Section::circle(d);
  EXPECT_NEAR(s.A, kPi * r * r, 1e-15);
  // Radius of gyration of a disc about a diameter is r/2; perpendicular-axis theorem: J = Ip.
  EXPECT_NEAR(s.Iy, s.A * r * r / 4, 1e-12 * s.Iy);
  EXPECT_NEAR(s.Iz, s.Iy, 1e-15 * s.Iy);
  EXPECT_NEAR(s.J, s.Iy + s.Iz, 1e-12 * s.J);
  // Cowper (1966), Table 1, solid circle at nu = 0.3: k = 6(1.3)/(8.8) = 0.886.
  EXPECT_NEAR(s.Asy / s.A, 0.886, 1e-3);
  EXPECT_EQ(s.Asy, s.Asz);
  EXPECT_NO_THROW(s.validate("circle"));
}

TEST(Section, TubeIsTheDifferenceOfTwoCirclesAndASolidCircleAtFullWall) {
  const double d = 0.05, t = 0.004, di = d - 2 * t;
  const Section s = Section::tube(d, t), o = Section::circle(d), i = Section::circle(di);
  EXPECT_NEAR(s.A, o.A - i.A, 1e-12 * s.A);
  EXPECT_NEAR(s.Iy, o.Iy - i.Iy, 1e-12 * s.Iy);
  EXPECT_NEAR(s.Iz, o.Iz - i.Iz, 1e-12 * s.Iz);
  EXPECT_NEAR(s.J, o.J - i.J, 1e-12 * s.J);
  // t = d/2: the solid circle, shear coefficient included (Cowper's m = 0).
  const Section full = Section::tube(d, d / 2);
  EXPECT_NEAR(full.A, o.A, 1e-14 * o.A);
  EXPECT_NEAR(full.Iy, o.Iy, 1e-14 * o.Iy);
  EXPECT_NEAR(full.J, o.J, 1e-14 * o.J);
  EXPECT_NEAR(full.Asy, o.Asy, 1e-14 * o.Asy);
  EXPECT_NEAR(full.Asz, o.Asz, 1e-14 * o.Asz);
}

TEST(Section, ThinTubeApproachesTheThinWallFormulas) {
  // Bredt: J = 4 A_m^2 t / s = 2 pi r_m^3 t; exactly J = 2 pi r_m^3 t (1 + t^2 / (4 r_m^2)).
  // Cowper (1966), Table 1, thin-walled round tube: k = 2 (1 + nu) / (4 + 3 nu) = 0.530 at 0.3.
  const double d = 0.1;
  for (double t : {1e-3, 1e-4}) {
    const Section s = Section::tube(d, t);
    const double rm = (d - t) / 2;
    EXPECT_NEAR(s.J, 2 * kPi * rm * rm * rm * t * (1 + t * t / (4 * rm * rm)), 1e-12 * s.J);
    EXPECT_NEAR(s.J / (2 * kPi * rm * rm * rm * t), 1.0, t * t / (rm * rm));
    // Cowper's hollow-circle k(m) is invariant under m -> 1/m, so it is stationary at m = 1 and
    // the thin-wall value is approached quadratically in t/d.
    EXPECT_NEAR(s.Asy / s.A, 2 * 1.3 / (4 + 3 * 0.3), 2 * (t / d) * (t / d));
  }
}

TEST(Section, RectangleSecondMomentsByQuadrature) {
  // Iy = int z^2 dA, Iz = int y^2 dA with 2-point Gauss in each direction (exact for z^2).
  const double b = 0.03, h = 0.07;
  const Section s = Section::rectangle(b, h);
  const double g = 1.0 / std::sqrt(3.0);
  double A = 0, Iy = 0, Iz = 0;
  for (double gy : {-g, g})
    for (double gz : {-g, g}) {
      const double y = 0.5 * b * gy, z = 0.5 * h * gz, w = 0.25 * b * h;
      A += w;
      Iy += w * z * z;
      Iz += w * y * y;
    }
  EXPECT_NEAR(s.A, A, 1e-14 * A);
  EXPECT_NEAR(s.Iy, Iy, 1e-14 * Iy);
  EXPECT_NEAR(s.Iz, Iz, 1e-14 * Iz);
  // Swapping b and h swaps the bending axes and keeps J.
  const Section t = Section::rectangle(h, b);
  EXPECT_NEAR(t.Iy, s.Iz, 1e-15 * s.Iz);
  EXPECT_NEAR(t.Iz, s.Iy, 1e-15 * s.Iy);
  EXPECT_NEAR(t.J, s.J, 1e-14 * s.J);
  // Cowper (1966), Table 1, rectangle at nu = 0.3: k = 10(1.3)/(15.3) = 0.850.
  EXPECT_NEAR(s.Asy / s.A, 0.850, 1e-3);
  EXPECT_EQ(s.Asy, s.Asz);
}

TEST(Section, SquareTorsionConstantMatchesThePublishedValue) {
  // J = 0.1406 a^4 for a square of side a (Timoshenko & Goodier, Theory of Elasticity, 1970,
  // sec 109 table: k1 = 0.141; Roark's Formulas, Table 10.7 case 4: 2.25 (a/2)^4).
  for (double a : {0.01, 1.0, 3.0}) {
    const Section s = Section::rectangle(a, a);
    EXPECT_NEAR(s.J / (a * a * a * a), 0.1406, 1e-3 * 0.1406);
    EXPECT_LT(s.J, s.Iy + s.Iz);  // less than the polar moment for a non-circular section
  }
}

TEST(Section, NarrowRectangleTendsToTheThinStripFormula) {
  // J ~ (b h^3 / 3)(1 - 0.630 h / b) for b >> h (Roark, Table 10.7 case 4, and
  // Timoshenko & Goodier sec 109), and J / (b h^3 / 3) -> 1.
  double previous = 0.0;
  for (double ratio : {10.0, 30.0, 100.0, 1000.0}) {
    const double h = 0.002, b = ratio * h;
    const Section s = Section::rectangle(b, h);
    const double strip = b * h * h * h / 3;
    EXPECT_NEAR(s.J / (strip * (1 - 0.630 / ratio)), 1.0, 1e-3) << ratio;
    EXPECT_GT(s.J / strip, previous);
    previous = s.J / strip;
  }
  EXPECT_NEAR(previous, 1.0, 1e-3);
}

/// Torsion constant of a b x h rectangle from the Prandtl stress function: laplacian(phi) = -2
/// in the section, phi = 0 on the boundary, J = 2 int phi dA (Timoshenko & Goodier, sec 104).
/// Five-point finite differences on an n x m interior grid, trapezoidal integration (exact
/// for the boundary zeros); second-order accurate.
double prandtl_torsion_constant(double b, double h, int n) {
  const int m = static_cast<int>(std::lround(n * h / b));
  const double dx = b / (n + 1), dy = h / (m + 1);
  const int N = n * m;
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(5 * N);
  auto id = [n](int i, int j) { return j * n + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int k = id(i, j);
      trip.emplace_back(k, k, 2 / (dx * dx) + 2 / (dy * dy));
      if (i > 0) trip.emplace_back(k, id(i - 1, j), -1 / (dx * dx));
      if (i < n - 1) trip.emplace_back(k, id(i + 1, j), -1 / (dx * dx));
      if (j > 0) trip.emplace_back(k, id(i, j - 1), -1 / (dy * dy));
      if (j < m - 1) trip.emplace_back(k, id(i, j + 1), -1 / (dy * dy));
    }
  SparseMat A(N, N);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<SparseMat> ldlt(A);
  const VecX phi = ldlt.solve(VecX::Constant(N, 2.0));
  return 2 * phi.sum() * dx * dy;
}

TEST(Section, RectangleTorsionConstantAgreesWithAFiniteDifferenceSolution) {
  // Independent check of the series: Richardson extrapolation of two FD grids (O(h^2) error).
  for (double aspect : {1.0, 2.0, 4.0}) {
    const double b = 0.04, h = aspect * b;
    const double J1 = prandtl_torsion_constant(b, h, 40);
    const double J2 = prandtl_torsion_constant(b, h, 81);  // grid spacing b/82 = half of b/41
    const double J = (4 * J2 - J1) / 3;
    EXPECT_NEAR(Section::rectangle(b, h).J / J, 1.0, 2e-5) << aspect;
  }
}

TEST(Section, ValidateRejectsNonPhysicalValues) {
  const Section good = Section::rectangle(0.02, 0.04);
  EXPECT_NO_THROW(good.validate("beam 'b1'"));
  Section nos = good;
  nos.Asy = nos.Asz = 0.0;  // zero shear area = rigid in shear: allowed
  EXPECT_NO_THROW(nos.validate("beam 'b1'"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double Section::*fields[] = {&Section::A, &Section::Iy, &Section::Iz, &Section::J};
  for (auto f : fields)
    for (double v : {0.0, -1e-6, nan, std::numeric_limits<double>::infinity()}) {
      Section s = good;
      s.*f = v;
      try {
        s.validate("beam 'b1'");
        ADD_FAILURE() << "no throw for " << v;
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("beam 'b1'"), std::string::npos) << e.what();
      }
    }
  for (auto f : {&Section::Asy, &Section::Asz})
    for (double v : {-1e-6, nan}) {
      Section s = good;
      s.*f = v;
      EXPECT_THROW(s.validate("x"), InputError);
    }
}

TEST(Section, FactoriesRejectBadDimensions) {
  EXPECT_THROW(Section::circle(0.0), InputError);
  EXPECT_THROW(Section::circle(-0.01), InputError);
  EXPECT_THROW(Section::circle(std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_THROW(Section::tube(0.05, 0.0), InputError);
  EXPECT_THROW(Section::tube(0.05, -0.001), InputError);
  EXPECT_THROW(Section::tube(0.05, 0.0251), InputError);
  EXPECT_THROW(Section::tube(0.0, 0.0), InputError);
  EXPECT_NO_THROW(Section::tube(0.05, 0.025));
  EXPECT_THROW(Section::rectangle(0.0, 0.01), InputError);
  EXPECT_THROW(Section::rectangle(0.01, -0.01), InputError);
}

}  // namespace
}  // namespace pkmfe
