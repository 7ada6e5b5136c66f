#pragma once
/// \file sweep.hpp
/// The pipeline behind `pkmfe sweep MODEL`: the workspace map of a family file's `sweep` grid
/// (run_sweep(), studies/sweep.hpp; Ch.5 eq 51). Every computed pose is appended to
/// OUT/STEM.partial.csv at once (sweep_partial.hpp); a stopped sweep (signal, --max-poses)
/// keeps that file and says how to resume; `--resume` reads it back and computes only the
/// missing poses; the final files (io/output/sweep_output.hpp) are written when the grid is
/// complete, and the partial file is then removed.
///
/// Nothing here prints but to the Console it is given; signal handlers are the caller's (it
/// passes a stop_signal poll and a guard around the computation).
///
/// Several processes (`mpirun -np N pkmfe sweep`, SweepProcesses) share one sweep: each
/// computes an interleaved share of the poses, rank 0 alone reads and writes the partial file
/// and the final files, and the result is the same, byte for byte, as one process's.
#include <cstdint>
#include <functional>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// The processes of a job that share one sweep: this process's rank, the job's size and the
/// two collective operations the sweep needs (every process calls them in the same order).
/// The default is one process, which needs neither operation.
struct SweepProcesses {
  int rank = 0;   ///< this process, 0 .. count - 1; rank 0 reads and writes the files
  int count = 1;  ///< processes of the job, >= 1
  /// Rank 0's bytes, returned on every rank (the others' arguments are ignored).
  std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)> broadcast;
  /// Every rank's bytes, in rank order, on rank 0 (empty on the others).
  std::function<std::vector<std::vector<std::uint8_t>>(const std::vector<std::uint8_t>&)> gather;
};

/// The arguments of `pkmfe sweep MODEL`.
struct SweepCommand {
  std::string model;              ///< family file with a 'sweep:' grid
  ReadOptions read;               ///< --set overrides of the file's parameters
  std::string out = "sweep";      ///< output directory (created)
  int threads = 0;                ///< worker threads; 0: all cores
  int modes = 0;                  ///< frequencies per pose; 0: analysis.modal.modes or 3
  bool resume = false;            ///< continue from OUT/STEM.partial.csv if there is one
  int max_poses = 0;              ///< > 0: compute at most this many new poses, then stop
  std::string images = "both";    ///< heat maps: "svg", "png" or "both"
  std::string program = "pkmfe";  ///< argv[0], for the resume command
  /// Polled by the worker threads before each pose (concurrently: must be thread-safe, e.g.
  /// read a std::atomic set by a signal handler): non-zero, the number of the signal (SIGINT,
  /// SIGTERM) that asks the sweep to stop. Empty: never stopped by a signal.
  std::function<int()> stop_signal;
  /// Runs the computation it is given (e.g. with signal handlers installed for its duration,
  /// and only then). Empty: the computation is run directly.
  std::function<void(const std::function<void()>& compute)> guard;
  /// The processes sharing the sweep (default: this one alone). Ranks > 0 read the file, compute
  /// their share and send it to rank 0; they write no file and print nothing (their errors are
  /// reported by rank 0, "process R: ..."); sweep_command() returns CommandOutcome::done on
  /// them, the job's exit code is rank 0's.
  SweepProcesses processes;
};

/// `pkmfe sweep`: reads the family file, resumes or refuses an existing partial file, runs the
/// sweep with a progress bar on console.err (unless quiet), and either writes the final files
/// and prints the summary (CommandOutcome::done) or, stopped with poses left, prints the
/// resume command on console.err (CommandOutcome::stopped). Throws InputError for a file that
/// is not a family file with a grid, a partial file without --resume or made for another
/// input, grid or options, and an unwritable output directory.
CommandOutcome sweep_command(const SweepCommand& command, const Console& console);

}  // namespace pkmfe
