/// A-posteriori accuracy of the stiffness solves: over-refined members give ill_conditioned
/// results (never a wrong answer with status ok), tiny elements are an input error, huge loads
/// give non_finite, and many over-refined beams give one warning.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/detail/solve_accuracy.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::all_fixed;
using testing::cantilever;
using testing::point_load;
using testing::steel;
using testing::test_section;

constexpr double kPi = 3.14159265358979323846;

// Measured table (docs/reliability.md, "Numerics"): the probe estimate against the analytic tip
// deflection P L^3 / (3 E I) and f1 = (1.8751^2 / 2 pi) sqrt(E I / (rho A L^4)).
TEST(SolveAccuracy, ProbeEstimateTracksTheErrorOfAnOverRefinedCantilever) {
  const double L = 1.0, P = 10.0;
  const Section s = test_section();
  const double E = steel().E, rhoA = steel().rho * s.A;
  const double w_exact = P * L * L * L / (3 * E * s.Iy);
  const double f1_exact =
      1.8751 * 1.8751 / (2 * kPi) * std::sqrt(E * s.Iy / (rhoA * L * L * L * L));
  std::printf("%8s %12s %12s %12s %s\n", "elements", "estimate", "tip err", "f1 err", "status");
  for (int n : {20, 500, 1000, 2000, 5000, 10000}) {
    Model m = cantilever(L, n);
    const int tip = *m.find_node("tip");
    m.add_load_case(point_load("z", tip, Vec3(0, 0, -P)));
    System sys(m);
    const double est = sys.stiffness_solve_error();
    const VecX x = sys.static_response(MatX(sys.load_vector(m.load_cases()[0])));
    const double w = x(sys.dof(DofOwner::node(tip), 2));
    EigenOptions eo;
    eo.modes = 2;
    eo.check_missing_modes = false;
    const EigenResult er = solve_generalized_eigs(sys.K(), sys.M(), eo);
    const double f1 = er.eigenvalues.size() ? std::sqrt(er.eigenvalues(0)) / (2 * kPi) : 0.0;
    const StaticResult r = solve_static(sys, m.load_cases()[0]);
    std::printf("%8d %12.3g %12.3g %12.3g %s\n", n, est, std::abs(w / -w_exact - 1),
                std::abs(f1 / f1_exact - 1), to_string(r.status));
    // Never a result that is off by more than the limit with status ok.
    if (r.ok()) {
      EXPECT_LT(std::abs(r.displacement(sys, DofOwner::node(tip))(2) / -w_exact - 1), 1e-5) << n;
    }
    if (n <= 500) {
      EXPECT_TRUE(r.ok()) << n << ": " << r.message;
    }
    if (n >= 1000) {
      EXPECT_EQ(r.status, Status::ill_conditioned) << n;
      EXPECT_NE(r.message.find("beam 'beam'"), std::string::npos) << r.message;
      EXPECT_NE(r.message.find("static displacements"), std::string::npos) << r.message;
    }
  }
}

TEST(SolveAccuracy, OverRefinedCantileverRefusesCartesianStiffnessAndModes) {
  Model m = cantilever(1.0, 5000);
  System sys(m);
  const CartesianStiffnessResult c = cartesian_stiffness(sys, DofOwner::node(*m.find_node("tip")));
  EXPECT_EQ(c.status, Status::ill_conditioned);
  EXPECT_NE(c.message.find("Cartesian stiffness at"), std::string::npos) << c.message;
  EigenOptions eo;
  eo.modes = 4;
  const ModalResult mr = solve_modal(sys, eo);
  EXPECT_EQ(mr.status, Status::ill_conditioned) << mr.message;
  EXPECT_NE(mr.message.find("modes are not reliable"), std::string::npos) << mr.message;
  EXPECT_NE(mr.message.find("beam 'beam'"), std::string::npos) << mr.message;
}

TEST(SolveAccuracy, WellConditionedModelKeepsItsDigits) {
  Model m = cantilever(1.0, 20);
  System sys(m);
  EXPECT_LT(sys.stiffness_solve_error(), 1e-9);
  EXPECT_TRUE(sys.warnings().empty());
}

TEST(SolveAccuracy, NanometreElementNextToMetreOnesIsAnInputError) {
  Model m;
  const int a = m.add_node("root", Vec3::Zero());
  const int b = m.add_node("mid", Vec3(1.0, 0, 0));
  const int c = m.add_node("stub", Vec3(1.0 + 1e-9, 0, 0));
  m.add_beam("long", a, b, test_section(), steel(), 4);
  m.add_beam("short", b, c, test_section(), steel(), 1);
  m.add_support(a, all_fixed());
  try {
    System sys(m);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("beam 'short'"), std::string::npos) << what;
    EXPECT_NE(what.find("1e-09 m"), std::string::npos) << what;
  }
}

