#pragma once
/// \file reader.hpp
/// The model reader proper (private to io/input): the Model under construction plus the
/// bookkeeping for messages. Its parts are defined one concept per file: the facade
/// (model_reader.cpp), the structure (reader_structure.cpp), joints and springs
/// (reader_joints.cpp), family files and their trajectory (reader_family.cpp), mechanism files
/// (reader_mechanism.cpp), the analysis
/// block (reader_analysis.cpp) and analysis.transient with its load histories
/// (reader_transient.cpp); CSV tables are read by tables.cpp.
#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <pkmfe/io/input/detail/reader_checks.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/kinematics/mechanism.hpp>
#include <string>
#include <utility>

namespace pkmfe::detail {

/// One parameter of the file (or a family's parameter), before it is resolved.
struct ParameterEntry {
  std::string name;
  YAML::Node value;     ///< the scalar (a markless node for --set and family defaults)
  std::string key;      ///< "parameters.L", "variables.x" or "--set L"
  bool family = false;  ///< a parameter of the family (set on it when written or overridden)
  bool written = true;  ///< in the file or set by --set (false: a family default)
};

/// One entry of `repeat` (docs/model-format.md "Repetition"): a group of items written once
/// and read `copies` times.
struct RepeatGroup {
  YAML::Node node;   ///< the entry (its nodes, beams, ... are the templates)
  std::string path;  ///< "repeat[i]"
  std::string name;
  std::string index = "k";  ///< the copy index variable, 1..copies
  int copies = 0;
  bool rotate = false;  ///< `about` given: copy k is turned about axis through point
  Vec3 axis = Vec3::UnitZ(), point = Vec3::Zero();
  YAML::Node angle;  ///< rad, an expression per copy (default 2 pi (k - 1) / copies)
  bool has_angle = false;
  std::vector<std::pair<std::string, YAML::Node>> each;  ///< per-copy values (lists)
  Names nodes, bodies;  ///< the group's own names as written (references to them are local)
};

/// The copy being read: its group, index and rigid motion x -> R (x - point) + point.
struct CopyContext {
  const RepeatGroup* group = nullptr;
  int k = 0;
  Mat3 R = Mat3::Identity();
  Vec3 point = Vec3::Zero();
};

/// Reads one model file; every check throws InputError "FILE:LINE: KEY: what" (Checks).
class Reader : public Checks {
 public:
  explicit Reader(std::string file, ReadOptions options = {})
      : Checks(std::move(file)), options_(std::move(options)) {}

  /// Parses `text` (the file's bytes) and reads it; the warnings end in ModelFile::warnings.
  ModelFile read(const std::string& text);

 private:
  ModelFile out_;
  ReadOptions options_;
  std::vector<ParameterEntry> params_;
  std::vector<RepeatGroup> repeats_;
  const CopyContext* copy_ = nullptr;    ///< while a repeat's copy is read
  std::vector<LoadCase> pending_loads_;  ///< top-level cases, completed by the repeats' forces
  std::map<std::string, Material> materials_;
  std::map<std::string, Section> sections_;
  Names material_names_, section_names_, body_names_, load_names_;
  long total_elements_ = 0;
  bool has_trajectory_ = false;      ///< a family file's `trajectory` was read (before `analysis`)
  double move_duration_ = 0.0;       ///< its duration, s
  bool warned_coordinates_ = false;  ///< the "did you give mm?" warning was given

  Model& model() { return out_.model; }

  // ---- model_reader.cpp: the root ------------------------------------------------------------
  /// `pkmfe: 1`, then a structure file or a family file.
  void read_root(const YAML::Node& root);

  // ---- reader_parameters.cpp: parameters, --set, their resolution ---------------------------
  /// The entries of a `parameters` (or `variables`) block: identifiers that are not built-in
  /// names, each a number or an expression; `family_names` non-empty: a family's parameters
  /// block, whose names must be among them.
  void collect_parameters(const YAML::Node& block, const std::string& path, bool family,
                          const Names& family_names, const std::string& family_name);
  /// A family's parameters the file does not set, as defaults usable in expressions.
  void add_family_defaults(const Family& family);
  /// options_.set applied to params_ (an unknown name is an error with a suggestion).
  void apply_overrides();
  /// Every entry evaluated in dependency order into variables() and out_.parameters (cycles,
  /// unknown names and bad values are errors at the entry).
  void resolve_parameters();
  /// The order in which params_ can be evaluated (Kahn), or a "cycle: a -> b -> a" error.
  std::vector<std::size_t> parameter_order();
  /// The entries params_[i]'s expression uses (syntax and unknown names are errors).
  std::vector<std::size_t> parameter_dependencies(std::size_t i);
  /// "cycle: a -> b -> a" at the first entry of a cycle among the unresolved entries.
  [[noreturn]] void report_cycle(const std::vector<std::vector<std::size_t>>& deps,
                                 const std::vector<std::size_t>& missing) const;

