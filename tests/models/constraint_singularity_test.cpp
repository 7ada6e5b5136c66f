/// Constraint singularities (docs/indices.md): the families' constraint wrenches against the
/// solver's free motions of the rigid mechanism (reciprocal, complementary ranks), the Delta's
/// constraint-singular pose (all rods vertical: the platform gains the rotation about z, even
/// with the actuators held), and families where they cannot occur.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/delta.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/models/pus6.hpp>
#include <pkmfe/models/rrr3_planar.hpp>
#include <pkmfe/models/schonflies_4leg.hpp>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::platform_twist;
using testing::rank_of;

/// Platform twists (6 x k) of the free modes of `family`'s model at `pose` (links stiffened by
/// `scale` through the family's Young's moduli is the caller's business).
MatX free_twists(const Family& family, const Pose& pose) {
  const Model m = family.build(pose);
  System sys(m);
  const MobilityResult mob = analyse_mobility(sys);
  MatX t(6, mob.free.size());
  for (std::size_t c = 0; c < mob.free.size(); ++c)
    t.col(c) = platform_twist(sys, m, family.platform_body(m), pose.position, mob.free[c].x);
  return t;
}

/// The reciprocal product of wrenches W (6 x c) with twists T (6 x k): W_f . v + W_m . w.
MatX reciprocal(const MatX& W, const MatX& T) { return W.transpose() * T; }

Delta rigid_delta(int mode) {
  Delta f;
  f.set_parameter("actuator_mode", mode);
  f.set_parameter("arm_youngs_modulus", 1e3 * f.parameter("arm_youngs_modulus"));
  f.set_parameter("rod_youngs_modulus", 1e3 * f.parameter("rod_youngs_modulus"));
  return f;
}

KinematicIndices indices_at(const Family& f, const Pose& pose) {
  const Model m = f.build(f.home_pose());
  return pose_kinematics(f, pose, m);
}

// Passive actuators, rigid links: the solver's free platform twists are exactly the motions the
// three couples allow (reciprocal to them, ranks 3 + 3 = 6), at home and off it.
TEST(ConstraintSingularity, DeltaCouplesAreReciprocalToTheSolversFreeTwists) {
  const Delta f = rigid_delta(0);
  for (const Vec3& x : {Vec3(0, 0, -0.8), Vec3(0.15, 0.1, -0.85), Vec3(-0.1, 0.12, -0.9)}) {
    const Pose pose = Pose::from_rotation_z(x, 0.0);
    const auto W = f.constraint_wrenches(pose);
    ASSERT_TRUE(W.has_value());
    const MatX T = free_twists(f, pose);
    ASSERT_EQ(T.cols(), 3);
    EXPECT_LT(reciprocal(*W, T).cwiseAbs().maxCoeff(), 1e-9 * T.cwiseAbs().maxCoeff());
    EXPECT_EQ(rank_of(*W, 1e-9), 3);
    const KinematicIndices k = indices_at(f, pose);
    ASSERT_TRUE(k.ok()) << k.message;
    EXPECT_TRUE(k.constraint_available);
    EXPECT_GT(k.measures.constraint_distance, 0.5);
    EXPECT_FALSE(k.measures.constraint_singular);
  }
}

// Platform radius = base radius + arm length: at z = -0.8 the arms are horizontal and all six
// rods vertical, so the three couples e_i x (-z) are horizontal (rank 2): distance 0, flagged.
// The solver agrees: with passive actuators the rigid model has mobility 4, the fourth twist
// being the rotation about z (outside the task space); with held actuators the platform still
// turns about z, and it also translates in x and y (mobility 3): all rows of J_inv are along z
// there, so the pose is a direct (type 2) singularity as well, but not a type 1 one.
TEST(ConstraintSingularity, DeltaWithVerticalRodsGainsTheRotationAboutZ) {
  for (int mode : {0, 1}) {
    Delta f = rigid_delta(mode);
    f.set_parameter("platform_radius", 0.55);
    const Pose pose = Pose::from_rotation_z(Vec3(0, 0, -0.8), 0.0);
    ASSERT_TRUE(f.inverse_kinematics(pose).reachable) << f.inverse_kinematics(pose).reason;
    const auto W = f.constraint_wrenches(pose);
    ASSERT_TRUE(W.has_value());
    EXPECT_EQ(rank_of(*W, 1e-9), 2);
    EXPECT_LT(constraint_distance(*W, 3, std::nan("")), 1e-12);
    const MatX T = free_twists(f, pose);
    ASSERT_EQ(T.cols(), mode == 0 ? 4 : 3) << "actuator_mode " << mode;
    // The free twists contain the pure rotation about z: its projection on them is complete.
    Vec6 wz = Vec6::Zero();
    wz(5) = 1.0;
    const Eigen::JacobiSVD<MatX> svd(T, Eigen::ComputeThinU);
    const MatX U = svd.matrixU().leftCols(rank_of(T, 1e-9));
    EXPECT_NEAR((U * (U.transpose() * wz)).norm(), 1.0, 1e-9);
    EXPECT_LT(reciprocal(*W, T).cwiseAbs().maxCoeff(), 1e-9 * T.cwiseAbs().maxCoeff());
    if (mode == 0) {
      const KinematicIndices k = indices_at(f, pose);
      ASSERT_TRUE(k.ok()) << k.message;
      EXPECT_TRUE(k.measures.constraint_singular);
      EXPECT_TRUE(k.measures.direct_singular);
      EXPECT_FALSE(k.measures.inverse_singular);
      EXPECT_TRUE(k.measures.singular());
    }
  }
}