TEST(SolveAccuracy, OverflowingLoadIsNonFinite) {
  Model m = cantilever(1.0, 4);
  const int tip = *m.find_node("tip");
  m.add_load_case(point_load("huge", tip, Vec3(0, 0, -1e300)));
  System sys(m);
  const StaticResult r = solve_static(sys, m.load_cases()[0]);
  EXPECT_EQ(r.status, Status::non_finite) << r.message;
  EXPECT_THROW(r.displacement(sys, DofOwner::node(tip)), ResultError);
}

TEST(SolveAccuracy, ManyOverRefinedBeamsGiveOneSummaryWarning) {
  Model m;
  const int a = m.add_node("root", Vec3::Zero());
  const int b = m.add_node("b", Vec3(1, 0, 0));
  const int c = m.add_node("c", Vec3(1, 1, 0));
  const int d = m.add_node("d", Vec3(0, 1, 0));
  m.add_beam("m1", a, b, test_section(), steel(), 1000);
  m.add_beam("m2", b, c, test_section(), steel(), 1000);
  m.add_beam("m3", c, d, test_section(), steel(), 1200);
  m.add_support(a, all_fixed());
  System sys(m);
  ASSERT_EQ(sys.warnings().size(), 1u);
  EXPECT_NE(sys.warnings()[0].find("3 beams"), std::string::npos) << sys.warnings()[0];
  EXPECT_NE(sys.warnings()[0].find("beam 'm3'"), std::string::npos) << sys.warnings()[0];
}

TEST(SolveAccuracy, DescribeReducedNamesTheUnknown) {
  Model m = cantilever(1.0, 1);
  System sys(m);
  EXPECT_EQ(sys.describe_reduced(2), "node tip uz");
  EXPECT_EQ(sys.describe_reduced(-1), "");
}

}  // namespace
}  // namespace pkmfe

namespace pkmfe {
namespace {

// One step of iterative refinement on the tip-loaded cantilever of the table above: it lowers
// the error of an over-refined but acceptable model (500 elements: the tip deflection against
// P L^3 / (3 E I)) and does not rescue the 10,000-element one, whose estimated error after the
// step stays above the limit (the refusal).
TEST(SolveAccuracy, IterativeRefinementLowersTheErrorAndRefusesTenThousandElements) {
  const double P = 10.0;
  const double w_exact = P / (3 * testing::steel().E * testing::test_section().Iy);
  for (int n : {500, 10000}) {
    Model m = testing::cantilever(1.0, n);
    const int tip = *m.find_node("tip");
    m.add_load_case(testing::point_load("z", tip, Vec3(0, 0, -P)));
    System sys(m);
    const VecX b = sys.reduce(sys.load_vector(m.load_cases()[0]));
    const VecX x0 = sys.stiffness_factor().solve(b);
    VecX x1;
    const detail::Refinement ref = detail::refined_solve(sys.stiffness_factor(), sys.K(), b, x1);
    const auto tip_error = [&](const VecX& z) {
      return std::abs(sys.expand(z)(sys.dof(DofOwner::node(tip), 2)) / -w_exact - 1);
    };
    std::printf("%6d elements: residual %.3g -> %.3g, correction %.3g, tip error %.3g -> %.3g\n", n,
                ref.residual_before, ref.residual_after, ref.correction, tip_error(x0),
                tip_error(x1));
    if (n == 500) {
      // The residual barely moves (rounding A x leaves cond(A) eps ||b||); the error does.
      EXPECT_LT(ref.residual_after, ref.residual_before);
      EXPECT_LT(tip_error(x1), 0.2 * tip_error(x0));
      EXPECT_NEAR(ref.correction, tip_error(x0), 0.5 * tip_error(x0));  // the step's estimate
      EXPECT_LE(ref.error_after, detail::kSolveErrorLimit);
      const StaticResult r = solve_static(sys, m.load_cases()[0]);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_DOUBLE_EQ(r.residual_after, ref.residual_after);
      EXPECT_LT(tip_error(x1), 1e-5);
    } else {
      EXPECT_GT(ref.error_after, detail::kSolveErrorLimit);
      EXPECT_GT(tip_error(x1), 1e-2);  // the refused answer is indeed wrong
    }
  }
}

}  // namespace
}  // namespace pkmfe
