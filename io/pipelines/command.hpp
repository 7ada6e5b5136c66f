#pragma once
/// \file command.hpp
/// What the command pipelines (solve.hpp, simulate.hpp, info.hpp, sweep.hpp) share: the
/// Console they write their messages to, and the outcome they return. Errors are thrown
/// (InputError for bad input, NumericalError for a numerical failure); the caller maps
/// outcomes and errors to exit codes.
#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <string>
#include <utility>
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
  failed,   ///< some analyses failed (named on stderr); what succeeded was written (exit 1)
};

/// The common start of a command that reads one model file and may write into an output
/// directory: the file read (its warnings printed), the time the read took, and the directory
/// locked for the whole run (one run at a time per directory).
struct CommandStart {
  ModelFile file;
  double read_s = 0.0;               ///< s spent reading the file
  std::unique_ptr<OutputLock> lock;  ///< held until the command ends; null without an output dir
};

/// Reads `model` with `read` ("reading MODEL" noted), prints its warnings, and locks `out`
/// unless it is empty. Throws InputError for a bad file or a directory in use.
CommandStart start_command(const std::string& model, const ReadOptions& read,
                           const std::string& out, const Console& console);

/// After a run: the solver's warnings (those of the reader were printed when it read the file)
/// and, with verbose, the timings.
void print_solver_notes(const Console& console, const ModelFile& file, const SolveReport& report);

/// Seconds elapsed since t0 on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point t0);

/// The end of a solve or simulate command: the read time first in the timings, the solver's
/// notes, the files written by `write_files` (when it is set; each noted, with the time it
/// took), then the summary of the report.
CommandOutcome finish_command(const Console& console, const ModelFile& file, SolveReport& report,
                              double read_s,
                              const std::function<std::vector<std::string>()>& write_files);

/// A progress line on a stream: "\rpkmfe WHAT [####....]TAIL", redrawn at most ten times a
/// second (always when done); the line is ended when done or by finish().
class ProgressLine {
 public:
  ProgressLine(std::ostream& err, std::string what) : err_(err), what_(std::move(what)) {}
  /// Draws the bar filled to part / whole (full when whole <= 0) followed by `tail`, unless
  /// the last draw was under 0.1 s ago and this one is not `done`. `tail` is called only when
  /// drawing.
  void draw(double part, double whole, bool done, const std::function<std::string()>& tail);
  /// Ends a line left open (the run stopped early).
  void finish();

 private:
  std::ostream& err_;
  std::string what_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool open_ = false;  ///< a progress line without its '\n'
};

}  // namespace pkmfe
