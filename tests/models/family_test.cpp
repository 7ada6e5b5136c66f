/// The family interface: registry, parameter table and validation, poses, generic Jacobians.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/models/family.hpp>

#include "family_test_util.hpp"

namespace pkmfe {
namespace {

using testing::rel_diff;

TEST(Family, RegistryKnowsBothFamilies) {
  for (const std::string& n : family_names()) {
    const auto f = make_family(n);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->name(), n);
    EXPECT_FALSE(f->description().empty());
    EXPECT_EQ(static_cast<int>(f->task_coordinates().size()), f->dof());
    EXPECT_EQ(f->task_basis().rows(), 6);
    EXPECT_EQ(f->task_basis().cols(), f->dof());
    EXPECT_GE(static_cast<int>(f->actuated_joint_names().size()), f->dof());  // redundant: more
    const IkResult ik = f->inverse_kinematics(f->home_pose());
    EXPECT_TRUE(ik.reachable) << n << ": " << ik.reason;
  }
  try {
    make_family("delta_3rss");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("delta_3rss"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("stewart_6ups"), std::string::npos);
  }
}

TEST(Family, ParametersAreValidatedByName) {
  for (const std::string& n : family_names()) {
    auto f = make_family(n);
    for (const auto& q : f->parameters()) {
      EXPECT_EQ(q.value, q.default_value) << q.name;
      EXPECT_FALSE(q.unit.empty()) << q.name;
      EXPECT_FALSE(q.doc.empty()) << q.name;
    }
    auto expect_error = [&](const std::string& name, double v, const std::string& what) {
      try {
        f->set_parameter(name, v);
        ADD_FAILURE() << name << " = " << v << " accepted";
      } catch (const InputError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("'" + name + "'"), std::string::npos) << msg;
        EXPECT_NE(msg.find(what), std::string::npos) << msg;
      }
    };
    expect_error("no_such_parameter", 1.0, "unknown");
    expect_error("platform_mass", -1.0, "outside");
    expect_error("platform_mass", std::nan(""), "not finite");
    expect_error("actuator_mode", 1.5, "integer");
    expect_error("actuator_mode", 3, "outside");
    const double old = f->parameter("platform_mass");
    f->set_parameter("platform_mass", 2 * old);
    EXPECT_EQ(f->parameter("platform_mass"), 2 * old);
    f->reset_parameters();
    EXPECT_EQ(f->parameter("platform_mass"), old);
  }
  // Cross-parameter consistency: rejected, naming the parameter, old value kept.
  auto s = make_family("stewart_6ups");
  const double lmin = s->parameter("leg_length_min");
  try {
    s->set_parameter("leg_length_min", 0.5);
    ADD_FAILURE() << "leg_length_min above leg_length_max accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'leg_length_min'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s->parameter("leg_length_min"), lmin);
  auto q = make_family("schonflies_4leg");
  try {
    q->set_parameter("branch", 0);
    ADD_FAILURE() << "branch 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'branch'"), std::string::npos);
  }
  EXPECT_EQ(q->parameter("branch"), 1.0);
}

TEST(Family, PoseConversions) {
  const Pose p = Pose::from_rpy(Vec3(1, 2, 3), 0.1, -0.2, 0.3);
  EXPECT_LT((p.rpy() - Vec3(0.1, -0.2, 0.3)).norm(), 1e-14);
  // R = Rz Ry Rx (Ch.2 eq 3): entry r31 = -sin(beta), r21 = cos(beta) sin(gamma).
  EXPECT_NEAR(p.rotation(2, 0), -std::sin(-0.2), 1e-15);
  EXPECT_NEAR(p.rotation(1, 0), std::cos(-0.2) * std::sin(0.3), 1e-15);
  const Pose z = Pose::from_rotation_z(Vec3::Zero(), 0.4);
  EXPECT_NEAR(z.rotation_z(), 0.4, 1e-15);
}

// displaced() integrates the task twist: a small step along wz changes the rotation by exp.
TEST(Family, DisplacedFollowsTheTaskBasis) {
  for (const std::string& n : family_names()) {
    const auto f = make_family(n);
    const Pose h = f->home_pose();
    VecX dx = VecX::Zero(f->dof());
    dx(f->dof() - 1) = 0.01;  // wz is the last task coordinate of the rotating families
    const Pose d = f->displaced(h, dx);
    if (f->task_basis()(5, f->dof() - 1) == 1.0) {
      EXPECT_NEAR(d.rotation_z() - h.rotation_z(), 0.01, 1e-14);
      EXPECT_LT((d.position - h.position).norm(), 1e-15);
    } else {  // a translational family: the last task coordinate is a translation
      const Vec3 v = f->task_basis().col(f->dof() - 1).head<3>();
      EXPECT_LT((d.position - h.position - 0.01 * v).norm(), 1e-14) << n;
    }
    // The generic finite-difference Jacobian agrees with the family's analytic one.
    EXPECT_LT(rel_diff(f->inverse_jacobian(h), f->inverse_jacobian_fd(h)), 1e-7) << n;
  }
}

}  // namespace
}  // namespace pkmfe
