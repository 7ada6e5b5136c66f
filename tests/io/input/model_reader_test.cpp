#include <gtest/gtest.h>

#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/input/sha256.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/input/reader_fixture.hpp"

namespace pkmfe {
namespace {

// A small valid model; the error tests below replace one of its lines (numbered here).
const char* kBase =
    "pkmfe: 1\n"                                                                     // 1
    "materials:\n"                                                                   // 2
    "  steel: {E: 210e9, nu: 0.3, rho: 7850}\n"                                      // 3
    "sections:\n"                                                                    // 4
    "  rod: {shape: circle, d: 0.02}\n"                                              // 5
    "nodes:\n"                                                                       // 6
    "  a: [0, 0, 0]\n"                                                               // 7
    "  b: [1, 0, 0]\n"                                                               // 8
    "beams:\n"                                                                       // 9
    "  - {name: beam, nodes: [a, b], section: rod, material: steel, elements: 4}\n"  // 10
    "supports:\n"                                                                    // 11
    "  a: fixed\n"                                                                   // 12
    "loads:\n"                                                                       // 13
    "  - name: tip\n"                                                                // 14
    "    forces: [{node: b, F: [0, 0, -100]}]\n"                                     // 15
    "analysis:\n"                                                                    // 16
    "  static: {loads: [tip]}\n"                                                     // 17
    "  modal: {modes: 3}\n";                                                         // 18

/// kBase with line `line` (1-based) replaced by `text` (which may hold several lines).
std::string with_line(int line, const std::string& text) {
  std::istringstream in(kBase);
  std::string out, l;
  for (int i = 1; std::getline(in, l); ++i) out += (i == line ? text : l) + "\n";
  return out;
}

/// kBase with `text` appended.
std::string with_extra(const std::string& text) { return std::string(kBase) + text; }

/// Reads `yaml` expecting an InputError whose one-line message holds "test.yaml:LINE:", the key
/// and `what`.
void expect_input_error(const std::string& yaml, int line, const std::string& key,
                        const std::string& what) {
  test::expect_reader_error(yaml, "test.yaml", line, key, what);
}

TEST(ReaderTest, ReadsBaseModel) {
  const ModelFile f = read_model_string(kBase, "dir/test.yaml");
  EXPECT_EQ(f.model.name, "test");  // default: the file's stem
  EXPECT_EQ(f.source, "dir/test.yaml");
  EXPECT_EQ(f.sha256, sha256_hex(kBase));
  ASSERT_EQ(f.model.nodes().size(), 5u);  // a, b and 3 internal nodes
  EXPECT_TRUE(f.model.find_node("beam.1").has_value());
  EXPECT_TRUE(f.model.find_node("beam.3").has_value());
  EXPECT_EQ(f.model.beams().size(), 4u);
  EXPECT_NEAR(f.model.beams()[0].material.G, 210e9 / 2.6, 1.0);
  EXPECT_NEAR(f.model.beams()[0].section.A, M_PI * 0.01 * 0.01, 1e-15);
  ASSERT_EQ(f.model.supports().size(), 1u);
  for (bool b : f.model.supports()[0].fixed) EXPECT_TRUE(b);
  ASSERT_EQ(f.model.load_cases().size(), 1u);
  EXPECT_EQ(f.model.load_cases()[0].loads[0].F, Vec3(0, 0, -100));
  EXPECT_TRUE(f.analysis.run_static);
  EXPECT_EQ(f.analysis.static_loads, std::vector<std::string>{"tip"});
  EXPECT_TRUE(f.analysis.run_modal);
  EXPECT_EQ(f.analysis.modal.modes, 3);
  EXPECT_EQ(f.analysis.modes_where, "dir/test.yaml:18: analysis.modal.modes");
  EXPECT_FALSE(f.analysis.run_cartesian);
  EXPECT_EQ(f.user_nodes, (std::vector<std::string>{"a", "b"}));
}

// Every kind of item and option of the contract in one file.
TEST(ReaderTest, ReadsEveryFeature) {
  const std::string yaml = R"(pkmfe: 1
name: everything
description: all keys
materials:
  steel: {E: 210e9, G: 80e9, rho: 7850}
  alu: {E: 70e9, nu: 0.33, rho: 2700}
sections:
  sq: {A: 1.0e-4, Iy: 8.3e-10, Iz: 8.4e-10, J: 1.4e-9, Asy: 8e-5, Asz: 8e-5}
  rod: {shape: circle, d: 0.02}
  tube: {shape: tube, d: 0.03, t: 0.002}
  bar: {shape: rectangle, b: 0.01, h: 0.02}
nodes:
  a: [0, 0, 0]
  p1: [0.5, 0, 0]
  p2: [0.5, 0, 0]
  b: [1, 0, 0]
  c1: [0, 1, 0]
  c2: [1, 1, 0]
  g1: [0, 2, 0]
  g2: [1, 2, 0]
  q1: [0, 2, 0]
  q2: [1, 2, 0]
  q3: [1, 2, 0]
  r1: [2, 0, 0]
  r2: [2, 0, 0]
  s1: [3, 0, 0]
  s2: [3, 0, 0]
  t1: [4, 0, 0]
  t2: [4, 0, 0]
beams:
  - {name: left, nodes: [a, p1], section: sq, material: steel, elements: 2, up: [0, 0, 1]}
  - {name: right, nodes: [p2, b], section: rod, material: alu, roll: 0.5}
  - {nodes: [b, r1], section: tube, material: steel}
  - {nodes: [r2, s1], section: bar, material: steel}
  - {nodes: [s2, t1], section: bar, material: steel}
  - {nodes: [q1, c1], section: bar, material: steel}
  - {nodes: [q3, c2], section: bar, material: steel}
rigid_bodies:
  - {name: platform, mass: 2.0, inertia: [0.01, 0.02, 0.03, 0.001, 0, 0], nodes: [c1, c2]}
  - {name: ground, fixed: true, nodes: [g1, g2]}
  - {name: puck, mass: 1.0, com: [5, 5, 5], inertia: [1, 2, 3]}
joints:
  - {name: pin, type: spherical, nodes: [p1, p2], actuation: [passive, locked, {stiffness: 5}]}
  - {name: hinge, type: revolute, nodes: [g1, q1], axis: [0, 0, 2], actuation: locked}
  - {name: slide, type: prismatic, nodes: [q2, q3], axis: [1, 0, 0],
     actuation: {stiffness: 2.0e7},
     mass: {left: {m: 0.5, J: [1e-4, 1e-4, 1e-4]}, right: {m: 0.25}}}
  - {name: uj, type: universal, nodes: [r1, r2], axes: [[1, 0, 0], [0, 1, 0]]}
  - {name: flex, type: flexure, nodes: [s1, s2], axis: [0, 0, 1], stiffness: 15.0}
  - {name: flex6, type: flexure, real: true, nodes: [t1, t2], stiffness: [1, 2, 3, 4, 5, 6]}
  - {name: glue, type: fixed, nodes: [g2, q2]}
springs:
  - {name: k1, nodes: [b], stiffness: [1, 1, 1, 0, 0, 0]}
  - {name: k2, nodes: [a, b], axis: [0, 0, 1], stiffness: 100}
supports:
  a: [1, 1, 1, 0, 0, 1]
  t2: pinned
masses:
  p1: {m: 0.1, J: [1e-4, 1e-4, 1e-4]}
loads:
  - name: tip
    forces: [{node: p1, F: [0, 0, -1.0], M: [0, 1, 0]}, {node: platform, F: [1, 0, 0]},
             {body: platform, M: [0, 0, 1]}]
    gravity: [0, 0, -9.81]
  - name: other
    gravity: [0, 0, -9.81]
analysis:
  formulation: exact
  mass: lumped
  beam: timoshenko
  static: {}
  modal: {modes: 7, shift: -10}
  cartesian_stiffness: {body: platform}
)";
  const ModelFile f = read_model_string(yaml, "all.yaml");
  const Model& m = f.model;
  EXPECT_EQ(m.name, "everything");
  EXPECT_EQ(m.nodes().size(), 17u + 1u);  // 17 + left.1
  EXPECT_EQ(m.beams().size(), 8u);
  EXPECT_TRUE(m.find_node("left.1").has_value());
  EXPECT_EQ(m.beams()[0].orientation.up, Vec3(0, 0, 1));
  EXPECT_EQ(m.beams()[2].orientation.roll, 0.5);
  EXPECT_EQ(m.beams()[2].member, "right");
  EXPECT_EQ(m.beams()[3].member, "beam3");  // default name: beam<index from 1>
  EXPECT_NEAR(m.beams()[2].material.G, 70e9 / 2.66, 1.0);
  EXPECT_EQ(m.beams()[0].section.Asy, 8e-5);

  ASSERT_EQ(m.bodies().size(), 3u);
  EXPECT_EQ(m.bodies()[0].com, Vec3(0.5, 1, 0));  // mean of its nodes
  EXPECT_EQ(m.bodies()[0].inertia(0, 1), 0.001);
  EXPECT_TRUE(m.bodies()[1].fixed);
  EXPECT_EQ(m.bodies()[1].mass, 0.0);
  EXPECT_EQ(m.bodies()[2].com, Vec3(5, 5, 5));
  EXPECT_EQ(m.bodies()[2].inertia(2, 2), 3.0);

  ASSERT_EQ(m.joints().size(), 7u);
  const Joint& pin = m.joints()[0];
  ASSERT_EQ(pin.actuation.size(), 3u);
  EXPECT_EQ(pin.actuation[1], Actuation::locked);
  EXPECT_EQ(pin.actuation[2], Actuation::elastic);
  EXPECT_EQ(pin.actuator_stiffness[2], 5.0);
  EXPECT_EQ(m.joints()[1].type, JointType::revolute);
  EXPECT_EQ(m.joints()[1].actuation, std::vector<Actuation>{Actuation::locked});
  const Joint& slide = m.joints()[2];
  EXPECT_EQ(slide.actuator_stiffness, std::vector<double>{2.0e7});
  EXPECT_EQ(slide.mass_a.m, 0.5);
  EXPECT_EQ(slide.mass_a.J(1, 1), 1e-4);
  EXPECT_EQ(slide.mass_b.m, 0.25);
  EXPECT_EQ(m.joints()[3].axes.size(), 2u);
  ASSERT_EQ(m.joints()[4].stiffness.rows(), 1);
  EXPECT_EQ(m.joints()[4].stiffness(0, 0), 15.0);
  EXPECT_TRUE(m.joints()[5].flexure_real);
  ASSERT_EQ(m.joints()[5].stiffness.rows(), 6);
  EXPECT_EQ(m.joints()[5].stiffness(4, 4), 5.0);
  EXPECT_EQ(m.joints()[6].type, JointType::fixed);

  ASSERT_EQ(m.springs().size(), 2u);
  EXPECT_EQ(m.springs()[0].node_b, -1);
  EXPECT_EQ(m.springs()[1].k(2, 2), 100.0);
  EXPECT_EQ(m.springs()[1].k(0, 0), 0.0);

  ASSERT_EQ(m.supports().size(), 2u);
  EXPECT_EQ(m.supports()[0].fixed, (std::array<bool, 6>{true, true, true, false, false, true}));
  EXPECT_EQ(m.supports()[1].fixed, (std::array<bool, 6>{true, true, true, false, false, false}));
  ASSERT_EQ(m.point_masses().size(), 1u);
  EXPECT_EQ(m.point_masses()[0].m, 0.1);

  ASSERT_EQ(m.load_cases().size(), 2u);
  const LoadCase& tip = m.load_cases()[0];
  ASSERT_EQ(tip.loads.size(), 3u);
  EXPECT_EQ(tip.loads[0].M, Vec3(0, 1, 0));
  EXPECT_TRUE(tip.loads[1].target == DofOwner::body(0));  // no node named platform
  EXPECT_TRUE(tip.loads[2].target == DofOwner::body(0));
  EXPECT_EQ(tip.gravity, Vec3(0, 0, -9.81));

  const AnalysisSettings& a = f.analysis;
  EXPECT_EQ(a.system.mass, MassModel::lumped);
  EXPECT_EQ(a.system.beam, BeamTheory::timoshenko);
  EXPECT_EQ(a.static_loads, (std::vector<std::string>{"tip", "other"}));  // all by default
  EXPECT_EQ(a.modal.modes, 7);
  EXPECT_EQ(a.modal.shift, -10.0);
  EXPECT_TRUE(a.run_cartesian);
  EXPECT_TRUE(a.cartesian_owner == DofOwner::body(0));
  EXPECT_EQ(a.cartesian_target, "platform");
}

TEST(ReaderTest, LumpedTranslationalAndNoAnalysis) {
  ModelFile f = read_model_string(with_line(17, "  mass: lumped_translational"), "t.yaml");
  EXPECT_EQ(f.analysis.system.mass, MassModel::lumped_translational);
  EXPECT_FALSE(f.analysis.run_static);
  const std::string base = kBase;
  f = read_model_string(base.substr(0, base.find("analysis:")), "t");
  EXPECT_FALSE(f.analysis.run_static || f.analysis.run_modal || f.analysis.run_cartesian);
}

TEST(ReaderTest, FileThatDoesNotExist) {
  try {
    read_model_file("/nonexistent/dir/model.yaml");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/model.yaml: cannot read"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_model_file("/"), InputError);  // a directory
}

TEST(ReaderTest, ReadsExamples) {
  for (const char* name :
       {"cantilever", "portal_frame", "two_beams_pinned", "four_bar", "tripod_3rps"}) {
    const std::string path = std::string(PKMFE_SOURCE_DIR) + "/examples/" + name + ".yaml";
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(read_model_file(path));
  }
}

// ---- bad input: each message holds file:line and the key ------------------------------------

TEST(ReaderErrorTest, MalformedYaml) {
  expect_input_error(with_line(8, "  b: [1, 0, 0"), 9, "yaml", "malformed YAML");
  expect_input_error(with_line(3, "  steel: {E: 210e9, nu: 0.3, rho: 7850"), 4, "yaml",
                     "malformed YAML");
}

TEST(ReaderErrorTest, NotAMapOrEmpty) {
  expect_input_error("", 1, "pkmfe", "pkmfe: 1");
  expect_input_error("- 1\n- 2\n", 1, "pkmfe", "a model file is a map");
}

TEST(ReaderErrorTest, FormatVersion) {
  expect_input_error(with_line(1, "pkmfe: 2"), 1, "pkmfe", "unsupported format version 2");
  expect_input_error(with_line(1, "pkmfe: one"), 1, "pkmfe", "expected an integer");
  expect_input_error(with_line(1, "name: x"), 1, "pkmfe", "missing required key 'pkmfe'");
}

TEST(ReaderErrorTest, UnknownKeyWithSuggestion) {
  expect_input_error(with_line(10, "  - {name: beam, nodes: [a, b], secton: rod, material: steel}"),
                     10, "beams[0].secton", "unknown key 'secton' (did you mean 'section'?)");
  expect_input_error(with_line(2, "materails:"), 2, "materails", "did you mean 'materials'?");
  expect_input_error(with_line(3, "  steel: {E: 210e9, nu: 0.3, roh: 7850}"), 3,
                     "materials.steel.roh", "did you mean 'rho'?");
  expect_input_error(with_line(18, "  modl: {modes: 3}"), 18, "analysis.modl",
                     "did you mean 'modal'?");
  expect_input_error(with_line(18, "  zzzzzzzz: 1"), 18, "analysis.zzzzzzzz", "expected one of");
}

TEST(ReaderErrorTest, FamilyKeysAndNotImplementedYet) {
  // A family file takes no explicit structure; family keys need a family.
  expect_input_error(with_extra("family: stewart_6ups\n"), 2, "materials",
                     "unknown key 'materials'");
  expect_input_error(with_extra("sweep: {x: [0, 1, 0.1]}\n"), 19, "sweep",
                     "belongs to a family file");
  expect_input_error(with_extra("pose: {position: [0, 0, 0]}\n"), 19, "pose",
                     "belongs to a family file");
  expect_input_error(with_extra("parameters: {}\n"), 19, "parameters", "belongs to a family file");
  expect_input_error(with_extra("  transient: {t_end: 1}\n"), 19, "analysis.transient.loads",
                     "nothing would move");
  expect_input_error(with_extra("  formulation: sead\n"), 19, "analysis.formulation",
                     "unknown value 'sead' (did you mean 'seed'?)");
  EXPECT_EQ(read_model_string(with_extra("  formulation: seed\n"), "t").analysis.system.formulation,
            Formulation::seed);
}

TEST(ReaderErrorTest, MissingRequiredKey) {
  expect_input_error(with_line(10, "  - {name: beam, nodes: [a, b], section: rod}"), 10,
                     "beams[0].material", "missing required key 'material'");
  expect_input_error(with_line(3, "  steel: {E: 210e9, rho: 7850}"), 3, "materials.steel.G",
                     "missing required key 'G'");
  expect_input_error(with_line(6, "nodez:"), 6, "nodez", "did you mean 'nodes'");
  expect_input_error(with_line(14, "  - gravity: [0, 0, -9.81]"), 14, "loads[0].name",
                     "missing required key 'name'");
}

TEST(ReaderErrorTest, WrongType) {
  expect_input_error(with_line(3, "  steel: {E: abc, nu: 0.3, rho: 7850}"), 3, "materials.steel.E",
                     "expected a number, got 'abc'");
  expect_input_error(with_line(8, "  b: 5"), 8, "nodes.b", "expected a list of 3 numbers");
  expect_input_error(with_line(8, "  b: [1, 0]"), 8, "nodes.b", "expected a list of 3 numbers");
  expect_input_error(
      with_line(10,
                "  - {name: beam, nodes: [a, b], section: rod, material: steel, elements: "
                "2.5}"),
      10, "beams[0].elements", "expected an integer");
  expect_input_error(with_line(12, "  a: [1, 1, 1, 0, 0, 2]"), 12, "supports.a[5]",
                     "expected 0 or 1");
  expect_input_error(with_line(12, "  a: clamped"), 12, "supports.a", "expected fixed, pinned");
  expect_input_error(with_line(10, "  x: 1"), 10, "beams", "expected a list of beams");
  expect_input_error(with_line(17, "  static: [tip]"), 17, "analysis.static", "expected a map");
  expect_input_error(with_line(17, "  mass: heavy"), 17, "analysis.mass", "unknown value 'heavy'");
  expect_input_error(with_line(17, "  beam: timoshenk"), 17, "analysis.beam",
                     "did you mean 'timoshenko'");
}

TEST(ReaderErrorTest, NonPositiveProperties) {
  expect_input_error(with_line(3, "  steel: {E: 0, nu: 0.3, rho: 7850}"), 3, "materials.steel.E",
                     "must be positive");
  expect_input_error(with_line(3, "  steel: {E: 210e9, G: -1, rho: 7850}"), 3, "materials.steel.G",
                     "must be positive");
  expect_input_error(with_line(3, "  steel: {E: 210e9, nu: 0.3, rho: -7850}"), 3,
                     "materials.steel.rho", "must be positive");
  expect_input_error(with_line(3, "  steel: {E: 210e9, nu: 0.7, rho: 7850}"), 3,
                     "materials.steel.nu", "Poisson");
  const char* props[] = {"A", "Iy", "Iz", "J"};
  for (const char* p : props) {
    std::string line = "  rod: {A: 1e-4, Iy: 1e-9, Iz: 1e-9, J: 2e-9}";
    line.replace(line.find(std::string(p) + ": ") + std::string(p).size() + 2,
                 std::string(p) == "A" ? 4 : 4, "-0.0");
    SCOPED_TRACE(line);
    expect_input_error(with_line(5, line), 5, std::string("sections.rod.") + p, "must be positive");
  }
  expect_input_error(with_line(5, "  rod: {shape: circle, d: 0}"), 5, "sections.rod.d",
                     "must be positive");
  expect_input_error(with_line(5, "  rod: {shape: tube, d: 0.02, t: 0.02}"), 5, "sections.rod.t",
                     "at most d/2");
}

TEST(ReaderErrorTest, NotFinite) {
  expect_input_error(with_line(3, "  steel: {E: .nan, nu: 0.3, rho: 7850}"), 3, "materials.steel.E",
                     "finite");
  expect_input_error(with_line(8, "  b: [1, .inf, 0]"), 8, "nodes.b[1]", "finite");
  expect_input_error(with_line(8, "  b: [1, -.Inf, 0]"), 8, "nodes.b[1]", "finite");
  expect_input_error(with_line(8, "  b: [1e999, 0, 0]"), 8, "nodes.b[0]", "finite");
  expect_input_error(with_line(15, "    forces: [{node: b, F: [0, 0, nan]}]"), 15,
                     "loads[0].forces[0].F[2]", "finite");
}

TEST(ReaderErrorTest, DuplicateNames) {
  expect_input_error(with_line(8, "  a: [1, 0, 0]"), 8, "nodes.a", "duplicate node name 'a'");
  expect_input_error(with_line(3,
                               "  steel: {E: 1, nu: 0.3, rho: 1}\n  steel: {E: 2, nu: 0.3, "
                               "rho: 1}"),
                     4, "materials.steel", "duplicate material name 'steel'");
  expect_input_error(with_line(10,
                               "  - {name: beam, nodes: [a, b], section: rod, material: steel}\n"
                               "  - {name: beam, nodes: [b, a], section: rod, material: steel}"),
                     11, "beams[1].name", "duplicate beam name 'beam'");
  expect_input_error(with_line(17, "  static: {loads: [tip]}\n  static: {loads: [tip]}"), 18,
                     "analysis.static", "duplicate key 'static'");
  expect_input_error(with_line(15, "    forces: [{node: b, F: [0, 0, -100]}]\n  - name: tip"), 16,
                     "loads[1].name", "duplicate load case name 'tip'");
}

TEST(ReaderErrorTest, UnknownReferences) {
  expect_input_error(
      with_line(10, "  - {name: beam, nodes: [a, b], section: rod, material: steal}"), 10,
      "beams[0].material", "unknown material 'steal' (did you mean 'steel'?)");
  expect_input_error(with_line(10,
                               "  - {name: beam, nodes: [a, b], section: rd, material: "
                               "steel}"),
                     10, "beams[0].section", "unknown section 'rd'");
  expect_input_error(with_line(10,
                               "  - {name: beam, nodes: [a, c], section: rod, material: "
                               "steel}"),
                     10, "beams[0].nodes[1]", "unknown node 'c'");
  expect_input_error(with_line(12, "  x: fixed"), 12, "supports.x", "unknown node 'x'");
  expect_input_error(with_line(15, "    forces: [{body: b, F: [0, 0, -100]}]"), 15,
                     "loads[0].forces[0].body", "unknown rigid body 'b'");
  expect_input_error(with_line(17, "  static: {loads: [tipp]}"), 17, "analysis.static.loads[0]",
                     "unknown load case 'tipp' (did you mean 'tip'?)");
  expect_input_error(with_extra("  cartesian_stiffness: {node: bb}\n"), 19,
                     "analysis.cartesian_stiffness.node", "unknown node or rigid body 'bb'");
  expect_input_error(with_extra("rigid_bodies:\n  - {name: p, mass: 1, nodes: [a, zz]}\n"), 20,
                     "rigid_bodies[0].nodes[1]", "unknown node 'zz'");
}

TEST(ReaderErrorTest, ZeroLengthBeam) {
  expect_input_error(with_line(8, "  b: [0, 0, 0]"), 10, "beams[0].nodes", "zero length");
}

const char* kJointBase =
    "pkmfe: 1\n"                                                         // 1
    "materials: {steel: {E: 210e9, nu: 0.3, rho: 7850}}\n"               // 2
    "sections: {rod: {shape: circle, d: 0.02}}\n"                        // 3
    "nodes: {a: [0, 0, 0], b: [1, 0, 0], c: [1, 0, 0], d: [2, 0, 0]}\n"  // 4
    "beams:\n"                                                           // 5
    "  - {name: l, nodes: [a, b], section: rod, material: steel}\n"      // 6
    "  - {name: r, nodes: [c, d], section: rod, material: steel}\n"      // 7
    "supports: {a: fixed, d: fixed}\n"                                   // 8
    "joints:\n";                                                         // 9

TEST(ReaderErrorTest, JointChecks) {
  const std::string base = kJointBase;
  EXPECT_NO_THROW(read_model_string(
      base + "  - {name: j, type: revolute, nodes: [b, c], axis: [0, 0, 1]}\n", "test.yaml"));
  expect_input_error(base + "  - {name: j, type: revolute, nodes: [a, c], axis: [0, 0, 1]}\n", 10,
                     "joints[0].nodes", "do not coincide");
  expect_input_error(base + "  - {name: j, type: revolute, nodes: [b, c], axis: [0, 0, 0]}\n", 10,
                     "joints[0].axis", "zero length");
  expect_input_error(
      base + "  - {name: j, type: universal, nodes: [b, c], axes: [[0, 0, 1], [0, 0, -2]]}\n", 10,
      "joints[0].axes", "parallel");
  expect_input_error(base + "  - {name: j, type: revolute, nodes: [b, c]}\n", 10, "joints[0].axis",
                     "needs one axis");
  expect_input_error(base + "  - {name: j, type: spherical, nodes: [b, c], axis: [1, 0, 0]}\n", 10,
                     "joints[0].axis", "takes no axis");
  expect_input_error(base + "  - {name: j, type: revolut, nodes: [b, c], axis: [0, 0, 1]}\n", 10,
                     "joints[0].type", "did you mean 'revolute'");
  expect_input_error(
      base + "  - {name: j, type: revolute, nodes: [b, c], axis: [0, 0, 1], stiffness: 3}\n", 10,
      "joints[0].stiffness", "only flexure joints");
  expect_input_error(base + "  - {name: j, type: flexure, nodes: [b, c], axis: [0, 0, 1]}\n", 10,
                     "joints[0].stiffness", "missing required key 'stiffness'");
  expect_input_error(base + "  - {name: j, type: spherical, nodes: [b, c], actuation: [locked]}\n",
                     10, "joints[0].actuation", "one per joint coordinate");
  expect_input_error(
      base +
          "  - {name: j, type: prismatic, nodes: [b, c], axis: [1, 0, 0], actuation: "
          "{stiffness: 0}}\n",
      10, "joints[0].actuation.stiffness", "must be positive");
  expect_input_error(
      base +
          "  - {name: j, type: prismatic, nodes: [b, c], axis: [1, 0, 0], actuation: "
          "free}\n",
      10, "joints[0].actuation", "unknown value 'free'");
  expect_input_error(
      base + "  - {name: j, type: flexure, real: true, nodes: [b, c], stiffness: [1, 2, 3]}\n", 10,
      "joints[0].stiffness", "6x6");
  expect_input_error(base +
                         "  - {name: j, type: spherical, nodes: [b, c]}\n"
                         "  - {name: j, type: spherical, nodes: [b, c]}\n",
                     11, "joints[1].name", "duplicate joint name 'j'");
}

TEST(ReaderErrorTest, ModalModes) {
  expect_input_error(with_line(18, "  modal: {modes: 0}"), 18, "analysis.modal.modes",
                     "at least 1");
  expect_input_error(with_line(18, "  modal: {modes: -3}"), 18, "analysis.modal.modes",
                     "at least 1");
  // Checked by EigenOptions::validate, reported at the line of the key.
  expect_input_error(with_line(18, "  modal:\n    shift: -5\n    modes: 0"), 20,
                     "analysis.modal.modes: must be at least 1 (got 0)", "at least 1");
}

TEST(ReaderErrorTest, BodyChecks) {
  expect_input_error(with_extra("rigid_bodies:\n  - {name: p, nodes: [b]}\n"), 20,
                     "rigid_bodies[0].mass", "missing required key 'mass'");
  expect_input_error(
      with_extra("rigid_bodies:\n  - {name: p, mass: 1, inertia: [1, 1, 1, 5, 0, 0], nodes: "
                 "[b]}\n"),
      20, "rigid_bodies[0].inertia", "positive semi-definite");
  expect_input_error(with_extra("rigid_bodies:\n  - {name: p, mass: -1, nodes: [b]}\n"), 20,
                     "rigid_bodies[0].mass", "must not be negative");
}

TEST(ReaderTest, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("section", "section"), 0);
  EXPECT_EQ(edit_distance("roh", "rho"), 1);  // a transposition counts once
}

}  // namespace
}  // namespace pkmfe

