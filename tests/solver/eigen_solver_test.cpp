/// \file eigen_solver_test.cpp
/// solve_generalized_eigs against closed forms (spring-mass chains, the 2D Dirichlet
/// Laplacian), static condensation of massless dofs, the dense path against the sparse one,
/// repeated eigenvalues, a singular K, reuse of the factorisation, and invalid input.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <random>
#include <string>
#include <vector>

namespace pkmfe {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

constexpr double kPi = 3.14159265358979323846;

/// Spring of stiffness k between dofs a and b (b < 0: to the ground).
void add_spring(Triplets& t, int a, int b, double k) {
  t.emplace_back(a, a, k);
  if (b >= 0) {
    t.emplace_back(b, b, k);
    t.emplace_back(a, b, -k);
    t.emplace_back(b, a, -k);
  }
}

SparseMat assemble(int n, const Triplets& t) {
  SparseMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

SparseMat diagonal(const VecX& d) {
  Triplets t;
  for (int i = 0; i < d.size(); ++i) t.emplace_back(i, i, d(i));  // zeros stay stored
  return assemble(static_cast<int>(d.size()), t);
}

/// Fixed-free chain: ground -k- m_0 -k- m_1 ... -k- m_{n-1} (n springs, n masses), dofs
/// offset..offset+n-1 of an N-dof system.
void add_chain(Triplets& t, int offset, int n, double k, bool fixed) {
  if (fixed) add_spring(t, offset, -1, k);
  for (int i = 0; i + 1 < n; ++i) add_spring(t, offset + i, offset + i + 1, k);
}

/// lambda_j = 4 k/m sin^2((2j - 1) pi / (2 (2n + 1))), j = 1..n, of the fixed-free chain:
/// the modes sin((2j - 1) pi i / (2n + 1)), i = 1..n, satisfy the interior recurrence and the
/// free-end condition u_{n+1} = u_n (Dirichlet-Neumann second difference).
double fixed_free_lambda(int j, int n, double k, double m) {
  const double s = std::sin((2.0 * j - 1.0) * kPi / (2.0 * (2.0 * n + 1.0)));
  return 4.0 * k / m * s * s;
}

/// Free-free chain (n masses, n - 1 springs): lambda_j = 4 k/m sin^2((j - 1) pi / (2n)).
double free_free_lambda(int j, int n, double k, double m) {
  const double s = std::sin((j - 1.0) * kPi / (2.0 * n));
  return 4.0 * k / m * s * s;
}

MatX dense_sym(const SparseMat& A) { return MatX(A); }

/// Lowest eigenvalues of the dense pencil (K, M), M positive definite, by Eigen.
VecX dense_reference(const MatX& K, const MatX& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(K, M);
  return es.eigenvalues();
}

void expect_relative(const VecX& got, const VecX& want, double tol, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (int i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got(i), want(i), tol * std::abs(want(i))) << what << ", mode " << i;
}

/// Phi' M Phi = I, residuals below `res_tol`, eigenvalues ascending.
void expect_mass_normalised(const EigenResult& r, const SparseMat& M, double tol, double res_tol,
                            const std::string& what) {
  const Eigen::Index k = r.eigenvalues.size();
  ASSERT_EQ(r.eigenvectors.cols(), k) << what;
  const MatX G = r.eigenvectors.transpose() * (M * r.eigenvectors);
  EXPECT_LT((G - MatX::Identity(k, k)).cwiseAbs().maxCoeff(), tol) << what;
  ASSERT_EQ(r.residuals.size(), k) << what;
  EXPECT_LT(r.residuals.maxCoeff(), res_tol) << what;
  for (Eigen::Index i = 1; i < k; ++i) EXPECT_LE(r.eigenvalues(i - 1), r.eigenvalues(i)) << what;
}

EigenOptions options(int modes, bool dense) {
  EigenOptions o;
  o.modes = modes;
  o.force_dense = dense;
  o.force_sparse = !dense;
  return o;
}

TEST(EigenSolver, ClosedFormOfTheFixedFreeChainIsRight) {
  // The formula used below, checked against Eigen's dense solver on a small chain.
  const int n = 30;
  const double k = 7.0, m = 0.4;
  Triplets t;
  add_chain(t, 0, n, k, true);
  const MatX K = dense_sym(assemble(n, t));
  const VecX ref = dense_reference(K, m * MatX::Identity(n, n));
  for (int j = 1; j <= n; ++j)
    EXPECT_NEAR(ref(j - 1), fixed_free_lambda(j, n, k, m), 1e-12 * 4.0 * k / m) << j;
  Triplets f;
  add_chain(f, 0, n, k, false);
  const VecX ref_free = dense_reference(dense_sym(assemble(n, f)), m * MatX::Identity(n, n));
  for (int j = 1; j <= n; ++j)
    EXPECT_NEAR(ref_free(j - 1), free_free_lambda(j, n, k, m), 1e-12 * 4.0 * k / m) << j;
}

/// Two identical uncoupled fixed-free chains of nc masses (k = m = 1), dofs interleaved.
void twin_chains(int nc, SparseMat& K, SparseMat& M) {
  Triplets t;
  for (int c = 0; c < 2; ++c) {
    add_spring(t, c, -1, 1.0);
    for (int i = 0; i + 1 < nc; ++i) add_spring(t, 2 * i + c, 2 * (i + 1) + c, 1.0);
  }
  K = assemble(2 * nc, t);
  M = diagonal(VecX::Constant(2 * nc, 1.0));
}

class EigenPaths : public ::testing::TestWithParam<bool> {};  // true = dense path

TEST_P(EigenPaths, FixedFreeChain) {
  const bool dense = GetParam();
  const int n = 400, modes = 8;
  const double k = 2.5e5, m = 0.3;
  Triplets t;
  add_chain(t, 0, n, k, true);
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, m));
  EigenOptions o = options(modes, dense);
  o.shift = -10.0;
  const EigenResult r = solve_generalized_eigs(K, M, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.dense, dense);
  VecX want(modes);
  for (int j = 1; j <= modes; ++j) want(j - 1) = fixed_free_lambda(j, n, k, m);
  expect_relative(r.eigenvalues, want, 1e-9, "eigenvalues");
  expect_mass_normalised(r, M, 1e-9, 1e-8, "chain");
  // K-orthogonality: Phi' K Phi = diag(lambda).
  const MatX Kp = r.eigenvectors.transpose() * (K * r.eigenvectors);
  EXPECT_LT((Kp - MatX(r.eigenvalues.asDiagonal())).norm(), 1e-9 * r.eigenvalues(modes - 1));
  if (!dense) {
    EXPECT_GT(r.operator_solves, modes);
    EXPECT_GE(r.iterations, 1);
  } else {
    EXPECT_EQ(r.iterations, 0);
  }
}