  // ---- reader_repeat.cpp: repetition -------------------------------------------------------
  void read_repeats(const YAML::Node& list);
  RepeatGroup read_repeat(const YAML::Node& g, const std::string& p);
  void read_repeat_about(const YAML::Node& a, const std::string& p, RepeatGroup& group);
  void read_repeat_each(const YAML::Node& e, const std::string& p, RepeatGroup& group);
  /// Calls read(group[key]) for every copy of every group that has `key`, with the copy's
  /// variables, rotation, names and error context set.
  void for_each_copy(const char* key, const std::function<void(const YAML::Node&)>& read);
  /// The copy's variables (index, each) added to variables(); its rotation.
  CopyContext enter_copy(const RepeatGroup& g, int k);
  /// A name defined in the file: in a copy, with {index} replaced by k, or NAME_k.
  std::string defined_name(const std::string& written) const;
  /// A reference: in a copy, a name of the group's own is the copy's name; others stay.
  std::string node_name(const std::string& written) const;
  std::string body_name(const std::string& written) const;
  /// Positions (R (x - point) + point), directions (R v) and tensors (R J R^T) of a copy.
  Vec3 place(const Vec3& x) const;
  Vec3 turn(const Vec3& v) const;
  Mat3 turn(const Mat3& J) const;
  bool rotated() const;
  /// In a rotated copy, a restraint mask must map onto itself under R.
  void check_mask_turns(const std::array<bool, 6>& fixed, const YAML::Node& at,
                        const std::string& key) const;

  // ---- reader_structure.cpp: a file of nodes, beams, ... -------------------------------------
  /// A file that spells its structure out: materials ... loads, then analysis; the Model is
  /// validated at the end.
  void read_structure_file(const YAML::Node& root);
  /// The keys of a family file (parameters, pose, sweep, trajectory) are errors here.
  void reject_family_keys(const YAML::Node& root) const;
  void read_materials(const YAML::Node& map);
  void read_sections(const YAML::Node& map);
  void read_nodes(const YAML::Node& map);
  /// A node's position: every coordinate within kMaxCoordinate m (a warning from
  /// kWarnCoordinate m on, once per file).
  Vec3 node_position(const YAML::Node& x, const std::string& p);
  /// A warning for E below 1 MPa with a solid's density (MPa or GPa given as Pa).
  void warn_about_units(const YAML::Node& m, const std::string& p, double E, double rho);
  void read_beams(const YAML::Node& list);
  void read_bodies(const YAML::Node& list);
  void read_supports(const YAML::Node& map);
  void read_masses(const YAML::Node& map);
  void read_loads(const YAML::Node& list);
  void read_point_loads(const YAML::Node& f, const std::string& p, LoadCase& lc);
  /// The cases read into pending_loads_, added to the Model (after the repeats' forces).
  void add_pending_loads(const YAML::Node& at);
  /// References by name, with suggestions.
  int node_ref(const YAML::Node& n, const std::string& key);
  DofOwner owner_ref(const YAML::Node& n, const std::string& key, bool body_only);
  /// Two distinct node references.
  std::pair<int, int> node_pair(const YAML::Node& n, const std::string& key);

  // ---- reader_joints.cpp: joints and springs -------------------------------------------------
  void read_joints(const YAML::Node& list);
  /// The steps of one joint, in the order of their checks.
  Joint joint_ends(const YAML::Node& j, const std::string& p, const Names& type_names,
                   const Names& joint_names);
  void read_joint_axes(const YAML::Node& j, const std::string& p, Joint& joint) const;
  std::optional<MatX> joint_stiffness(const YAML::Node& j, const std::string& p, const Joint& joint,
                                      int m) const;
  void read_joint_actuation(const YAML::Node& a, const std::string& ap, Joint& joint, int m) const;
  /// Parses one actuation value: passive | locked | {stiffness: k}; returns k (0 otherwise).
  Actuation actuation_value(const YAML::Node& n, const std::string& key, double& k) const;
  void read_joint_mass(const YAML::Node& n, const std::string& p, JointMass& a, JointMass& b) const;
  void read_springs(const YAML::Node& list);
  Mat6 spring_stiffness(const YAML::Node& s, const std::string& p) const;

