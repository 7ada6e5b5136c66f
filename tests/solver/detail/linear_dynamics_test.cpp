/// The fused products of LinearDynamics against the separate sparse products they replace
/// (K z + C v + M a, K z + C v, (C + c M) v) for each damping kind on the case-study robot; and
/// the factorisation kept by a LinearDynamics across integrator runs: the same step sequence and
/// state, to the last bit, as a fresh one with the same matrices, with no more factorisations.
#include <gtest/gtest.h>

#include <pkmfe/models/family.hpp>
#include <pkmfe/solver/detail/linear_dynamics.hpp>
#include <pkmfe/solver/detail/recorder.hpp>
#include <pkmfe/solver/detail/segment_load.hpp>
#include <pkmfe/solver/detail/sundials_driver.hpp>
#include <pkmfe/solver/system.hpp>

namespace pkmfe {
namespace {

struct Robot {
  std::unique_ptr<Family> family = make_family("schonflies_4leg");
  Model model = family->build(family->home_pose());
  System sys{model};
  int n = sys.reduced_dofs();
};

Damping rayleigh() {
  Damping d;
  d.kind = Damping::Kind::rayleigh;
  d.alpha = 4.6;
  d.beta = 3.7e-5;
  return d;
}

/// C v computed the long way for each kind.
VecX damping_force(const Damping& d, const SparseMat& K, const SparseMat& M, const MatX& Phi,
                   const VecX& omega, const VecX& v) {
  if (d.kind == Damping::Kind::rayleigh) return d.alpha * (M * v) + d.beta * (K * v);
  if (d.kind == Damping::Kind::modal) {
    const MatX U = M * Phi;
    VecX dc(omega.size());
    for (int i = 0; i < omega.size(); ++i) dc(i) = 2.0 * d.zeta(omega(i)) * omega(i);
    return U * (dc.asDiagonal() * (U.transpose() * v));
  }
  return VecX::Zero(v.size());
}

TEST(LinearDynamics, FusedProductsEqualTheSeparateOnes) {
  Robot r;
  const SparseMat& K = r.sys.K();
  const SparseMat& M = r.sys.M();
  // Modes for the modal damping: any n x 3 basis serves the identity being checked.
  const MatX Phi = MatX::Random(r.n, 3) * 0.1;
  const VecX omega = (VecX(3) << 130.0, 400.0, 900.0).finished();
  Damping modal;
  modal.kind = Damping::Kind::modal;
  modal.ratio = 0.03;
  for (const Damping& d : {Damping{}, rayleigh(), modal}) {
    detail::LinearDynamics ld(K, M, d, Phi, omega);
    const VecX z = VecX::Random(r.n) * 1e-4, v = VecX::Random(r.n) * 1e-2,
               a = VecX::Random(r.n) * 10.0;
    const VecX Cv = damping_force(d, K, M, Phi, omega, v);
    VecX out(r.n);
    ld.apply_dynamic(z, v, a, out);
    const VecX dyn = K * z + Cv + M * a;
    EXPECT_LE((out - dyn).norm(), 1e-13 * (K * z).norm() + 1e-13 * (M * a).norm() + 1e-300)
        << d.describe();
    ld.apply_static(z, v, out);
    const VecX sta = K * z + Cv;
    EXPECT_LE((out - sta).norm(), 1e-13 * ((K * z).norm() + Cv.norm())) << d.describe();
    const double c = 2.0e3;
    ld.apply_damped_mass(v, c, out);
    const VecX dm = Cv + c * (M * v);
    EXPECT_LE((out - dm).norm(), 1e-13 * dm.norm()) << d.describe();
    VecX Cv2(r.n);
    ld.apply_C(v, Cv2);
    EXPECT_LE((Cv2 - Cv).norm(), 1e-13 * (Cv.norm() + 1e-300)) << d.describe();
  }
}

/// Runs IDA over [0, 0.01] and, with its history, over [0.01, 0.02], the second run on `second`
/// (or on the first LinearDynamics when null): the step load of fx_1000N, Rayleigh damping.
struct TwoRuns {
  long steps = 0, setups = 0;
  VecX z, v;
};

TwoRuns two_runs(Robot& r, bool keep_matrices, double refactor_ratio) {
  TransientOptions o;
  o.method = TransientMethod::ida;
  o.t_end = 0.02;
  o.dt_out = 1e-3;
  o.rtol = 1e-6;
  o.atol = 1e-12;
  o.refactor_ratio = refactor_ratio;
  o.damping = rayleigh();
  o.record = {r.sys.dof(DofOwner::body(r.family->platform_body(r.model)), 0)};
  const LoadCase* lc = nullptr;
  for (const auto& c : r.model.load_cases())
    if (c.name == "fx_1000N") lc = &c;
  MatX F(r.n, 1);
  F.col(0) = r.sys.reduce(r.sys.load_vector(*lc));
  detail::SegmentLoad load(F, {LoadHistory::make_step()});
  TransientResult res;
  const std::vector<double> outs = detail::output_times(o.t_end, o.dt_out);
  detail::Recorder rec(o, res, static_cast<int>(outs.size()));
  rec.set_matrices(r.sys.T(), r.sys.K(), r.sys.M());
  detail::LinearDynamics first(r.sys.K(), r.sys.M(), o.damping, {}, {});
  std::string message;
  EXPECT_TRUE(first.factor_mass(message, r.sys)) << message;
  detail::LinearDynamics second(r.sys.K(), r.sys.M(), o.damping, {}, {});
  EXPECT_TRUE(second.factor_mass(message, r.sys)) << message;
  detail::SundialsDriver driver(o.method, r.n, o);
  TwoRuns out;
  out.z = VecX::Zero(r.n);
  out.v = VecX::Zero(r.n);
  EXPECT_TRUE(driver.run(first, load, {0.0, 0.01}, outs, out.z, out.v, rec, res, true, false));
  detail::LinearDynamics& next = keep_matrices ? first : second;
  EXPECT_TRUE(driver.run(next, load, {0.01, 0.02}, outs, out.z, out.v, rec, res, false, true));
  out.steps = res.stats.steps;
  out.setups = first.setups() + second.setups();
  return out;
}

TEST(LinearDynamics, KeptFactorisationGivesTheSameSteps) {
  // refactor_ratio 0: a kept factorisation is used only at the very same cj, where a fresh one
  // is the same matrix: the same steps and state to the last bit.
  Robot r;
  const TwoRuns kept = two_runs(r, true, 0.0), fresh = two_runs(r, false, 0.0);
  EXPECT_EQ(kept.steps, fresh.steps);
  EXPECT_GT(kept.steps, 20);
  EXPECT_EQ(kept.z, fresh.z);
  EXPECT_EQ(kept.v, fresh.v);
  EXPECT_LE(kept.setups, fresh.setups);
}

}  // namespace
}  // namespace pkmfe