TEST_P(EigenPaths, RepeatedEigenvaluesOfTwoIdenticalChains) {
  // Two identical uncoupled chains, dofs interleaved: every eigenvalue is double.
  const bool dense = GetParam();
  const int nc = 200, n = 2 * nc, modes = 6;
  const double k = 1.0e3, m = 2.0;
  SparseMat K, M;
  twin_chains(nc, K, M);
  K *= k;
  M *= m;
  const EigenResult r = solve_generalized_eigs(K, M, options(modes, dense));
  ASSERT_TRUE(r.ok()) << r.message;
  VecX want(modes);
  for (int j = 0; j < modes; ++j) want(j) = fixed_free_lambda(j / 2 + 1, nc, k, m);
  expect_relative(r.eigenvalues, want, 1e-9, "double eigenvalues");
  expect_mass_normalised(r, M, 1e-9, 1e-8, "pair");
  // Each pair spans the whole 2D eigenspace: the M-projector onto span(pair) reproduces both
  // single-chain modes (v, 0) and (0, v).
  for (int p = 0; p < modes / 2; ++p) {
    const MatX Q = r.eigenvectors.middleCols(2 * p, 2);
    for (int c = 0; c < 2; ++c) {
      VecX v = VecX::Zero(n);
      for (int i = 0; i < nc; ++i)
        v(2 * i + c) = std::sin((2.0 * p + 1.0) * kPi * (i + 1) / (2.0 * nc + 1.0));
      const VecX proj = Q * (Q.transpose() * (M * v));
      EXPECT_LT((proj - v).norm(), 1e-7 * v.norm()) << "pair " << p << " chain " << c;
    }
  }
}

