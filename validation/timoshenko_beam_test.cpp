/// Simply supported (hinged-hinged) stocky beam against the exact Timoshenko and Rayleigh beam
/// frequency equations.
///
/// Source: S. M. Han, H. Benaroya, T. Wei, "Dynamics of transversely vibrating beams using four
/// engineering theories", J. Sound Vib. 225(5), 1999, 935-988 (hinged-hinged case). With
/// w = W sin(n pi x / L), psi = Psi cos(n pi x / L) both boundary conditions (w = 0 and
/// M = E I psi' = 0) hold exactly and the Timoshenko equations
///   rho A w_tt = k G A (w'' - psi'),   rho I psi_tt = E I psi'' + k G A (w' - psi)
/// give, with b^2 = rho A L^4 omega^2 / (E I), r^2 = I / (A L^2), s^2 = E I / (k G A L^2),
///   b^4 r^2 s^2 - b^2 (1 + (n pi)^2 (r^2 + s^2)) + (n pi)^4 = 0,
/// a quadratic in b^2 whose lower root is the bending frequency of mode n (the upper one is the
/// second, shear, spectrum). s = 0 (rigid in shear) gives the Rayleigh beam (Euler-Bernoulli
/// with rotary inertia), b^2 = (n pi)^4 / (1 + (n pi)^2 r^2).
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <string>

#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::kPi;
using validation::ReportRow;

constexpr double kL = 1.0;        // m
constexpr double kB = 0.1;        // m, width (local y)
constexpr double kH = 0.2;        // m, depth (local z): L / h = 5
constexpr double kK = 5.0 / 6.0;  // shear coefficient of the rectangle (Timoshenko)
constexpr int kElements = 100;
constexpr int kModes = 5;  // below the cut-off sqrt(k G A / (rho I)) of the second spectrum

Material steel() { return Material::from_nu(210e9, 0.3, 7850.0); }

Section stocky_section() {
  Section s;
  s.A = kB * kH;
  s.Iy = kB * kH * kH * kH / 12.0;  // bending in x-z (w, ry): the studied plane
  s.Iz = kH * kB * kB * kB / 12.0;
  s.J = 0.229 * kH * kB * kB * kB;  // restrained below; any positive value
  s.Asy = s.Asz = kK * s.A;
  return s;
}

/// Hinged-hinged frequency (Hz) of mode n from the frequency equation above; shear = false gives
/// the Rayleigh beam.
double hinged_hinged_hz(int n, bool shear) {
  const Material mat = steel();
  const Section s = stocky_section();
  const double r2 = s.Iy / (s.A * kL * kL);
  const double s2 = shear ? mat.E * s.Iy / (kK * mat.G * s.A * kL * kL) : 0.0;
  const double a2 = (n * kPi) * (n * kPi);
  const double B = 1.0 + a2 * (r2 + s2);
  double b2;
  if (shear) {
    // Lower root of r2 s2 X^2 - B X + a2^2 = 0, written without cancellation.
    b2 = 2.0 * a2 * a2 / (B + std::sqrt(B * B - 4.0 * r2 * s2 * a2 * a2));
  } else {
    b2 = a2 * a2 / B;
  }
  const double omega = std::sqrt(b2 * mat.E * s.Iy / (mat.rho * s.A)) / (kL * kL);
  return omega / (2.0 * kPi);
}

/// Beam along x, bending in the x-z plane only: w and ry free, the other dofs restrained (in a
/// straight beam axial, torsional and x-y bending motions are uncoupled from it); w = 0 at both
/// ends (hinges).
Model hinged_beam() {
  Model m;
  m.name = "hinged_stocky_beam";
  const int a = m.add_node("a", Vec3::Zero());
  const int b = m.add_node("b", Vec3(kL, 0.0, 0.0));
  m.add_beam("beam", a, b, stocky_section(), steel(), kElements);
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) {
    const bool end = (i == a || i == b);
    m.add_support(i, {true, true, end, true, false, true});
  }
  return m;
}

ModalResult solve(BeamTheory theory, bool dense) {
  const Model m = hinged_beam();
  SystemOptions so;
  so.beam = theory;
  so.mass = MassModel::consistent;
  System sys(m, so);
  EigenOptions eo;
  eo.modes = kModes;
  eo.force_dense = dense;
  eo.force_sparse = !dense;
  return solve_modal(sys, eo);
}

// Timoshenko beams with k A shear areas, converged within 0.1% on the first five modes. Shear
// and rotary inertia lower f1 by 6% and f5 by 49% from the Euler-Bernoulli value at L/h = 5.
// The element (Przemieniecki's, shear strain constant along an element) converges like h^2 here
// (f5: +0.41%, +0.10%, +0.025% at 40, 80, 160 elements), against h^4 for the Euler-Bernoulli
// element below.
TEST(TimoshenkoBeam, HingedHingedStockyBeam) {
  for (bool dense : {false, true}) {
    const ModalResult r = solve(BeamTheory::timoshenko, dense);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.frequencies_hz.size(), kModes);
    for (int n = 1; n <= kModes; ++n) {
      ReportRow row;
      row.case_name =
          std::string("Timoshenko hinged beam L/h = 5, 100 el, ") + (dense ? "dense" : "sparse");
      row.quantity = "f" + std::to_string(n) + " (Hz)";
      row.reference = hinged_hinged_hz(n, true);
      row.value = r.frequencies_hz(n - 1);
      row.tolerance = 1e-3;
      row.source = std::string(validation::kHanBenaroyaWei) + ", Timoshenko";
      check(row);
    }
  }
}

// The same beam with Euler-Bernoulli elements (consistent mass with rotary inertia) converges
// to the Rayleigh beam, which is 5% (f1) to 45% (f5) above the Timoshenko values: the test above
// does see the shear flexibility.
TEST(TimoshenkoBeam, HingedHingedRayleighLimit) {
  const ModalResult r = solve(BeamTheory::euler_bernoulli, false);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.frequencies_hz.size(), kModes);
  for (int n = 1; n <= kModes; ++n) {
    ReportRow row;
    row.case_name = "Euler-Bernoulli + rotary inertia, hinged beam L/h = 5, 100 el";
    row.quantity = "f" + std::to_string(n) + " (Hz)";
    row.reference = hinged_hinged_hz(n, false);
    row.value = r.frequencies_hz(n - 1);
    row.tolerance = 1e-3;
    row.source = std::string(validation::kHanBenaroyaWei) + ", Rayleigh";
    check(row);
    EXPECT_GT(hinged_hinged_hz(n, false), 1.04 * hinged_hinged_hz(n, true));
  }
}

}  // namespace
}  // namespace pkmfe
