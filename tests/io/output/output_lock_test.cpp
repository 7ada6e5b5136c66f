/// The output directory's lock, the removal of stale temporaries and of an earlier series.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <string>

namespace pkmfe {
namespace {

namespace fs = std::filesystem;

class OutputLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pkmfe_lock_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void touch(const std::string& name) const { std::ofstream(dir_ / name) << "x"; }
  bool has(const std::string& name) const { return fs::exists(dir_ / name); }
  fs::path dir_;
};

TEST_F(OutputLockTest, ASecondLockFailsNamingTheHolderAndIsFreeAfterRelease) {
  {
    const OutputLock first(dir_.string());
    EXPECT_TRUE(fs::is_directory(dir_));
    try {
      const OutputLock second(dir_.string());
      ADD_FAILURE() << "a second lock was taken";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find((dir_ / ".pkmfe.lock").string() + ": in use by pid " +
                         std::to_string(::getpid())),
                std::string::npos)
          << msg;
    }
  }
  EXPECT_NO_THROW(OutputLock again(dir_.string()));
}

TEST_F(OutputLockTest, StaleTemporariesOfOurPatternAreRemovedNothingElse) {
  fs::create_directories(dir_);
  for (const char* n : {".results.json.tmp.Ab12Cd", ".pkmfe-probe.q1w2e3", "keep.tmp.txt",
                        ".hidden", "results.json", ".x.tmp.toolong1"})
    touch(n);
  { const OutputLock lock(dir_.string()); }
  EXPECT_FALSE(has(".results.json.tmp.Ab12Cd"));
  EXPECT_FALSE(has(".pkmfe-probe.q1w2e3"));
  for (const char* n : {"keep.tmp.txt", ".hidden", "results.json", ".x.tmp.toolong1"})
    EXPECT_TRUE(has(n)) << n;
}

TEST_F(OutputLockTest, RemoveSeriesRemovesOnlyThePrefixAndSuffix) {
  fs::create_directories(dir_);
  for (const char* n : {"mode_001.vtu", "mode_012.vtu", "mode_001.pvd", "modes.pvd", "xmode_1.vtu"})
    touch(n);
  EXPECT_EQ(remove_series(dir_.string(), "mode_", ".vtu"), 2);
  EXPECT_FALSE(has("mode_001.vtu"));
  EXPECT_FALSE(has("mode_012.vtu"));
  for (const char* n : {"mode_001.pvd", "modes.pvd", "xmode_1.vtu"}) EXPECT_TRUE(has(n)) << n;
}

TEST_F(OutputLockTest, TheSignalCleanupLeavesFinishedFilesAlone) {
  fs::create_directories(dir_);
  write_file_atomic((dir_ / "a.txt").string(), "done");
  remove_own_temporaries();  // nothing is being written: nothing to remove
  EXPECT_TRUE(has("a.txt"));
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir_)) n += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace pkmfe
