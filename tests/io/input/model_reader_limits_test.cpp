/// The reader's limits and the messages of out-of-range input: file kind and size, nesting
/// depth, hexadecimal and subnormal numbers, coordinates, output counts, and the unit warnings.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <string>

#include "io/input/reader_fixture.hpp"

namespace pkmfe {
namespace {

std::string base(const std::string& material, const std::string& b, const std::string& extra) {
  return "pkmfe: 1\n"
         "materials:\n"
         "  steel: " +
         material +
         "\n"
         "sections:\n"
         "  rod: {shape: circle, d: 0.02}\n"
         "nodes:\n"
         "  a: [0, 0, 0]\n"
         "  b: " +
         b +
         "\n"
         "beams:\n"
         "  - {name: beam, nodes: [a, b], section: rod, material: steel}\n"
         "supports:\n"
         "  a: fixed\n"
         "loads:\n"
         "  - name: tip\n"
         "    forces: [{node: b, F: [0, 0, -100]}]\n" +
         extra;
}
const std::string kSteel = "{E: 210e9, nu: 0.3, rho: 7850}";
const std::string kStatic = "analysis: {static: {loads: [tip]}}\n";

std::string error_of(const std::string& yaml) { return test::reader_error_of(yaml, "t.yaml"); }

bool has(const std::string& s, const std::string& part) { return s.find(part) != s.npos; }

TEST(ReaderLimitsTest, OnlyRegularFilesBelowTheSizeLimit) {
  const std::string msg = [] {
    try {
      read_model_file("/dev/zero");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_EQ(msg, "/dev/zero: cannot read model file: not a regular file");
  const std::string path =
      (std::filesystem::temp_directory_path() / "pkmfe_reader_limits_large.yaml").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << "pkmfe: 1\n" << std::string(kMaxModelFileBytes, '#') << "\n";
  }
  try {
    read_model_file(path);
    ADD_FAILURE() << "no error for a file above the limit";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "larger than the 4 MiB (4194304 bytes) limit")) << e.what();
  }
  std::remove(path.c_str());
}

TEST(ReaderLimitsTest, NestingTooDeep) {
  const std::string deep = "pkmfe: 1\nnodes: " + std::string(600, '[') + std::string(600, ']');
  const std::string msg = error_of(deep);
  EXPECT_TRUE(has(msg, "t.yaml:2: yaml: the nesting is too deep")) << msg;
}

TEST(ReaderLimitsTest, HexadecimalAndSubnormalNumbers) {
  std::string msg = error_of(base("{E: 0x1p40, nu: 0.3, rho: 7850}", "[1, 0, 0]", kStatic));
  EXPECT_TRUE(has(msg, "t.yaml:3: materials.steel.E: expected a decimal number, got '0x1p40'"))
      << msg;
  msg = error_of(base("{E: max, nu: 0.3, rho: 7850}", "[1, 0, 0]", kStatic));
  EXPECT_TRUE(has(msg, "t.yaml:3: materials.steel.E: expected a number, got 'max'")) << msg;
  EXPECT_FALSE(has(msg, "hexadecimal")) << msg;
  msg = error_of(base("{E: 1e-310, nu: 0.3, rho: 7850}", "[1, 0, 0]", kStatic));
  EXPECT_TRUE(has(msg, "t.yaml:3: materials.steel.E: is too small: 1e-310 is a subnormal")) << msg;
}

TEST(ReaderLimitsTest, CoordinatesInRange) {
  const std::string msg = error_of(base(kSteel, "[0, -1e308, 0]", kStatic));
  EXPECT_TRUE(has(msg, "t.yaml:8: nodes.b[1]: coordinate -1e+308 m is out of range")) << msg;
  const ModelFile f = read_model_string(base(kSteel, "[2500, 0, 0]", kStatic), "t.yaml");
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_TRUE(has(f.warnings[0], "t.yaml:8: nodes.b[0]: coordinate 2500 m: did you give mm?"))
      << f.warnings[0];
}

TEST(ReaderLimitsTest, UnitAndNothingToSolveWarnings) {
  ModelFile f =
      read_model_string(base("{E: 210000, nu: 0.3, rho: 7850}", "[1, 0, 0]", kStatic), "t.yaml");
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_TRUE(has(f.warnings[0], "E = 210000 Pa with rho = 7850 kg/m^3: did you give MPa?"))
      << f.warnings[0];
  f = read_model_string(base(kSteel, "[1, 0, 0]", ""), "t.yaml");
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_TRUE(has(f.warnings[0], "t.yaml:1: analysis: nothing to solve")) << f.warnings[0];
  f = read_model_string(base(kSteel, "[1, 0, 0]", kStatic), "t.yaml");
  EXPECT_TRUE(f.warnings.empty());
}

TEST(ReaderLimitsTest, OutputCountAndEndTime) {
  const std::string transient =
      "analysis:\n  transient:\n    t_end: 1e300\n    dt_out: 1e-300\n"
      "    loads: [{load: tip, history: step}]\n";
  std::string msg = error_of(base(kSteel, "[1, 0, 0]", transient));
  EXPECT_TRUE(has(msg,
                  "analysis.transient.dt_out: t_end / dt_out = 1e+300 s / 1e-300 s gives "
                  "inf output times (at most 1000000)"))
      << msg;
  const std::string long_run =
      "analysis:\n  transient:\n    t_end: 2e6\n    loads: [{load: tip, history: step}]\n";
  msg = error_of(base(kSteel, "[1, 0, 0]", long_run));
  EXPECT_TRUE(has(msg,
                  "t.yaml:18: analysis.transient.t_end: the simulated time 2e+06 s is longer "
                  "than the maximum of 1e+06 s"))
      << msg;
}

}  // namespace
}  // namespace pkmfe
