#pragma once
/// \file simulate.hpp
/// The transient pipeline behind `pkmfe simulate`: the file's analysis.transient (with the
/// command-line overrides), its load patterns and histories, the initial state, the record list,
/// solve_transient (solver/transient.hpp), and the histories collected by the user's names.
///
/// Nothing here prints but simulate_command(), to the Console it is given; progress goes
/// through a callback.
#include <functional>
#include <optional>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// Command-line overrides of analysis.transient (`pkmfe simulate --method ... --t-end ...`).
struct SimulateOptions {
  std::optional<TransientMethod> method;
  double t_end = 0.0;   ///< > 0: overrides analysis.transient.t_end
  double dt_out = 0.0;  ///< > 0: overrides analysis.transient.dt_out
  int modes = 0;        ///< > 0: overrides analysis.transient.modes
  /// Keep deformed shapes for a VTK time series (every snapshot_every-th output time; about 100
  /// frames when the file does not say).
  bool snapshots = false;
  /// Called after every output time with (t, t_end); may be empty.
  std::function<void(double, double)> progress;
};

/// The transient settings that will be run: the file's block with the overrides applied, or,
/// for a file without analysis.transient and with a --t-end, every load case as a step at
/// t = 0 and the loaded nodes as outputs. dt_out defaults to t_end / 1000. Throws InputError
/// ("FILE:LINE: analysis.transient...: ..." or "FILE: --dt-out: ...") for a missing t_end
/// (neither in the file nor --t-end), dt_out > t_end, or too many output times or values.
TransientSettings effective_transient(const ModelFile& file, const SimulateOptions& options);

/// Runs the transient analysis. The report holds the model summary, the transient histories,
/// the timings (build, mobility, initial_static, transient, total) and the warnings. Throws
/// InputError for bad settings (above, and modes not below the dof count), NumericalError for a
/// mechanism, a singular stiffness (initial static) or an integrator failure.
SolveReport run_simulation(const ModelFile& file, const SimulateOptions& options = {});

/// The arguments of `pkmfe simulate MODEL`.
struct SimulateCommand {
  std::string model;                 ///< model file path
  ReadOptions read;                  ///< --set overrides of the file's parameters
  std::string out;                   ///< result directory (created); empty: no files
  std::vector<std::string> formats;  ///< "json", "csv", "svg"; empty: all three
  std::string method;                ///< "ida", "cvode", "modal"; empty: the file's
  double t_end = 0.0;                ///< s; > 0: overrides analysis.transient.t_end
  double dt_out = 0.0;               ///< s; > 0: overrides analysis.transient.dt_out
  int modes = 0;                     ///< > 0: overrides analysis.transient.modes
  bool vtk = false;                  ///< also the deformed shape over time (transient.pvd)
};

/// `pkmfe simulate`: reads the model file, runs run_simulation() with a progress bar on
/// console.err (unless quiet), writes the result files into command.out when given, and
/// prints the summary. Throws as read_model_file() and run_simulation() do.
CommandOutcome simulate_command(const SimulateCommand& command, const Console& console);

}  // namespace pkmfe
