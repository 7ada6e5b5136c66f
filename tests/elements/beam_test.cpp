/// Tests of the 3D beam element (elements/beam.hpp): frame, stiffness, mass, end forces.
/// Every expectation is a physical or mathematical property (analytic solutions, rigid-body
/// modes, invariance, energy-derived matrices), never a number stored from our own output.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <random>
#include <vector>

namespace pkmfe {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Mat12x6 = Eigen::Matrix<double, 12, 6>;

Material steel() { return Material::from_nu(210e9, 0.3, 7850.0); }

/// A section with distinct Iy, Iz, J and shear areas, so that swapped axes are detected.
Section asymmetric_section() {
  Section s = Section::rectangle(0.02, 0.05);
  s.Asy = 0.6 * s.A;
  s.Asz = 0.9 * s.A;
  return s;
}

class Rng {
 public:
  explicit Rng(unsigned seed) : gen_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen_); }
  Vec3 vec3(double a = -1.0, double b = 1.0) {
    return Vec3(uniform(a, b), uniform(a, b), uniform(a, b));
  }
  /// Uniformly distributed rotation (normalised Gaussian quaternion).
  Mat3 rotation() {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Quaterniond q(n(gen_), n(gen_), n(gen_), n(gen_));
    return q.normalized().toRotationMatrix();
  }

 private:
  std::mt19937 gen_;
};

struct Beam {
  Vec3 xa, xb;
  BeamOrientation orientation;
  double length() const { return (xb - xa).norm(); }
  Mat3 frame() const { return beam_frame(xa, xb, orientation); }
};

Beam random_beam(Rng& rng) {
  Beam b;
  b.xa = rng.vec3();
  b.xb = b.xa + rng.vec3(0.2, 0.6);
  b.orientation.up = rng.vec3();
  b.orientation.roll = rng.uniform(-kPi, kPi);
  return b;
}

Mat12 global(const Mat12& local, const Mat3& R) {
  const Mat12 T = beam_transformation(R);
  return T.transpose() * local * T;
}

/// 12x6 map from the rigid motion [translation; rotation] of a point p to both nodal arrays.
Mat12x6 rigid_modes(const Vec3& xa, const Vec3& xb, const Vec3& p) {
  Mat12x6 G;
  G.topRows<6>() = rigid_transfer(xa, p);
  G.bottomRows<6>() = rigid_transfer(xb, p);
  return G;
}

Eigen::Matrix<double, 12, 1> sorted_eigenvalues(const Mat12& A) {
  Eigen::SelfAdjointEigenSolver<Mat12> es(A, Eigen::EigenvaluesOnly);
  return es.eigenvalues();
}

// ---- frame -------------------------------------------------------------------------------------

TEST(BeamFrame, IsRightHandedOrthonormalWithXAlongTheAxis) {
  Rng rng(1);
  for (int trial = 0; trial < 50; ++trial) {
    const Beam b = random_beam(rng);
    const Mat3 R = b.frame();
    EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((R.row(0).transpose() - (b.xb - b.xa).normalized()).norm(), 1e-14);
  }
}

TEST(BeamFrame, DefaultReferenceIsGlobalZForAHorizontalBeam) {
  // Beam along global X: z = Z, y = z x x = Z x X = Y, so R = I.
  const Mat3 R = beam_frame(Vec3(1, 2, 3), Vec3(3, 2, 3), {});
  EXPECT_LT((R - Mat3::Identity()).norm(), 1e-15);
  // Inclined beam: local z is the normalised component of Z normal to the axis.
  const Vec3 xa(0, 0, 0), xb(1, 1, 1);
  const Mat3 R2 = beam_frame(xa, xb, {});
  const Vec3 x = xb.normalized();
  const Vec3 z = (Vec3::UnitZ() - x.z() * x).normalized();
  EXPECT_LT((R2.row(2).transpose() - z).norm(), 1e-15);
  EXPECT_LT((R2.row(1).transpose() - z.cross(x)).norm(), 1e-15);
}

TEST(BeamFrame, DefaultReferenceIsGlobalXForAVerticalBeam) {
  for (double sign : {1.0, -1.0}) {
    // Exactly vertical and within 1e-7 rad of vertical: reference X.
    for (double tilt : {0.0, 1e-7}) {
      const Vec3 xb(tilt, 0.0, sign);
      const Mat3 R = beam_frame(Vec3::Zero(), xb, {});
      const Vec3 x = xb.normalized();
      const Vec3 z = (Vec3::UnitX() - x.x() * x).normalized();
      EXPECT_LT((R.row(2).transpose() - z).norm(), 1e-14) << "sign " << sign << " tilt " << tilt;
      EXPECT_LT((R.row(1).transpose() - z.cross(x)).norm(), 1e-14);
    }
  }
  // 1e-4 rad from vertical: still the global Z reference (z has a positive Z component).
  const Mat3 R = beam_frame(Vec3::Zero(), Vec3(1e-4, 0.0, 1.0), {});
  EXPECT_GT(R(2, 2), 0.0);
  EXPECT_NEAR(R(2, 1), 0.0, 1e-14);
}