TEST(EigenSolver, RepeatedEigenvaluesMissedByOneLanczosPassAreRecovered) {
  // A single-vector Lanczos run only sees one direction of each eigenspace (exactly, in exact
  // arithmetic). On these 2 x 1000 chains with a small shift, Spectra converges to the first
  // eigenvalue pair's one copy and the next eigenvalue; the deflated check must add the copy.
  const int nc = 1000, modes = 3;
  SparseMat K, M;
  twin_chains(nc, K, M);
  EigenOptions o = options(modes, false);
  o.shift = -1e-3;
  const EigenResult r = solve_generalized_eigs(K, M, o);
  ASSERT_TRUE(r.ok()) << r.message;
  VecX want(modes);
  for (int j = 0; j < modes; ++j) want(j) = fixed_free_lambda(j / 2 + 1, nc, 1.0, 1.0);
  expect_relative(r.eigenvalues, want, 1e-9, "recovered copies");
  expect_mass_normalised(r, M, 1e-9, 1e-8, "recovered copies");
  EXPECT_GE(r.deflation_passes, 1);
  // The Sturm count just above the highest eigenvalue of the first pass counts both copies of
  // every pair below it (the analytic count), more than the 3 modes: that is what sent the
  // check on to the deflation passes.
  int pairs_below = 0;
  while (fixed_free_lambda(pairs_below + 1, nc, 1.0, 1.0) < r.sturm_shift) ++pairs_below;
  EXPECT_EQ(r.sturm_count, 2 * pairs_below);
  EXPECT_GT(r.sturm_count, modes);
  RecordProperty("recovered_modes", r.recovered_modes);

  // Without the check the result may lack copies; then the check must have recovered them.
  EigenOptions plain = o;
  plain.check_missing_modes = false;
  const EigenResult p = solve_generalized_eigs(K, M, plain);
  ASSERT_TRUE(p.ok()) << p.message;
  EXPECT_EQ(p.deflation_passes, 0);
  bool plain_right = true;
  for (int j = 0; j < modes; ++j)
    plain_right = plain_right && std::abs(p.eigenvalues(j) - want(j)) < 1e-9 * want(j);
  if (!plain_right) {
    EXPECT_GE(r.recovered_modes, 1);
  }
}

TEST_P(EigenPaths, SemiDefiniteMassMatchesStaticCondensation) {
  // Chain whose even dofs are massless (like a lumped beam's rotations); masses vary.
  const bool dense = GetParam();
  const int n = 400, modes = 6;
  Triplets t;
  add_spring(t, 0, -1, 3.0e4);
  for (int i = 0; i + 1 < n; ++i) add_spring(t, i, i + 1, 1.0e4 * (1.0 + 0.3 * std::cos(i)));
  const SparseMat K = assemble(n, t);
  VecX mass = VecX::Zero(n);
  std::vector<int> massive, massless;
  for (int i = 0; i < n; ++i) {
    if (i % 2 == 1) {
      mass(i) = 0.5 + 0.25 * std::sin(0.7 * i);
      massive.push_back(i);
    } else {
      massless.push_back(i);
    }
  }
  const SparseMat M = diagonal(mass);

  // Reference: eliminate the massless dofs statically (Schur complement of K_ss).
  const MatX Kd = dense_sym(K);
  const int nm = static_cast<int>(massive.size()), ns = static_cast<int>(massless.size());
  MatX Kmm(nm, nm), Kms(nm, ns), Kss(ns, ns);
  for (int a = 0; a < nm; ++a) {
    for (int b = 0; b < nm; ++b) Kmm(a, b) = Kd(massive[a], massive[b]);
    for (int b = 0; b < ns; ++b) Kms(a, b) = Kd(massive[a], massless[b]);
  }
  for (int a = 0; a < ns; ++a)
    for (int b = 0; b < ns; ++b) Kss(a, b) = Kd(massless[a], massless[b]);
  const MatX Kc = Kmm - Kms * Kss.ldlt().solve(Kms.transpose());
  VecX mm(nm);
  for (int a = 0; a < nm; ++a) mm(a) = mass(massive[a]);
  const VecX ref = dense_reference(Kc, MatX(mm.asDiagonal())).head(modes);

  const EigenResult r = solve_generalized_eigs(K, M, options(modes, dense));
  ASSERT_TRUE(r.ok()) << r.message;
  expect_relative(r.eigenvalues, ref, 1e-9, "condensed reference");
  expect_mass_normalised(r, M, 1e-9, 1e-8, "semi-definite M");
  // The massless dofs of each mode are the static response to the massive ones.
  for (int i = 0; i < modes; ++i) {
    VecX um(nm), us(ns);
    for (int a = 0; a < nm; ++a) um(a) = r.eigenvectors(massive[a], i);
    for (int a = 0; a < ns; ++a) us(a) = r.eigenvectors(massless[a], i);
    const VecX us_static = -Kss.ldlt().solve(Kms.transpose() * um);
    EXPECT_LT((us - us_static).norm(), 1e-8 * us.norm()) << "mode " << i;
  }
}

