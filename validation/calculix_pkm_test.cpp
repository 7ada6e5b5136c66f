/// Joints and rigid bodies compared with CalculiX: a two-beam hinge and the case-study robot.
///
/// Source: CalculiX CrunchiX (ccx, G. Dhondt, http://www.calculix.de) 2.20, an independent FE
/// code, on decks from validation::calculix_pkm_frequency_deck(): B31 beams, *RIGID BODY with
/// the bodies' mass and inertia as point masses, and joints built from translations only
/// (short stiff connector beams from the beam end to points on the joint axis, those points in
/// the body's rigid set), because ccx 2.20 ignores *EQUATION on the rotational dofs of beam
/// nodes. pkmfe models the same structures with its exact joint elimination.
///
/// Tolerances. The peer differs from pkmfe by (a) its expanded-solid B31 beam, run with 8x the
/// default elements (it converges like h^2 here: from 4x to 8x f1..f10 drop by 0.1-0.4%, so the
/// 8x values are within about 0.15% of converged; docs/performance.md); (b) shear: ccx's solid
/// section is shear-flexible with the shear coefficient of its (equivalent) rectangle, about 0.85,
/// while pkmfe's Euler-Bernoulli default has none and its Timoshenko option uses the tube's own
/// shear area (Cowper, 0.53 A): on the robot, Timoshenko lowers f1..f10 by 0.2-1.1% from
/// Euler-Bernoulli, so ccx, with 0.53/0.85 of that shear flexibility, must lie within about 0.8% of
/// Euler-Bernoulli and 1.2% of Timoshenko, on the other side of each; (c) connectors 1e5 times
/// stiffer than the stiffest beam, not rigid (0.003% on f1..f10 from 1e5 to 1e6). Asserted:
/// Euler-Bernoulli at the default mesh (the case study's model) within 1%, Timoshenko at 4x
/// within 1.5%, on f1..f10 at four poses. The hinge case (slender square members, L / a = 100,
/// shear negligible) is held to 0.5% on 8 modes, like the frame case of calculix_frame_test.cpp,
/// and so is the same model with both joints fixed (the generator's weld path); the welded pkmfe
/// model must be > 10% above the ccx hinge in f1, so that a connector construction that welded (or
/// freed) the joint fails.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "calculix.hpp"
#include "report.hpp"