TEST(BeamFrame, UpVectorGivesLocalZInThePlaneOfAxisAndUp) {
  Rng rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    Beam b = random_beam(rng);
    b.orientation.roll = 0.0;
    const Mat3 R = b.frame();
    const Vec3 x = R.row(0).transpose(), z = R.row(2).transpose();
    const Vec3 up = b.orientation.up;
    EXPECT_NEAR(z.dot(x.cross(up)), 0.0, 1e-14);  // z in span(x, up)
    EXPECT_GT(z.dot(up), 0.0);                    // same side as up
    EXPECT_NEAR(z.dot(up), (up - up.dot(x) * x).norm(), 1e-14);
  }
}

TEST(BeamFrame, RollRotatesTheSectionAboutLocalX) {
  Rng rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    Beam b = random_beam(rng);
    const double r = b.orientation.roll;
    b.orientation.roll = 0.0;
    const Mat3 R0 = b.frame();
    b.orientation.roll = r;
    const Mat3 R = b.frame();
    // Rotating the section by r about x (right-hand rule) maps y0 -> cos r y0 + sin r z0.
    const Mat3 Rx = Eigen::AngleAxisd(r, R0.row(0).transpose()).toRotationMatrix();
    EXPECT_LT((R.row(0) - R0.row(0)).norm(), 1e-15);
    EXPECT_LT((R.row(1).transpose() - Rx * R0.row(1).transpose()).norm(), 1e-14);
    EXPECT_LT((R.row(2).transpose() - Rx * R0.row(2).transpose()).norm(), 1e-14);
  }
}

TEST(BeamFrame, RejectsBadGeometry) {
  const Vec3 a(1, 2, 3);
  EXPECT_THROW(beam_frame(a, a, {}), InputError);
  EXPECT_THROW(beam_frame(a, a + Vec3(1e-14, 0, 0), {}), InputError);
  BeamOrientation parallel;
  parallel.up = Vec3(2, 0, 0);
  EXPECT_THROW(beam_frame(a, a + Vec3(1, 0, 0), parallel), InputError);
  parallel.up = Vec3(-1, 1e-9, 0);
  EXPECT_THROW(beam_frame(a, a + Vec3(1, 0, 0), parallel), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(beam_frame(Vec3(nan, 0, 0), Vec3(1, 0, 0), {}), InputError);
  EXPECT_THROW(beam_frame(Vec3::Zero(), Vec3(1, 0, nan), {}), InputError);
  BeamOrientation bad_up;
  bad_up.up = Vec3(0, nan, 1);
  EXPECT_THROW(beam_frame(Vec3::Zero(), Vec3(1, 0, 0), bad_up), InputError);
  BeamOrientation bad_roll;
  bad_roll.roll = std::numeric_limits<double>::infinity();
  EXPECT_THROW(beam_frame(Vec3::Zero(), Vec3(1, 0, 0), bad_roll), InputError);
}

TEST(BeamTransformation, IsOrthogonalBlockDiagonal) {
  Rng rng(4);
  const Mat3 R = rng.rotation();
  const Mat12 T = beam_transformation(R);
  EXPECT_LT((T * T.transpose() - Mat12::Identity()).norm(), 1e-14);
  Vec12 u = Vec12::Random();
  const Vec12 ul = T * u;
  for (int k = 0; k < 4; ++k)
    EXPECT_LT((ul.segment<3>(3 * k) - R * u.segment<3>(3 * k)).norm(), 1e-14);
}

// ---- stiffness ---------------------------------------------------------------------------------

TEST(BeamTransformation, BlockwiseGlobalMatrixEqualsTheFullProduct) {
  // beam_to_global(R, A) = T' A T (T = blockdiag(R, R, R, R)) for any A, not only symmetric
  // element matrices: every 3 x 3 block and every coupling between blocks.
  Rng rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 R = rng.rotation();
    Mat12 A;
    for (int i = 0; i < 12; ++i)
      for (int j = 0; j < 12; ++j) A(i, j) = rng.uniform(-1.0, 1.0) * std::pow(10.0, i % 4);
    const Mat12 full = global(A, R);
    EXPECT_LT((beam_to_global(R, A) - full).norm(), 1e-14 * full.norm()) << "trial " << trial;
  }
}

TEST(BeamStiffness, IsSymmetricPositiveSemidefinite) {
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Mat12 K = beam_stiffness_local(0.7, asymmetric_section(), steel(), th);
    EXPECT_LT((K - K.transpose()).norm(), 1e-15 * K.norm());
    EXPECT_GT(sorted_eigenvalues(K)(0), -1e-12 * K.norm());
  }
}

