/// A two-storey 3D frame compared with CalculiX.
///
/// Source: CalculiX CrunchiX (ccx, G. Dhondt, http://www.calculix.de), an independent FE code:
/// B31 beam elements with *BEAM SECTION SECTION=RECT, *FREQUENCY step. ccx expands B31 into 3D
/// solid elements, so it is shear-flexible and carries rotary inertia: pkmfe is run with
/// Timoshenko beams (Cowper's shear areas of Section::rectangle); the members are slender
/// (L / h >= 25), where the shear coefficient hardly matters. Both codes converged: pkmfe with
/// 20 elements per member, ccx with 80 (its B31 converges like h^1.5..h^2 on this frame: 20, 40,
/// 80 elements per member give f1 0.3%, 0.1% and 0.04% above the extrapolated value). The
/// tolerance is 0.5% on the first 10 frequencies.
///
/// Torsion: the expanded B31 rectangle of ccx 2.20 has the torsional stiffness G Ip of an
/// unwarped section (Ip = Iy + Iz, the polar moment), not the Saint-Venant G J: a square
/// cantilever's torsional frequency from ccx equals sqrt(G Ip / (rho Ip)) / (4 L) within 0.1%
/// for 10 to 80 elements, 8.9% above the Saint-Venant value (test PeerTorsionIsUnwarped below).
/// Several of the frame's modes store 10-35% of their strain energy in member torsion, so the
/// pkmfe model of this comparison is given J = Ip, the torsion constant ccx actually uses (which
/// also makes pkmfe's torsional inertia rho J per length the physical rho Ip); with
/// the Saint-Venant J, pkmfe's f3 and f10 are 2.4% and 3.0% below ccx. Square sections, so that
/// ccx's and pkmfe's section axes cannot differ.
///
/// The frame is rigid-jointed (members share nodes, no pkmfe joints): ccx 2.20 silently ignores
/// equations on beam rotational dofs, so joints cannot be compared this way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <string>
#include <vector>

#include "calculix.hpp"
#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::RectangleDims;
using validation::ReportRow;

constexpr int kModes = 10;

struct Frame {
  Model model;
  std::map<std::string, RectangleDims> sections;
};

/// One bay of 4 m (x) by 3 m (y), storeys of 3.5 m and 3 m; columns 0.14 m square, beams along
/// x 0.12 m square, along y 0.10 m square; steel; the four column bases clamped. Torsion
/// constant J = Ip (ccx's).
Frame two_storey_frame(int elements_per_member) {
  const double X[2] = {0.0, 4.0}, Y[2] = {0.0, 3.0}, Z[3] = {0.0, 3.5, 6.5};
  const Material steel = Material::from_nu(210e9, 0.3, 7850.0);
  Frame f;
  f.model.name = "two_storey_frame";
  int node[2][2][3];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        node[i][j][k] =
            f.model.add_node("n" + std::to_string(i) + std::to_string(j) + std::to_string(k),
                             Vec3(X[i], Y[j], Z[k]));
  auto member = [&](const std::string& name, int a, int b, double side) {
    Section s = Section::rectangle(side, side);
    s.J = s.Iy + s.Iz;  // ccx's unwarped torsion (see the file comment)
    f.model.add_beam(name, a, b, s, steel, elements_per_member);
    f.sections[name] = RectangleDims{side, side};
  };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
        member("col" + std::to_string(i) + std::to_string(j) + std::to_string(k), node[i][j][k],
               node[i][j][k + 1], 0.14);
  for (int k = 1; k < 3; ++k) {
    for (int j = 0; j < 2; ++j)
      member("bx" + std::to_string(j) + std::to_string(k), node[0][j][k], node[1][j][k], 0.12);
    for (int i = 0; i < 2; ++i)
      member("by" + std::to_string(i) + std::to_string(k), node[i][0][k], node[i][1][k], 0.10);
  }
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i)
      f.model.add_support(node[i][j][0], {true, true, true, true, true, true});
  return f;
}

TEST(CalculixFrame, TwoStoreyFrameFrequencies) {
  const std::optional<std::string> ccx = validation::find_on_path("ccx");
  if (!ccx)
    GTEST_SKIP() << "ccx (CalculiX) is not on PATH; install the Debian package calculix-ccx to "
                    "run this comparison";

  // Reference: ccx, 80 B31 elements per member.
  const Frame fine = two_storey_frame(80);
  const validation::CalculixRun run = validation::run_calculix(
      *ccx, validation::calculix_frequency_deck(fine.model, fine.sections, kModes));
  ASSERT_TRUE(run.ok) << run.message;
  ASSERT_EQ(static_cast<int>(run.frequencies_hz.size()), kModes);

  // pkmfe, 20 elements per member, Timoshenko (and Euler-Bernoulli, reported only).
  const Frame frame = two_storey_frame(20);
  for (BeamTheory theory : {BeamTheory::timoshenko, BeamTheory::euler_bernoulli}) {
    SystemOptions so;
    so.beam = theory;
    System sys(frame.model, so);
    EigenOptions eo;
    eo.modes = kModes;
    const ModalResult r = solve_modal(sys, eo);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.frequencies_hz.size(), kModes);
    const bool timo = theory == BeamTheory::timoshenko;
    for (int k = 0; k < kModes; ++k) {
      ReportRow row;
      row.case_name = std::string("two-storey 3D frame, 20 el/member, ") +
                      (timo ? "Timoshenko" : "Euler-Bernoulli");
      row.quantity = "f" + std::to_string(k + 1) + " (Hz)";
      row.reference = run.frequencies_hz[k];
      row.value = r.frequencies_hz(k);
      row.tolerance = timo ? 5e-3 : 0.0;
      row.source = std::string(validation::kCalculix) + " " + run.version + ", B31, 80 el/member";
      check(row);
    }
  }
}

