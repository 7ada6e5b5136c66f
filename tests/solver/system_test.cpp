/// System: DOF map, descriptions, constraint summary, warnings and option checks.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/system.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::cantilever;

TEST(System, DofMapAndDescriptions) {
  Model m = cantilever(1.0, 2);  // nodes root, tip, beam.1
  RigidBody b;
  b.name = "mass";
  b.mass = 1.0;
  b.com = Vec3(1.1, 0, 0);
  b.nodes = {*m.find_node("tip")};
  m.add_rigid_body(b);
  System sys(m);
  EXPECT_EQ(sys.full_dofs(), 6 * 3 + 6);
  // Root clamped (6) and the tip attached to the body (6) are eliminated.
  EXPECT_EQ(sys.reduced_dofs(), sys.full_dofs() - 12);
  EXPECT_EQ(sys.constraints().rows, 12);
  EXPECT_EQ(sys.constraints().redundant, 0);
  EXPECT_EQ(sys.describe(sys.dof(DofOwner::node(1), 2)), "node tip uz");
  EXPECT_EQ(sys.describe(sys.dof(DofOwner::body(0), 5)), "body mass rz");
  // T maps z to x: the expanded zero vector is zero, T has full column rank.
  EXPECT_EQ(sys.T().rows(), sys.full_dofs());
  EXPECT_EQ(sys.T().cols(), sys.reduced_dofs());
  const MatX T = MatX(sys.T());
  EXPECT_EQ(Eigen::FullPivLU<MatX>(T).rank(), sys.reduced_dofs());
}

TEST(System, WarnsAboutOverRefinedMembers) {
  EXPECT_TRUE(System(cantilever(1.0, 40)).warnings().empty());
  Model fine = cantilever(1.0, 1500);
  const System sys(fine);
  ASSERT_EQ(sys.warnings().size(), 1u);
  EXPECT_NE(sys.warnings()[0].find("beam 'beam'"), std::string::npos);
}

TEST(System, RejectsBadOptions) {
  Model m = cantilever(1.0, 1);
  SystemOptions o;
  o.rank_tolerance = 0.0;
  EXPECT_THROW(System(m, o), InputError);
  o = SystemOptions{};
  o.pivot_threshold = 1.5;
  EXPECT_THROW(System(m, o), InputError);
}

}  // namespace
}  // namespace pkmfe