namespace pkmfe {
namespace {

using validation::check;
using validation::ReportRow;

/// Beam 1 (1 m, clamped at x = 0) -R(z, passive)- hub (rigid body, 0.5 kg, com off the axis)
/// -R(y, elastic, 200 N m/rad)- beam 2 (1 m along x, far end held in translation only). Steel,
/// 10 mm square sections with J = Iy + Iz (ccx's unwarped torsion). `welded`: both joints
/// fixed.
Model two_beam_hinge(int elements, bool welded) {
  const Material steel = Material::from_nu(210e9, 0.3, 7850.0);
  Section s = Section::rectangle(0.01, 0.01);
  s.J = s.Iy + s.Iz;
  Model m;
  m.name = "two_beam_hinge";
  const int root = m.add_node("root", Vec3::Zero());
  const int t1 = m.add_node("beam1_tip", Vec3(1, 0, 0));
  const int h1 = m.add_node("hub_1", Vec3(1, 0, 0));
  const int h2 = m.add_node("hub_2", Vec3(1, 0, 0));
  const int s2 = m.add_node("beam2_start", Vec3(1, 0, 0));
  const int end = m.add_node("beam2_end", Vec3(2, 0, 0));
  m.add_beam("beam1", root, t1, s, steel, elements);
  m.add_beam("beam2", s2, end, s, steel, elements);
  RigidBody hub;
  hub.name = "hub";
  hub.mass = 0.5;
  hub.com = Vec3(1.0, 0.0, 0.05);
  hub.inertia = Vec3(4e-4, 5e-4, 3e-4).asDiagonal();
  hub.nodes = {h1, h2};
  m.add_rigid_body(hub);
  Joint j1;
  j1.name = "hinge_z";
  j1.type = welded ? JointType::fixed : JointType::revolute;
  j1.node_a = t1;
  j1.node_b = h1;
  if (!welded) j1.axes = {Vec3::UnitZ()};
  m.add_joint(j1);
  Joint j2;
  j2.name = "hinge_y";
  j2.type = welded ? JointType::fixed : JointType::revolute;
  j2.node_a = s2;
  j2.node_b = h2;
  if (!welded) {
    j2.axes = {Vec3::UnitY()};
    j2.actuation = {Actuation::elastic};
    j2.actuator_stiffness = {200.0};
  }
  m.add_joint(j2);
  m.add_support(root, {true, true, true, true, true, true});
  m.add_support(end, {true, true, true, false, false, false});
  return m;
}

VecX pkmfe_frequencies(const Model& m, BeamTheory theory, int modes) {
  SystemOptions so;
  so.beam = theory;
  System sys(m, so);
  EigenOptions eo;
  eo.modes = modes;
  const ModalResult r = solve_modal(sys, eo);
  EXPECT_TRUE(r.ok()) << r.message;
  return r.ok() ? r.frequencies_hz : VecX::Zero(modes);
}

TEST(CalculixPkm, TwoBeamHingeFrequencies) {
  const std::optional<std::string> ccx = validation::find_on_path("ccx");
  if (!ccx)
    GTEST_SKIP() << "ccx (CalculiX) is not on PATH; install the Debian package calculix-ccx to "
                    "run this comparison";
  constexpr int kModes = 8;
  validation::CalculixPkmOptions co;
  co.modes = kModes;
  const validation::CalculixRun run = validation::run_calculix(
      *ccx, validation::calculix_pkm_frequency_deck(two_beam_hinge(80, false), co));
  ASSERT_TRUE(run.ok) << run.message;
  ASSERT_EQ(static_cast<int>(run.frequencies_hz.size()), kModes);

  const VecX f = pkmfe_frequencies(two_beam_hinge(20, false), BeamTheory::timoshenko, kModes);
  const VecX fw = pkmfe_frequencies(two_beam_hinge(20, true), BeamTheory::timoshenko, kModes);
  std::printf("two-beam hinge: ccx %.3f s\n", run.seconds);
  for (int k = 0; k < kModes; ++k)
    std::printf("  f%d ccx %9.4f  pkmfe %9.4f (%+.3f%%)  pkmfe welded %9.4f\n", k + 1,
                run.frequencies_hz[k], f(k),
                100 * validation::relative_error(f(k), run.frequencies_hz[k]), fw(k));
  for (int k = 0; k < kModes; ++k) {
    ReportRow row;
    row.case_name = "two beams, revolute + elastic revolute, rigid hub, 20 el/beam, Timoshenko";
    row.quantity = "f" + std::to_string(k + 1) + " (Hz)";
    row.reference = run.frequencies_hz[k];
    row.value = f(k);
    row.tolerance = 5e-3;
    row.source = std::string(validation::kCalculix) + " " + run.version +
                 ", B31 80 el/beam, joints as connectors";
    check(row);
  }
  // The welded variant through the generator's fixed-joint path: ccx and pkmfe agree too.
  const validation::CalculixRun welded = validation::run_calculix(
      *ccx, validation::calculix_pkm_frequency_deck(two_beam_hinge(80, true), co));
  ASSERT_TRUE(welded.ok) << welded.message;
  ASSERT_EQ(static_cast<int>(welded.frequencies_hz.size()), kModes);
  for (int k = 0; k < kModes; ++k) {
    ReportRow row;
    row.case_name = "two beams, both joints fixed, rigid hub, 20 el/beam, Timoshenko";
    row.quantity = "f" + std::to_string(k + 1) + " (Hz)";
    row.reference = welded.frequencies_hz[k];
    row.value = fw(k);
    row.tolerance = 5e-3;
    row.source = std::string(validation::kCalculix) + " " + welded.version +
                 ", B31 80 el/beam, joints as connectors";
    check(row);
  }
  // The construction is a hinge, not a weld: the welded structure is far stiffer.
  EXPECT_GT(validation::relative_error(fw(0), run.frequencies_hz[0]), 0.10)
      << "welded f1 " << fw(0) << " Hz, ccx hinge f1 " << run.frequencies_hz[0] << " Hz";
}

/// The case-study robot with every link's element count multiplied by `refine`.
std::unique_ptr<Family> robot(int refine) {
  auto f = make_family("schonflies_4leg");
  for (const char* p : {"arm_elements", "coupler_elements", "link2_elements"})
    f->set_parameter(p, refine * f->parameter(p));
  return f;
}

TEST(CalculixPkm, SchonfliesRobotFrequencies) {
  const std::optional<std::string> ccx = validation::find_on_path("ccx");
  if (!ccx)
    GTEST_SKIP() << "ccx (CalculiX) is not on PATH; install the Debian package calculix-ccx to "
                    "run this comparison";
  constexpr int kModes = 10;
  const auto coarse = robot(1), fine = robot(4), peer = robot(8);
  const Vec3 positions[] = {Vec3(0, 0, -0.70), Vec3(0.10, 0.05, -0.65), Vec3(-0.05, -0.10, -0.75),
                            Vec3(0.15, 0.15, -0.60)};
  validation::CalculixPkmOptions co;
  co.modes = kModes;
  for (const Vec3& p : positions) {
    const Pose pose = Pose::from_rotation_z(p, 0.0);
    ASSERT_TRUE(coarse->inverse_kinematics(pose).reachable);
    const validation::CalculixRun run = validation::run_calculix(
        *ccx, validation::calculix_pkm_frequency_deck(peer->build(pose), co));
    ASSERT_TRUE(run.ok) << run.message;
    ASSERT_EQ(static_cast<int>(run.frequencies_hz.size()), kModes);
    const VecX eb = pkmfe_frequencies(coarse->build(pose), BeamTheory::euler_bernoulli, kModes);
    const VecX ti = pkmfe_frequencies(fine->build(pose), BeamTheory::timoshenko, kModes);
    std::printf("pose (%.2f, %.2f, %.2f): ccx %.3f s\n", p.x(), p.y(), p.z(), run.seconds);
    for (int k = 0; k < kModes; ++k) {
      std::printf(
          "  f%-2d ccx %9.3f  pkmfe EB(default mesh) %9.3f (%+.2f%%)  Timoshenko(4x) "
          "%9.3f (%+.2f%%)\n",
          k + 1, run.frequencies_hz[k], eb(k),
          100 * validation::relative_error(eb(k), run.frequencies_hz[k]), ti(k),
          100 * validation::relative_error(ti(k), run.frequencies_hz[k]));
      ReportRow row;
      char name[160];
      std::snprintf(name, sizeof name, "schonflies_4leg at (%.2f, %.2f, %.2f), 4x mesh, Timoshenko",
                    p.x(), p.y(), p.z());
      row.case_name = name;
      row.quantity = "f" + std::to_string(k + 1) + " (Hz)";
      row.reference = run.frequencies_hz[k];
      row.value = ti(k);
      row.tolerance = 1.5e-2;
      row.source = std::string(validation::kCalculix) + " " + run.version +
                   ", B31 8x mesh, joints as connectors";
      check(row);
      ReportRow eb_row = row;
      std::snprintf(name, sizeof name,
                    "schonflies_4leg at (%.2f, %.2f, %.2f), default mesh, Euler-Bernoulli", p.x(),
                    p.y(), p.z());
      eb_row.case_name = name;
      eb_row.value = eb(k);
      eb_row.tolerance = 1e-2;
      check(eb_row);
    }
  }
}

// Without ccx: the deck of the robot keeps every field within ccx's 20 characters (longer ones
// are silently truncated: "8.333333333333333e-02" is read as 8.33) and writes the spring and
// mass values with a decimal point (without one ccx reads a degree of freedom).
TEST(CalculixPkm, DeckFieldsFitCcx) {
  const auto f = robot(1);
  validation::CalculixPkmOptions co;
  const std::string deck = validation::calculix_pkm_frequency_deck(f->build(f->home_pose()), co);
  std::istringstream in(deck);
  std::string line, previous;
  int springs = 0, masses = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;  // SPRINGA's blank first data line
    if (line[0] == '*') {
      previous = line;
      continue;
    }
    if (previous == "*HEADING") continue;
    std::istringstream fields(line);
    std::string field;
    while (std::getline(fields, field, ',')) EXPECT_LE(field.size(), 21u) << line;  // + space
    if (previous.rfind("*SPRING", 0) == 0 || previous.rfind("*MASS", 0) == 0) {
      EXPECT_NE(line.find('.'), std::string::npos) << previous << ": " << line;
      (previous[1] == 'S' ? springs : masses)++;
    }
  }
  EXPECT_EQ(springs, 4);  // the four elastic actuators
  EXPECT_EQ(masses, 9);   // eight parallelogram bars and the platform
}

// Not run by default (a few seconds; for docs/performance.md): ccx's convergence in its mesh and
// its wall time per pose at the home pose, element counts 1x, 2x, 4x, 8x, beside pkmfe's time
// for the same pose from scratch (build, System, 10 modes). Run with
// --gtest_also_run_disabled_tests --gtest_filter='*CcxMeshStudy*'.
TEST(CalculixPkm, DISABLED_CcxMeshStudy) {
  const std::optional<std::string> ccx = validation::find_on_path("ccx");
  if (!ccx) GTEST_SKIP() << "ccx (CalculiX) is not on PATH";
  validation::CalculixPkmOptions co;
  co.modes = 10;
  for (int r : {1, 2, 4, 8}) {
    const auto f = robot(r);
    const Model m = f->build(f->home_pose());
    const validation::CalculixRun run =
        validation::run_calculix(*ccx, validation::calculix_pkm_frequency_deck(m, co));
    ASSERT_TRUE(run.ok) << run.message;
    std::printf("refine %d (%zu beam elements): ccx %.3f s:", r, m.beams().size(), run.seconds);
    for (double hz : run.frequencies_hz) std::printf(" %.3f", hz);
    // pkmfe from scratch on the same pose: build the model, the System, 10 modes.
    const auto t0 = std::chrono::steady_clock::now();
    const Model mp = f->build(f->home_pose());
    System sys(mp);
    EigenOptions eo;
    eo.modes = 10;
    const ModalResult res = solve_modal(sys, eo);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(res.ok()) << res.message;
    std::printf("\n  pkmfe from scratch %.4f s:", t);
    for (int k = 0; k < res.frequencies_hz.size(); ++k) std::printf(" %.3f", res.frequencies_hz(k));
    std::printf("\n");
  }
}

}  // namespace
}  // namespace pkmfe
