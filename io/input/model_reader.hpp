#pragma once
/// \file model_reader.hpp
/// Reader of pkmfe model files (YAML, format version 1; docs/model-format.md is the reference
/// of every key, its type, unit and default).
///
/// Every problem in the input is reported as an InputError whose message is one line,
/// "FILE:LINE: KEY: what is wrong", LINE 1-based and KEY the dotted path of the offending key
/// (e.g. "beams[2].section", "materials.steel.E"). Unknown keys are errors with a "did you
/// mean" suggestion. A load history's CSV table (analysis.transient.loads[].history.table) is
/// read with the model, relative to the model file's directory; its errors name the model key
/// and "TABLE:LINE".
#include <cmath>
#include <memory>
#include <optional>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/load_history.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/models/trajectory.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// One entry of analysis.transient.loads: a load case scaled by a history.
struct TransientLoadSpec {
  std::string load;     ///< load case name
  LoadHistory history;  ///< validated; a table's rows already read
};

/// analysis.transient (docs/model-format.md "analysis.transient"). Times in s.
struct TransientSettings {
  /// The integrator's settings as the file gives them: method, t_end (0: not given; the --t-end
  /// option must then supply it), dt_out (0: not given, t_end / 1000), rtol, atol, max_step,
  /// control_velocities, modes, damping, snapshot_every (0: about 100 VTK frames). The record
  /// list and the progress callback are set by `pkmfe simulate`; the command-line overrides
  /// are applied by effective_transient().
  TransientOptions integrator;
  bool modes_given = false;  ///< `modes` written in the file (otherwise capped to the dofs)
  /// initial: rest, or {static: case}: the static deflection under that case, at rest.
  std::string initial_static;
  std::vector<TransientLoadSpec> loads;
  /// Names of the nodes and bodies whose 6 dofs are recorded (resolved, in `outputs` order);
  /// default: the nodes and bodies loaded by the transient loads (and the initial case).
  std::vector<std::string> outputs;
  std::vector<DofOwner> output_owners;

  // Along a family file's `trajectory` (docs/model-format.md "Along a trajectory"); the keys
  // below are errors without one, and t_end, loads, initial, outputs, snapshot_every and
  // control_velocities are errors with one.
  bool trajectory = false;       ///< the file has a trajectory: `pkmfe simulate` follows it
  double move_duration = 0.0;    ///< s, the trajectory's duration (t_end = it + settle_window)
  double settle_window = 0.5;    ///< s simulated after the end of the move
  double update_interval = 0.0;  ///< s between re-evaluations of K, M and the load (0: dt_out)
  /// m or rad: K, M re-evaluated only after the pose moved this much (0: at every update time)
  double update_tolerance = 1e-5;
  Vec3 gravity = Vec3::Zero();     ///< m/s^2 (zero: none)
  double settle_tolerance = 1e-5;  ///< m, for the settling time
  /// "FILE:LINE: analysis.transient" and the same for some keys, prefixes of errors found
  /// once the dof count is known or an option overrides the file.
  std::string where, modes_where;
};

/// Largest number of output times of a transient analysis, and of recorded values
/// (6 x outputs x output times).
inline constexpr long kMaxTransientOutputTimes = 1000000;
inline constexpr long kMaxTransientRecordedValues = 5000000;
/// Longest simulated time, s (1e6 s, about 11.6 days). The integrators follow the structure's
/// vibration periods (milliseconds for a machine), so a longer span is a units mistake or weeks
/// of computing; IDA and CVODE also fail on such spans with misleading messages ("tolerances
/// too tight").
inline constexpr double kMaxTransientEndTime = 1e6;
/// The number of output times of a transient analysis, floor(t_end / dt_out) + 1, as a double
/// (it may be far beyond any integer type): compare it with kMaxTransientOutputTimes before
/// converting it.
inline double transient_output_times(double t_end, double dt_out) {
  return std::floor(t_end / dt_out * (1.0 + 1e-12)) + 1.0;
}

/// The `analysis` section of a model file.
struct AnalysisSettings {
  /// analysis.formulation, analysis.mass and analysis.beam: how the System is built (the
  /// elimination's tolerances at their defaults).
  SystemOptions system;

  /// analysis.static: solve these load cases (all of the model's cases when `loads` is omitted).
  bool run_static = false;
  std::vector<std::string> static_loads;

  /// analysis.modal: the `modes` lowest modes, shift-and-invert around `shift` (rad^2/s^2);
  /// the eigensolver's other settings at their defaults. A `shift` of the file is used as is;
  /// without one, the default -1 with reuse_stiffness_factor on (shift 0 on K's factor where K
  /// is positive definite).
  bool run_modal = false;
  EigenOptions modal;
  /// "FILE:LINE: analysis.modal.modes" (or "FILE:LINE: analysis.modal"), the prefix of errors
  /// about the number of modes found only once the dof count is known.
  std::string modes_where;