TEST_P(EigenPaths, MoreModesThanMassiveDofsIsReported) {
  const bool dense = GetParam();
  const int n = 40;
  Triplets t;
  add_chain(t, 0, n, 100.0, true);
  VecX mass = VecX::Zero(n);
  mass(5) = 1.0;
  mass(20) = 2.0;
  mass(39) = 1.5;  // three massive dofs: three finite eigenvalues
  EigenOptions o = options(5, dense);
  o.dense_threshold = 0;
  const EigenResult r = solve_generalized_eigs(assemble(n, t), diagonal(mass), o);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("finite"), std::string::npos) << r.message;
  EXPECT_LE(r.eigenvalues.size(), 3);
  for (int i = 0; i < r.eigenvalues.size(); ++i) EXPECT_TRUE(std::isfinite(r.eigenvalues(i)));
  // Asking for the three finite ones works.
  o.modes = 3;
  const EigenResult r3 = solve_generalized_eigs(assemble(n, t), diagonal(mass), o);
  ASSERT_TRUE(r3.ok()) << r3.message;
  expect_mass_normalised(r3, diagonal(mass), 1e-9, 1e-8, "three massive dofs");
}

TEST_P(EigenPaths, FreeFreeChainHasAZeroEigenvalue) {
  const bool dense = GetParam();
  const int n = 400, modes = 4;
  const double k = 1.0e4, m = 2.0;
  Triplets t;
  add_chain(t, 0, n, k, false);
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, m));
  EigenOptions o = options(modes, dense);
  o.shift = -1.0;
  const EigenResult r = solve_generalized_eigs(K, M, o);
  ASSERT_TRUE(r.ok()) << r.message;
  const double l2 = free_free_lambda(2, n, k, m);
  EXPECT_LT(std::abs(r.eigenvalues(0)), 1e-8 * l2);
  VecX want(modes - 1);
  for (int j = 2; j <= modes; ++j) want(j - 2) = free_free_lambda(j, n, k, m);
  expect_relative(r.eigenvalues.tail(modes - 1), want, 1e-9, "free-free");
  // The zero mode is the rigid translation 1/sqrt(n m).
  const VecX rigid = VecX::Constant(n, 1.0 / std::sqrt(n * m));
  EXPECT_NEAR(std::abs(r.eigenvectors.col(0).dot(M * rigid)), 1.0, 1e-9);
  expect_mass_normalised(r, M, 1e-9, 1e-8, "free-free");
}

INSTANTIATE_TEST_SUITE_P(Eigen, EigenPaths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "dense" : "sparse"; });

/// 3D lattice of springs with random stiffnesses and masses (an unstructured-looking pencil).
void lattice(int nx, int ny, int nz, unsigned seed, SparseMat& K, SparseMat& M) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const int n = nx * ny * nz;
  auto id = [&](int i, int j, int l) { return (l * ny + j) * nx + i; };
  Triplets t;
  for (int l = 0; l < nz; ++l)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = id(i, j, l);
        if (i + 1 < nx) add_spring(t, a, id(i + 1, j, l), 1e3 * u(gen));
        if (j + 1 < ny) add_spring(t, a, id(i, j + 1, l), 1e3 * u(gen));
        if (l + 1 < nz) add_spring(t, a, id(i, j, l + 1), 1e3 * u(gen));
        if (l == 0) add_spring(t, a, -1, 1e3 * u(gen));  // grounded bottom layer
      }
  K = assemble(n, t);
  VecX mass(n);
  for (int i = 0; i < n; ++i) mass(i) = u(gen);
  M = diagonal(mass);
}