TEST(BeamStiffness, FreeBeamHasExactlySixRigidBodyModesInTheGlobalFrame) {
  Rng rng(5);
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    for (int trial = 0; trial < 10; ++trial) {
      const Beam b = random_beam(rng);
      const Mat12 K =
          global(beam_stiffness_local(b.length(), asymmetric_section(), steel(), th), b.frame());
      const auto ev = sorted_eigenvalues(K);
      const double lmax = ev(11);
      for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(ev(i)), 1e-12 * lmax) << i;
      EXPECT_GT(ev(6), 1e-8 * lmax);
      // The six rigid motions about an arbitrary point are in the null space.
      const Mat12x6 G = rigid_modes(b.xa, b.xb, rng.vec3());
      for (int k = 0; k < 6; ++k)
        EXPECT_LT((K * G.col(k)).norm(), 1e-12 * lmax * G.col(k).norm()) << "mode " << k;
    }
  }
}

TEST(BeamStiffness, EquivariantAndSpectrumInvariantUnderRigidRotation) {
  Rng rng(6);
  for (int trial = 0; trial < 10; ++trial) {
    const Beam b = random_beam(rng);
    const Mat3 Q = rng.rotation();
    const Vec3 t = rng.vec3();
    Beam bq = b;
    bq.xa = Q * b.xa + t;
    bq.xb = Q * b.xb + t;
    bq.orientation.up = Q * b.orientation.up;
    const Mat12 TQ = beam_transformation(Q);
    const Section s = asymmetric_section();
    const Mat12 K1 =
        global(beam_stiffness_local(b.length(), s, steel(), BeamTheory::timoshenko), b.frame());
    const Mat12 K2 =
        global(beam_stiffness_local(bq.length(), s, steel(), BeamTheory::timoshenko), bq.frame());
    const Mat12 M1 = global(
        beam_mass_local(b.length(), s, steel(), MassModel::consistent, BeamTheory::timoshenko),
        b.frame());
    const Mat12 M2 = global(
        beam_mass_local(bq.length(), s, steel(), MassModel::consistent, BeamTheory::timoshenko),
        bq.frame());
    EXPECT_LT((sorted_eigenvalues(K1) - sorted_eigenvalues(K2)).norm(), 1e-12 * K1.norm());
    EXPECT_LT((sorted_eigenvalues(M1) - sorted_eigenvalues(M2)).norm(), 1e-12 * M1.norm());
    EXPECT_LT((K2 - TQ * K1 * TQ.transpose()).norm(), 1e-12 * K1.norm());
    EXPECT_LT((M2 - TQ * M1 * TQ.transpose()).norm(), 1e-12 * M1.norm());
  }
}

/// Tip displacement of a one-element cantilever (node 1 clamped) under a tip load f (6 values,
/// global frame), from the reduced 6x6 system.
Vec6 cantilever_tip(const Mat12& K_global, const Vec6& f) {
  const Mat6 K22 = K_global.bottomRightCorner<6, 6>();
  return K22.ldlt().solve(f);
}

TEST(BeamStiffness, EulerBernoulliCantileverIsExactWithOneElementInBothPlanes) {
  const Section s = asymmetric_section();
  const Material m = steel();
  const double L = 0.8, P = 1000.0, C = 50.0;
  const Mat12 K = beam_stiffness_local(L, s, m, BeamTheory::euler_bernoulli);
  // Tip force along local y: v = P L^3/(3 E Iz), rz = P L^2/(2 E Iz).
  Vec6 f = Vec6::Zero();
  f(1) = P;
  Vec6 u = cantilever_tip(K, f);
  EXPECT_NEAR(u(1), P * L * L * L / (3 * m.E * s.Iz), 1e-12 * std::abs(u(1)));
  EXPECT_NEAR(u(5), P * L * L / (2 * m.E * s.Iz), 1e-12 * std::abs(u(5)));
  EXPECT_NEAR(u(2), 0.0, 1e-14);
  EXPECT_NEAR(u(4), 0.0, 1e-14);
  // Tip force along local z: w = P L^3/(3 E Iy), ry = -P L^2/(2 E Iy) (ry = -dw/dx).
  f.setZero();
  f(2) = P;
  u = cantilever_tip(K, f);
  EXPECT_NEAR(u(2), P * L * L * L / (3 * m.E * s.Iy), 1e-12 * std::abs(u(2)));
  EXPECT_NEAR(u(4), -P * L * L / (2 * m.E * s.Iy), 1e-12 * std::abs(u(4)));
  EXPECT_NEAR(u(1), 0.0, 1e-14);
  // Tip moments: about z, v = C L^2/(2 E Iz), rz = C L/(E Iz); about y, w = -C L^2/(2 E Iy),
  // ry = C L/(E Iy).
  f.setZero();
  f(5) = C;
  u = cantilever_tip(K, f);
  EXPECT_NEAR(u(1), C * L * L / (2 * m.E * s.Iz), 1e-12 * std::abs(u(1)));
  EXPECT_NEAR(u(5), C * L / (m.E * s.Iz), 1e-12 * std::abs(u(5)));
  f.setZero();
  f(4) = C;
  u = cantilever_tip(K, f);
  EXPECT_NEAR(u(2), -C * L * L / (2 * m.E * s.Iy), 1e-12 * std::abs(u(2)));
  EXPECT_NEAR(u(4), C * L / (m.E * s.Iy), 1e-12 * std::abs(u(4)));
}

