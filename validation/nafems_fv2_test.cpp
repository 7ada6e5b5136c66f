/// NAFEMS FV2, pin-ended double cross, in-plane vibration.
///
/// Source: NAFEMS, Selected Benchmarks for Natural Frequency Analysis (F. Abbassian,
/// D. J. Dawswell, N. C. Knowles), publication R0015, Glasgow, 1987, test FV2; also The Standard
/// NAFEMS Benchmarks, TNSB Rev. 3, 1990. Eight arms of 5 m at 45 degrees from a common centre
/// (four 10 m members crossing at the centre), 0.125 m square section, E = 200 GPa, nu = 0.3,
/// rho = 8000 kg/m^3; the outer end of each arm pinned (ux = uy = 0); in-plane vibration in x-y
/// (uz = rx = ry = 0 at every node, rz free). Reference: f1 = 11.336 Hz, f2..f8 = 17.709 Hz,
/// f9 = 45.345 Hz, f10..f16 = 57.390 Hz. These are closed-form single-arm values (pinned-pinned,
/// pinned-clamped Euler-Bernoulli arms) that ignore the coupling of the arms at the centre, so
/// NAFEMS's target is 0.3% on modes 1 and 9 (exact for those shapes up to the discretisation)
/// and 1% on the repeated groups.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <string>
#include <vector>

#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::kPi;
using validation::ReportRow;

/// The FV2 model with `per_arm` elements per arm.
Model double_cross(int per_arm) {
  const double arm = 5.0, side = 0.125;
  Section s;
  s.A = side * side;
  s.Iy = s.Iz = side * side * side * side / 12.0;
  // Torsion plays no part in-plane (rx restrained); Saint-Venant J of a square, 0.1406 a^4
  // (Timoshenko & Goodier, Theory of Elasticity, ch. 10).
  s.J = 0.1406 * side * side * side * side;
  const Material steel = Material::from_nu(200e9, 0.3, 8000.0);

  Model m;
  m.name = "nafems_fv2";
  const int centre = m.add_node("centre", Vec3::Zero());
  std::vector<int> tips;
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4.0;
    const std::string name = "arm" + std::to_string(k);
    const int tip = m.add_node(name + ".tip", Vec3(arm * std::cos(a), arm * std::sin(a), 0.0));
    tips.push_back(tip);
    m.add_beam(name, centre, tip, s, steel, per_arm);
  }
  // In-plane: uz, rx, ry restrained at every node (the internal beam nodes "<arm>.<k>" too);
  // the tips pinned in x and y as well.
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) {
    bool tip = false;
    for (int t : tips) tip = tip || (t == i);
    m.add_support(i, {tip, tip, true, true, true, false});
  }
  return m;
}

struct Fv2Reference {
  int first, last;  ///< modes (1-based) of the group
  double hz;
  double tolerance;
};

const Fv2Reference kFv2[] = {
    {1, 1, 11.336, 0.003}, {2, 8, 17.709, 0.01}, {9, 9, 45.345, 0.003}, {10, 16, 57.390, 0.01}};

/// Solves FV2 and checks (or, with assert_tolerance false, only reports) the 16 frequencies.
void run_fv2(int per_arm, MassModel mass, bool dense, bool assert_tolerance) {
  const Model m = double_cross(per_arm);
  SystemOptions so;
  so.mass = mass;
  System sys(m, so);
  EigenOptions eo;
  eo.modes = 16;
  eo.force_dense = dense;
  eo.force_sparse = !dense;
  const ModalResult r = solve_modal(sys, eo);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.frequencies_hz.size(), 16);
  EXPECT_EQ(r.dense, dense);

  const char* mass_name = mass == MassModel::consistent ? "consistent" : "lumped";
  const std::string case_name = "FV2, " + std::to_string(per_arm) + " el/arm, " + mass_name + ", " +
                                (dense ? "dense" : "sparse");
  for (const Fv2Reference& g : kFv2) {
    for (int k = g.first; k <= g.last; ++k) {
      ReportRow row;
      row.case_name = case_name;
      row.quantity = "f" + std::to_string(k) + " (Hz)";
      row.reference = g.hz;
      row.value = r.frequencies_hz(k - 1);
      row.tolerance = assert_tolerance ? g.tolerance : 0.0;
      row.source = validation::kNafems;
      check(row);
    }
  }
}

// The NAFEMS mesh (4 elements per arm) and a converged one (16 per arm), consistent mass,
// through the sparse (Spectra shift-invert with the missing-mode check: two groups of 7 equal
// frequencies) and the dense path.
TEST(NafemsFv2, FourElementsPerArmSparse) { run_fv2(4, MassModel::consistent, false, true); }
TEST(NafemsFv2, FourElementsPerArmDense) { run_fv2(4, MassModel::consistent, true, true); }
TEST(NafemsFv2, SixteenElementsPerArmSparse) { run_fv2(16, MassModel::consistent, false, true); }
TEST(NafemsFv2, SixteenElementsPerArmDense) { run_fv2(16, MassModel::consistent, true, true); }

// Lumped mass (Ch.5 eqs 35-36): error O(h^2) and from below, reported on the NAFEMS mesh and
// at 16 elements per arm, asserted converged at 32.
TEST(NafemsFv2, LumpedMassFourElementsPerArm) { run_fv2(4, MassModel::lumped, false, false); }
TEST(NafemsFv2, LumpedMassSixteenElementsPerArm) { run_fv2(16, MassModel::lumped, false, false); }
TEST(NafemsFv2, LumpedMassThirtyTwoElementsPerArm) { run_fv2(32, MassModel::lumped, false, true); }

}  // namespace
}  // namespace pkmfe