TEST(EigenSolver, SparseAndDensePathsAgreeOnALattice) {
  SparseMat K, M;
  lattice(8, 7, 6, 21, K, M);  // 336 dofs
  const EigenResult rs = solve_generalized_eigs(K, M, options(12, false));
  const EigenResult rd = solve_generalized_eigs(K, M, options(12, true));
  ASSERT_TRUE(rs.ok()) << rs.message;
  ASSERT_TRUE(rd.ok()) << rd.message;
  expect_relative(rs.eigenvalues, rd.eigenvalues, 1e-9, "sparse vs dense");
  expect_mass_normalised(rs, M, 1e-9, 1e-8, "sparse");
  expect_mass_normalised(rd, M, 1e-9, 1e-8, "dense");
  // Same modes up to sign (the spectrum of this random lattice is simple).
  for (int i = 0; i < 12; ++i)
    EXPECT_NEAR(std::abs(rs.eigenvectors.col(i).dot(M * rd.eigenvectors.col(i))), 1.0, 1e-7);
  // Default path choice: 336 > dense_threshold -> sparse; 200 modes > n/2 -> dense.
  EigenOptions o;
  o.modes = 5;
  EXPECT_FALSE(solve_generalized_eigs(K, M, o).dense);
  o.modes = 200;
  const EigenResult many = solve_generalized_eigs(K, M, o);
  EXPECT_TRUE(many.dense);
  EXPECT_TRUE(many.ok()) << many.message;
}

TEST(EigenSolver, SturmCountStandsInForTheDeflationPassOnASimpleSpectrum) {
  // The random lattice's spectrum is simple: the Sturm count just above the 12th eigenvalue is
  // 12 (checked against the dense spectrum), so no deflation pass runs, and the result is the
  // one of the first Lanczos pass, bitwise (the check changes nothing it does not add).
  SparseMat K, M;
  lattice(8, 7, 6, 21, K, M);  // 336 dofs
  const EigenResult r = solve_generalized_eigs(K, M, options(12, false));
  ASSERT_TRUE(r.ok()) << r.message;
  const VecX all = dense_reference(dense_sym(K), dense_sym(M));
  int below = 0;
  while (below < all.size() && all(below) < r.sturm_shift) ++below;
  EXPECT_EQ(r.sturm_count, below);
  EXPECT_EQ(r.sturm_count, 12);
  EXPECT_EQ(r.deflation_passes, 0);
  EXPECT_GT(r.sturm_shift, r.eigenvalues(11));
  EigenOptions plain = options(12, false);
  plain.check_missing_modes = false;
  const EigenResult p = solve_generalized_eigs(K, M, plain);
  ASSERT_TRUE(p.ok()) << p.message;
  EXPECT_EQ(p.sturm_count, -1);
  EXPECT_EQ((r.eigenvalues - p.eigenvalues).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(r.operator_solves, p.operator_solves);
}

TEST(EigenSolver, SimplicialAndSupernodalFactorsGiveTheSameModes) {
  // The shift-invert solve on either CHOLMOD method, forced: the same eigenvalues to 1e-9, and
  // those of Eigen's dense solver.
  SparseMat K, M;
  lattice(9, 8, 7, 23, K, M);  // 504 dofs
  CholmodFactor simp(CholmodFactor::Kind::llt), sup(CholmodFactor::Kind::llt);
  simp.set_method(CholmodFactor::Method::simplicial);
  sup.set_method(CholmodFactor::Method::supernodal);
  const EigenResult rs = solve_generalized_eigs(K, M, options(10, false), simp);
  const EigenResult rp = solve_generalized_eigs(K, M, options(10, false), sup);
  ASSERT_TRUE(rs.ok()) << rs.message;
  ASSERT_TRUE(rp.ok()) << rp.message;
  EXPECT_FALSE(simp.supernodal());
  EXPECT_TRUE(sup.supernodal());
  expect_relative(rs.eigenvalues, rp.eigenvalues, 1e-9, "simplicial vs supernodal");
  expect_relative(rs.eigenvalues, dense_reference(dense_sym(K), dense_sym(M)).head(10), 1e-9,
                  "simplicial vs dense");
  for (int i = 0; i < 10; ++i)
    EXPECT_NEAR(std::abs(rs.eigenvectors.col(i).dot(M * rp.eigenvectors.col(i))), 1.0, 1e-7);
}

TEST(EigenSolver, ReusedFactorGivesScaledEigenvaluesForScaledK) {
  SparseMat K, M;
  lattice(10, 10, 5, 22, K, M);  // 500 dofs
  EigenOptions o = options(6, false);
  CholmodFactor factor(CholmodFactor::Kind::llt);
  const EigenResult r1 = solve_generalized_eigs(K, M, o, factor);
  ASSERT_TRUE(r1.ok()) << r1.message;
  const double s = 3.7;
  const SparseMat K2 = s * K;
  const EigenResult r2 = solve_generalized_eigs(K2, M, o, factor);
  ASSERT_TRUE(r2.ok()) << r2.message;
  expect_relative(r2.eigenvalues, s * r1.eigenvalues, 1e-9, "scaled K");
  EXPECT_EQ(factor.analysis_count(), 1);  // symbolic analysis reused
  // Same mode shapes (mass normalisation does not depend on K).
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(std::abs(r1.eigenvectors.col(i).dot(M * r2.eigenvectors.col(i))), 1.0, 1e-7);
}

TEST(EigenSolver, InvalidInputIsReported) {
  const int n = 20;
  Triplets t;
  add_chain(t, 0, n, 50.0, true);
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, 1.0));
  auto fails = [](const EigenResult& r, const std::string& needle) {
    EXPECT_FALSE(r.ok());
    EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
  };
  EigenOptions o;
  o.modes = n + 1;
  fails(solve_generalized_eigs(K, M, o), "modes");
  o.modes = 0;
  fails(solve_generalized_eigs(K, M, o), "modes");
  o.modes = 3;
  fails(solve_generalized_eigs(K, diagonal(VecX::Constant(n + 1, 1.0)), o), "size mismatch");
  fails(solve_generalized_eigs(SparseMat(n, n + 1), M, o), "not square");
  SparseMat Kbad = K;
  Kbad.coeffRef(3, 3) = std::nan("");
  fails(solve_generalized_eigs(Kbad, M, o), "non-finite");
  EigenOptions both = o;
  both.force_dense = both.force_sparse = true;
  fails(solve_generalized_eigs(K, M, both), "force_dense");
  EigenOptions bad_ncv = o;
  bad_ncv.ncv = 3;
  fails(solve_generalized_eigs(K, M, bad_ncv), "ncv");
  CholmodFactor ldlt(CholmodFactor::Kind::ldlt);
  fails(solve_generalized_eigs(K, M, options(3, false), ldlt), "llt");

  // sigma between the first and second eigenvalues: K - sigma M is indefinite.
  const double l1 = fixed_free_lambda(1, n, 50.0, 1.0), l2 = fixed_free_lambda(2, n, 50.0, 1.0);
  for (bool dense : {false, true}) {
    EigenOptions s = options(3, dense);
    s.shift = 0.5 * (l1 + l2);
    const EigenResult r = solve_generalized_eigs(K, M, s);
    fails(r, "not positive definite");
    EXPECT_NE(r.message.find("column"), std::string::npos) << r.message;
  }
}

