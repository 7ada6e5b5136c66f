// Transient analysis against closed forms (single dof), modal closed forms (cantilever), and the
// three methods against each other.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>

#include "test_models.hpp"

namespace pkmfe {
namespace {

using testing::kPi;

constexpr double kMass = 2.0;     // kg
constexpr double kSpring = 8e4;   // N/m  -> omega = 200 rad/s
constexpr double kForce = 100.0;  // N

/// One translational dof: a point mass on a spring to ground, every other dof restrained.
Model sdof() {
  Model m;
  const int p = m.add_node("p", Vec3::Zero());
  m.add_support(p, {false, true, true, true, true, true});
  Spring s;
  s.name = "k";
  s.node_a = p;
  s.k(0, 0) = kSpring;
  m.add_spring(s);
  m.add_point_mass(p, kMass);
  m.add_load_case(testing::point_load("push", p, Vec3(kForce, 0, 0)));
  return m;
}

const double kOmega = std::sqrt(kSpring / kMass);

/// Free response of x'' + 2 zeta w x' + w^2 x = 0 from the roots of the characteristic
/// polynomial (complex arithmetic; an independent form of the oscillator solution).
double free_response(double zeta, double x0, double v0, double t) {
  const double w = kOmega;
  if (std::abs(zeta - 1.0) < 1e-12) return (x0 + (v0 + w * x0) * t) * std::exp(-w * t);
  using C = std::complex<double>;
  const C r = w * std::sqrt(C(zeta * zeta - 1.0, 0.0));
  const C l1 = -zeta * w + r, l2 = -zeta * w - r;
  const C c1 = (v0 - l2 * x0) / (l1 - l2), c2 = (l1 * x0 - v0) / (l1 - l2);
  return std::real(c1 * std::exp(l1 * t) + c2 * std::exp(l2 * t));
}

struct Sdof {
  Model model = sdof();
  System sys{model};
  int ux = sys.dof(DofOwner::node(0), 0);
  TransientLoad load(const LoadHistory& h) const {
    return {"push", sys.load_vector(model.load_cases()[0]), h};
  }
  TransientOptions options(TransientMethod m, double t_end, double dt) const {
    TransientOptions o;
    o.method = m;
    o.t_end = t_end;
    o.dt_out = dt;
    o.rtol = 1e-10;
    o.atol = 1e-14;
    o.modes = 1;
    o.record = {ux};
    return o;
  }
};

/// Rayleigh mass-proportional damping giving ratio zeta at omega.
Damping rayleigh_for(double zeta) {
  Damping d;
  d.kind = Damping::Kind::rayleigh;
  d.alpha = 2.0 * zeta * kOmega;
  return d;
}

const TransientMethod kMethods[] = {TransientMethod::ida, TransientMethod::cvode,
                                    TransientMethod::modal};

double tolerance(TransientMethod m) { return m == TransientMethod::modal ? 1e-10 : 2e-6; }

TEST(TransientSdof, FreeVibrationAllDampingRegimes) {
  for (const double zeta : {0.0, 0.1, 1.0, 2.5}) {
    for (const TransientMethod m : kMethods) {
      Sdof s;
      auto o = s.options(m, 0.2, 1e-3);
      o.damping = rayleigh_for(zeta);
      TransientInitial init;
      const double x0 = 1e-3, v0 = 0.05;
      init.z = VecX::Constant(1, x0);
      init.v = VecX::Constant(1, v0);
      const TransientResult r = solve_transient(s.sys, {}, o, init);
      ASSERT_TRUE(r.ok()) << r.message;
      double err = 0.0;
      for (int k = 0; k < r.time.size(); ++k)
        err = std::max(err, std::abs(r.recorded(0, k) - free_response(zeta, x0, v0, r.time(k))));
      EXPECT_LT(err, tolerance(m) * x0 * 10) << "zeta " << zeta << " " << to_string(m);
    }
  }
}

TEST(TransientSdof, StepResponseUndampedAndDamped) {
  const double xs = kForce / kSpring;
  for (const double zeta : {0.0, 0.05}) {
    for (const TransientMethod m : kMethods) {
      Sdof s;
      auto o = s.options(m, 0.1, 5e-4);
      o.damping = rayleigh_for(zeta);
      const auto r = solve_transient(s.sys, {s.load(LoadHistory::make_step())}, o);
      ASSERT_TRUE(r.ok()) << r.message;
      double err = 0.0;
      for (int k = 0; k < r.time.size(); ++k) {
        // step response = static + free response from (-xs, 0)
        const double exact = xs + free_response(zeta, -xs, 0.0, r.time(k));
        err = std::max(err, std::abs(r.recorded(0, k) - exact));
      }
      EXPECT_LT(err, tolerance(m) * xs * 10) << "zeta " << zeta << " " << to_string(m);
    }
  }
}

TEST(TransientSdof, DelayedStepAndPulseOffTheOutputGrid) {
  // Breakpoints at 0.01234 and 0.01234 + 0.00321 s, not on the 1 ms output grid.
  const double xs = kForce / kSpring, t0 = 0.01234, d = 0.00321;
  for (const TransientMethod m : kMethods) {
    Sdof s;
    auto o = s.options(m, 0.06, 1e-3);
    const auto r = solve_transient(s.sys, {s.load(LoadHistory::make_impulse(d, t0))}, o);
    ASSERT_TRUE(r.ok()) << r.message;
    double err = 0.0;
    for (int k = 0; k < r.time.size(); ++k) {
      const double t = r.time(k);
      double exact = 0.0;
      if (t >= t0) exact += xs * (1.0 - std::cos(kOmega * (t - t0)));
      if (t >= t0 + d) exact -= xs * (1.0 - std::cos(kOmega * (t - t0 - d)));
      err = std::max(err, std::abs(r.recorded(0, k) - exact));
    }
    EXPECT_LT(err, tolerance(m) * xs * 10) << to_string(m);
  }
}

TEST(TransientSdof, RampEqualsItsTable) {
  const double xs = kForce / kSpring, tr = 0.0137;
  for (const TransientMethod m : kMethods) {
    Sdof s;
    auto o = s.options(m, 0.05, 1e-3);
    const auto ramp = solve_transient(s.sys, {s.load(LoadHistory::make_ramp(tr))}, o);
    const auto table = solve_transient(
        s.sys, {s.load(LoadHistory::make_table({0.0, tr, 1.0}, {0.0, 1.0, 1.0}))}, o);
    ASSERT_TRUE(ramp.ok() && table.ok()) << ramp.message << table.message;
    double err = 0.0, diff = 0.0;
    for (int k = 0; k < ramp.time.size(); ++k) {
      const double t = ramp.time(k);
      // x = xs (t - sin(w t)/w)/tr for t < tr; after: the difference of two such ramps
      auto r0 = [&](double tt) {
        return tt <= 0 ? 0.0 : xs * (tt - std::sin(kOmega * tt) / kOmega) / tr;
      };
      const double exact = r0(t) - r0(t - tr);
      err = std::max(err, std::abs(ramp.recorded(0, k) - exact));
      diff = std::max(diff, std::abs(ramp.recorded(0, k) - table.recorded(0, k)));
    }
    EXPECT_LT(err, tolerance(m) * xs * 10) << to_string(m);
    EXPECT_LT(diff, tolerance(m) * xs * 10) << to_string(m);
  }
}

TEST(TransientSdof, HarmonicSteadyStateAmplitudeAndPhase) {
  const double zeta = 0.1, Omega = 0.8 * kOmega, r = Omega / kOmega;
  const double X = kForce / kSpring / std::sqrt(std::pow(1 - r * r, 2) + std::pow(2 * zeta * r, 2));
  const double phi = std::atan2(2 * zeta * r, 1 - r * r);
  for (const TransientMethod m : kMethods) {
    Sdof s;
    // 2 zeta w t = 40 at the end: the free transient has decayed by e^-20.
    const double t_end = 1.0;
    auto o = s.options(m, t_end, 2e-4);
    o.damping = rayleigh_for(zeta);
    const auto res =
        solve_transient(s.sys, {s.load(LoadHistory::make_harmonic(Omega / (2 * kPi)))}, o);
    ASSERT_TRUE(res.ok()) << res.message;
    double err = 0.0;
    for (int k = 0; k < res.time.size(); ++k) {
      const double t = res.time(k);
      if (t < 0.8) continue;
      err = std::max(err, std::abs(res.recorded(0, k) - X * std::sin(Omega * t - phi)));
    }
    // modal samples a harmonic at 32 points per period, linear in between: O((h w)^2 / 12)
    const double tol = m == TransientMethod::modal ? 5e-3 : 1e-5;
    EXPECT_LT(err, tol * X) << to_string(m);
  }
}

// ---- cantilever -------------------------------------------------------------------------------

struct Beam {
  Model model = testing::cantilever(0.5, 4);
  System sys{model};
  int tip_uz = sys.dof(DofOwner::node(1), 2);
  TransientLoad load(const LoadHistory& h) const {
    LoadCase lc = testing::point_load("tip", 1, Vec3(0, 0, -50.0));
    return {"tip", sys.load_vector(lc), h};
  }
  TransientOptions options(TransientMethod m) const {
    TransientOptions o;
    o.method = m;
    o.t_end = 0.03;
    o.dt_out = 2.5e-4;
    o.rtol = 1e-10;
    o.atol = 1e-15;
    o.modes = sys.reduced_dofs();
    o.record = {tip_uz};
    o.snapshot_every = 1;
    return o;
  }
};

TEST(TransientCantilever, StepLoadMatchesModalClosedForm) {
  Beam b;
  const MatX K(b.sys.K()), M(b.sys.M());
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> es(K, M);
  const VecX fz = b.sys.reduce(b.load(LoadHistory::make_step()).f_full);
  const VecX w2 = es.eigenvalues();
  const MatX& Phi = es.eigenvectors();
  const VecX Tt = MatX(b.sys.T()).row(b.tip_uz).transpose();
  for (const TransientMethod m : kMethods) {
    const auto r = solve_transient(b.sys, {b.load(LoadHistory::make_step())}, b.options(m));
    ASSERT_TRUE(r.ok()) << r.message;
    double err = 0.0, peak = 0.0;
    for (int k = 0; k < r.time.size(); ++k) {
      const double t = r.time(k);
      double u = 0.0;
      for (int i = 0; i < w2.size(); ++i)
        u += Tt.dot(Phi.col(i)) * Phi.col(i).dot(fz) / w2(i) * (1 - std::cos(std::sqrt(w2(i)) * t));
      err = std::max(err, std::abs(r.recorded(0, k) - u));
      peak = std::max(peak, std::abs(u));
    }
    EXPECT_LT(err, (m == TransientMethod::modal ? 1e-9 : 1e-4) * peak) << to_string(m);
  }
}

TEST(TransientCantilever, DampedStepReachesTheStaticDeflection) {
  Beam b;
  LoadCase lc = testing::point_load("tip", 1, Vec3(0, 0, -50.0));
  b.model.add_load_case(lc);
  System sys(b.model);
  const StaticResult st = solve_static(sys, b.model.load_cases()[0]);
  ASSERT_TRUE(st.ok());
  for (const TransientMethod m : kMethods) {
    auto o = b.options(m);
    o.t_end = 0.5;
    o.dt_out = 0.01;
    o.snapshot_every = 0;
    o.modes = 4;  // modal: 4 modes + the static correction
    o.damping.kind = Damping::Kind::rayleigh;
    o.damping.alpha = 60.0;  // every mode decays like exp(-30 t) at least
    o.damping.beta = 1e-5;   // and the stiff ones much faster
    const auto r = solve_transient(b.sys, {b.load(LoadHistory::make_step())}, o);
    ASSERT_TRUE(r.ok()) << r.message;
    const double last = r.recorded(0, r.time.size() - 1);
    EXPECT_NEAR(last, st.x(b.tip_uz), 1e-6 * std::abs(st.x(b.tip_uz))) << to_string(m);
  }
}

TEST(TransientCantilever, UndampedEnergyIsConserved) {
  Beam b;
  const TransientLoad l = b.load(LoadHistory::make_step());
  for (const TransientMethod m : kMethods) {
    auto o = b.options(m);
    o.control_velocities = true;  // every mode followed: the energy of the stiff ones too
    const auto r = solve_transient(b.sys, {l}, o);
    ASSERT_TRUE(r.ok()) << r.message;
    // Under a constant load for t > 0: E = T + U - f'x is constant (0 at rest).
    double drift = 0.0, scale = 0.0;
    for (std::size_t k = 0; k < r.snapshots.size(); ++k) {
      const double E = r.kinetic(k) + r.strain(k) - l.f_full.dot(r.snapshots[k]);
      drift = std::max(drift, std::abs(E));
      scale = std::max(scale, r.strain(k));
    }
    EXPECT_LT(drift, (m == TransientMethod::modal ? 1e-9 : 1e-4) * scale) << to_string(m);
  }
}

TEST(TransientCantilever, MethodsAgreeWithRayleighAndModalDamping) {
  Beam b;
  std::vector<TransientLoad> loads{b.load(LoadHistory::make_step(0.003)),
                                   b.load(LoadHistory::make_harmonic(120.0, 0.3))};
  for (const Damping::Kind dk : {Damping::Kind::rayleigh, Damping::Kind::modal}) {
    std::vector<TransientResult> r;
    for (const TransientMethod m : kMethods) {
      auto o = b.options(m);
      o.damping.kind = dk;
      o.damping.alpha = 20.0;
      o.damping.beta = 2e-5;
      o.damping.ratio = 0.03;
      r.push_back(solve_transient(b.sys, loads, o));
      ASSERT_TRUE(r.back().ok()) << r.back().message;
    }
    const double peak = r[2].recorded.cwiseAbs().maxCoeff();
    // modal samples the harmonic load linearly at 32 points per period
    EXPECT_LT((r[0].recorded - r[1].recorded).cwiseAbs().maxCoeff(), 1e-4 * peak);
    EXPECT_LT((r[0].recorded - r[2].recorded).cwiseAbs().maxCoeff(), 5e-3 * peak);
  }
}

TEST(TransientCantilever, ErrorShrinksAsToleranceTightens) {
  Beam b;
  auto ref = b.options(TransientMethod::modal);
  const auto exact = solve_transient(b.sys, {b.load(LoadHistory::make_step())}, ref);
  ASSERT_TRUE(exact.ok());
  for (const TransientMethod m : {TransientMethod::ida, TransientMethod::cvode}) {
    std::vector<double> err;
    for (const double rtol : {1e-5, 1e-7, 1e-9}) {
      auto o = b.options(m);
      o.rtol = rtol;
      o.atol = rtol * 1e-5;
      const auto r = solve_transient(b.sys, {b.load(LoadHistory::make_step())}, o);
      ASSERT_TRUE(r.ok()) << r.message;
      err.push_back((r.recorded - exact.recorded).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(err[1], 0.3 * err[0]) << to_string(m);
    EXPECT_LT(err[2], 0.3 * err[1]) << to_string(m);
  }
}

TEST(TransientErrors, InvalidOptionsAndMasslessUnknowns) {
  Sdof s;
  auto o = s.options(TransientMethod::ida, 0.1, 1e-3);
  o.dt_out = 0.0;
  EXPECT_THROW(solve_transient(s.sys, {}, o), InputError);
  o = s.options(TransientMethod::ida, -1.0, 1e-3);
  EXPECT_THROW(solve_transient(s.sys, {}, o), InputError);
  o = s.options(TransientMethod::ida, 0.1, 1e-3);
  EXPECT_THROW(solve_transient(s.sys, {s.load(LoadHistory::make_ramp(0.0))}, o), InputError);
  EXPECT_THROW(solve_transient(s.sys, {s.load(LoadHistory::make_table({0.0, 0.0}, {1.0, 2.0}))}, o),
               InputError);

  // Lumped translational mass leaves the cantilever's rotations massless.
  Model beam = testing::cantilever(0.5, 4);
  SystemOptions so;
  so.mass = MassModel::lumped_translational;
  System sys(beam, so);
  TransientOptions to;
  to.t_end = 0.01;
  to.dt_out = 1e-3;
  const auto r = solve_transient(sys, {}, to);
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.message.find("not positive definite"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("node"), std::string::npos) << r.message;
}

TEST(TransientErrors, TypedOutcomes) {
  EXPECT_EQ(TransientResult().status, Status::not_run);
  EXPECT_FALSE(TransientResult().ok());
  Sdof s;
  for (const TransientMethod m : kMethods) {
    const auto r =
        solve_transient(s.sys, {s.load(LoadHistory::make_step())}, s.options(m, 0.01, 1e-3));
    EXPECT_EQ(r.status, Status::ok) << to_string(m) << ": " << r.message;
    // A non-finite initial state is reported, not integrated.
    TransientInitial bad;
    bad.z = VecX::Constant(s.sys.reduced_dofs(), std::nan(""));
    const auto nf = solve_transient(s.sys, {}, s.options(m, 0.01, 1e-3), bad);
    EXPECT_EQ(nf.status, Status::non_finite) << to_string(m);
    EXPECT_FALSE(nf.message.empty());
  }
  // An integrator that runs out of steps has not converged.
  auto o = s.options(TransientMethod::ida, 0.1, 0.1);
  o.max_steps = 1;
  const auto r = solve_transient(s.sys, {s.load(LoadHistory::make_harmonic(50.0))}, o);
  EXPECT_EQ(r.status, Status::not_converged) << r.message;
  EXPECT_NE(r.message.find("max_steps"), std::string::npos) << r.message;

  // Massless rotations: M is not positive definite.
  Model beam = testing::cantilever(0.5, 4);
  SystemOptions so;
  so.mass = MassModel::lumped_translational;
  System sys(beam, so);
  TransientOptions to;
  to.t_end = 0.01;
  to.dt_out = 1e-3;
  EXPECT_EQ(solve_transient(sys, {}, to).status, Status::not_positive_definite);
}

}  // namespace
}  // namespace pkmfe