  // ---- reader_family.cpp: a family file and its trajectory ----------------------------------
  void read_family_file(const YAML::Node& root);
  void read_family_parameters(const YAML::Node& root, Family& family, const std::string& fname);
  Pose read_pose(const YAML::Node& pn, const Pose& home) const;
  void build_family_model(const YAML::Node& root, const FamilySpec& spec, const std::string& fname);
  SweepGrid read_sweep(const YAML::Node& sw, const Pose& pose) const;
  void read_trajectory_block(const YAML::Node& n, FamilySpec& spec);
  void check_trajectory_keys(const YAML::Node& n, const std::string& p) const;
  void check_trajectory_reachable(const YAML::Node& n, const std::string& p, const Trajectory& traj,
                                  const Family& fam) const;
  /// With a trajectory: `pkmfe simulate` follows it (defaults without analysis.transient).
  void follow_trajectory(const FamilySpec& spec);

  // ---- reader_mechanism.cpp: a structure file declared a mechanism --------------------------
  /// `mechanism`, then `pose` (the Model moved there), `sweep` and `trajectory`: the file
  /// becomes a family file of a MechanismFamily (out_.family).
  void read_mechanism_file(const YAML::Node& root);
  MechanismSpec read_mechanism_spec(const YAML::Node& mn) const;
  void check_sweep_task(const YAML::Node& sw, const SweepGrid& grid, const MechanismSpec& ms) const;

  // ---- reader_analysis.cpp: the analysis block ----------------------------------------------
  /// Runs `check` (an options struct's validate(), which throws InputError "KEY: what (got
  /// v)", KEY dotted as the file spells it under `map`) and reports its error at KEY's node
  /// (at `map` when the file does not give KEY) as "FILE:LINE: PATH.KEY: what (got v)".
  void validated(const YAML::Node& map, const std::string& path,
                 const std::function<void()>& check) const;
  void read_analysis(const YAML::Node& a);
  void read_analysis_models(const YAML::Node& a, const std::string& p);
  void read_static(const YAML::Node& st, const std::string& sp);
  void read_modal(const YAML::Node& mo, const std::string& mp);
  void read_cartesian(const YAML::Node& c, const std::string& cp);

  // ---- reader_transient.cpp: analysis.transient and its load histories -----------------------
  void read_transient(const YAML::Node& t, const std::string& p);
  void check_transient_keys(const YAML::Node& t, const std::string& p) const;
  void read_transient_method(const YAML::Node& t, const std::string& p, TransientSettings& s) const;
  void read_transient_times(const YAML::Node& t, const std::string& p, TransientSettings& s) const;
  void read_trajectory_span(const YAML::Node& t, const std::string& p, TransientSettings& s) const;
  void read_transient_solver(const YAML::Node& t, const std::string& p, TransientSettings& s) const;
  void read_transient_loads(const YAML::Node& t, const std::string& p, TransientSettings& s) const;
  void warn_about_histories(const YAML::Node& t, const std::string& p, const TransientSettings& s);
  void read_transient_outputs(const YAML::Node& t, const std::string& p, TransientSettings& s);
  void check_recorded_values(const YAML::Node& t, const std::string& p,
                             const TransientSettings& s) const;
  /// TransientOptions::validate() of the file's settings (the times not given are checked
  /// once the command line has supplied them, by effective_transient()).
  void validate_integrator(const YAML::Node& t, const std::string& p,
                           const TransientSettings& s) const;
  /// The nodes and bodies loaded by the transient loads and the initial case (in order of
  /// appearance); the named nodes when the loads are gravity only.
  void default_outputs(TransientSettings& s);
  std::string load_case_ref(const YAML::Node& n, const std::string& key) const;
  Damping damping(const YAML::Node& n, const std::string& key) const;
  /// A start time t0 >= 0.
  double start_time(const YAML::Node& n, const std::string& key) const;
  LoadHistory history(const YAML::Node& n, const std::string& key) const;
  void history_parameters(const YAML::Node& v, const std::string& kind, const std::string& kp,
                          LoadHistory& h) const;
};

}  // namespace pkmfe::detail
