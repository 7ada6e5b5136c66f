#pragma once
/// \file command.hpp
/// What the command pipelines (solve.hpp, simulate.hpp, info.hpp, sweep.hpp) share: the
/// Console they write their messages to, and the outcome they return. Errors are thrown
/// (InputError for bad input, NumericalError for a numerical failure); the caller maps
/// outcomes and errors to exit codes.
#include <chrono>
#include <ostream>
#include <string>
#include <vector>

namespace pkmfe {

struct ModelFile;
struct SolveReport;

/// Where a command writes: the summary on `out` (unless quiet), notes (with verbose), warnings
/// and progress bars (unless quiet) on `err`.
struct Console {
  std::ostream& out;
  std::ostream& err;
  bool quiet = false;
  bool verbose = false;

  /// With verbose: "pkmfe: WHAT" on err.
  void note(const std::string& what) const;
  /// Unless quiet: "pkmfe: warning: W" on err for each warning.
  void warn(const std::vector<std::string>& warnings) const;
  /// Unless quiet: `text` on out.
  void print(const std::string& text) const;
};

/// How a command ended when it did not throw.
enum class CommandOutcome {
  done,     ///< everything asked for was computed and written
  stopped,  ///< a sweep stopped with poses left (signal or --max-poses), resumable
};

/// After a run: the solver's warnings (those of the reader were printed when it read the file)
/// and, with verbose, the timings.
void print_solver_notes(const Console& console, const ModelFile& file, const SolveReport& report);

/// Seconds elapsed since t0 on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point t0);

}  // namespace pkmfe