TEST(EigenSolver, DirichletLaplacianOnA141x141Grid) {
  // 5-point Laplacian / h^2 on an N x N interior grid, M = rho I (19,881 dofs):
  // lambda_ij = 4/(rho h^2) [sin^2(i pi/(2(N+1))) + sin^2(j pi/(2(N+1)))].
  const int N = 141, n = N * N, modes = 10;
  const double h = 1.0 / (N + 1), rho = 2.5;
  Triplets t;
  t.reserve(5 * n);
  auto id = [N](int i, int j) { return j * N + i; };
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const int a = id(i, j);
      t.emplace_back(a, a, 4.0 / (h * h));
      if (i + 1 < N) {
        t.emplace_back(a, id(i + 1, j), -1.0 / (h * h));
        t.emplace_back(id(i + 1, j), a, -1.0 / (h * h));
      }
      if (j + 1 < N) {
        t.emplace_back(a, id(i, j + 1), -1.0 / (h * h));
        t.emplace_back(id(i, j + 1), a, -1.0 / (h * h));
      }
    }
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, rho));

  std::vector<double> all;
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) {
      const double si = std::sin(i * kPi / (2.0 * (N + 1))),
                   sj = std::sin(j * kPi / (2.0 * (N + 1)));
      all.push_back(4.0 / (rho * h * h) * (si * si + sj * sj));
    }
  std::sort(all.begin(), all.end());
  VecX want(modes);
  for (int i = 0; i < modes; ++i) want(i) = all[i];  // (1,1) (1,2)x2 (2,2) (1,3)x2 (2,3)x2 (1,4)x2

  EigenOptions o;
  o.modes = modes;
  o.shift = -1.0;
  const EigenResult r = solve_generalized_eigs(K, M, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.dense);
  expect_relative(r.eigenvalues, want, 1e-8, "Laplacian");
  expect_mass_normalised(r, M, 1e-9, 1e-8, "Laplacian");
  RecordProperty("operator_solves", r.operator_solves);
  RecordProperty("iterations", r.iterations);
}

