#pragma once
/// \file solve.hpp
/// The solve pipeline behind `pkmfe solve` and `pkmfe info` (`pkmfe simulate`: simulate.hpp):
/// builds the System of a model
/// file, runs the analyses it asks for, and collects the results by the user's names (nodes,
/// bodies, joints, load cases; internal beam nodes as "<beam>.<k>").
///
/// Nothing here prints but solve_command(), to the Console it is given; the summaries are
/// returned as text.
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <pkmfe/io/pipelines/report.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

struct RunOptions {
  /// > 0: number of modes to compute, overriding analysis.modal.modes and turning the modal
  /// analysis on (the `--modes` option).
  int modes = 0;
  /// Keep the mode shapes (for VTK output and the "modes" array of results.json).
  bool mode_shapes = false;
  /// Threads requested; recorded in the results (the solve is single-threaded for now).
  int threads = 1;
};

struct MobilityResult;

/// Counts and structure of a built System.
ModelSummary summarize(const ModelFile& file, const System& system, const MobilityResult& mob);

/// Builds the System and counts: no static, modal or stiffness solve (`pkmfe info`).
/// Throws InputError for an invalid model.
ModelSummary inspect_model(const ModelFile& file);

/// Runs the analyses of the file. Throws InputError for bad settings found only now (modal
/// modes > the dof count, with the file:line of the key), NumericalError for numerical
/// failures: a mechanism (mobility > 0) when a static or Cartesian stiffness analysis is asked
/// for (naming the free directions), a failed factorisation, an eigensolver that did not
/// converge. A modal analysis alone is allowed on a mechanism (its zero modes are reported).
/// analysis.transient is not run here (`pkmfe simulate`, simulate.hpp); the report says so
/// (transient_skipped).
SolveReport run_analyses(const ModelFile& file, const RunOptions& options = {});

/// The per-node (Model::nodes() order) and per-body 6-vectors of a full solution vector x
/// (System::full_dofs() entries: a mode, a deflection).
ModeShape mode_shape(const System& system, const Model& model, const VecX& x);

/// A report with the file's identity filled in (version, formulation, mass and beam models,
/// sha256, the reader's warnings, node and body names), before any analysis.
SolveReport report_of(const ModelFile& file);

/// A few lines for the terminal: dofs, mobility, loaded-node displacements, first
/// frequencies, Cartesian stiffness diagonal, timings.
std::string format_summary(const SolveReport& report);

/// The `pkmfe info` text: counts, dofs, mobility, joints and their free coordinates, analyses.
std::string format_info(const ModelSummary& summary, const AnalysisSettings& analysis);

/// The arguments of `pkmfe solve MODEL`.
struct SolveCommand {
  std::string model;                 ///< model file path
  ReadOptions read;                  ///< --set overrides of the file's parameters
  std::string out;                   ///< result directory (created); empty: no files
  std::vector<std::string> formats;  ///< "json", "csv"; empty: both
  bool vtk = false;                  ///< also the VTK files (mode shapes, static deflections)
  bool mode_shapes = false;          ///< the mode shapes in results.json
  int modes = 0;                     ///< > 0: overrides analysis.modal.modes
  int threads = 1;                   ///< recorded (the solve is single-threaded)
};

/// `pkmfe solve`: reads the model file, runs its analyses (run_analyses()), writes the result
/// files into command.out when given, and prints the summary (format_summary()). Throws as
/// read_model_file() and run_analyses() do, InputError for an unusable output directory.
CommandOutcome solve_command(const SolveCommand& command, const Console& console);

}  // namespace pkmfe