TEST(BeamStiffness, AxialAndTorsionalCantilever) {
  const Section s = asymmetric_section();
  const Material m = steel();
  const double L = 1.3, P = 2e4, Tq = 75.0;
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Mat12 K = beam_stiffness_local(L, s, m, th);
    Vec6 f = Vec6::Zero();
    f(0) = P;
    f(3) = Tq;
    const Vec6 u = cantilever_tip(K, f);
    EXPECT_NEAR(u(0), P * L / (m.E * s.A), 1e-12 * std::abs(u(0)));
    EXPECT_NEAR(u(3), Tq * L / (m.G * s.J), 1e-12 * std::abs(u(3)));
    EXPECT_NEAR(u.segment<2>(1).norm() + u.segment<2>(4).norm(), 0.0, 1e-14);
  }
}

TEST(BeamStiffness, TimoshenkoCantileverAddsShearDeflectionExactly) {
  // Deep beam (L/h = 4) so that shear is ~10% of the deflection.
  const Section s = asymmetric_section();
  const Material m = steel();
  const double L = 0.2, P = 1000.0;
  const Mat12 K = beam_stiffness_local(L, s, m, BeamTheory::timoshenko);
  Vec6 f = Vec6::Zero();
  f(1) = P;
  Vec6 u = cantilever_tip(K, f);
  const double vy = P * L * L * L / (3 * m.E * s.Iz) + P * L / (m.G * s.Asy);
  EXPECT_NEAR(u(1), vy, 1e-12 * vy);
  EXPECT_NEAR(u(5), P * L * L / (2 * m.E * s.Iz), 1e-12 * std::abs(u(5)));  // section rotation
  f.setZero();
  f(2) = P;
  u = cantilever_tip(K, f);
  const double wz = P * L * L * L / (3 * m.E * s.Iy) + P * L / (m.G * s.Asz);
  EXPECT_NEAR(u(2), wz, 1e-12 * wz);
  EXPECT_NEAR(u(4), -P * L * L / (2 * m.E * s.Iy), 1e-12 * std::abs(u(4)));
  // The shear term is significant here (the test would fail without it).
  EXPECT_GT(P * L / (m.G * s.Asz), 1e-2 * wz);
}

TEST(BeamStiffness, RotatedCantileverInTheGlobalFrame) {
  Rng rng(7);
  const Section s = asymmetric_section();
  const Material m = steel();
  const double P = 500.0;
  for (int trial = 0; trial < 5; ++trial) {
    const Beam b = random_beam(rng);
    const Mat3 R = b.frame();
    const double L = b.length();
    const Mat12 K = global(beam_stiffness_local(L, s, m, BeamTheory::euler_bernoulli), R);
    Vec6 f = Vec6::Zero();
    f.head<3>() = P * R.row(1).transpose();  // along local y
    const Vec6 u = cantilever_tip(K, f);
    const double v = P * L * L * L / (3 * m.E * s.Iz), rz = P * L * L / (2 * m.E * s.Iz);
    EXPECT_LT((u.head<3>() - v * R.row(1).transpose()).norm(), 1e-12 * v);
    EXPECT_LT((u.tail<3>() - rz * R.row(2).transpose()).norm(), 1e-12 * rz);
  }
}

TEST(BeamStiffness, RejectsNonPositiveLength) {
  const Section s = asymmetric_section();
  EXPECT_THROW(beam_stiffness_local(0.0, s, steel(), BeamTheory::euler_bernoulli), InputError);
  EXPECT_THROW(beam_stiffness_local(-1.0, s, steel(), BeamTheory::euler_bernoulli), InputError);
  EXPECT_THROW(beam_stiffness_local(std::numeric_limits<double>::quiet_NaN(), s, steel(),
                                    BeamTheory::euler_bernoulli),
               InputError);
  EXPECT_THROW(beam_mass_local(0.0, s, steel(), MassModel::consistent, BeamTheory::euler_bernoulli),
               InputError);
}

// ---- matrices from the energy, by Gauss quadrature of the exact static shape functions --------

