#pragma once
// Shared by the optimisation tests: a model text read with its optimize block, and the input
// error of reading it.
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/optimize/spec.hpp>
#include <string>

namespace pkmfe::optimize_test {

struct Problem {
  std::string yaml;
  ModelFile file;
  OptimizeSpec spec;
};

/// The file `yaml` (named "t.yaml" in messages) and its optimize block.
inline Problem setup(const std::string& yaml) {
  Problem s{yaml, read_model_string(yaml, "t.yaml"), {}};
  s.spec = read_optimize_spec(yaml, "t.yaml", s.file);
  return s;
}

/// The InputError message of reading the block (and building its evaluator), "" if none.
inline std::string block_error(const std::string& yaml) {
  try {
    Problem s = setup(yaml);
    DesignEvaluator ev(yaml, "t.yaml", s.file, s.spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pkmfe::optimize_test
