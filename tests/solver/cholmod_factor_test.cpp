/// \file cholmod_factor_test.cpp
/// CholmodFactor: solves, failure detection, refactorisation with the same pattern, the split
/// triangular operators used by the eigensolver, moves and one object per thread.
#include <cholmod.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <random>
#include <thread>
#include <vector>

namespace pkmfe {
namespace {

/// Random sparse symmetric matrix with about `per_col` off-diagonal entries per column in
/// [-1, 1] and diagonal = row sum of |off-diagonal| + diag_extra (SPD if diag_extra > 0).
SparseMat random_spd(int n, int per_col, double diag_extra, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_int_distribution<int> row(0, n - 1);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> t;
  VecX absrow = VecX::Zero(n);
  for (int j = 0; j < n; ++j) {
    for (int c = 0; c < per_col; ++c) {
      const int i = row(gen);
      if (i == j) continue;
      const double v = val(gen);
      t.emplace_back(i, j, v);
      t.emplace_back(j, i, v);
      absrow(i) += std::abs(v);
      absrow(j) += std::abs(v);
    }
  }
  for (int j = 0; j < n; ++j) t.emplace_back(j, j, absrow(j) + diag_extra);
  SparseMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());  // duplicates summed: still symmetric, dominant
  return A;
}

VecX random_vec(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  VecX v(n);
  for (int i = 0; i < n; ++i) v(i) = val(gen);
  return v;
}

double rel_residual(const SparseMat& A, const VecX& x, const VecX& b) {
  return (A * x - b).norm() / b.norm();
}

class CholmodFactorKinds : public ::testing::TestWithParam<CholmodFactor::Kind> {};

TEST_P(CholmodFactorKinds, SolvesRandomSparseSpd) {
  const int n = 400;
  const SparseMat A = random_spd(n, 4, 0.5, 1);
  CholmodFactor f(GetParam());
  ASSERT_TRUE(f.compute(A));
  EXPECT_TRUE(f.analyzed());
  EXPECT_TRUE(f.ok());
  EXPECT_EQ(f.rows(), n);
  EXPECT_EQ(f.failed_column(), -1);
  EXPECT_GT(f.rcond(), 0.0);
  EXPECT_LE(f.rcond(), 1.0);
  const VecX b = random_vec(n, 2);
  const VecX x = f.solve(b);
  EXPECT_LT(rel_residual(A, x, b), 1e-12);

  // Several right-hand sides at once.
  MatX B(n, 3);
  for (int c = 0; c < 3; ++c) B.col(c) = random_vec(n, 10 + c);
  const MatX X = f.solve(B);
  for (int c = 0; c < 3; ++c) EXPECT_LT(rel_residual(A, X.col(c), B.col(c)), 1e-12);
}

TEST_P(CholmodFactorKinds, ReadsOnlyTheUpperTriangle) {
  const int n = 200;
  const SparseMat A = random_spd(n, 3, 1.0, 3);
  const SparseMat U = A.triangularView<Eigen::Upper>();
  CholmodFactor f(GetParam());
  ASSERT_TRUE(f.compute(U));
  const VecX b = random_vec(n, 4);
  EXPECT_LT(rel_residual(A, f.solve(b), b), 1e-12);
}

TEST_P(CholmodFactorKinds, RefactorizeSamePatternReusesAnalysis) {
  const int n = 300;
  SparseMat A = random_spd(n, 4, 0.5, 5);
  CholmodFactor f(GetParam());
  f.analyze(A);
  ASSERT_TRUE(f.factorize(A));
  const VecX b = random_vec(n, 6);
  const VecX x1 = f.solve(b);

  // New values on the same pattern: scale off-diagonals, shift the diagonal.
  SparseMat A2 = A;
  for (int j = 0; j < n; ++j)
    for (SparseMat::InnerIterator it(A2, j); it; ++it)
      it.valueRef() = (it.row() == j) ? 3.0 * it.value() + 2.0 : 0.7 * it.value();
  ASSERT_TRUE(f.factorize(A2));
  EXPECT_EQ(f.analysis_count(), 1);
  const VecX x2 = f.solve(b);
  EXPECT_LT(rel_residual(A2, x2, b), 1e-12);
  EXPECT_GT((x2 - x1).norm(), 1e-3 * x1.norm());  // really the new matrix

  // A different pattern is detected and re-analysed rather than silently misread.
  const SparseMat A3 = random_spd(n, 5, 0.5, 7);
  ASSERT_TRUE(f.factorize(A3));
  EXPECT_EQ(f.analysis_count(), 2);
  EXPECT_LT(rel_residual(A3, f.solve(b), b), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Cholmod, CholmodFactorKinds,
                         ::testing::Values(CholmodFactor::Kind::llt, CholmodFactor::Kind::ldlt),
                         [](const auto& info) {
                           return info.param == CholmodFactor::Kind::llt ? "llt" : "ldlt";
                         });

TEST(CholmodFactor, LltDetectsNotPositiveDefinite) {
  const int n = 300;
  SparseMat A = random_spd(n, 4, 0.5, 8);
  A.coeffRef(123, 123) = -1.0;  // a negative diagonal entry: indefinite
  CholmodFactor f(CholmodFactor::Kind::llt);
  EXPECT_FALSE(f.compute(A));
  EXPECT_FALSE(f.ok());
  EXPECT_GE(f.failed_column(), 0);
  EXPECT_LT(f.failed_column(), n);
  EXPECT_GE(f.failed_dof(), 0);
  EXPECT_LT(f.failed_dof(), n);
  EXPECT_EQ(f.rcond(), 0.0);
  EXPECT_THROW(f.solve(VecX(VecX::Ones(n))), NumericalError);

  // The same object recovers with positive definite values on the same pattern.
  A.coeffRef(123, 123) = 100.0;
  EXPECT_TRUE(f.factorize(A));
  EXPECT_EQ(f.failed_column(), -1);
  EXPECT_EQ(f.analysis_count(), 1);
}

TEST(CholmodFactor, LltFailedDofIsTheMechanism) {
  // Chain of springs with a free (zero-stiffness) dof 7: the zero pivot is found at dof 7.
  const int n = 12;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i)
    if (i != 7) t.emplace_back(i, i, 2.0);
  for (int i = 0; i + 1 < n; ++i) {
    if (i == 6 || i == 7) continue;
    t.emplace_back(i, i + 1, -0.5);
    t.emplace_back(i + 1, i, -0.5);
  }
  t.emplace_back(7, 7, 0.0);  // stored zero: singular
  SparseMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  CholmodFactor f;
  EXPECT_FALSE(f.compute(A));
  EXPECT_EQ(f.failed_dof(), 7);
}

TEST(CholmodFactor, LdltHandlesIndefiniteAndDetectsZeroPivot) {
  // LDL' without pivoting factors a nonsingular indefinite matrix whose pivots are nonzero.
  const int n = 300;
  SparseMat A = random_spd(n, 4, 0.5, 9);
  for (int j = 0; j < n; j += 3) A.coeffRef(j, j) = -A.coeff(j, j);  // still dominant
  CholmodFactor f(CholmodFactor::Kind::ldlt);
  ASSERT_TRUE(f.compute(A));
  const VecX b = random_vec(n, 10);
  EXPECT_LT(rel_residual(A, f.solve(b), b), 1e-12);
  CholmodFactor g(CholmodFactor::Kind::llt);
  EXPECT_FALSE(g.compute(A));

  // [[0 1]; [1 0]]: every ordering meets an exact zero pivot first.
  SparseMat Z(2, 2);
  Z.insert(0, 0) = 0.0;
  Z.insert(1, 1) = 0.0;
  Z.insert(0, 1) = 1.0;
  Z.insert(1, 0) = 1.0;
  CholmodFactor h(CholmodFactor::Kind::ldlt);
  EXPECT_FALSE(h.compute(Z));
  EXPECT_EQ(h.failed_column(), 0);
}

class CholmodFactorMethods : public ::testing::TestWithParam<CholmodFactor::Method> {};

INSTANTIATE_TEST_SUITE_P(Cholmod, CholmodFactorMethods,
                         ::testing::Values(CholmodFactor::Method::automatic,
                                           CholmodFactor::Method::simplicial,
                                           CholmodFactor::Method::supernodal),
                         [](const auto& info) {
                           return info.param == CholmodFactor::Method::automatic    ? "automatic"
                                  : info.param == CholmodFactor::Method::simplicial ? "simplicial"
                                                                                    : "supernodal";
                         });

TEST_P(CholmodFactorMethods, SplitTriangularSolvesComposeToInverse) {
  const int n = 9;
  const SparseMat A = random_spd(n, 3, 0.3, 11);
  CholmodFactor f(CholmodFactor::Kind::llt);
  f.set_method(GetParam());
  ASSERT_TRUE(f.compute(A));
  if (GetParam() != CholmodFactor::Method::automatic) {
    EXPECT_EQ(f.supernodal(), GetParam() == CholmodFactor::Method::supernodal);
  }
  MatX Ainv_split(n, n);
  MatX G(n, n);  // G = L^{-1} P, so G' G = A^{-1} and G A G' = I
  VecX y(n);
  for (int i = 0; i < n; ++i) {
    const VecX e = VecX::Unit(n, i);
    f.apply_Linv_P(e.data(), y.data());
    G.col(i) = y;
    f.apply_Pt_Ltinv(y.data(), Ainv_split.col(i).data());
  }
  const MatX Ad = MatX(A);
  const MatX Ainv = Ad.inverse();
  EXPECT_LT((Ainv_split - Ainv).norm(), 1e-12 * Ainv.norm());
  EXPECT_LT((G * Ad * G.transpose() - MatX::Identity(n, n)).norm(), 1e-12);
  // apply_Pt_Ltinv is the transpose of apply_Linv_P.
  MatX H(n, n);
  for (int i = 0; i < n; ++i) {
    const VecX e = VecX::Unit(n, i);
    f.apply_Pt_Ltinv(e.data(), H.col(i).data());
  }
  EXPECT_LT((H - G.transpose()).norm(), 1e-13 * G.norm());
  // In-place use (x and y alias).
  VecX z = VecX::Unit(n, 2);
  f.apply_Linv_P(z.data(), z.data());
  f.apply_Pt_Ltinv(z.data(), z.data());
  EXPECT_LT((z - Ainv.col(2)).norm(), 1e-12 * Ainv.norm());
}

/// Dense SPD n x n matrix stored sparse (every entry), with a random well-conditioned spectrum.
SparseMat dense_spd(int n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  MatX B(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) B(i, j) = val(gen);
  const MatX A = B * B.transpose() + n * MatX::Identity(n, n);
  return A.sparseView(0.0, 0.0);
}

/// Tridiagonal SPD chain (second difference plus a diagonal shift): a factor without fill.
SparseMat chain_spd(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.5);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  SparseMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(CholmodFactor, AutomaticMethodChoosesByFlopsPerFactorEntry) {
  // A chain has 1 off-diagonal per column of L (about 2 flops per entry): simplicial. A dense
  // 200 x 200 matrix has n^3 / 3 flops over n^2 / 2 entries (~130 per entry): supernodal.
  CholmodFactor chain(CholmodFactor::Kind::llt);
  ASSERT_TRUE(chain.compute(chain_spd(500)));  // 500 <= kSimplicialMaxRows
  EXPECT_FALSE(chain.supernodal());
  CholmodFactor dense(CholmodFactor::Kind::llt);
  ASSERT_TRUE(dense.compute(dense_spd(200, 5)));
  EXPECT_TRUE(dense.supernodal());
}

TEST(CholmodFactor, SimplicialAndSupernodalAgreeOnBothSidesOfTheCrossover) {
  // The same solves and half-solves to round-off, whichever side of kSupernodalSwitch the matrix
  // lies on (the random sparse one below it, the dense one above it).
  for (const SparseMat& A : {random_spd(600, 4, 0.5, 31), dense_spd(150, 32)}) {
    const int n = static_cast<int>(A.rows());
    CholmodFactor simp(CholmodFactor::Kind::llt), sup(CholmodFactor::Kind::llt);
    simp.set_method(CholmodFactor::Method::simplicial);
    sup.set_method(CholmodFactor::Method::supernodal);
    ASSERT_TRUE(simp.compute(A));
    ASSERT_TRUE(sup.compute(A));
    EXPECT_FALSE(simp.supernodal());
    EXPECT_TRUE(sup.supernodal());
    const VecX b = random_vec(n, 33);
    const VecX xs = simp.solve(b), xp = sup.solve(b);
    EXPECT_LT(rel_residual(A, xs, b), 1e-13);
    EXPECT_LT((xs - xp).norm(), 1e-12 * xp.norm());
    VecX ys(n), yp(n), zs(n), zp(n);
    simp.apply_Linv_P(b.data(), ys.data());
    sup.apply_Linv_P(b.data(), yp.data());
    EXPECT_LT((ys - yp).norm(), 1e-12 * yp.norm());  // same ordering: the same L
    simp.apply_Pt_Ltinv(ys.data(), zs.data());
    sup.apply_Pt_Ltinv(yp.data(), zp.data());
    EXPECT_LT((zs - xp).norm(), 1e-12 * xp.norm());
    EXPECT_LT((zp - xp).norm(), 1e-12 * xp.norm());
  }
}

/// x = A^{-1} b and the number of negative pivots by CHOLMOD called directly on the upper
/// triangle of A: its default ordering, a simplicial factor, computed as L L' (pattern
/// converted before the numeric factorisation) for llt and as L D L' for ldlt, as CholmodFactor
/// documents, or (supernodal) a supernodal L L' with CholmodFactor's amalgamation. Nothing
/// pre-permuted: CHOLMOD forms A(p,p)
/// itself. `negative` only for simplicial factors.
struct DirectCholmod {
  VecX x;
  int negative = 0;
};
DirectCholmod cholmod_directly(const SparseMat& A, const VecX& b, bool llt,
                               bool supernodal = false) {
  const SparseMat U = A.triangularView<Eigen::Upper>();
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.supernodal = supernodal ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
  for (int i = 0; i < 3; ++i) c.zrelax[i] = CholmodFactor::kSupernodalZrelax[i];
  c.final_ll = llt ? 1 : 0;
  cholmod_sparse As;
  As.nrow = As.ncol = static_cast<std::size_t>(U.rows());
  As.nzmax = static_cast<std::size_t>(U.nonZeros());
  As.p = const_cast<int*>(U.outerIndexPtr());
  As.i = const_cast<int*>(U.innerIndexPtr());
  As.nz = nullptr;
  As.x = const_cast<double*>(U.valuePtr());
  As.z = nullptr;
  As.stype = 1;
  As.itype = CHOLMOD_INT;
  As.xtype = CHOLMOD_REAL;
  As.dtype = CHOLMOD_DOUBLE;
  As.sorted = 1;
  As.packed = 1;
  cholmod_factor* L = cholmod_analyze(&As, &c);
  if (llt && !supernodal) cholmod_change_factor(CHOLMOD_PATTERN, 1, 0, 1, 1, L, &c);
  cholmod_factorize(&As, L, &c);
  DirectCholmod out;
  if (!supernodal) {
    const int* Lp = static_cast<const int*>(L->p);
    const double* Lx = static_cast<const double*>(L->x);
    for (std::size_t j = 0; j < L->n; ++j) out.negative += Lx[Lp[j]] < 0.0 ? 1 : 0;
  }
  cholmod_dense Bd;
  Bd.nrow = static_cast<std::size_t>(b.size());
  Bd.ncol = 1;
  Bd.nzmax = Bd.d = Bd.nrow;
  Bd.x = const_cast<double*>(b.data());
  Bd.z = nullptr;
  Bd.xtype = CHOLMOD_REAL;
  Bd.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* X = cholmod_solve(CHOLMOD_A, L, &Bd, &c);
  out.x = Eigen::Map<const VecX>(static_cast<const double*>(X->x), b.size());
  cholmod_free_dense(&X, &c);
  cholmod_free_factor(&L, &c);
  cholmod_finish(&c);
  return out;
}

/// A pre-permuted L L' of `spd` with its diagonal entry 123 made negative fails, and names
/// unknown 123 (the original numbering): the columns before it in the elimination order do not
/// see that entry, and its own pivot is negative.
void expect_failure_names_the_unknown(const SparseMat& spd, CholmodFactor::Method method) {
  SparseMat bad = spd;
  bad.coeffRef(123, 123) = -1.0;
  CholmodFactor f(CholmodFactor::Kind::llt);
  f.set_method(method);
  EXPECT_FALSE(f.compute(bad));
  EXPECT_TRUE(f.prepermuted());
  EXPECT_EQ(f.failed_dof(), 123);
}

TEST(CholmodFactor, PrepermutedSimplicialFactorsEqualCholmodsOwnBitForBit) {
  // The simplicial factors are of triu(P A P') in its natural order (no transposes per
  // factorisation); CHOLMOD on A itself does the same arithmetic, so every number is equal.
  const SparseMat spd = random_spd(500, 4, 0.5, 41);
  SparseMat shift(500, 500);
  shift.setIdentity();
  const SparseMat indefinite = random_spd(500, 4, 0.5, 43) - 3.0 * shift;
  const VecX b = random_vec(500, 45);
  for (const CholmodFactor::Kind kind : {CholmodFactor::Kind::llt, CholmodFactor::Kind::ldlt}) {
    const bool llt = kind == CholmodFactor::Kind::llt;
    const SparseMat& A = llt ? spd : indefinite;
    CholmodFactor f(kind);
    f.set_method(CholmodFactor::Method::simplicial);
    ASSERT_TRUE(f.compute(A));
    EXPECT_TRUE(f.prepermuted());
    const DirectCholmod ref = cholmod_directly(A, b, llt);
    const VecX x = f.solve(b);
    int unequal = 0;
    for (int i = 0; i < x.size(); ++i) unequal += x(i) != ref.x(i) ? 1 : 0;
    EXPECT_EQ(unequal, 0) << (llt ? "llt" : "ldlt");
    EXPECT_LT(rel_residual(A, x, b), llt ? 1e-13 : 1e-10);  // ldlt: indefinite, no pivoting
    MatX B2(500, 2);
    B2 << b, 2.0 * b;
    const MatX X2 = f.solve(B2);
    EXPECT_TRUE(X2.col(0) == ref.x);
    if (!llt) {
      EXPECT_GT(ref.negative, 0);
      EXPECT_EQ(f.negative_pivots(), ref.negative);
    } else {
      // The half-solves compose to the same solve.
      VecX y(500), z(500);
      f.apply_Linv_P(b.data(), y.data());
      f.apply_Pt_Ltinv(y.data(), z.data());
      EXPECT_LT((z - ref.x).norm(), 1e-13 * ref.x.norm());
    }
    // A refactorisation with new values keeps the analysis and the equality.
    const SparseMat A2 = 2.0 * A;
    ASSERT_TRUE(f.factorize(A2));
    EXPECT_EQ(f.analysis_count(), 1);
    EXPECT_TRUE(f.solve(b) == cholmod_directly(A2, b, llt).x);
  }
  expect_failure_names_the_unknown(spd, CholmodFactor::Method::simplicial);
}

/// SPD matrix of a 3D grid of nodes with `d` unknowns each, every node coupled to its six
/// neighbours by a random dense d x d block (fill-heavy: large supernodes, like a 3D frame).
SparseMat grid_spd(int nx, int ny, int nz, int d, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> val(-1.0, 1.0);
  const int n = nx * ny * nz * d;
  std::vector<Eigen::Triplet<double>> t;
  VecX absrow = VecX::Zero(n);
  const auto node = [&](int x, int y, int z) { return ((z * ny + y) * nx + x) * d; };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int a = node(x, y, z);
        const int nb[3] = {x + 1 < nx ? node(x + 1, y, z) : -1, y + 1 < ny ? node(x, y + 1, z) : -1,
                           z + 1 < nz ? node(x, y, z + 1) : -1};
        for (const int b : nb) {
          if (b < 0) continue;
          for (int i = 0; i < d; ++i)
            for (int j = 0; j < d; ++j) {
              const double v = val(gen);
              t.emplace_back(a + i, b + j, v);
              t.emplace_back(b + j, a + i, v);
              absrow(a + i) += std::abs(v);
              absrow(b + j) += std::abs(v);
            }
        }
      }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, absrow(i) + 0.1);
  SparseMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(CholmodFactor, PrepermutedSupernodalFactorsEqualCholmodsOwnBitForBit) {
  // Supernodal factors are of tril(P A P') in its natural order (no transpose of A per
  // factorisation, no copy of A kept): the same supernodes and arithmetic as CHOLMOD's on A.
  const SparseMat A = grid_spd(9, 8, 7, 3, 61);
  const int n = static_cast<int>(A.rows());
  const VecX b = random_vec(n, 63);
  CholmodFactor f(CholmodFactor::Kind::llt);
  f.set_method(CholmodFactor::Method::supernodal);
  ASSERT_TRUE(f.compute(A));
  EXPECT_TRUE(f.supernodal());
  EXPECT_TRUE(f.prepermuted());
  const DirectCholmod ref = cholmod_directly(A, b, true, true);
  EXPECT_TRUE(f.solve(b) == ref.x);
  EXPECT_LT(rel_residual(A, ref.x, b), 1e-13);
  MatX B2(n, 2);
  B2 << b, 2.0 * b;
  const MatX X2 = f.solve(B2);  // two columns: BLAS-3 kernels, other round-off
  EXPECT_LT((X2.col(0) - ref.x).norm(), 1e-13 * ref.x.norm());
  EXPECT_LT((X2.col(1) - 2.0 * ref.x).norm(), 1e-13 * ref.x.norm());
  VecX y(n), z(n);
  f.apply_Linv_P(b.data(), y.data());
  f.apply_Pt_Ltinv(y.data(), z.data());
  EXPECT_LT((z - ref.x).norm(), 1e-13 * ref.x.norm());
  // New values on the same pattern: no new analysis, still equal.
  SparseMat A2 = A;
  for (int k = 0; k < A2.nonZeros(); ++k) A2.valuePtr()[k] *= 1.0 + 0.01 * (k % 5);
  ASSERT_TRUE(f.factorize(A2));
  EXPECT_EQ(f.analysis_count(), 1);
  EXPECT_TRUE(f.solve(b) == cholmod_directly(A2, b, true, true).x);
  // An upper pattern with as many entries, one of them moved, is another pattern: re-analysed.
  const SparseMat U = A.triangularView<Eigen::Upper>();
  std::vector<Eigen::Triplet<double>> t;
  bool moved = false;
  for (int j = 0; j < n; ++j)
    for (SparseMat::InnerIterator it(U, j); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (!moved && r < j && r > 0 && U.coeff(r - 1, j) == 0.0) {
        t.emplace_back(r - 1, j, 0.01 * it.value());  // (r, j) -> (r - 1, j)
        moved = true;
      } else {
        t.emplace_back(r, j, it.value());
      }
    }
  ASSERT_TRUE(moved);
  SparseMat U3(n, n);
  U3.setFromTriplets(t.begin(), t.end());
  ASSERT_EQ(U3.nonZeros(), U.nonZeros());
  ASSERT_TRUE(f.factorize(U3));
  EXPECT_EQ(f.analysis_count(), 2);
  EXPECT_TRUE(f.prepermuted());
  const VecX b3 = U3.selfadjointView<Eigen::Upper>() * ref.x;
  EXPECT_LT((f.solve(b3) - ref.x).norm(), 1e-10 * ref.x.norm());
  expect_failure_names_the_unknown(A, CholmodFactor::Method::supernodal);
}