/// Interpolation of one bending plane in [v1, theta1, v2, theta2] (theta the section rotation,
/// positive with dv/dx) from the exact static solution of a Timoshenko beam without span load:
/// theta = b0 + b1 x + b2 x^2, v = c0 + b0 x + b1 x^2/2 + b2 x^3/3 - 2 beta b2 x, beta = EI/(G As)
/// (from EI theta'' + G As (v' - theta) = 0, shear force constant). beta = 0 is Euler-Bernoulli.
/// Returns K = int EI theta'^2 + G As gamma^2 and M = int rhoA v^2 + rhoI theta^2 (4-point Gauss,
/// exact for these polynomial degrees).
void energy_matrices(double L, double EI, double beta, double rhoA, double rhoI, Eigen::Matrix4d& K,
                     Eigen::Matrix4d& M) {
  Eigen::Matrix4d A;  // nodal values from the coefficients (c0, b0, b1, b2)
  A << 1, 0, 0, 0,    //
      0, 1, 0, 0,     //
      1, L, L * L / 2, L * L * L / 3 - 2 * beta * L,  //
      0, 1, L, L * L;
  const Eigen::Matrix4d C = A.inverse();
  const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                        0.8611363115940526};
  const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                        0.3478548451374538};
  K.setZero();
  M.setZero();
  const Eigen::RowVector4d gamma = Eigen::RowVector4d(0, 0, 0, -2 * beta) * C;  // v' - theta
  const double GAs = beta > 0 ? EI / beta : 0.0;
  for (int q = 0; q < 4; ++q) {
    const double x = 0.5 * L * (1 + gx[q]), w = 0.5 * L * gw[q];
    const Eigen::RowVector4d Nv =
        Eigen::RowVector4d(1, x, x * x / 2, x * x * x / 3 - 2 * beta * x) * C;
    const Eigen::RowVector4d Nt = Eigen::RowVector4d(0, 1, x, x * x) * C;
    const Eigen::RowVector4d dNt = Eigen::RowVector4d(0, 0, 1, 2 * x) * C;
    K += w * (EI * dNt.transpose() * dNt + GAs * gamma.transpose() * gamma);
    M += w * (rhoA * Nv.transpose() * Nv + rhoI * Nt.transpose() * Nt);
  }
}

Eigen::Matrix4d plane_block(const Mat12& X, const int (&idx)[4], double s) {
  const double sg[4] = {1.0, s, 1.0, s};
  Eigen::Matrix4d B;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) B(i, j) = sg[i] * sg[j] * X(idx[i], idx[j]);
  return B;
}

TEST(BeamMass, BendingMatricesEqualTheEnergyOfTheExactStaticShapeFunctions) {
  // Validates the transcription of Przemieniecki eqs 5.116/5.139 (K) and 11.41/11.53 (M)
  // independently: ry = -dw/dx in the x-z plane, rz = +dv/dx in the x-y plane.
  const Material m = steel();
  const double L = 0.25;
  const int xy[4] = {1, 5, 7, 11}, xz[4] = {2, 4, 8, 10};
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Section s = asymmetric_section();
    const Mat12 K = beam_stiffness_local(L, s, m, th);
    const Mat12 M = beam_mass_local(L, s, m, MassModel::consistent, th);
    const bool timo = th == BeamTheory::timoshenko;
    Eigen::Matrix4d Ke, Me;
    energy_matrices(L, m.E * s.Iz, timo ? m.E * s.Iz / (m.G * s.Asy) : 0.0, m.rho * s.A,
                    m.rho * s.Iz, Ke, Me);
    EXPECT_LT((plane_block(K, xy, 1.0) - Ke).norm(), 1e-10 * Ke.norm());
    EXPECT_LT((plane_block(M, xy, 1.0) - Me).norm(), 1e-10 * Me.norm());
    energy_matrices(L, m.E * s.Iy, timo ? m.E * s.Iy / (m.G * s.Asz) : 0.0, m.rho * s.A,
                    m.rho * s.Iy, Ke, Me);
    EXPECT_LT((plane_block(K, xz, -1.0) - Ke).norm(), 1e-10 * Ke.norm());
    EXPECT_LT((plane_block(M, xz, -1.0) - Me).norm(), 1e-10 * Me.norm());
  }
}

// ---- mass --------------------------------------------------------------------------------------

TEST(BeamMass, SymmetricAndPositive) {
  const Section s = asymmetric_section();
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    for (MassModel mm : {MassModel::consistent, MassModel::lumped}) {
      const Mat12 M = beam_mass_local(0.4, s, steel(), mm, th);
      EXPECT_LT((M - M.transpose()).norm(), 1e-15 * M.norm());
      EXPECT_GT(sorted_eigenvalues(M)(0), 0.0);
    }
  }
  const Mat12 Mt = beam_mass_local(0.4, s, steel(), MassModel::lumped_translational,
                                   BeamTheory::euler_bernoulli);
  EXPECT_LT((Mt - Mt.transpose()).norm(), 1e-15 * Mt.norm());
  EXPECT_GE(sorted_eigenvalues(Mt)(0), 0.0);
}

TEST(BeamMass, LumpedIsDiagonalWithMasslessRotationsForTranslationalOnly) {
  const Section s = asymmetric_section();
  const double L = 0.4;
  for (MassModel mm : {MassModel::lumped, MassModel::lumped_translational}) {
    const Mat12 M = beam_mass_local(L, s, steel(), mm, BeamTheory::euler_bernoulli);
    const Mat12 off = M - Mat12(M.diagonal().asDiagonal());
    EXPECT_EQ(off.norm(), 0.0);
    for (int n = 0; n < 2; ++n)
      for (int k = 3; k < 6; ++k) {
        if (mm == MassModel::lumped_translational)
          EXPECT_EQ(M(6 * n + k, 6 * n + k), 0.0);
        else
          EXPECT_GT(M(6 * n + k, 6 * n + k), 0.0);
      }
  }
}

