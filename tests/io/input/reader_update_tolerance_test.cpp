/// analysis.transient.update_tolerance (adaptive updates along a trajectory): read, defaulted,
/// passed through unchanged, and refused with "FILE:LINE: KEY: what" when negative, not a
/// number, or given without a trajectory.
#include <gtest/gtest.h>

#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/studies/trajectory_response.hpp>
#include <string>

#include "io/input/reader_fixture.hpp"

namespace pkmfe {
namespace {

const char* kMove =
    "pkmfe: 1\n"                                                               // 1
    "family: schonflies_4leg\n"                                                // 2
    "pose: {position: [0, 0, -0.70], rotation_z: 0}\n"                         // 3
    "trajectory: {type: line, to: {position: [0.05, 0, -0.70]}, law: scurve,"  //
    " vmax: 1.0, amax: 10, jmax: 500}\n"                                       // 4
    "analysis:\n"                                                              // 5
    "  transient:\n";                                                          // 6

const TransientSettings& settings(const ModelFile& f) { return f.analysis.transient; }

TEST(UpdateToleranceReaderTest, ReadAndDefault) {
  const ModelFile given =
      read_model_string(std::string(kMove) + "    update_tolerance: 2.5e-4\n", "move.yaml");
  EXPECT_DOUBLE_EQ(settings(given).update_tolerance, 2.5e-4);
  const ModelFile fixed =
      read_model_string(std::string(kMove) + "    update_tolerance: 0\n", "move.yaml");
  EXPECT_EQ(settings(fixed).update_tolerance, 0.0);
  const ModelFile defaulted =
      read_model_string(std::string(kMove) + "    dt_out: 1.0e-3\n", "move.yaml");
  // The file's default is the study's.
  EXPECT_EQ(settings(defaulted).update_tolerance, TrajectoryResponseOptions{}.update_tolerance);
}

TEST(UpdateToleranceReaderTest, BadValuesNameTheLine) {
  test::expect_reader_error(std::string(kMove) + "    update_tolerance: -1.0e-5\n", "move.yaml", 7,
                            "analysis.transient.update_tolerance: ", "must not be negative");
  test::expect_reader_error(std::string(kMove) + "    update_tolerance: small\n", "move.yaml", 7,
                            "analysis.transient.update_tolerance: ", "number");
  test::expect_reader_error(std::string(kMove) + "    update_tolerance: .nan\n", "move.yaml", 7,
                            "analysis.transient.update_tolerance: ", "");
}

TEST(UpdateToleranceReaderTest, OnlyAlongATrajectory) {
  const std::string frozen =
      "pkmfe: 1\n"
      "family: schonflies_4leg\n"
      "pose: {position: [0, 0, -0.70], rotation_z: 0}\n"
      "analysis:\n"
      "  transient:\n"
      "    update_tolerance: 1.0e-5\n"
      "    t_end: 1\n"
      "    loads: [{load: fx_1000N}]\n";
  test::expect_reader_error(frozen, "move.yaml", 6,
                            "analysis.transient.update_tolerance: ", "only along a trajectory");
}

TEST(UpdateToleranceOptionsTest, ValidateNamesTheKey) {
  TrajectoryResponseOptions o;
  o.update_tolerance = -1.0;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("update_tolerance: must be >= 0"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(got -1)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pkmfe
