#pragma once
/// \file report.hpp
/// What a run of `pkmfe solve` or `pkmfe simulate` found, collected by the user's names (nodes,
/// bodies, joints, load cases; internal beam nodes as "<beam>.<k>"): the model summary, the
/// static cases, the modes, the Cartesian stiffness, the transient and trajectory histories,
/// the timings and the warnings. Filled by the pipelines (solve.hpp, simulate.hpp), read by
/// the writers (io/output/).
#include <optional>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/kinematics/mobility_count.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/solver/transient.hpp>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

/// A 6-vector under a user name: [ux uy uz rx ry rz] (m, rad) or [Fx Fy Fz Mx My Mz] (N, N m).
struct NamedVec6 {
  std::string name;
  Vec6 value = Vec6::Zero();
};

struct StaticCaseReport {
  std::string name;
  std::vector<NamedVec6> displacements;  ///< every node, in model order (Model::nodes())
  std::vector<NamedVec6> bodies;         ///< every rigid body reference (at its com)
  /// Support reactions (by node name), then fixed-body reactions (by body name): the wrench the
  /// support exerts on the structure, global axes.
  std::vector<NamedVec6> reactions;
  /// Joint coordinates theta (m for prismatic, rad for revolute coordinates), by joint name.
  std::vector<std::pair<std::string, std::vector<double>>> joints;
  /// Wrench transmitted by each joint (side b on side a), by joint name.
  std::vector<NamedVec6> joint_wrenches;
  /// Displacements of the loaded nodes and bodies, in the order of the load case's forces.
  std::vector<NamedVec6> loaded;
  double strain_energy = 0.0;  ///< J
};

struct ModeShape {
  std::vector<Vec6> nodes;   ///< per node (Model::nodes() order), mass-normalised
  std::vector<Vec6> bodies;  ///< per rigid body reference
};

struct ModalReport {
  std::vector<double> frequencies_hz;
  std::vector<double> eigenvalues;  ///< omega^2, rad^2/s^2
  std::vector<double> residuals;
  std::vector<ModeShape> shapes;  ///< empty unless RunOptions::mode_shapes
  bool dense = false;
};

/// A transient analysis (`pkmfe simulate`): the recorded histories by output name.
struct TransientReport {
  std::string method;   ///< "ida", "cvode", "modal"
  std::string damping;  ///< "none", "rayleigh alpha=.. beta=..", "modal zeta=.."
  std::string initial;  ///< "rest" or "static <case>"
  double t_end = 0.0, dt_out = 0.0, rtol = 0.0, atol = 0.0, max_step = 0.0;
  bool control_velocities = false;
  /// (load case, history description) per transient load.
  std::vector<std::pair<std::string, std::string>> loads;
  std::vector<double> time_s;
  /// Per output (node or body name): [ux uy uz rx ry rz] at each output time, and velocities.
  struct Output {
    std::string name;
    bool body = false;
    std::vector<Vec6> displacement, velocity;
  };
  std::vector<Output> outputs;
  std::vector<double> kinetic, strain, load_power;  ///< J, J, W at each output time
  /// Deformed shapes at the snapshot times (every node and body), for the VTK time series.
  std::vector<double> snapshot_time;
  std::vector<ModeShape> snapshots;
  TransientStats stats;  ///< integrator counters (steps, factorisations, ..., modes, wall time)
};