// All n eigenpairs: the dense path, chosen even when the sparse one is forced (Lanczos finds
// at most n - 1), equal to Eigen's generalized solver; n + 1 is invalid input.
TEST(EigenSolver, AllEigenpairsComeFromTheDensePath) {
  const int n = 12;
  const double k = 7.0, m = 0.4;
  Triplets t;
  add_chain(t, 0, n, k, true);
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, m));
  const VecX ref = dense_reference(dense_sym(K), dense_sym(M));
  for (bool dense : {false, true}) {
    const EigenResult r = solve_generalized_eigs(K, M, options(n, dense));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.status, Status::ok);
    EXPECT_TRUE(r.dense);
    expect_relative(r.eigenvalues, ref, 1e-10, "all modes");
    expect_mass_normalised(r, M, 1e-10, 1e-10, "all modes");
  }
  // n - 1 still goes through Lanczos when forced.
  const EigenResult sparse = solve_generalized_eigs(K, M, options(n - 1, false));
  ASSERT_TRUE(sparse.ok()) << sparse.message;
  EXPECT_FALSE(sparse.dense);
  expect_relative(sparse.eigenvalues, ref.head(n - 1), 1e-9, "n - 1 modes");
  const EigenResult over = solve_generalized_eigs(K, M, options(n + 1, true));
  EXPECT_EQ(over.status, Status::invalid_input);
  EXPECT_NE(over.message.find("modes = 13"), std::string::npos) << over.message;
  // A single dof is a problem too.
  const EigenResult one = solve_generalized_eigs(
      diagonal(VecX::Constant(1, 4.0)), diagonal(VecX::Constant(1, 1.0)), options(1, true));
  ASSERT_TRUE(one.ok()) << one.message;
  EXPECT_NEAR(one.eigenvalues(0), 4.0, 1e-12);
}

TEST(EigenSolver, StatusOfEachFailureKind) {
  const int n = 20;
  Triplets t;
  add_chain(t, 0, n, 50.0, true);
  const SparseMat K = assemble(n, t);
  const SparseMat M = diagonal(VecX::Constant(n, 1.0));
  EXPECT_EQ(EigenResult().status, Status::not_run);
  EXPECT_EQ(solve_generalized_eigs(K, M, options(3, true)).status, Status::ok);
  EigenOptions o = options(0, true);
  EXPECT_EQ(solve_generalized_eigs(K, M, o).status, Status::invalid_input);
  SparseMat Kbad = K;
  Kbad.coeffRef(3, 3) = std::nan("");
  EXPECT_EQ(solve_generalized_eigs(Kbad, M, options(3, true)).status, Status::non_finite);
  SparseMat Mbad = M;
  Mbad.coeffRef(2, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(solve_generalized_eigs(K, Mbad, options(3, false)).status, Status::non_finite);
  CholmodFactor ldlt(CholmodFactor::Kind::ldlt);
  EXPECT_EQ(solve_generalized_eigs(K, M, options(3, false), ldlt).status, Status::invalid_input);
  const double l1 = fixed_free_lambda(1, n, 50.0, 1.0), l2 = fixed_free_lambda(2, n, 50.0, 1.0);
  for (bool dense : {false, true}) {
    EigenOptions s = options(3, dense);
    s.shift = 0.5 * (l1 + l2);
    EXPECT_EQ(solve_generalized_eigs(K, M, s).status, Status::not_positive_definite);
    // Fewer massive directions than modes.
    VecX mass = VecX::Zero(n);
    mass(4) = 1.0;
    mass(11) = 2.0;
    EXPECT_EQ(solve_generalized_eigs(K, diagonal(mass), options(4, dense)).status,
              Status::invalid_input);
  }
}

// One restart with a minimal Lanczos basis cannot converge on a 336-dof lattice.
TEST(EigenSolver, LanczosThatDoesNotConvergeIsNotConverged) {
  SparseMat K, M;
  lattice(8, 7, 6, 21, K, M);
  EigenOptions o = options(12, false);
  o.max_iterations = 1;
  o.ncv = 13;
  o.tolerance = 1e-14;
  const EigenResult r = solve_generalized_eigs(K, M, o);
  EXPECT_EQ(r.status, Status::not_converged) << r.message;
  EXPECT_NE(r.message.find("did not converge"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace pkmfe
