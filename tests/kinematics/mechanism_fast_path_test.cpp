/// The fast position analysis (sparse LU of a square subset of the loop equations, per-thread
/// memory of solved poses, the model moved in place) against the dense reference (the complete
/// orthogonal decomposition at every Newton iteration, a fresh Model per pose): same
/// configurations to 1e-12, same outcomes and messages where the pose is unreachable.
#include <gtest/gtest.h>

#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/mechanism_data.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>
#include <random>
#include <thread>

#include "test_mechanisms.hpp"

namespace pkmfe {
namespace {

using testing::family_as_mechanism;
using testing::FourBar;

std::vector<Pose> random_poses(const Pose& home, double dx, double da, bool full, int n) {
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = home.position + dx * Vec3(u(gen), u(gen), u(gen));
    const double a = da * u(gen), b = da * u(gen), c = da * u(gen);
    out.push_back(full ? Pose::from_rpy(p, a, b, c) : Pose::from_rotation_z(p, c));
  }
  return out;
}

PositionResult dense_inverse(const Mechanism& m, const Pose& p) {
  const detail::DenseReference dense;
  return m.inverse(p);
}

PositionResult dense_forward(const Mechanism& m, const VecX& q) {
  const detail::DenseReference dense;
  return m.forward(q);
}

/// Largest difference of two configurations: link origins (m) and rotations.
double configuration_gap(const LinkPoses& a, const LinkPoses& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.origin.size(); ++k) {
    worst = std::max(worst, (a.origin[k] - b.origin[k]).cwiseAbs().maxCoeff());
    worst = std::max(worst, (a.rotation[k] - b.rotation[k]).cwiseAbs().maxCoeff());
  }
  return worst;
}