/// The elastic response along a family file's trajectory (`pkmfe simulate`,
/// studies/trajectory_response.hpp): the platform reference point's deviation from the rigid path.
struct TrajectoryReport {
  std::string description;  ///< Trajectory::describe()
  std::string method;       ///< "ida", "cvode"
  std::string damping;      ///< Damping::describe()
  double move_end = 0.0;    ///< s, the duration of the move (the stop)
  double settle_window = 0.0, t_end = 0.0, dt_out = 0.0, update_interval = 0.0;  ///< s
  double rtol = 0.0, atol = 0.0, max_step = 0.0;
  Vec3 gravity = Vec3::Zero();    ///< m/s^2
  double settle_tolerance = 0.0;  ///< m
  std::vector<double> time_s;
  std::vector<Vec3> path;               ///< rigid position of the platform reference point, m
  std::vector<Vec6> deviation;          ///< elastic [ux uy uz rx ry rz] of that point, m and rad
  std::vector<double> kinetic, strain;  ///< elastic energies, J
  double peak_deviation = 0.0;          ///< max |u| during the move, m
  double peak_time = 0.0;               ///< s
  double residual_amplitude = 0.0;      ///< max |u - end_static| after the stop, m
  std::optional<double> settling_time;  ///< s after the stop; empty: not settled in the window
  Vec3 end_static = Vec3::Zero();       ///< static deflection at the end pose (gravity), m
  int updates = 0, rebuilds = 0;
  TransientStats stats;  ///< integrator counters
  /// VTK animation (with --vtk): the model at the pose of each snapshot time (the rigid
  /// configuration) and the elastic deflection there.
  std::vector<double> snapshot_time;
  std::vector<Model> snapshot_models;
  std::vector<ModeShape> snapshots;
};

struct CartesianReport {
  std::string target;  ///< node or body name
  bool body = false;   ///< the target is a rigid body's reference
  Mat6 K = Mat6::Zero();
  Mat6 C = Mat6::Zero();
};

/// Counts and structure of a model (what `pkmfe info` prints and results.json's "model").
struct ModelSummary {
  std::string name;
  std::string source;
  int nodes = 0;       ///< all nodes including internal beam nodes
  int user_nodes = 0;  ///< nodes named in the file
  int members = 0;     ///< user beams
  int beam_elements = 0;
  int bodies = 0;
  int fixed_bodies = 0;
  int joints = 0;
  int springs = 0;
  int supports = 0;
  int point_masses = 0;
  int load_cases = 0;
  int full_dofs = 0;
  int dofs = 0;  ///< independent dofs after eliminating the constraints
  int constraint_rows = 0;
  int redundant_constraints = 0;
  int mobility = 0;
  std::vector<std::string> free_directions;  ///< one line per zero-stiffness mode
  std::string mobility_summary;
  struct JointLine {
    std::string name, type, node_a, node_b;
    std::vector<std::string> coordinates;  ///< "rot1 passive", "trans1 elastic 2e+07"
  };
  std::vector<JointLine> joint_lines;
  /// Gruebler-Kutzbach against the rank of the rigid linkage (results.json
  /// "model.mobility_count", `pkmfe info`).
  MobilityCount mobility_count;
};

/// An analysis of a run that failed while others succeeded (`pkmfe solve` writes what succeeded,
/// this entry in its place, and exits 1).
struct FailedAnalysis {
  std::string section;    ///< results.json key: "static", "modal" or "cartesian_stiffness"
  std::string load_case;  ///< the static load case ("static" only)
  Status status = Status::failed;
  std::string message;  ///< "FILE: what failed: why", as printed on stderr
};

struct SolveReport {
  ModelSummary model;
  std::string version;
  SystemOptions system;  ///< what the System was built with (formulation, mass, beam)
  std::string sha256;
  /// The resolved parameters of the file (ModelFile::parameters), SI units.
  std::vector<std::pair<std::string, double>> parameters;
  int threads = 1;
  std::vector<std::string> node_names;  ///< Model::nodes() order (mode shapes are in it)
  std::vector<std::string> body_names;  ///< Model::bodies() order
  std::vector<StaticCaseReport> statics;
  std::optional<ModalReport> modal;
  std::optional<CartesianReport> cartesian;
  std::optional<TransientReport> transient;
  std::optional<TrajectoryReport> trajectory;  ///< `pkmfe simulate` of a family's trajectory
  /// A family file: the kinematic indices at its pose (models/kinematic_indices.hpp).
  std::optional<KinematicIndices> kinematics;
  /// The file has analysis.transient but this run did not do it (`pkmfe solve`).
  bool transient_skipped = false;
  /// Analyses that failed (empty when everything asked for was computed).
  std::vector<FailedAnalysis> failures;
  std::vector<std::pair<std::string, double>> timings_s;  ///< in order of execution
  std::vector<std::string> warnings;
};

}  // namespace pkmfe