TEST(CholmodFactor, ShiftedFactorisationEqualsTheFormedMatrixBitForBit) {
  // factorize_shifted(K, s, M) writes K - s M into the stored matrix without forming it when
  // K and M share a pattern; the factor and its solves equal those of the formed matrix.
  const SparseMat K = random_spd(300, 4, 0.5, 51);
  SparseMat M = K;  // same compressed pattern, other values
  for (int k = 0; k < M.nonZeros(); ++k) M.valuePtr()[k] = 0.01 * (k % 7) + 0.1;
  const double s = 0.37;
  const VecX b = random_vec(300, 53);
  for (const CholmodFactor::Kind kind : {CholmodFactor::Kind::llt, CholmodFactor::Kind::ldlt}) {
    CholmodFactor formed(kind), shifted(kind);
    const SparseMat A = (K - s * M).triangularView<Eigen::Upper>();
    const bool ok = formed.compute(A);
    ASSERT_EQ(shifted.factorize_shifted(K, s, M), ok);
    ASSERT_EQ(shifted.factorize_shifted(K, 2.0 * s, M),
              formed.compute(SparseMat((K - 2.0 * s * M).triangularView<Eigen::Upper>())));
    EXPECT_EQ(shifted.analysis_count(), 1);  // the second shift kept the analysis
    ASSERT_TRUE(formed.ok());
    EXPECT_TRUE(shifted.solve(b) == formed.solve(b));
    if (kind == CholmodFactor::Kind::ldlt) {
      EXPECT_EQ(shifted.negative_pivots(), formed.negative_pivots());
    }
  }
  // M on another pattern (a diagonal): the matrix is formed, with the same result.
  SparseMat D(300, 300);
  D.setIdentity();
  CholmodFactor formed(CholmodFactor::Kind::ldlt), shifted(CholmodFactor::Kind::ldlt);
  ASSERT_TRUE(formed.compute(SparseMat((K - 3.0 * D).triangularView<Eigen::Upper>())));
  ASSERT_TRUE(shifted.factorize_shifted(K, 3.0, D));
  EXPECT_TRUE(shifted.solve(b) == formed.solve(b));
  EXPECT_GT(shifted.negative_pivots(), 0);
  EXPECT_EQ(shifted.negative_pivots(), formed.negative_pivots());
}

