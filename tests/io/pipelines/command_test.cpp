// The command pipelines write only to the Console they are given and return an outcome.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <functional>
#include <pkmfe/io/pipelines/command.hpp>
#include <pkmfe/io/pipelines/info.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/io/pipelines/sweep.hpp>
#include <sstream>
#include <string>

namespace pkmfe {
namespace {

std::string example(const std::string& name) {
  return std::string(PKMFE_SOURCE_DIR) + "/examples/" + name + ".yaml";
}

TEST(CommandPipelines, InfoAndSolvePrintOnTheConsoleOnly) {
  std::ostringstream out, err;
  const Console console{out, err, false, false};
  EXPECT_EQ(info_command(example("cantilever"), console), CommandOutcome::done);
  EXPECT_NE(out.str().find("mobility 0"), std::string::npos) << out.str();
  out.str("");
  SolveCommand solve;
  solve.model = example("cantilever");
  EXPECT_EQ(solve_command(solve, console), CommandOutcome::done);
  EXPECT_NE(out.str().find("tip u = [0, 0, -0.01905] m"), std::string::npos) << out.str();
  EXPECT_EQ(err.str(), "");
}

TEST(CommandPipelines, QuietPrintsNothing) {
  std::ostringstream out, err;
  const Console console{out, err, true, false};
  SolveCommand solve;
  solve.model = example("cantilever");
  EXPECT_EQ(solve_command(solve, console), CommandOutcome::done);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(err.str(), "");
}

TEST(CommandPipelines, SweepStoppedByMaxPosesThenResumed) {
  const std::string dir = ::testing::TempDir() + "pkmfe_command_sweep";
  std::filesystem::remove_all(dir);
  std::ostringstream out, err;
  const Console console{out, err, true, false};
  SweepCommand sweep;
  sweep.model = example("schonflies_sweep");
  sweep.out = dir;
  sweep.threads = 1;
  sweep.max_poses = 3;
  sweep.images = "svg";
  int guarded = 0;
  sweep.guard = [&guarded](const std::function<void()>& compute) {
    ++guarded;
    compute();
  };
  EXPECT_EQ(sweep_command(sweep, console), CommandOutcome::stopped);
  EXPECT_EQ(guarded, 1);
  EXPECT_NE(err.str().find("--max-poses 3 reached): 3 of"), std::string::npos) << err.str();
  EXPECT_NE(err.str().find("resume with: pkmfe sweep"), std::string::npos) << err.str();
  EXPECT_TRUE(std::filesystem::exists(dir + "/schonflies_sweep.partial.csv"));

  // A stop signal reported by the poll stops the sweep before any new pose.
  sweep.max_poses = 0;
  sweep.resume = true;
  sweep.stop_signal = [] { return SIGINT; };
  err.str("");
  EXPECT_EQ(sweep_command(sweep, console), CommandOutcome::stopped);
  EXPECT_NE(err.str().find("interrupted by SIGINT): 3 of"), std::string::npos) << err.str();

  sweep.stop_signal = nullptr;
  EXPECT_EQ(sweep_command(sweep, console), CommandOutcome::done);
  EXPECT_FALSE(std::filesystem::exists(dir + "/schonflies_sweep.partial.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/schonflies_sweep.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pkmfe
