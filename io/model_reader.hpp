#pragma once
/// \file model_reader.hpp
/// Reader of pkmfe model files (YAML, format version 1; docs/model-format.md is the reference
/// of every key, its type, unit and default).
///
/// Every problem in the input is reported as an InputError whose message is one line,
/// "FILE:LINE: KEY: what is wrong", LINE 1-based and KEY the dotted path of the offending key
/// (e.g. "beams[2].section", "materials.steel.E"). Unknown keys are errors with a "did you
/// mean" suggestion; keys of the contract that are not implemented yet (family, parameters,
/// pose, sweep, analysis.transient, formulation 'seed') are reported as "not implemented yet".
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elements/beam.hpp"
#include "models/family.hpp"
#include "models/model.hpp"
#include "solver/sweep.hpp"
#include "solver/system.hpp"

namespace pkmfe {

/// Model-file spellings: "exact", "consistent", "euler-bernoulli", ...
const char* formulation_name(Formulation f);
const char* mass_model_name(MassModel m);
const char* beam_theory_name(BeamTheory b);

/// The `analysis` section of a model file.
struct AnalysisSettings {
  Formulation formulation = Formulation::exact;  ///< solver/system.hpp
  MassModel mass = MassModel::consistent;
  BeamTheory beam = BeamTheory::euler_bernoulli;

  /// analysis.static: solve these load cases (all of the model's cases when `loads` is omitted).
  bool run_static = false;
  std::vector<std::string> static_loads;

  /// analysis.modal: the `modes` lowest modes, shift-and-invert around `shift` (rad^2/s^2).
  bool run_modal = false;
  int modes = 10;
  bool has_shift = false;
  double shift = -1.0;
  /// "FILE:LINE: analysis.modal.modes" (or "FILE:LINE: analysis.modal"), the prefix of errors
  /// about the number of modes found only once the dof count is known.
  std::string modes_where;

  /// analysis.cartesian_stiffness: the 6x6 stiffness at a node or a rigid body's reference.
  bool run_cartesian = false;
  std::string cartesian_target;  ///< the node's or body's name
  DofOwner cartesian_owner;
  std::string cartesian_where;  ///< "FILE:LINE: analysis.cartesian_stiffness.node"
};

/// A family file (`family:` instead of nodes/beams/...): the family with its parameters set,
/// the pose the Model was built at, and the optional workspace grid.
struct FamilySpec {
  std::shared_ptr<Family> family;  ///< parameters already applied
  Pose pose;
  bool has_sweep = false;
  SweepGrid sweep;
};

/// A model file once read: the Model, what to compute, and where it came from.
struct ModelFile {
  std::optional<FamilySpec> family;  ///< set for a family file; `model` is then built at its pose
  Model model;
  AnalysisSettings analysis;
  std::string source;                   ///< the path (or the name given to read_model_string)
  std::string sha256;                   ///< SHA-256 of the file's bytes, hex
  std::vector<std::string> user_nodes;  ///< node names as written in `nodes`, in file order
  std::vector<std::string> warnings;    ///< non-fatal remarks ("FILE:LINE: KEY: ...")
};

/// Limits that keep a hostile or mistyped file from exhausting memory.
inline constexpr int kMaxElementsPerBeam = 10000;
inline constexpr long kMaxElementsTotal = 1000000;

/// Reads and validates a model file. Throws InputError (one line, "FILE:LINE: KEY: ...") for
/// any problem, including a file that does not exist or cannot be read ("FILE: cannot read").
ModelFile read_model_file(const std::string& path);

/// Same, from a string; `name_for_errors` replaces FILE in messages and is stored as `source`.
ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors);

/// Edit distance (optimal string alignment: insertions, deletions, substitutions and adjacent
/// transpositions), used for "did you mean".
int edit_distance(const std::string& a, const std::string& b);

}  // namespace pkmfe