void expect_same_as_dense(const Mechanism& m, const std::vector<Pose>& poses, int min_ok) {
  int ok = 0, fallbacks = 0;
  for (const Pose& p : poses) {
    const int before = detail::dense_fallbacks();
    const PositionResult fast = m.inverse(p);
    const bool fell_back = detail::dense_fallbacks() > before;
    const PositionResult dense = dense_inverse(m, p);
    ASSERT_EQ(fast.status, dense.status) << fast.message << " | " << dense.message;
    EXPECT_EQ(fast.message, dense.message);
    if (!dense.ok()) continue;
    ++ok;
    fallbacks += fell_back ? 1 : 0;
    EXPECT_LE((fast.actuators - dense.actuators).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(configuration_gap(fast.links, dense.links), 1e-12);
  }
  EXPECT_GE(ok, min_ok);
  EXPECT_EQ(fallbacks, 0) << "reachable poses the sparse path did not solve";
}

TEST(MechanismFastPath, StewartInverseEqualsTheDenseReference) {
  const auto fam = make_family("stewart_6ups");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rx", "ry", "rz"});
  // Up to 3 cm and 0.15 rad from home: several path steps for some of them.
  expect_same_as_dense(mech->mechanism(), random_poses(fam->home_pose(), 0.03, 0.15, true, 40), 40);
}

TEST(MechanismFastPath, SchonfliesInverseEqualsTheDenseReference) {
  // 164 loop equations on 150 unknowns: the square subset leaves out redundant joint rows.
  const auto fam = make_family("schonflies_4leg");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rz"});
  expect_same_as_dense(mech->mechanism(), random_poses(fam->home_pose(), 0.15, 0.5, false, 30), 20);
}

TEST(MechanismFastPath, FourBarForwardInverseAndUnreachableAsDense) {
  const FourBar fb;
  const MechanismFamily mech(fb.model(), fb.spec());
  const Mechanism& m = mech.mechanism();
  for (double dq : {-0.6, -0.1, 0.3, 1.0, 4.0}) {  // 4 rad: past the crank's reach
    const PositionResult fast = m.forward(VecX::Constant(1, dq));
    const PositionResult dense = dense_forward(m, VecX::Constant(1, dq));
    ASSERT_EQ(fast.status, dense.status) << fast.message << " | " << dense.message;
    EXPECT_EQ(fast.message, dense.message);
    if (dense.ok()) {
      EXPECT_LE(configuration_gap(fast.links, dense.links), 1e-12);
    }
  }
  // Unreachable: the fast path gives up and the dense path's outcome and message are the result.
  const Pose far = Pose::from_rotation_z(Vec3(0.3, 0.1, 0), 2.0);
  const int before = detail::dense_fallbacks();
  const PositionResult fast = m.inverse(far), dense = dense_inverse(m, far);
  EXPECT_EQ(detail::dense_fallbacks(), before + 1);
  EXPECT_EQ(fast.status, Status::not_converged);
  EXPECT_EQ(fast.message, dense.message);
  EXPECT_EQ(fast.iterations, dense.iterations);
}

TEST(MechanismFastPath, InverseJacobianMatchesFiniteDifferencesOnTheSparsePath) {
  const auto fam = make_family("schonflies_4leg");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rz"});
  const Pose q = Pose::from_rotation_z(fam->home_pose().position + Vec3(0.04, 0.03, -0.02), -0.2);
  const MatX J = mech->inverse_jacobian(q);
  EXPECT_LE((J - mech->inverse_jacobian_fd(q, 1e-5)).cwiseAbs().maxCoeff(),
            1e-7 * J.cwiseAbs().maxCoeff());
  EXPECT_LE((J - fam->inverse_jacobian(q)).cwiseAbs().maxCoeff(),
            1e-9 * J.cwiseAbs().maxCoeff());  // the closed form
}

/// Family::update() (through build(), with the remembered analysis) moves the model as a fresh
/// dense analysis does, and the remembered analysis is the fresh one (also on another thread,
/// in another order). The inverse Jacobian on the sparse path equals the dense one.
TEST(MechanismFastPath, UpdateInPlaceEqualsAFreshBuild) {
  const auto fam = make_family("schonflies_4leg");
  const auto mech = family_as_mechanism(*fam, {"x", "y", "z", "rz"});
  Model model = mech->build(mech->home_pose());
  for (const Pose& p : random_poses(fam->home_pose(), 0.08, 0.3, false, 6)) {
    mech->update(model, p);
    const Model fresh = mech->mechanism().posed_model(dense_inverse(mech->mechanism(), p).links);
    ASSERT_EQ(model.nodes().size(), fresh.nodes().size());
    double gap = 0.0;
    for (std::size_t i = 0; i < model.nodes().size(); ++i)
      gap = std::max(gap, (model.nodes()[i].x - fresh.nodes()[i].x).cwiseAbs().maxCoeff());
    for (std::size_t b = 0; b < model.bodies().size(); ++b) {
      gap = std::max(gap, (model.bodies()[b].com - fresh.bodies()[b].com).cwiseAbs().maxCoeff());
      gap = std::max(gap, (model.bodies()[b].inertia - fresh.bodies()[b].inertia).norm() /
                              std::max(1e-30, fresh.bodies()[b].inertia.norm()));
    }
    for (std::size_t j = 0; j < model.joints().size(); ++j)
      for (std::size_t k = 0; k < model.joints()[j].axes.size(); ++k)
        gap = std::max(gap, (model.joints()[j].axes[k] - fresh.joints()[j].axes[k]).norm());
    EXPECT_LE(gap, 1e-12);
    // build() at the pose: the same numbers as the update, exactly.
    const Model built = mech->build(p);
    for (std::size_t i = 0; i < model.nodes().size(); ++i)
      EXPECT_EQ(model.nodes()[i].x, built.nodes()[i].x);
  }
  // Remembered results are a function of the pose alone: another thread, other order.
  const std::vector<Pose> ps = random_poses(fam->home_pose(), 0.08, 0.3, false, 6);
  std::vector<VecX> here, there(ps.size());
  for (const Pose& p : ps) here.push_back(mech->inverse_kinematics(p).q);
  std::thread other([&] {
    for (std::size_t i = ps.size(); i-- > 0;) there[i] = mech->inverse_kinematics(ps[i]).q;
  });
  other.join();
  for (std::size_t i = 0; i < ps.size(); ++i) EXPECT_EQ(here[i], there[i]);
  EXPECT_THROW(mech->update(model, Pose::from_rotation_z(Vec3(5, 5, 5), 0.0)), InputError);
  for (const Pose& p : ps) {
    const MatX fast = mech->inverse_jacobian(p);
    const detail::DenseReference dense;
    EXPECT_LE((fast - mech->inverse_jacobian(p)).cwiseAbs().maxCoeff(),
              1e-12 * fast.cwiseAbs().maxCoeff());
  }
}

}  // namespace
}  // namespace pkmfe
