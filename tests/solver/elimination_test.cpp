/// Exact constraint elimination against an independent Lagrange-multiplier (saddle-point)
/// solve, and refill at a new pose against a fresh build.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <random>

#include "random_models.hpp"
#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::random_model;

TEST(Elimination, EqualsLagrangeMultiplierSolveOnRandomClosedLoops) {
  int tested = 0;
  for (unsigned seed = 1; seed < 60 && tested < 6; ++seed) {
    Model m = random_model(seed);
    System sys(m);
    if (analyse_mobility(sys).mobility != 0) continue;
    ++tested;
    EXPECT_EQ(sys.constraints().redundant, 3) << "seed " << seed;
    const StaticResult r = solve_static(sys, m.load_cases()[0]);
    ASSERT_TRUE(r.ok()) << r.message;
    // Saddle point [K C'; C 0] [x; l] = [f; 0] over the full unknowns, all rows (the redundant
    // ones make it singular but consistent: minimum-norm solution, x unique).
    const auto& rows = sys.constraint_rows();
    const int n = sys.full_dofs(), nr = static_cast<int>(rows.size());
    // Constraint rows scaled to the stiffness so that the saddle matrix is well balanced.
    MatX A = MatX::Zero(n + nr, n + nr);
    A.topLeftCorner(n, n) = MatX(sys.K_full());
    const double s = A.topLeftCorner(n, n).cwiseAbs().maxCoeff();
    for (int i = 0; i < nr; ++i)
      for (const auto& t : rows[i].terms) {
        A(n + i, t.first) += s * t.second;
        A(t.first, n + i) += s * t.second;
      }
    VecX rhs = VecX::Zero(n + nr);
    rhs.head(n) = sys.load_vector(m.load_cases()[0]);
    const VecX sol = A.completeOrthogonalDecomposition().solve(rhs);
    const VecX xl = sol.head(n);
    EXPECT_LT((xl - r.x).norm(), 1e-8 * r.x.norm()) << "seed " << seed;
    EXPECT_LT((A * sol - rhs).norm(), 1e-8 * rhs.norm());
  }
  EXPECT_GE(tested, 3);
}

/// Applies a rigid motion x -> R x + t to every position, axis and inertia of a model.
void move_rigidly(const Model& src, Model& dst, const Mat3& R, const Vec3& t) {
  for (std::size_t i = 0; i < src.nodes().size(); ++i)
    dst.set_node_position(static_cast<int>(i), R * src.nodes()[i].x + t);
  for (std::size_t j = 0; j < src.joints().size(); ++j) {
    std::vector<Vec3> axes;
    for (const auto& a : src.joints()[j].axes) axes.push_back(R * a);
    dst.set_joint_axes(static_cast<int>(j), axes);
  }
  for (std::size_t b = 0; b < src.bodies().size(); ++b) {
    const RigidBody& body = src.bodies()[b];
    dst.set_body_inertial(static_cast<int>(b), body.mass, R * body.com + t,
                          R * body.inertia * R.transpose());
  }
}

// Refill at a rigidly moved pose equals a fresh build there, and the frequencies are those of
// the original pose (invariance).
TEST(Elimination, RefillAtANewPoseEqualsAFreshBuild) {
  for (unsigned seed = 1; seed < 40; ++seed) {
    Model m = random_model(seed);
    System sys(m);
    if (analyse_mobility(sys).mobility != 0) continue;
    EigenOptions eo;
    eo.modes = 6;
    const ModalResult f0 = solve_modal(sys, eo);
    ASSERT_TRUE(f0.ok()) << f0.message;
    Model moved = m;
    // Beams keep their default orientation reference (global Z), which does not rotate with
    // the model: use a rotation about Z so that the sections rotate with it.
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
    move_rigidly(m, moved, R, Vec3(0.1, -0.2, 0.3));
    sys.refill(moved);
    EXPECT_EQ(sys.rebuilds(), 0);
    System fresh(moved);
    EXPECT_LT((MatX(sys.K()) - MatX(fresh.K())).norm(), 1e-9 * MatX(fresh.K()).norm());
    EXPECT_LT((MatX(sys.M()) - MatX(fresh.M())).norm(), 1e-9 * MatX(fresh.M()).norm());
    EXPECT_LT((MatX(sys.T()) - MatX(fresh.T())).norm(), 1e-9 * MatX(fresh.T()).norm());
    const ModalResult f1 = solve_modal(sys, eo);
    ASSERT_TRUE(f1.ok());
    for (int k = 0; k < 6; ++k)
      EXPECT_NEAR(f1.frequencies_hz(k), f0.frequencies_hz(k), 1e-7 * f0.frequencies_hz(k));
    return;
  }
  FAIL() << "no stiff random model drawn";
}

