// The solve pipeline on model files: physics against analytic results, error classes that are
// found only at solve time, the info summary, and the VTK text.
#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/vtk.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <string>

namespace pkmfe {
namespace {

std::string example(const std::string& name) {
  return std::string(PKMFE_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

const Vec6* find(const std::vector<NamedVec6>& v, const std::string& name) {
  for (const auto& x : v)
    if (x.name == name) return &x.value;
  return nullptr;
}

// Euler-Bernoulli cantilever: tip deflection F L^3 / (3 E I), rotation F L^2 / (2 E I); the
// compliance at the tip L^3 / (3 E I); first frequency (1.8751^2 / 2 pi) sqrt(E I / (rho A L^4)).
TEST(RunTest, CantileverAgainstBeamTheory) {
  const ModelFile f = read_model_file(example("cantilever"));
  RunOptions opt;
  opt.mode_shapes = true;
  const SolveReport r = run_analyses(f, opt);
  const double E = 210e9, I = 0.01 * 0.01 * 0.01 * 0.01 / 12.0, L = 1.0, F = 10.0;
  const double rhoA = 7850 * 1e-4;
  ASSERT_EQ(r.statics.size(), 1u);
  const Vec6* tip = find(r.statics[0].displacements, "tip");
  ASSERT_NE(tip, nullptr);
  EXPECT_NEAR((*tip)(2), -F * L * L * L / (3 * E * I), 1e-9);
  EXPECT_NEAR((*tip)(4), F * L * L / (2 * E * I), 1e-9);
  ASSERT_EQ(r.statics[0].loaded.size(), 1u);
  EXPECT_EQ(r.statics[0].loaded[0].name, "tip");
  // The support reaction balances the load: Fz = +F, My = -F L about the root... sign per the
  // wrench the support exerts on the structure.
  const Vec6* root = find(r.statics[0].reactions, "root");
  ASSERT_NE(root, nullptr);
  EXPECT_NEAR((*root)(2), F, 1e-6);
  EXPECT_EQ(r.model.mobility, 0);
  EXPECT_EQ(r.model.dofs, 120);
  ASSERT_TRUE(r.modal.has_value());
  ASSERT_EQ(r.modal->frequencies_hz.size(), 6u);
  const double f1 =
      1.87510407 * 1.87510407 / (2 * M_PI) * std::sqrt(E * I / (rhoA * L * L * L * L));
  EXPECT_NEAR(r.modal->frequencies_hz[0], f1, 1e-4 * f1);
  EXPECT_NEAR(r.modal->frequencies_hz[1], f1, 1e-4 * f1);  // square section: a pair
  ASSERT_EQ(r.modal->shapes.size(), 6u);
  EXPECT_EQ(r.modal->shapes[0].nodes.size(), f.model.nodes().size());
  ASSERT_TRUE(r.cartesian.has_value());
  EXPECT_NEAR(r.cartesian->C(2, 2), L * L * L / (3 * E * I), 1e-9);
  EXPECT_EQ(r.sha256.size(), 64u);
  EXPECT_EQ(r.system.formulation, Formulation::exact);

  const std::string s = format_summary(r);
  EXPECT_NE(s.find("mobility 0"), std::string::npos) << s;
  EXPECT_NE(s.find("tip u = "), std::string::npos) << s;
}

// Two cantilevers of length L/2 pinned together: each takes half the load.
TEST(RunTest, TwoBeamsPinnedShareTheLoad) {
  const SolveReport r = run_analyses(read_model_file(example("two_beams_pinned")));
  const double E = 210e9, I = 8.3333e-10, L = 0.5, F = 1.0;
  const Vec6* p1 = find(r.statics[0].displacements, "p1");
  const Vec6* p2 = find(r.statics[0].displacements, "p2");
  ASSERT_TRUE(p1 && p2);
  EXPECT_NEAR((*p1)(2), -(F / 2) * L * L * L / (3 * E * I), 1e-10);
  EXPECT_NEAR((*p1)(2), (*p2)(2), 1e-14);
  EXPECT_NEAR((*p1)(4), -(*p2)(4), 1e-12);  // symmetric: opposite end rotations
}

// By construction: statics of the seed formulation equal the exact formulation's to round-off; its
// frequencies are upper bounds of the exact ones.
TEST(RunTest, SeedFormulationMatchesExactStatics) {
  for (const char* name : {"two_beams_pinned", "tripod_3rps"}) {
    SCOPED_TRACE(name);
    ModelFile f = read_model_file(example(name));
    const SolveReport exact = run_analyses(f);
    f.analysis.system.formulation = Formulation::seed;
    const SolveReport seed = run_analyses(f);
    EXPECT_EQ(seed.system.formulation, Formulation::seed);
    ASSERT_EQ(seed.statics.size(), exact.statics.size());
    for (std::size_t c = 0; c < exact.statics.size(); ++c) {
      double scale = 0.0;
      for (const auto& d : exact.statics[c].displacements) scale = std::max(scale, d.value.norm());
      for (std::size_t i = 0; i < exact.statics[c].displacements.size(); ++i)
        EXPECT_LE((seed.statics[c].displacements[i].value - exact.statics[c].displacements[i].value)
                      .norm(),
                  1e-8 * scale)
            << exact.statics[c].displacements[i].name;
    }
    for (std::size_t k = 0; k < exact.modal->frequencies_hz.size(); ++k)
      EXPECT_GE(seed.modal->frequencies_hz[k], exact.modal->frequencies_hz[k] * (1 - 1e-9));
  }
}

TEST(RunTest, ExamplesAreStructures) {
  for (const char* name :
       {"cantilever", "portal_frame", "two_beams_pinned", "four_bar", "tripod_3rps"}) {
    SCOPED_TRACE(name);
    const ModelFile f = read_model_file(example(name));
    const ModelSummary s = inspect_model(f);
    EXPECT_EQ(s.mobility, 0);
    const SolveReport r = run_analyses(f);
    EXPECT_EQ(r.modal->frequencies_hz.size(), 6u);
    for (double fr : r.modal->frequencies_hz) EXPECT_GT(fr, 0.0);
  }
}

TEST(RunTest, TripodInfoListsJointCoordinates) {
  const ModelFile f = read_model_file(example("tripod_3rps"));
  const ModelSummary s = inspect_model(f);
  EXPECT_EQ(s.joints, 9);
  EXPECT_EQ(s.bodies, 2);
  EXPECT_EQ(s.fixed_bodies, 1);
  const std::string text = format_info(s, f.analysis);
  EXPECT_NE(text.find("p1: prismatic leg1_tube_top - leg1_rod_bottom: trans1 elastic 2e+07"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("s1: spherical"), std::string::npos);
  EXPECT_NE(text.find("rot1 passive, rot2 passive, rot3 passive"), std::string::npos);
}

const char* kHinged =
    "pkmfe: 1\n"
    "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n"
    "sections: {rod: {shape: circle, d: 0.02}}\n"
    "nodes: {g: [0, 0, 0], a: [0, 0, 0], b: [1, 0, 0]}\n"
    "beams: [{name: arm, nodes: [a, b], section: rod, material: steel, elements: 2}]\n"
    "supports: {g: fixed}\n"
    "joints: [{name: hinge, type: revolute, nodes: [g, a], axis: [0, 0, 1]}]\n"
    "loads: [{name: push, forces: [{node: b, F: [0, 10, 0]}]}]\n"
    "analysis:\n"
    "  static: {}\n"
    "  modal: {modes: 2}\n";  // line 11

TEST(RunTest, MechanismIsANumericalErrorNamingTheFreeDirection) {
  const ModelFile f = read_model_string(kHinged, "hinged.yaml");
  try {
    run_analyses(f);
    ADD_FAILURE();
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("hinged.yaml: the model is a mechanism"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint hinge rot1"), std::string::npos) << msg;
  }
  EXPECT_EQ(inspect_model(f).mobility, 1);
  // Locking the hinge makes it a structure.
  std::string locked = kHinged;
  locked.replace(locked.find("axis: [0, 0, 1]}"), 16, "axis: [0, 0, 1], actuation: locked}");
  EXPECT_EQ(run_analyses(read_model_string(locked, "locked.yaml")).model.mobility, 0);
}

TEST(RunTest, ModesNotLessThanDofsIsAnInputErrorWithTheKeyLine) {
  std::string yaml = kHinged;
  yaml.replace(yaml.find("  static: {}\n"), 13, "");
  yaml.replace(yaml.find("modes: 2"), 8, "modes: 14");  // now line 10; 13 independent dofs
  const ModelFile f = read_model_string(yaml, "m.yaml");
  try {
    run_analyses(f);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.yaml:10: analysis.modal.modes: 14 modes", 0), 0u)
        << e.what();
  }
  RunOptions opt;
  opt.modes = 100;
  EXPECT_THROW(run_analyses(f, opt), InputError);
}

TEST(RunTest, ModalAloneIsAllowedOnAMechanism) {
  std::string yaml = kHinged;
  yaml.replace(yaml.find("  static: {}\n"), 13, "");
  const SolveReport r = run_analyses(read_model_string(yaml, "free.yaml"));
  EXPECT_EQ(r.model.mobility, 1);
  ASSERT_EQ(r.modal->frequencies_hz.size(), 2u);
  EXPECT_LT(r.modal->frequencies_hz[0], 1e-3);  // the swinging mode
  EXPECT_GT(r.modal->frequencies_hz[1], 1.0);
}

TEST(VtkTest, PointsCellsAndData) {
  const ModelFile f = read_model_file(example("tripod_3rps"));
  const Model& m = f.model;
  std::vector<Vec6> nodes(m.nodes().size(), Vec6::Constant(0.5)), bodies(m.bodies().size());
  bodies[1] << 1, 2, 3, 4, 5, 6;
  const std::string s = vtu_string(m, nodes, bodies);
  const std::size_t np = m.nodes().size() + m.bodies().size();
  std::size_t links = 0;
  for (const auto& b : m.bodies()) links += b.nodes.size();
  const std::size_t nc = m.beams().size() + m.bodies().size() + links;
  EXPECT_NE(s.find("NumberOfPoints=\"" + std::to_string(np) + "\" NumberOfCells=\"" +
                   std::to_string(nc) + "\""),
            std::string::npos);
  EXPECT_NE(s.find("Name=\"displacement\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(s.find("Name=\"rotation\" NumberOfComponents=\"3\""), std::string::npos);
  EXPECT_NE(s.find("          1 2 3\n"), std::string::npos);  // the platform's displacement
  EXPECT_NE(s.find("          4 5 6\n"), std::string::npos);  // and rotation
  const std::string pvd = pvd_string({{8.5, "mode_001.vtu"}, {9.25, "a&b.vtu"}});
  EXPECT_NE(pvd.find("<DataSet timestep=\"8.5\" group=\"\" part=\"0\" file=\"mode_001.vtu\"/>"),
            std::string::npos);
  EXPECT_NE(pvd.find("file=\"a&amp;b.vtu\""), std::string::npos);
}

}  // namespace
}  // namespace pkmfe
