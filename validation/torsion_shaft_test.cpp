/// Fixed-free shaft in free torsional vibration.
///
/// Source: the wave equation of a uniform shaft, rho Ip theta_tt = G Jt theta_xx, fixed at
/// x = 0 and free at x = L: f_n = (2 n - 1) / (4 L) sqrt(G Jt / (rho Ip)) (e.g. R. D. Blevins,
/// Formulas for Natural Frequency and Mode Shape, Van Nostrand Reinhold, 1979, torsion of uniform
/// shafts). Jt is the torsion constant (Saint-Venant), Ip = Iy + Iz the polar moment that
/// carries the rotational inertia; they are equal only for circular sections. For a square of
/// side a, Jt = 0.1406 a^4 (S. P. Timoshenko, J. N. Goodier, Theory of Elasticity, 3rd ed., 1970,
/// torsion of rectangular bars) and Ip = a^4 / 6.
///
/// pkmfe's masses give torsion the inertia rho Ip per length (the book notes' "rho*J" is right
/// only for circular sections; with it the square shaft came out sqrt(Ip / Jt) = 1.089 times
/// the reference). Both sections are asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <string>

#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::ReportRow;

constexpr double kL = 1.0;
constexpr int kElements = 100;  // linear torsion elements: error (k h)^2 / 24, 0.03% on f3
constexpr int kModes = 3;

Material steel() { return Material::from_nu(210e9, 0.3, 7850.0); }

/// Shaft along x, only the twist rx free (every other dof restrained: bending and axial motions
/// are uncoupled from torsion in a straight beam), clamped at x = 0.
ModalResult solve_shaft(const Section& s) {
  Model m;
  m.name = "torsion_shaft";
  const int a = m.add_node("root", Vec3::Zero());
  const int b = m.add_node("tip", Vec3(kL, 0.0, 0.0));
  m.add_beam("shaft", a, b, s, steel(), kElements);
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i)
    m.add_support(i, {true, true, true, i == a, true, true});
  System sys(m);
  EigenOptions eo;
  eo.modes = kModes;
  return solve_modal(sys, eo);
}

double shaft_hz(int n, double Jt, double Ip) {
  const Material mat = steel();
  return (2.0 * n - 1.0) / (4.0 * kL) * std::sqrt(mat.G * Jt / (mat.rho * Ip));
}

/// Solves the shaft and checks f1..f_kModes against the wave-equation frequencies (stiffness
/// from the torsion constant J, inertia from the polar moment Iy + Iz), within 0.1%.
void check_shaft(const Section& s, const std::string& case_name) {
  const ModalResult r = solve_shaft(s);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.frequencies_hz.size(), kModes);
  for (int n = 1; n <= kModes; ++n) {
    ReportRow row;
    row.case_name = case_name;
    row.quantity = "f" + std::to_string(n) + " (Hz)";
    row.reference = shaft_hz(n, s.J, s.Iy + s.Iz);
    row.value = r.frequencies_hz(n - 1);
    row.tolerance = 1e-3;
    row.source = validation::kShaft;
    check(row);
  }
}

TEST(TorsionShaft, CircularSection) {
  const double d = 0.02, pi = validation::kPi;
  Section s;
  s.A = pi * d * d / 4.0;
  s.Iy = s.Iz = pi * d * d * d * d / 64.0;
  s.J = pi * d * d * d * d / 32.0;  // = Ip for a circle
  check_shaft(s, "fixed-free shaft, circular 20 mm, 100 el");
}

// Square section: stiffness from the torsion constant Jt, inertia from the polar moment Ip.
TEST(TorsionShaft, SquareSectionUsesThePolarMomentForInertia) {
  const double a = 0.02;
  Section s;
  s.A = a * a;
  s.Iy = s.Iz = a * a * a * a / 12.0;
  s.J = 0.1406 * a * a * a * a;
  check_shaft(s, "fixed-free shaft, square 20 mm, 100 el");
}

}  // namespace
}  // namespace pkmfe
