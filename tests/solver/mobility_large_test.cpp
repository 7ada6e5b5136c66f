/// The null-space analysis of large models (block inverse iteration on the regularised factor
/// of the scaled Gram matrix) against the dense eigen solve, and on a nearly singular structure.
#include <gtest/gtest.h>

#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/mobility.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

/// Three members of `per` elements each along x (1 m), clamped at the root, with a revolute
/// joint "hinge" about z between the second and the third, and a free spherical joint "ball"
/// holding a fourth member hanging from the tip: mobility 1 + 3.
Model hinged_chain(int per) {
  Model m;
  int prev = m.add_node("n0", Vec3::Zero());
  m.add_support(prev, testing::all_fixed());
  auto joint = [&](const char* name, JointType type, int a, int b) {
    Joint j;
    j.name = name;
    j.type = type;
    if (type == JointType::revolute) j.axes = {Vec3(0, 0, 1)};
    j.node_a = a;
    j.node_b = b;
    m.add_joint(j);
  };
  for (int k = 1; k <= 3; ++k) {
    const int next = m.add_node("n" + std::to_string(k), Vec3(k / 3.0, 0, 0));
    m.add_beam("m" + std::to_string(k), prev, next, testing::test_section(), testing::steel(), per);
    prev = next;
    if (k == 2) {
      const int h = m.add_node("h", Vec3(2 / 3.0, 0, 0));
      joint("hinge", JointType::revolute, prev, h);
      prev = h;
    }
  }
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int e = m.add_node("e", Vec3(1, 0, -0.3));
  joint("ball", JointType::spherical, prev, b);
  m.add_beam("pendulum", b, e, testing::test_section(), testing::steel(), per);
  return m;
}

/// Orthonormal basis of the span of the free directions.
MatX span_of(const MobilityResult& r) {
  MatX N(r.free.at(0).x.size(), static_cast<int>(r.free.size()));
  for (std::size_t k = 0; k < r.free.size(); ++k) N.col(static_cast<int>(k)) = r.free[k].x;
  Eigen::ColPivHouseholderQR<MatX> qr(N);
  return MatX(qr.householderQ()).leftCols(qr.rank());
}

// A mid-size mechanism (4 x 40 elements: about 1000 unknowns, above the dense limit): the
// sparse path finds the same mobility and the same null space as the dense solve.
TEST(MobilityLarge, SparsePathMatchesTheDenseSolveOnAMechanism) {
  const Model m = hinged_chain(40);
  System sys(m);
  ASSERT_GT(sys.reduced_dofs(), 400);
  MobilityOptions dense;
  dense.dense_max_unknowns = 1 << 20;
  const MobilityResult a = analyse_mobility(sys, dense);
  const MobilityResult b = analyse_mobility(sys);  // sparse
  ASSERT_EQ(a.mobility, 4) << a.summary();
  ASSERT_EQ(b.mobility, 4) << b.summary();
  const MatX Qa = span_of(a), Qb = span_of(b);
  ASSERT_EQ(Qa.cols(), 4);
  ASSERT_EQ(Qb.cols(), 4);
  EXPECT_LT((Qb - Qa * (Qa.transpose() * Qb)).norm(), 1e-8);
  EXPECT_LT((Qa - Qb * (Qb.transpose() * Qa)).norm(), 1e-8);
  EXPECT_NE(b.summary().find("joint hinge"), std::string::npos) << b.summary();
  EXPECT_NE(b.summary().find("joint ball"), std::string::npos) << b.summary();
}

// A 1 m cantilever over-refined into 5000 elements: its L L' is nearly singular (rcond below
// 1e-13, so mobility_of runs the null-space analysis), yet it is a structure.
TEST(MobilityLarge, NearlySingularStiffCantileverHasMobilityZero) {
  const Model m = testing::cantilever(1.0, 5000);
  System sys(m);
  const CholmodFactor& F = sys.stiffness_factor();
  ASSERT_TRUE(F.ok());
  EXPECT_LT(F.rcond(), 1e-13);
  EXPECT_EQ(mobility_of(sys).mobility, 0);
  // The same member unsupported: its six rigid-body motions, and nothing else.
  Model free;
  free.add_beam("beam", free.add_node("a", Vec3::Zero()), free.add_node("b", Vec3(1, 0, 0)),
                testing::test_section(), testing::steel(), 5000);
  System fs(free);
  EXPECT_EQ(analyse_mobility(fs).mobility, 6);
}

TEST(MobilityLarge, OptionsRejectANegativeDenseLimit) {
  MobilityOptions o;
  o.dense_max_unknowns = -1;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace pkmfe