// Near the singular pose the distance falls continuously: it is the sine-like measure of how
// far the couples are from coplanar (smaller for a nearer platform radius).
TEST(ConstraintSingularity, DeltaDistanceFallsTowardsTheVerticalRods) {
  double last = 2.0;
  for (double r : {0.05, 0.25, 0.45, 0.53, 0.549}) {
    Delta f;
    f.set_parameter("platform_radius", r);
    const auto W = f.constraint_wrenches(Pose::from_rotation_z(Vec3(0, 0, -0.8), 0.0));
    ASSERT_TRUE(W.has_value()) << r;
    const double d = constraint_distance(*W, 3, std::nan(""));
    EXPECT_LT(d, last) << r;
    last = d;
  }
  EXPECT_LT(last, 0.01);
}

// Where constraint singularities cannot occur: the 6-dof families need no constraint (distance
// 1, also at the 6-PUS's direct singularity of Ch.18 sec 4), the Schoenflies couples and the
// planar family's out-of-plane wrenches keep their rank at every pose, and all are reciprocal
// to the task twists.
TEST(ConstraintSingularity, CannotOccurInTheOtherFamilies) {
  Pus6 ex;
  ex.set_parameter("geometry", 1);
  const KinematicReference ref =
      kinematic_reference(ex, ex.home_pose(), std::vector<ActuatorKind>(6, ActuatorKind::linear));
  const KinematicIndices k6 = kinematic_indices(ex, ex.home_pose(), ref);
  ASSERT_TRUE(k6.ok()) << k6.message;
  EXPECT_TRUE(k6.measures.direct_singular);
  EXPECT_EQ(k6.measures.constraint_distance, 1.0);
  EXPECT_FALSE(k6.measures.constraint_singular);
  for (const char* name : {"stewart_6ups", "pus6"}) {
    const auto f = make_family(name);
    const KinematicIndices k = indices_at(*f, f->home_pose());
    EXPECT_EQ(k.measures.constraint_distance, 1.0) << name;
    EXPECT_EQ(k.constraint_wrenches.cols(), 0);
  }
  Schonflies4Leg s;
  Rrr3Planar p;
  for (const Family* f : std::vector<const Family*>{&s, &p}) {
    const Pose home = f->home_pose();
    for (const double step : {0.0, 0.02, -0.03}) {
      VecX dx = VecX::Constant(f->dof(), step);
      const Pose pose = f->displaced(home, dx);
      const auto W = f->constraint_wrenches(pose);
      ASSERT_TRUE(W.has_value()) << f->name();
      EXPECT_LT(reciprocal(*W, f->task_basis()).cwiseAbs().maxCoeff(), 1e-15) << f->name();
      const KinematicIndices k = indices_at(*f, pose);
      ASSERT_TRUE(k.ok()) << f->name() << ": " << k.message;
      EXPECT_NEAR(k.measures.constraint_distance, 1.0, 1e-12) << f->name();
    }
  }
}

TEST(ConstraintSingularity, DistanceOfSimpleWrenchSets) {
  MatX W = MatX::Zero(6, 2);
  W(3, 0) = 1.0;
  W(4, 1) = 2.0;  // normalised first
  EXPECT_NEAR(constraint_distance(W, 4, std::nan("")), 1.0, 1e-15);
  W(4, 1) = 0.0;
  W(3, 1) = 1.0;  // two parallel couples: rank 1
  EXPECT_LT(constraint_distance(W, 4, std::nan("")), 1e-15);
  EXPECT_EQ(constraint_distance(MatX(6, 1), 4, 1.0), 0.0);  // fewer wrenches than needed
  EXPECT_EQ(constraint_distance(MatX(6, 0), 6, 1.0), 1.0);
  EXPECT_THROW(constraint_distance(MatX::Zero(5, 2), 4, 1.0), InputError);
}

}  // namespace
}  // namespace pkmfe