TEST(CholmodFactor, NegativePivotsCountTheEigenvaluesBelowTheShift) {
  // Sturm count on the fixed-free chain (k = m = 1): lambda_j = 4 sin^2((2j-1) pi / (4n+2)).
  const int n = 60;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, i + 1 < n ? 2.0 : 1.0);
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -1.0);
      t.emplace_back(i + 1, i, -1.0);
    }
  }
  SparseMat K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  SparseMat I(n, n);
  I.setIdentity();
  const double pi = 3.14159265358979323846;
  auto lambda = [&](int j) {
    const double s = std::sin((2.0 * j - 1.0) * pi / (4.0 * n + 2.0));
    return 4.0 * s * s;
  };
  CholmodFactor f(CholmodFactor::Kind::ldlt);
  for (int below : {0, 1, 2, 7, 30, 59, 60}) {
    // s halfway between lambda_below and lambda_{below + 1}
    const double lo = below == 0 ? -1.0 : lambda(below);
    const double hi = below == n ? 5.0 : lambda(below + 1);
    const double s = 0.5 * (lo + hi);
    const SparseMat A = K - s * I;
    ASSERT_TRUE(f.factorize(A)) << "s = " << s;
    EXPECT_EQ(f.negative_pivots(), below) << "s = " << s;
  }
  EXPECT_EQ(f.analysis_count(), 1);
  CholmodFactor llt(CholmodFactor::Kind::llt);
  ASSERT_TRUE(llt.compute(K));
  EXPECT_EQ(llt.negative_pivots(), -1);  // only an L D L' factor has a D to count
  EXPECT_EQ(llt.companion_ldlt().kind(), CholmodFactor::Kind::ldlt);
  EXPECT_EQ(&llt.companion_ldlt(), &llt.companion_ldlt());  // kept, not re-created
}

