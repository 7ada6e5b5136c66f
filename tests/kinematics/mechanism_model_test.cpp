/// The elastic model at a pose: the same structure at every pose (System::refill), the same
/// model as the Stewart family builds at the pose (two constructions against each other), and
/// sweeps on a mechanism whose results do not depend on the thread count.
#include <gtest/gtest.h>

#include <pkmfe/kinematics/mechanism_family.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/studies/sweep.hpp>

#include "test_mechanisms.hpp"

namespace pkmfe {
namespace {

VecX frequencies(const Model& m) {
  System sys(m, SystemOptions{});
  EigenOptions eo;
  eo.modes = 8;
  const ModalResult r = solve_modal(sys, eo);
  EXPECT_TRUE(r.ok()) << r.message;
  return r.frequencies_hz;
}

TEST(MechanismModel, StewartPosedModelEqualsTheFamilyModel) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = testing::family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  const Pose p = Pose::from_rpy(Vec3(0.006, -0.004, 0.258), -0.03, 0.04, 0.06);
  const Model a = mech->build(p), b = fam->build(p);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t i = 0; i < a.nodes().size(); ++i)
    EXPECT_LE((a.nodes()[i].x - b.nodes()[i].x).norm(), 1e-11) << a.nodes()[i].name;
  for (std::size_t j = 0; j < a.joints().size(); ++j)
    for (std::size_t k = 0; k < a.joints()[j].axes.size(); ++k)
      EXPECT_LE((a.joints()[j].axes[k].normalized() - b.joints()[j].axes[k].normalized()).norm(),
                1e-10)
          << a.joints()[j].name;
  EXPECT_LE((a.bodies()[1].inertia - b.bodies()[1].inertia).norm(), 1e-14);
  // Circular tubes: the beams' roll does not matter, so the frequencies agree.
  const VecX fa = frequencies(a), fb = frequencies(b);
  EXPECT_LE(((fa - fb).array() / fb.array()).abs().maxCoeff(), 1e-9);
}

TEST(MechanismModel, SameStructureAtEveryPose) {
  const testing::FourBar fb;
  const MechanismFamily mech(fb.model(), fb.spec());
  Model m = mech.build(mech.home_pose());
  System sys(m, SystemOptions{});
  const Pose p = Pose::from_rotation_z(Vec3(0.3, 0.1, 0), 0.3);
  mech.update(m, p);
  sys.refill(m);
  EXPECT_EQ(sys.rebuilds(), 0);
  EigenOptions eo;
  eo.modes = 6;
  const ModalResult refilled = solve_modal(sys, eo);
  ASSERT_TRUE(refilled.ok()) << refilled.message;
  const VecX fresh = frequencies(mech.build(p)).head(6);
  EXPECT_LE(((refilled.frequencies_hz - fresh).array() / fresh.array()).abs().maxCoeff(), 1e-9);
  // The rocker turned by 0.3 rad, the coupler's beams turned with it (their local z stays z).
  const RigidBody& rocker = m.bodies()[*m.find_body("rocker")];
  const Mat3 I0 = fb.model().bodies()[1].inertia;
  const Mat3 R = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  EXPECT_LE((rocker.inertia - R * I0 * R.transpose()).norm(), 1e-15);
}

TEST(MechanismModel, SweepDoesNotDependOnThreads) {
  const testing::FourBar fb;
  const MechanismFamily mech(fb.model(), fb.spec());
  SweepGrid grid;
  const Vec3 c = mech.home_pose().position;
  grid.x = {c.x(), c.x(), 1.0};
  grid.y = {c.y(), c.y(), 1.0};
  grid.z = {c.z(), c.z(), 1.0};
  grid.rotations_z = {-0.3, -0.15, 0.0, 0.2, 0.5, 2.0};  // rocker range: [-0.368, 0.767] rad
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SweepResult a = run_sweep(mech, grid, one), b = run_sweep(mech, grid, two);
  ASSERT_EQ(a.points.size(), 6u);
  EXPECT_EQ(a.reachable, 5);
  EXPECT_FALSE(a.points[5].reachable);
  EXPECT_NE(a.points[5].reason.find("no convergence"), std::string::npos);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_EQ(a.points[i].reachable, b.points[i].reachable);
    if (!a.points[i].reachable) continue;
    ASSERT_TRUE(a.points[i].ok()) << a.points[i].message;
    EXPECT_EQ(a.points[i].frequencies_hz, b.points[i].frequencies_hz);  // bit for bit
    EXPECT_EQ(a.points[i].kmin, b.points[i].kmin);
  }
}

/// Family::update turns the beams' local axes with their links, as build() at the pose does:
/// a rectangular section's stiffness in a sweep cell is that of `pkmfe solve` at the same pose.
TEST(MechanismModel, UpdateTurnsTheBeamsLocalAxes) {
  const auto fam = make_family("schonflies_4leg");
  const auto mech = testing::family_as_mechanism(*fam, {"x", "y", "z", "rz"});
  const Model home = mech->build(mech->home_pose());
  Model model = home;
  Pose p = mech->home_pose();
  p.position += Vec3(0.05, -0.04, 0.03);
  mech->update(model, p);
  const Model built = mech->build(p);
  double turned = 0.0;
  for (std::size_t e = 0; e < model.beams().size(); ++e) {
    EXPECT_EQ(model.beams()[e].orientation.up, built.beams()[e].orientation.up) << e;
    turned =
        std::max(turned, (built.beams()[e].orientation.up - home.beams()[e].orientation.up).norm());
  }
  EXPECT_GT(turned, 1e-3);  // the pose turns some links: the check is not vacuous
}

}  // namespace
}  // namespace pkmfe