TEST(BeamMass, EveryModelCarriesTheBarMassInEachGlobalTranslation) {
  Rng rng(8);
  const Section s = asymmetric_section();
  const Material m = steel();
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    for (MassModel mm :
         {MassModel::consistent, MassModel::lumped, MassModel::lumped_translational}) {
      const Beam b = random_beam(rng);
      const double L = b.length();
      const Mat12 M = global(beam_mass_local(L, s, m, mm, th), b.frame());
      const Mat12x6 G = rigid_modes(b.xa, b.xb, b.xa);
      for (int k = 0; k < 3; ++k) {
        const double mk = G.col(k).dot(M * G.col(k));
        EXPECT_NEAR(mk, m.rho * s.A * L, 1e-12 * m.rho * s.A * L);
      }
    }
  }
}

TEST(BeamMass, ConsistentMassRotatingAboutTheMidpointHasTheExactBarInertia) {
  // The consistent interpolation reproduces rigid motions exactly, so r' M r is the exact
  // inertia of the bar about its centroid: rho A L^3/12 + rho Iy L about local y,
  // rho A L^3/12 + rho Iz L about local z, and rho (Iy + Iz) L about x (the polar moment, not
  // the torsion constant J).
  const Section s = asymmetric_section();
  const Material m = steel();
  const double L = 0.6;
  const Vec3 xa(0, 0, 0), xb(L, 0, 0), mid(L / 2, 0, 0);
  const double rA = m.rho * s.A;
  const double exact[3] = {m.rho * (s.Iy + s.Iz) * L, rA * L * L * L / 12 + m.rho * s.Iy * L,
                           rA * L * L * L / 12 + m.rho * s.Iz * L};
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Mat12 M = beam_mass_local(L, s, m, MassModel::consistent, th);
    const Mat12x6 G = rigid_modes(xa, xb, mid);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(G.col(3 + k).dot(M * G.col(3 + k)), exact[k], 1e-12 * exact[k]) << k;
  }
  // Lumped (Ch.5 eqs 35-36): the two nodal masses m/2 at L/2 give m L^2/4 and each node adds
  // its half-beam's inertia about the half's centre, rho A (L/2)^3/12 + rho I L/2: in total
  // rho A L^3 (1/4 + 1/48) + rho I L (lumping the translations alone already over-weights the
  // bar's rho A L^3/12).
  const Mat12 Ml = beam_mass_local(L, s, m, MassModel::lumped, BeamTheory::euler_bernoulli);
  const Mat12x6 G = rigid_modes(xa, xb, mid);
  EXPECT_NEAR(G.col(4).dot(Ml * G.col(4)), rA * L * L * L * 13.0 / 48.0 + m.rho * s.Iy * L, 1e-12);
  EXPECT_NEAR(G.col(5).dot(Ml * G.col(5)), rA * L * L * L * 13.0 / 48.0 + m.rho * s.Iz * L, 1e-12);
}

TEST(BeamMass, ConsistentMassGivesTheExactRigidBodyMassMatrixAboutAnyPoint) {
  // Global frame, random orientation, random reference point p: G' M G equals the 6x6 rigid
  // mass of the bar about p, built from its centroid mass dyad (Ch.5 eq 35) and the transfer
  // G_c of eq 7. A section with J = Iy + Iz makes rho J the true polar inertia.
  Rng rng(9);
  Section s = asymmetric_section();
  s.J = s.Iy + s.Iz;
  const Material m = steel();
  for (BeamTheory th : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Beam b = random_beam(rng);
      const Mat3 R = b.frame();
      const double L = b.length(), mass = m.rho * s.A * L;
      const Vec3 c = 0.5 * (b.xa + b.xb), p = rng.vec3();
      const Vec3 Iloc(m.rho * (s.Iy + s.Iz) * L, mass * L * L / 12 + m.rho * s.Iy * L,
                      mass * L * L / 12 + m.rho * s.Iz * L);
      const Mat3 Ic = R.transpose() * Iloc.asDiagonal() * R;
      const Mat6 Gc = rigid_transfer(c, p);
      const Mat6 exact = Gc.transpose() * mass_dyad(mass, Ic) * Gc;
      const Mat12 M = global(beam_mass_local(L, s, m, MassModel::consistent, th), R);
      const Mat12x6 G = rigid_modes(b.xa, b.xb, p);
      EXPECT_LT((G.transpose() * M * G - exact).norm(), 1e-12 * exact.norm());
    }
  }
}

