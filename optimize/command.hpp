#pragma once
/// \file command.hpp
/// The pipeline behind `pkmfe optimize MODEL --out DIR` (docs/optimisation.md): reads the model
/// file and its `optimize` block, runs the optimisation (optimizer.hpp) with a progress line on
/// the console's err stream, writes the files (output.hpp) and prints the best design.
#include <functional>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <string>

namespace pkmfe {

/// The arguments of `pkmfe optimize MODEL`.
struct OptimizeCommand {
  std::string model;  ///< model file with an `optimize` block
  ReadOptions read;   ///< --set overrides of the file's parameters (not the variables)
  std::string out = "optimization";  ///< output directory (created)
  int threads = 0;                   ///< batch evaluation threads; 0: all cores
  bool resume = false;               ///< continue from OUT/optimize.checkpoint.json if there is one
  int max_generations = 0;           ///< > 0: run at most this many new generations, then stop
  /// > 1: the best design (and the Pareto front) evaluated again on the sweep grid with its
  /// steps divided by `refine` (optimize.json "refined"); the search itself uses the file's grid.
  int refine = 1;
  std::string program = "pkmfe";  ///< argv[0], for the resume command
  /// Polled after each generation (thread-safe): true stops the run after it.
  std::function<bool()> cancel;
};

/// `pkmfe optimize`: CommandOutcome::done when a feasible design was found, failed (exit 1)
/// when none was, stopped when `cancel` or max_generations stopped the run (the files hold
/// what was found, OUT/optimize.checkpoint.json the evaluations, and the resume command is
/// printed on err). Throws InputError for a bad file, optimize block or output directory, a
/// checkpoint without --resume, or one made for another input or block.
CommandOutcome optimize_command(const OptimizeCommand& command, const Console& console);

/// Ranks > 0 of `mpirun -np N pkmfe optimize` (distributed.hpp): reads the model and its block
/// silently, evaluates the blocks of designs rank 0 sends, writes nothing; returns rank 0's
/// exit code.
int optimize_worker(const OptimizeCommand& command);

}  // namespace pkmfe
