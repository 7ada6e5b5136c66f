/// The seed formulation (Ch.5's reduction) against the exact one: statics equal to round-off,
/// frequencies never below the exact ones (Rayleigh-Ritz on a subspace).
#include <gtest/gtest.h>

#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <tuple>

#include "random_models.hpp"
#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::all_fixed;
using testing::point_load;
using testing::steel;
using testing::test_section;

SystemOptions seed_options(MassModel mass = MassModel::consistent) {
  SystemOptions o;
  o.formulation = Formulation::seed;
  o.mass = mass;
  return o;
}

/// Checks seed against exact on a stiff model: statics, Cartesian stiffness at `target`,
/// frequencies as upper bounds. Returns the largest relative frequency increase.
double compare(const Model& m, const DofOwner& target, MassModel mass) {
  SystemOptions eo;
  eo.mass = mass;
  System exact(m, eo);
  System seed(m, seed_options(mass));
  EXPECT_LT(seed.reduced_dofs(), exact.reduced_dofs());
  for (const auto& lc : m.load_cases()) {
    const StaticResult a = solve_static(exact, lc);
    const StaticResult b = solve_static(seed, lc);
    EXPECT_TRUE(a.ok() && b.ok()) << a.message << b.message;
    EXPECT_LT((a.x - b.x).norm(), 1e-9 * a.x.norm()) << "load " << lc.name;
    for (std::size_t s = 0; s < a.support_reactions.size(); ++s)
      EXPECT_LT((a.support_reactions[s] - b.support_reactions[s]).norm(),
                1e-7 * (1.0 + a.support_reactions[s].norm()));
  }
  const CartesianStiffnessResult ka = cartesian_stiffness(exact, target);
  const CartesianStiffnessResult kb = cartesian_stiffness(seed, target);
  EXPECT_TRUE(ka.ok() && kb.ok());
  EXPECT_LT((ka.C - kb.C).norm(), 1e-9 * ka.C.norm());
  EigenOptions opts;
  opts.modes = std::min(6, seed.reduced_dofs() - 1);
  const ModalResult fa = solve_modal(exact, opts);
  const ModalResult fb = solve_modal(seed, opts);
  EXPECT_TRUE(fa.ok() && fb.ok()) << fa.message << fb.message;
  double worst = 0.0;
  for (int k = 0; k < opts.modes; ++k) {
    EXPECT_GE(fb.frequencies_hz(k), fa.frequencies_hz(k) * (1.0 - 1e-9)) << "mode " << k;
    worst = std::max(worst, fb.frequencies_hz(k) / fa.frequencies_hz(k) - 1.0);
  }
  return worst;
}

// Case b (flexible-flexible): two cantilevers pinned by a revolute; the joint node and the
// joint coordinate are condensed.
TEST(Seed, FlexibleFlexibleJointEqualsExactStatics) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int p1 = m.add_node("p1", Vec3(0.5, 0, 0));
  const int p2 = m.add_node("p2", Vec3(0.5, 0, 0));
  const int b = m.add_node("b", Vec3(1.0, 0.2, 0));
  m.add_beam("left", a, p1, test_section(), steel(), 3);
  m.add_beam("right", p2, b, test_section(), steel(), 3);
  m.add_support(a, all_fixed());
  m.add_support(b, all_fixed());
  Joint j;
  j.name = "hinge";
  j.type = JointType::revolute;
  j.axes = {Vec3(0, 1, 1)};
  j.node_a = p1;
  j.node_b = p2;
  m.add_joint(j);
  m.add_load_case(point_load("at_joint", p1, Vec3(10, -20, 30), Vec3(1, 2, 3)));
  m.add_load_case(point_load("away", *m.find_node("left.1"), Vec3(0, 0, 50)));
  for (MassModel mass : {MassModel::consistent, MassModel::lumped})
    EXPECT_GE(compare(m, DofOwner::node(*m.find_node("right.1")), mass), 0.0);
}

// Cases a/c (rigid-flexible): a rigid body on two legs, each a beam joined to the body and to
// the ground by revolutes and universals.
TEST(Seed, RigidFlexibleJointsEqualExactStatics) {
  for (unsigned seed = 1; seed < 60; ++seed) {
    Model m = testing::random_model(seed);
    {
      System exact(m);
      if (analyse_mobility(exact).mobility != 0) continue;
    }
    // The random models' passive joints between rigid bodies stay independent; the seed
    // formulation must accept them. Skip draws where a passive coordinate has no stiffness of
    // its own (the seed formulation refuses those clearly, tested below).
    try {
      System probe(m, seed_options());
    } catch (const NumericalError&) {
      continue;
    }
    const double worst = compare(m, DofOwner::body(1), MassModel::consistent);
    EXPECT_GE(worst, 0.0);
    return;
  }
  FAIL() << "no suitable random model";
}

// A pendulum hanging by a spherical joint is a mechanism: the seed system is singular too and
// the static solve names the free joint.
TEST(Seed, ReportsAMechanismLikeTheExactFormulation) {
  Model m = testing::pendulum_on_cantilever();
  System sys(m, seed_options());
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("mechanism"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("joint ball"), std::string::npos) << r.message;
}

// A link between two spherical joints can spin about its own axis with every retained unknown
// held: the condensed coordinates have no stiffness of their own, so the chapter's reduction
// cannot be formed, and the System says so naming them.
TEST(Seed, RefusesCondensedCoordinatesWithoutStiffness) {
  Model m;
  const int a = m.add_node("a", Vec3::Zero());
  const int ta = m.add_node("ta", Vec3(0.5, 0, 0));
  const int l0 = m.add_node("l0", Vec3(0.5, 0, 0));
  const int l1 = m.add_node("l1", Vec3(1.0, 0, 0.3));
  const int tb = m.add_node("tb", Vec3(1.0, 0, 0.3));
  const int b = m.add_node("b", Vec3(1.5, 0, 0.3));
  m.add_beam("A", a, ta, test_section(), steel(), 2);
  m.add_beam("link", l0, l1, test_section(), steel(), 1);
  m.add_beam("B", tb, b, test_section(), steel(), 2);
  m.add_support(a, all_fixed());
  m.add_support(b, all_fixed());
  for (auto [name, na, nb] : {std::tuple{"s1", ta, l0}, std::tuple{"s2", l1, tb}}) {
    Joint j;
    j.name = name;
    j.type = JointType::spherical;
    j.node_a = na;
    j.node_b = nb;
    m.add_joint(j);
  }
  try {
    System sys(m, seed_options());
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("no stiffness"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joint s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkmfe
