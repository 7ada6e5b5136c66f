/// analysis.transient in model files: every key, the load histories (tables from CSV files
/// relative to the model file), the defaults, and one error per kind of mistake with its
/// "FILE:LINE: KEY: what".
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <string>
#include <vector>

#include "io/input/reader_fixture.hpp"

namespace pkmfe {
namespace {

// A cantilever with two load cases; the tests append the transient block from line 20 on.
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
    "  - name: mid\n"                                                                // 16
    "    forces: [{node: beam.2, F: [0, 10, 0]}]\n"                                  // 17
    "analysis:\n"                                                                    // 18
    "  transient:\n";                                                                // 19

std::string with(const std::string& block) { return std::string(kBase) + block; }

ModelFile read(const std::string& block, const std::string& name = "test.yaml") {
  return read_model_string(with(block), name);
}

void expect_error(const std::string& block, int line, const std::string& key,
                  const std::string& what, const std::string& name = "test.yaml") {
  test::expect_reader_error(with(block), name, line, key + ": ", what);
}

/// A temporary directory holding CSV tables, removed at the end of the test.
struct TableDir : test::TempDir {
  TableDir() : TempDir("pkmfe_transient_reader_") {}
};

// Without t_end (--t-end supplies it) the integrator's checks do not judge dt_out against a
// guessed span: a 1 ns output interval is for a run of --t-end 1e-3 (1e6 output times).
TEST(TransientReaderTest, TimesNotGivenAreLeftToTheCommandLine) {
  const ModelFile f = read("    dt_out: 1.0e-9\n    loads: [{load: tip}]\n");
  EXPECT_EQ(f.analysis.transient.integrator.dt_out, 1e-9);
  EXPECT_EQ(f.analysis.transient.integrator.t_end, 0.0);
}

TEST(TransientReaderTest, EveryKey) {
  const ModelFile f = read(
      "    method: cvode\n"
      "    t_end: 0.5\n"
      "    dt_out: 1.0e-3\n"
      "    rtol: 1.0e-6\n"
      "    atol: 1.0e-10\n"
      "    max_step: 1.0e-3\n"
      "    control_velocities: true\n"
      "    modes: 12\n"
      "    damping: {rayleigh: [0.5, 2.0e-5]}\n"
      "    initial: {static: mid}\n"
      "    snapshot_every: 10\n"
      "    loads:\n"
      "      - {load: tip, history: step}\n"
      "      - {load: mid, history: {ramp: 0.01}}\n"
      "    outputs: [b, beam.2]\n");
  ASSERT_TRUE(f.analysis.has_transient);
  const TransientSettings& t = f.analysis.transient;
  EXPECT_EQ(t.integrator.method, TransientMethod::cvode);
  EXPECT_EQ(t.integrator.t_end, 0.5);
  EXPECT_EQ(t.integrator.dt_out, 1e-3);
  EXPECT_EQ(t.integrator.rtol, 1e-6);
  EXPECT_EQ(t.integrator.atol, 1e-10);
  EXPECT_EQ(t.integrator.max_step, 1e-3);
  EXPECT_TRUE(t.integrator.control_velocities);
  EXPECT_EQ(t.integrator.modes, 12);
  EXPECT_TRUE(t.modes_given);
  EXPECT_EQ(t.integrator.damping.kind, Damping::Kind::rayleigh);
  EXPECT_EQ(t.integrator.damping.alpha, 0.5);
  EXPECT_EQ(t.integrator.damping.beta, 2e-5);
  EXPECT_EQ(t.initial_static, "mid");
  EXPECT_EQ(t.integrator.snapshot_every, 10);
  ASSERT_EQ(t.loads.size(), 2u);
  EXPECT_EQ(t.loads[0].load, "tip");
  EXPECT_EQ(t.loads[0].history.kind, LoadHistory::Kind::step);
  EXPECT_EQ(t.loads[0].history.t0, 0.0);
  EXPECT_EQ(t.loads[1].load, "mid");
  EXPECT_EQ(t.loads[1].history.kind, LoadHistory::Kind::ramp);
  EXPECT_EQ(t.loads[1].history.duration, 0.01);
  EXPECT_EQ(t.outputs, (std::vector<std::string>{"b", "beam.2"}));
  ASSERT_EQ(t.output_owners.size(), 2u);
  EXPECT_EQ(t.output_owners[0], DofOwner::node(*f.model.find_node("b")));
  EXPECT_EQ(t.output_owners[1], DofOwner::node(*f.model.find_node("beam.2")));
  EXPECT_EQ(t.where, "test.yaml:20: analysis.transient");
  EXPECT_EQ(t.modes_where, "test.yaml:27: analysis.transient.modes");
  EXPECT_EQ(std::string(to_string(t.integrator.method)), "cvode");
}

TEST(TransientReaderTest, Defaults) {
  const ModelFile f = read("    t_end: 0.1\n    loads: [{load: tip}]\n");
  const TransientSettings& t = f.analysis.transient;
  EXPECT_EQ(t.integrator.method, TransientMethod::ida);
  EXPECT_EQ(t.integrator.dt_out, 0.0);  // t_end / 1000 when run (io/pipelines/simulate.hpp)
  EXPECT_EQ(t.integrator.rtol, 1e-8);
  EXPECT_EQ(t.integrator.atol, 1e-12);
  EXPECT_EQ(t.integrator.max_step, 0.0);
  EXPECT_FALSE(t.integrator.control_velocities);
  EXPECT_EQ(t.integrator.modes, 20);
  EXPECT_FALSE(t.modes_given);
  EXPECT_EQ(t.integrator.damping.kind, Damping::Kind::none);
  EXPECT_TRUE(t.initial_static.empty());
  EXPECT_EQ(t.integrator.snapshot_every, 0);
  ASSERT_EQ(t.loads.size(), 1u);
  EXPECT_EQ(t.loads[0].history.kind, LoadHistory::Kind::step);  // history: step by default
  // Outputs: the loaded nodes.
  EXPECT_EQ(t.outputs, std::vector<std::string>{"b"});
  // Not run by `solve`: no other analysis is switched on.
  EXPECT_FALSE(f.analysis.run_static);
  EXPECT_FALSE(f.analysis.run_modal);
}

TEST(TransientReaderTest, DefaultOutputsAreTheLoadedNodesOfLoadsAndInitialCase) {
  const ModelFile f = read(
      "    t_end: 0.1\n    initial: {static: mid}\n    loads: [{load: tip, history: constant}]\n");
  EXPECT_EQ(f.analysis.transient.outputs, (std::vector<std::string>{"beam.2", "b"}));
  EXPECT_EQ(f.analysis.transient.loads[0].history.kind, LoadHistory::Kind::constant);
  // A release test needs no loads.
  const ModelFile g = read("    t_end: 0.1\n    initial: {static: tip}\n");
  EXPECT_TRUE(g.analysis.transient.loads.empty());
  EXPECT_EQ(g.analysis.transient.outputs, std::vector<std::string>{"b"});
}

TEST(TransientReaderTest, Histories) {
  const ModelFile f = read(
      "    t_end: 1\n"
      "    loads:\n"
      "      - {load: tip, history: {step: 0.2}}\n"
      "      - {load: tip, history: {ramp: {duration: 0.1, t0: 0.3}}}\n"
      "      - {load: tip, history: {harmonic: {f_hz: 50, phase: 1.5, t0: 0.1}}}\n"
      "      - {load: tip, history: {harmonic: {f_hz: 5}}}\n"
      "      - {load: tip, history: {impulse: 0.002}}\n"
      "      - {load: tip, history: {impulse: {duration: 0.004, t0: 0.5}}}\n");
  const auto& l = f.analysis.transient.loads;
  ASSERT_EQ(l.size(), 6u);
  EXPECT_EQ(l[0].history.kind, LoadHistory::Kind::step);
  EXPECT_EQ(l[0].history.t0, 0.2);
  EXPECT_EQ(l[1].history.kind, LoadHistory::Kind::ramp);
  EXPECT_EQ(l[1].history.duration, 0.1);
  EXPECT_EQ(l[1].history.t0, 0.3);
  EXPECT_EQ(l[2].history.kind, LoadHistory::Kind::harmonic);
  EXPECT_EQ(l[2].history.frequency_hz, 50.0);
  EXPECT_EQ(l[2].history.phase, 1.5);
  EXPECT_EQ(l[2].history.t0, 0.1);
  EXPECT_EQ(l[3].history.phase, 0.0);
  EXPECT_EQ(l[3].history.t0, 0.0);
  EXPECT_EQ(l[4].history.kind, LoadHistory::Kind::impulse);
  EXPECT_EQ(l[4].history.duration, 0.002);
  EXPECT_EQ(l[4].history.t0, 0.0);
  EXPECT_EQ(l[5].history.duration, 0.004);
  EXPECT_EQ(l[5].history.t0, 0.5);
  // 50 Hz sampled at t_end / 1000 = 1 ms is only 20 points per period: fine, no warning.
  EXPECT_TRUE(f.warnings.empty());
}

TEST(TransientReaderTest, Warnings) {
  const ModelFile f = read(
      "    t_end: 1\n"
      "    dt_out: 0.01\n"
      "    loads:\n"
      "      - {load: tip, history: {step: 2}}\n"
      "      - {load: tip, history: {harmonic: {f_hz: 50}}}\n");
  ASSERT_EQ(f.warnings.size(), 2u);
  EXPECT_NE(f.warnings[0].find("test.yaml:23: analysis.transient.loads[0]: "), std::string::npos)
      << f.warnings[0];
  EXPECT_NE(f.warnings[0].find("never acts"), std::string::npos) << f.warnings[0];
  EXPECT_NE(f.warnings[1].find("fewer than 4 output points per period"), std::string::npos)
      << f.warnings[1];
}

TEST(TransientReaderTest, DampingForms) {
  EXPECT_EQ(read("    t_end: 1\n    damping: none\n    loads: [{load: tip}]\n")
                .analysis.transient.integrator.damping.kind,
            Damping::Kind::none);
  const Damping d = read("    t_end: 1\n    damping: {modal: 0.05}\n    loads: [{load: tip}]\n")
                        .analysis.transient.integrator.damping;
  EXPECT_EQ(d.kind, Damping::Kind::modal);
  EXPECT_EQ(d.ratio, 0.05);
}

TEST(TransientReaderTest, TableRelativeToTheModelFile) {
  TableDir dir;
  dir.write("hit.csv",
            "# an impact: time (s), factor\n"
            "t, factor\n"
            "0, 0\n"
            "\n"
            "0.001, 1   # peak\n"
            "0.002,0\n");
  const ModelFile f =
      read("    t_end: 0.01\n    loads: [{load: tip, history: {table: hit.csv}}]\n", dir.model());
  const LoadHistory& h = f.analysis.transient.loads[0].history;
  EXPECT_EQ(h.kind, LoadHistory::Kind::table);
  EXPECT_EQ(h.table_t, (std::vector<double>{0.0, 0.001, 0.002}));
  EXPECT_EQ(h.table_g, (std::vector<double>{0.0, 1.0, 0.0}));
  EXPECT_EQ(h.source, dir.path("hit.csv"));
  // An absolute path is taken as it is.
  const ModelFile g = read(
      "    t_end: 0.01\n    loads: [{load: tip, history: {table: " + dir.path("hit.csv") + "}}]\n",
      "elsewhere/test.yaml");
  EXPECT_EQ(g.analysis.transient.loads[0].history.table_t.size(), 3u);
}

TEST(TransientReaderTest, TableErrorsNameTheCsvFileAndLine) {
  TableDir dir;
  const std::string m = dir.model();
  const std::string key = "analysis.transient.loads[0].history.table";
  auto block = [](const std::string& file) {
    return "    t_end: 0.01\n    loads:\n      - {load: tip, history: {table: " + file + "}}\n";
  };
  dir.write("word.csv", "t, g\n0, 0\n0.1, x\n");
  expect_error(block("word.csv"), 22, key,
               dir.path("word.csv") + ":3: expected a finite factor, got 'x'", m);
  dir.write("three.csv", "0, 0\n0.1, 1, 2\n");
  expect_error(block("three.csv"), 22, key, "three.csv:2: expected two values 't, factor'", m);
  dir.write("one.csv", "0, 0\n0.1\n");
  expect_error(block("one.csv"), 22, key, "one.csv:2: expected two values", m);
  dir.write("back.csv", "0, 0\n0.2, 1\n0.1, 0\n");
  expect_error(block("back.csv"), 22, key, "back.csv:3: times must increase strictly", m);
  dir.write("nan.csv", "0, 0\nnan, 1\n");
  expect_error(block("nan.csv"), 22, key, "nan.csv:2: expected a finite time", m);
  dir.write("header2.csv", "t, g\nt, g\n0, 1\n");
  expect_error(block("header2.csv"), 22, key, "header2.csv:2: expected a finite time", m);
  dir.write("short.csv", "# only one row\n0, 1\n");
  expect_error(block("short.csv"), 22, key, "a table needs at least 2 rows", m);
  expect_error(block("none.csv"), 22, key, "cannot read table '" + dir.path("none.csv") + "'", m);
}

TEST(TransientReaderTest, Errors) {
  const std::string p = "analysis.transient";
  expect_error("    method: idaa\n    t_end: 1\n    loads: [{load: tip}]\n", 20, p + ".method",
               "unknown value 'idaa' (did you mean 'ida'?)");
  expect_error("    t_end: 0\n", 20, p + ".t_end", "must be positive");
  expect_error("    t_end: -1\n", 20, p + ".t_end", "must be positive");
  expect_error("    t_end: 1\n    dt_out: -0.1\n", 21, p + ".dt_out", "must be positive");
  expect_error("    t_end: 1\n    dt_out: 2\n", 21, p + ".dt_out", "must not exceed t_end");
  expect_error("    t_end: 100\n    dt_out: 1e-5\n", 21, p + ".dt_out", "output times (at most");
  expect_error("    t_end: 1\n    rtol: 0\n", 21, p + ".rtol", "must be positive");
  expect_error("    t_end: 1\n    rtol: 2\n", 21, p + ".rtol", "must be below 1");
  expect_error("    t_end: 1\n    atol: -1e-9\n", 21, p + ".atol", "must be positive");
  expect_error("    t_end: 1\n    max_step: -1\n", 21, p + ".max_step", "must not be negative");
  expect_error("    t_end: 1\n    control_velocities: maybe\n", 21, p + ".control_velocities",
               "expected true or false");
  expect_error("    t_end: 1\n    modes: 0\n", 21, p + ".modes", "at least 1");
  expect_error("    t_end: 1\n    modes: 2.5\n", 21, p + ".modes", "expected an integer");
  expect_error("    t_end: 1\n    snapshot_every: 0\n", 21, p + ".snapshot_every", "at least 1");
  expect_error("    t_end: 1\n    dampng: none\n", 21, p + ".dampng", "did you mean 'damping'");
  expect_error("    t_end: 1\n    damping: {modal: 10}\n", 21, p + ".damping.modal", "[0, 10)");
  expect_error("    t_end: 1\n    damping: {modal: -0.1}\n", 21, p + ".damping.modal", "[0, 10)");
  // Checked by TransientOptions::validate, reported at the line of the nested key.
  expect_error("    t_end: 1\n    damping:\n      modal: 12\n", 22, p + ".damping.modal",
               "the damping ratio must be in [0, 10) (got 12)");
  expect_error("    t_end: 1\n    method: cvode\n    rtol: 1\n", 22, p + ".rtol",
               "must be below 1 (got 1)");
  expect_error("    t_end: 1\n    damping: {rayleigh: [1]}\n", 21, p + ".damping.rayleigh",
               "a list of 2 numbers");
  expect_error("    t_end: 1\n    damping: {rayleigh: [-1, 0]}\n", 21, p + ".damping.rayleigh[0]",
               "must not be negative");
  expect_error("    t_end: 1\n    damping: {rayleigh: [1, 0], modal: 0.1}\n", 21, p + ".damping",
               "give one of");
  expect_error("    t_end: 1\n    damping: viscous\n", 21, p + ".damping", "unknown value");
  expect_error("    t_end: 1\n    initial: {static: tipp}\n", 21, p + ".initial.static",
               "unknown load case 'tipp' (did you mean 'tip'?)");
  expect_error("    t_end: 1\n    initial: still\n", 21, p + ".initial", "unknown value 'still'");
  expect_error("    t_end: 1\n    loads: [{load: nope}]\n", 21, p + ".loads[0].load",
               "unknown load case 'nope' (load cases: tip, mid)");
  expect_error("    t_end: 1\n    loads: [{lod: tip}]\n", 21, p + ".loads[0].lod",
               "did you mean 'load'");
  expect_error("    t_end: 1\n    loads: [{history: step}]\n", 21, p + ".loads[0].load",
               "missing required key 'load'");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: stepp}]\n", 21,
               p + ".loads[0].history", "did you mean 'step'");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {ramp: 0}}]\n", 21,
               p + ".loads[0].history.ramp", "must be positive");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {impulse: {t0: 1}}}]\n", 21,
               p + ".loads[0].history.impulse.duration", "missing required key 'duration'");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {harmonic: {phase: 1}}}]\n", 21,
               p + ".loads[0].history.harmonic.f_hz", "missing required key 'f_hz'");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {harmonic: {f_hz: -5}}}]\n", 21,
               p + ".loads[0].history.harmonic.f_hz", "must be positive");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {step: -1}}]\n", 21,
               p + ".loads[0].history.step", "must not be negative");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {step: 0, ramp: 1}}]\n", 21,
               p + ".loads[0].history", "give one history kind");
  expect_error("    t_end: 1\n    loads: [{load: tip, history: {constant: 1}}]\n", 21,
               p + ".loads[0].history.constant", "takes no value");
  expect_error("    t_end: 1\n    loads: [{load: tip}]\n    outputs: [bb]\n", 22, p + ".outputs[0]",
               "unknown node or rigid body 'bb' (did you mean 'b'?)");
  expect_error("    t_end: 1\n    loads: [{load: tip}]\n    outputs: [b, b]\n", 22,
               p + ".outputs[1]", "listed twice");
  expect_error("    t_end: 1\n    loads: [{load: tip}]\n    outputs: []\n", 22, p + ".outputs",
               "at least one");
  expect_error(
      "    t_end: 1\n    dt_out: 5e-6\n    loads: [{load: tip}]\n"
      "    outputs: [a, b, beam.1, beam.2, beam.3]\n",
      23, p + ".outputs", "recorded values (at most");
  expect_error("    t_end: 1\n", 20, p + ".loads", "nothing would move");
  expect_error("    [1, 2]\n", 20, p, "expected a map");
}

}  // namespace
}  // namespace pkmfe