  /// analysis.cartesian_stiffness: the 6x6 stiffness at a node or a rigid body's reference.
  bool run_cartesian = false;
  std::string cartesian_target;  ///< the node's or body's name
  DofOwner cartesian_owner;
  std::string cartesian_where;  ///< "FILE:LINE: analysis.cartesian_stiffness.node"

  /// analysis.transient: time integration (run by `pkmfe simulate`, not by `pkmfe solve`).
  bool has_transient = false;
  TransientSettings transient;
};

/// A family file (`family:` instead of nodes/beams/...): the family with its parameters set,
/// the pose the Model was built at, and the optional workspace grid.
struct FamilySpec {
  std::shared_ptr<Family> family;  ///< parameters already applied
  Pose pose;
  bool has_sweep = false;
  SweepGrid sweep;
  /// `trajectory:` (docs/trajectories.md): the platform's rigid motion from `pose`, run by
  /// `pkmfe simulate` with analysis.transient's settings; null without one.
  std::shared_ptr<const Trajectory> trajectory;
  std::string trajectory_where;  ///< "FILE:LINE: trajectory", the prefix of run-time errors
};

/// One `--set NAME=VALUE`: VALUE (a number or an expression over the file's parameters)
/// replaces the value of the parameter NAME (docs/model-format.md "Parameters and
/// expressions").
struct ParameterOverride {
  std::string name;
  std::string value;
};

/// How a model file is read.
struct ReadOptions {
  /// Parameter overrides, in command-line order (a later one for the same name wins).
  std::vector<ParameterOverride> set;
};

/// "NAME=VALUE" (the text of a --set option) split at the first '='. Throws InputError
/// "--set: expected NAME=VALUE, got 'TEXT'" when there is no '=' or NAME or VALUE is empty.
ParameterOverride parse_parameter_override(const std::string& text);

/// A model file once read: the Model, what to compute, and where it came from.
struct ModelFile {
  std::optional<FamilySpec> family;  ///< set for a family file; `model` is then built at its pose
  Model model;
  AnalysisSettings analysis;
  std::string source;                   ///< the path (or the name given to read_model_string)
  std::string sha256;                   ///< SHA-256 of the file's bytes, hex
  std::vector<std::string> user_nodes;  ///< node names as written in `nodes`, in file order
  std::vector<std::string> warnings;    ///< non-fatal remarks ("FILE:LINE: KEY: ...")
  /// The resolved parameters, SI units: a structure file's `parameters`, or a family file's
  /// `variables` then the family parameters it sets (in the file or by --set); in file order,
  /// then those added by --set.
  std::vector<std::pair<std::string, double>> parameters;
  std::vector<ParameterOverride> overrides;  ///< the --set options the file was read with
};

/// Limits that keep a hostile or mistyped file from exhausting memory.
inline constexpr int kMaxElementsPerBeam = 10000;
/// Beam elements per model: a static solve needs about 10 kB per element (measured: a 3D
/// lattice of 304,920 elements peaks at 2.9 GB resident), so 600,000 stay within about 8 GB with
/// the fill-in of a 3D structure growing faster than the element count.
inline constexpr long kMaxElementsTotal = 600000;
/// Peak resident memory of a static solve per beam element (bytes, measured; see above).
inline constexpr double kBytesPerElement = 1e4;
/// Largest model file read, bytes (4 MiB): the YAML parser keeps about 250 bytes per byte of a
/// file of short scalars ("0,0,0,..."), so 4 MiB stays near 1 GB at worst; real model files
/// are a few kB (a generated one with 50,000 nodes and beams fits). Only regular files are
/// read (not /dev/zero, pipes or sockets).
inline constexpr long kMaxModelFileBytes = 4L << 20;
/// Deepest nesting of YAML lists and maps (yaml-cpp's own limit, reported as such).
inline constexpr int kMaxYamlDepth = 500;
/// Largest |coordinate| of a node, m: beyond it the geometry is a units or typing mistake
/// (and lengths, their squares and products lose all precision). Coordinates of 1000 m and
/// more give a warning (millimetres given as metres).
inline constexpr double kMaxCoordinate = 1e6;
inline constexpr double kWarnCoordinate = 1000.0;

/// Reads and validates a model file. Throws InputError (one line, "FILE:LINE: KEY: ...") for
/// any problem, including a file that does not exist or cannot be read ("FILE: cannot read").
ModelFile read_model_file(const std::string& path);
/// Same, with options (--set overrides of parameters).
ModelFile read_model_file(const std::string& path, const ReadOptions& options);

/// Same, from a string; `name_for_errors` replaces FILE in messages and is stored as `source`.
ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors);
ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors,
                            const ReadOptions& options);

/// Edit distance (optimal string alignment: insertions, deletions, substitutions and adjacent
/// transpositions), used for "did you mean".
int edit_distance(const std::string& a, const std::string& b);

}  // namespace pkmfe