TEST(CholmodFactor, LdltRefusesSplitSolves) {
  const SparseMat A = random_spd(5, 2, 1.0, 12);
  CholmodFactor f(CholmodFactor::Kind::ldlt);
  ASSERT_TRUE(f.compute(A));
  VecX x = VecX::Ones(5), y(5);
  EXPECT_THROW(f.apply_Linv_P(x.data(), y.data()), std::logic_error);
}

TEST(CholmodFactor, MovedToAndMovedFromObjectsWork) {
  const int n = 150;
  const SparseMat A = random_spd(n, 3, 0.5, 13);
  const VecX b = random_vec(n, 14);
  CholmodFactor a(CholmodFactor::Kind::llt);
  ASSERT_TRUE(a.compute(A));
  const VecX xa = a.solve(b);

  CholmodFactor b2(std::move(a));  // move construction keeps the factorisation
  EXPECT_TRUE(b2.ok());
  EXPECT_LT((b2.solve(b) - xa).norm(), 1e-14 * xa.norm());

  CholmodFactor c(CholmodFactor::Kind::ldlt);
  c = std::move(b2);  // move assignment, also of the kind
  EXPECT_EQ(c.kind(), CholmodFactor::Kind::llt);
  EXPECT_LT((c.solve(b) - xa).norm(), 1e-14 * xa.norm());

  // Moved-from objects are empty and usable again.
  EXPECT_FALSE(a.analyzed());  // NOLINT(bugprone-use-after-move)
  EXPECT_FALSE(a.ok());
  EXPECT_THROW(a.solve(b), NumericalError);
  const SparseMat A2 = random_spd(n, 4, 0.5, 15);
  ASSERT_TRUE(a.compute(A2));
  EXPECT_LT(rel_residual(A2, a.solve(b), b), 1e-12);
  ASSERT_TRUE(b2.compute(A));  // NOLINT(bugprone-use-after-move)
  EXPECT_LT(rel_residual(A, b2.solve(b), b), 1e-12);
}

TEST(CholmodFactor, OneObjectPerThread) {
  const int n = 500;
  const int threads = 4;
  std::vector<double> residual(threads, 1.0);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([t, n, &residual]() {
      CholmodFactor f(t % 2 == 0 ? CholmodFactor::Kind::llt : CholmodFactor::Kind::ldlt);
      double worst = 0.0;
      SparseMat A = random_spd(n, 4, 0.5, 100 + t);
      for (int rep = 0; rep < 20; ++rep) {
        A.coeffRef(rep, rep) += 1.0;  // same pattern, new values
        if (!f.factorize(A)) return;
        const VecX b = random_vec(n, 200 + rep);
        worst = std::max(worst, rel_residual(A, f.solve(b), b));
      }
      residual[t] = worst;
    });
  }
  for (auto& th : pool) th.join();
  for (int t = 0; t < threads; ++t) EXPECT_LT(residual[t], 1e-12) << "thread " << t;
}

TEST(CholmodFactor, RejectsNonSquare) {
  SparseMat A(3, 4);
  CholmodFactor f;
  EXPECT_THROW(f.analyze(A), InputError);
}

}  // namespace
}  // namespace pkmfe