TEST(BeamMass, TimoshenkoReducesToEulerBernoulliWithoutShearFlexibility) {
  const Material m = steel();
  const double L = 0.3;
  Section s = asymmetric_section();
  const Mat12 Meb = beam_mass_local(L, s, m, MassModel::consistent, BeamTheory::euler_bernoulli);
  const Mat12 Keb = beam_stiffness_local(L, s, m, BeamTheory::euler_bernoulli);
  // Zero shear areas mean rigid in shear: Phi = 0, identical matrices.
  Section rigid = s;
  rigid.Asy = rigid.Asz = 0.0;
  EXPECT_LT(
      (beam_mass_local(L, rigid, m, MassModel::consistent, BeamTheory::timoshenko) - Meb).norm(),
      1e-15 * Meb.norm());
  EXPECT_LT((beam_stiffness_local(L, rigid, m, BeamTheory::timoshenko) - Keb).norm(),
            1e-15 * Keb.norm());
  // Very stiff in shear: the difference vanishes like Phi.
  Section stiff = s;
  stiff.Asy = stiff.Asz = 1e6 * s.A;
  const Mat12 Mt = beam_mass_local(L, stiff, m, MassModel::consistent, BeamTheory::timoshenko);
  EXPECT_LT((Mt - Meb).norm(), 1e-5 * Meb.norm());
  EXPECT_GT((beam_mass_local(L, s, m, MassModel::consistent, BeamTheory::timoshenko) - Meb).norm(),
            1e-3 * Meb.norm());
}

// ---- end forces --------------------------------------------------------------------------------

TEST(BeamEndForces, CantileverReactionsAndSelfEquilibrium) {
  Rng rng(10);
  const Section s = asymmetric_section();
  const Material m = steel();
  const double P = 300.0;
  for (int trial = 0; trial < 5; ++trial) {
    const Beam b = random_beam(rng);
    const Mat3 R = b.frame();
    const double L = b.length();
    const Mat12 Kl = beam_stiffness_local(L, s, m, BeamTheory::timoshenko);
    const Mat12 K = global(Kl, R);
    // Tip load P along local y: node 2 pushes the beam with +P, node 1 reacts with -P and the
    // clamping moment -P L about local z.
    Vec6 f = Vec6::Zero();
    f.head<3>() = P * R.row(1).transpose();
    Vec12 u = Vec12::Zero();
    u.tail<6>() = cantilever_tip(K, f);
    const Vec12 fl = beam_end_forces_local(Kl, R, u);
    Vec12 expected = Vec12::Zero();
    expected(1) = -P;
    expected(5) = -P * L;
    expected(7) = P;
    EXPECT_LT((fl - expected).norm(), 1e-10 * P * (1 + L));
    // Any displacement: the end forces are self-equilibrated (sum of forces and of moments
    // about node 1 vanish).
    const Vec12 ug = Vec12::Random() * 1e-3;
    const Vec12 g = beam_end_forces_local(Kl, R, ug);
    const Vec3 F = g.segment<3>(0) + g.segment<3>(6);
    const Vec3 Mo = g.segment<3>(3) + g.segment<3>(9) + Vec3(L, 0, 0).cross(g.segment<3>(6));
    EXPECT_LT(F.norm(), 1e-9 * g.norm());
    EXPECT_LT(Mo.norm(), 1e-9 * g.norm());
  }
}

// ---- convergence of the first cantilever frequency ----------------------------------------------