// The peer's torsion model, on which the comparison above relies (if a later ccx models
// Saint-Venant torsion, this fails and the frame's J = Ip must go): a 1 m cantilever of 10 mm
// square section, 10 B31 elements. Closed form of the fixed-free shaft, f1 = sqrt(G Jt /
// (rho Ip)) / (4 L) (e.g. Blevins, Formulas for Natural Frequency and Mode Shape, 1979, torsion
// of uniform shafts): with Jt = Ip (unwarped section) ccx has a frequency within 0.2%; with the
// Saint-Venant Jt = 0.1406 a^4 (Timoshenko & Goodier, Theory of Elasticity, 1970) it has none
// within 3%.
TEST(CalculixFrame, PeerTorsionIsUnwarped) {
  const std::optional<std::string> ccx = validation::find_on_path("ccx");
  if (!ccx)
    GTEST_SKIP() << "ccx (CalculiX) is not on PATH; install the Debian package calculix-ccx to "
                    "run this check";
  const double L = 1.0, a = 0.01;
  const Material steel = Material::from_nu(210e9, 0.3, 7850.0);
  Model m;
  m.name = "torsion_cantilever";
  const int root = m.add_node("root", Vec3::Zero());
  const int tip = m.add_node("tip", Vec3(L, 0.0, 0.0));
  m.add_beam("shaft", root, tip, Section::rectangle(a, a), steel, 10);
  m.add_support(root, {true, true, true, true, true, true});
  const validation::CalculixRun run = validation::run_calculix(
      *ccx, validation::calculix_frequency_deck(m, {{"shaft", {a, a}}}, 16));
  ASSERT_TRUE(run.ok) << run.message;
  const double Ip = a * a * a * a / 6.0, Jsv = 0.1406 * a * a * a * a;
  const double f_unwarped = std::sqrt(steel.G / steel.rho) / (4.0 * L);
  const double f_saint_venant = std::sqrt(steel.G * Jsv / (steel.rho * Ip)) / (4.0 * L);
  double nearest_unwarped = 1.0, nearest_sv = 1.0;
  for (double f : run.frequencies_hz) {
    nearest_unwarped = std::min(nearest_unwarped, std::abs(f / f_unwarped - 1.0));
    nearest_sv = std::min(nearest_sv, std::abs(f / f_saint_venant - 1.0));
  }
  EXPECT_LT(nearest_unwarped, 2e-3) << "ccx " << run.version << ": no torsion mode at G Ip";
  EXPECT_GT(nearest_sv, 3e-2) << "ccx " << run.version << " now models Saint-Venant torsion";
}

// The deck generator and parser on their own (no ccx needed): element and node counts,
// supports, and a .dat excerpt in ccx 2.20's format.
TEST(CalculixFrame, DeckAndParser) {
  const Frame f = two_storey_frame(2);
  const std::string deck = validation::calculix_frequency_deck(f.model, f.sections, 4);
  auto count = [&](const std::string& s) {
    int n = 0;
    for (std::size_t p = deck.find(s); p != std::string::npos; p = deck.find(s, p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("*ELEMENT, TYPE=B31"), 16);
  EXPECT_EQ(count("SECTION=RECT"), 16);
  EXPECT_NE(deck.find("*FREQUENCY\n4\n"), std::string::npos);
  const std::string dat =
      "\n     E I G E N V A L U E   O U T P U T\n\n"
      " MODE NO    EIGENVALUE                       FREQUENCY   \n"
      "                                     REAL PART            IMAGINARY PART\n"
      "                           (RAD/TIME)      (CYCLES/TIME     (RAD/TIME)\n\n"
      "      1   0.2758870E+04   0.5252495E+02   0.8359605E+01   0.0000000E+00\n"
      "      2   0.1102979E+05   0.1050228E+03   0.1671490E+02   0.0000000E+00\n\n"
      "     P A R T I C I P A T I O N   F A C T O R S\n\n"
      "      1   0.7164578E-13  -0.2942632E+01   0.3513131E-06   0.4289222E-14\n";
  const std::vector<double> hz = validation::parse_calculix_frequencies(dat);
  ASSERT_EQ(hz.size(), 2u);
  EXPECT_DOUBLE_EQ(hz[0], 8.359605);
  EXPECT_DOUBLE_EQ(hz[1], 16.71490);
}

}  // namespace
}  // namespace pkmfe