/// True if every column of `A` has strictly increasing row indices (sorted, no duplicates).
bool columns_sorted_and_unique(const SparseMat& A) {
  for (int j = 0; j < A.outerSize(); ++j)
    for (int k = A.outerIndexPtr()[j] + 1; k < A.outerIndexPtr()[j + 1]; ++k)
      if (A.innerIndexPtr()[k - 1] >= A.innerIndexPtr()[k]) return false;
  return true;
}

// The reduced K and M are T' K_full T and T' M_full T, stored in one compressed pattern that is
// symmetric, sorted, without duplicates, with every diagonal entry and every nonzero of both.
TEST(Elimination, ReducedMatricesAndTheirCommonPatternAreTKT) {
  int tested = 0;
  for (unsigned seed = 1; seed < 30; ++seed) {
    const Model m = random_model(seed);
    const System sys(m);
    ++tested;
    const SparseMat& K = sys.K();
    const SparseMat& M = sys.M();
    ASSERT_TRUE(K.isCompressed() && M.isCompressed());
    ASSERT_EQ(K.nonZeros(), M.nonZeros());
    EXPECT_TRUE(std::equal(K.outerIndexPtr(), K.outerIndexPtr() + K.cols() + 1, M.outerIndexPtr()));
    EXPECT_TRUE(std::equal(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros(), M.innerIndexPtr()));
    EXPECT_TRUE(columns_sorted_and_unique(K)) << "seed " << seed;
    const SparseMat T = sys.T();
    const MatX Kx = MatX(SparseMat(T.transpose() * sys.K_full() * T));
    const MatX Mx = MatX(SparseMat(T.transpose() * sys.M_full() * T));
    EXPECT_LE((MatX(K) - Kx).norm(), 1e-12 * Kx.norm()) << "seed " << seed;
    EXPECT_LE((MatX(M) - Mx).norm(), 1e-12 * Mx.norm()) << "seed " << seed;
    MatX stored = MatX::Zero(K.rows(), K.cols());
    for (int j = 0; j < K.outerSize(); ++j)
      for (SparseMat::InnerIterator it(K, j); it; ++it) stored(it.row(), j) = 1.0;
    EXPECT_EQ(stored, stored.transpose()) << "seed " << seed;
    for (int i = 0; i < K.rows(); ++i) {
      EXPECT_EQ(stored(i, i), 1.0) << "seed " << seed;
    }
    for (int j = 0; j < K.cols(); ++j)
      for (int i = 0; i < K.rows(); ++i) {
        if (Kx(i, j) != 0.0 || Mx(i, j) != 0.0) {
          EXPECT_EQ(stored(i, j), 1.0) << "seed " << seed << " (" << i << ", " << j << ")";
        }
      }
  }
  EXPECT_GE(tested, 20);
}

TEST(Elimination, RefillRejectsAnotherStructure) {
  Model a = testing::cantilever(1.0, 2);
  Model b = testing::cantilever(1.0, 3);
  System sys(a);
  EXPECT_THROW(sys.refill(b), InputError);
}

}  // namespace
}  // namespace pkmfe