/// First bending frequency (Hz) of a cantilever along global x (node 0 clamped) cut into n equal
/// elements; consistent/lumped mass by the dense generalised symmetric eigensolver;
/// lumped_translational by exact static condensation of the massless rotations first.
double cantilever_f1(int n, double Ltot, const Section& s, const Material& m, MassModel mm) {
  const int N = 6 * n;  // free dofs (nodes 1..n)
  MatX K = MatX::Zero(N + 6, N + 6), M = MatX::Zero(N + 6, N + 6);
  const double L = Ltot / n;
  const Mat12 Ke = beam_stiffness_local(L, s, m, BeamTheory::euler_bernoulli);
  const Mat12 Me = beam_mass_local(L, s, m, mm, BeamTheory::euler_bernoulli);
  for (int e = 0; e < n; ++e) {
    K.block<12, 12>(6 * e, 6 * e) += Ke;
    M.block<12, 12>(6 * e, 6 * e) += Me;
  }
  MatX Kf = K.bottomRightCorner(N, N), Mf = M.bottomRightCorner(N, N);
  if (mm == MassModel::lumped_translational) {
    std::vector<int> t, r;
    for (int i = 0; i < N; ++i) (i % 6 < 3 ? t : r).push_back(i);
    const MatX Ktt = Kf(t, t), Ktr = Kf(t, r), Krr = Kf(r, r);
    Kf = Ktt - Ktr * Krr.ldlt().solve(Ktr.transpose());
    Mf = MatX(Mf(t, t));
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(Kf, Mf, Eigen::EigenvaluesOnly);
  EXPECT_EQ(es.info(), Eigen::Success);
  return std::sqrt(es.eigenvalues()(0)) / (2 * kPi);
}

/// Analytic first cantilever frequency (Hz) of an Euler-Bernoulli beam,
/// (beta L)^2 sqrt(E I / (rho A L^4)) / (2 pi), beta L = 1.87510407 (first root of
/// cos(b) cosh(b) = -1; e.g. Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1),
/// and the first-order rotary-inertia (Rayleigh beam) correction factor
/// 1 - (r^2 / 2) int phi'^2 / int phi^2 (Rayleigh quotient with rho I phi'^2 added to the
/// kinetic energy), r^2 = I / A, phi the clamped-free mode, integrated by 8-point Gauss on 64
/// panels.
struct CantileverReference {
  double f_euler, rayleigh_factor;
};

CantileverReference cantilever_reference(double L, const Section& s, const Material& m) {
  const double b = 1.87510407;
  const double sig = (std::cosh(b) + std::cos(b)) / (std::sinh(b) + std::sin(b));
  const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                        0.9602898564975363};
  const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                        0.1012285362903763};
  double i0 = 0, i1 = 0;
  const int panels = 64;
  for (int p = 0; p < panels; ++p)
    for (int q = 0; q < 8; ++q) {
      const double xi = (q < 4 ? -gx[q] : gx[q - 4]), w = gw[q % 4] * 0.5 / panels;
      const double t = (p + 0.5 * (1 + xi)) / panels;  // x / L
      const double phi =
          std::cosh(b * t) - std::cos(b * t) - sig * (std::sinh(b * t) - std::sin(b * t));
      const double dphi = (b / L) * (std::sinh(b * t) + std::sin(b * t) -
                                     sig * (std::cosh(b * t) - std::cos(b * t)));
      i0 += w * phi * phi;
      i1 += w * dphi * dphi;
    }
  const double r2 = s.Iz / s.A;
  return {b * b * std::sqrt(m.E * s.Iz / (m.rho * s.A * L * L * L * L)) / (2 * kPi),
          1 - 0.5 * r2 * i1 / i0};
}

TEST(BeamConvergence, FirstCantileverFrequencyConvergesToTheAnalyticValue) {
  // Slender steel rod, L = 1 m, d = 20 mm (L/r = 200: rotary inertia lowers f1 by ~6e-5).
  const Section s = Section::circle(0.02);
  const Material m = steel();
  const double L = 1.0;
  const CantileverReference ref = cantilever_reference(L, s, m);
  const double f_exact = ref.f_euler;
  std::vector<double> fc(65), fl(65), ft(65);
  for (int n = 1; n <= 16; ++n) {
    fc[n] = cantilever_f1(n, L, s, m, MassModel::consistent);
    fl[n] = cantilever_f1(n, L, s, m, MassModel::lumped);
  }
  for (int n : {32, 64}) fl[n] = cantilever_f1(n, L, s, m, MassModel::lumped);
  for (int n : {16, 32}) ft[n] = cantilever_f1(n, L, s, m, MassModel::lumped_translational);

  // Consistent mass: within 0.05% at n = 16; one element is visibly off (the test can fail);
  // Rayleigh-Ritz with nested meshes gives monotonically decreasing frequencies; the limit is
  // the Rayleigh beam (rotary inertia included), to the first-order correction.
  EXPECT_LT(std::abs(fc[16] / f_exact - 1), 5e-4);
  EXPECT_GT(std::abs(fc[1] / f_exact - 1), 1e-3);
  for (int n = 1; n <= 8; n *= 2) EXPECT_GE(fc[n], fc[2 * n] * (1 - 1e-12)) << n;
  EXPECT_NEAR(fc[16] / (f_exact * ref.rayleigh_factor), 1.0, 1e-6);

  // Lumped mass converges only like 1/n^2 (its error at n = 16 is ~0.26%, larger than 0.05%):
  // the difference to the consistent result shrinks by ~4 per halving, the Richardson
  // extrapolation of n = 16, 32 meets the consistent limit, and n = 64 is within 0.05%.
  for (int n = 1; n <= 8; n *= 2)
    EXPECT_LT(std::abs(fc[2 * n] - fl[2 * n]), std::abs(fc[n] - fl[n])) << n;
  const double e16 = fl[16] - fc[16], e32 = fl[32] - fc[16];
  EXPECT_NEAR(e16 / e32, 4.0, 0.3);
  EXPECT_NEAR((4 * fl[32] - fl[16]) / 3 / fc[16], 1.0, 1e-5);
  EXPECT_LT(std::abs(fl[64] / f_exact - 1), 5e-4);

  // Lumped translational (massless rotations, condensed exactly): no rotary inertia, so its
  // limit is the Euler-Bernoulli value itself, not the Rayleigh beam one.
  EXPECT_NEAR((4 * ft[32] - ft[16]) / 3 / f_exact, 1.0, 1e-5);
  EXPECT_GT(std::abs(ref.rayleigh_factor - 1), 3e-5);  // the two limits are distinguishable
}

}  // namespace
}  // namespace pkmfe