namespace pkmfe {
namespace {

// A family file: parameters applied, pose read, the Model built there, sweep grid read; bad
// parameter names and values are named with their line.
TEST(ReaderFamilyTest, ReadsAFamilyFile) {
  const std::string yaml =
      "pkmfe: 1\n"
      "family: schonflies_4leg\n"
      "parameters: {arm_elements: 2}\n"
      "pose: {position: [0.05, 0, -0.7], rotation_z: 0.1}\n"
      "analysis: {static: {loads: [fx_1000N]}, modal: {modes: 4}}\n"
      "sweep: {x: [-0.1, 0.1, 0.05], z: [-0.75, -0.65, 0.05]}\n";
  const ModelFile f = read_model_string(yaml, "fam.yaml");
  ASSERT_TRUE(f.family.has_value());
  EXPECT_EQ(f.family->family->parameter("arm_elements"), 2.0);
  EXPECT_NEAR(f.family->pose.rotation_z(), 0.1, 1e-15);
  EXPECT_TRUE(f.family->has_sweep);
  EXPECT_EQ(f.family->sweep.size(), 5 * 1 * 3);
  // The model is the family's at that pose.
  const Model direct = f.family->family->build(f.family->pose);
  EXPECT_EQ(f.model.nodes().size(), direct.nodes().size());
  EXPECT_EQ(f.analysis.static_loads, std::vector<std::string>{"fx_1000N"});
  expect_input_error("pkmfe: 1\nfamily: stewart_6ups\nparameters: {leg_stifness: 1}\n", 3,
                     "parameters.leg_stifness", "unknown parameter");
  expect_input_error("pkmfe: 1\nfamily: nope\n", 2, "family", "nope");
  expect_input_error("pkmfe: 1\nfamily: schonflies_4leg\npose: {position: [0, 0, 5]}\n", 3, "pose",
                     "unreachable");
}

}  // namespace
}  // namespace pkmfe
