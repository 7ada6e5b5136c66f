#pragma once
/// \file reader_fixture.hpp
/// What the model-reader tests share: reading a model given as text, the message of the
/// InputError it throws, the "FILE:LINE: KEY: what" contract checked in one place, and a
/// temporary directory for files read with a model (CSV tables, large files).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <string>
#include <system_error>

namespace pkmfe::test {

/// The message of the InputError reading `yaml` (named `name` in messages) throws, or
/// "no error".
inline std::string reader_error_of(const std::string& yaml, const std::string& name) {
  try {
    read_model_string(yaml, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Reading `yaml` (named `name`) throws an InputError whose message is one line, starts with
/// "NAME:LINE: " and holds `key` and `what`.
inline void expect_reader_error(const std::string& yaml, const std::string& name, int line,
                                const std::string& key, const std::string& what) {
  try {
    read_model_string(yaml, name);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind(name + ":" + std::to_string(line) + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(key), std::string::npos) << "key '" << key << "' not in: " << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << "'" << what << "' not in: " << msg;
  }
}

/// A temporary directory named after the running test (and `prefix`), removed at its end.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix) {
    const ::testing::UnitTest& u = *::testing::UnitTest::GetInstance();
    dir_ = std::filesystem::temp_directory_path() /
           (prefix + std::to_string(u.random_seed()) + "_" + u.current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` to the file `name` in the directory.
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }
  /// The path of the file `name` in the directory.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// The path of "model.yaml" in the directory.
  std::string model() const { return path("model.yaml"); }

 private:
  std::filesystem::path dir_;
};

}  // namespace pkmfe::test
