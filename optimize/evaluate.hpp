#pragma once
/// \file evaluate.hpp
/// One design -> its quantities: the model file re-read with the design variables set as
/// parameter overrides (the `--set` mechanism), then, for a single pose, the file's analyses
/// (run_analyses(): modal frequencies, Cartesian stiffness, the kinematic indices of a family
/// file) or, for a family file with a `sweep` grid, the sweep (run_sweep() on one thread) with
/// its global indices and worst-pose values. A pure function of the design: no state is kept
/// between evaluations, so designs may be evaluated in any order, on any thread or process.
#include <map>
#include <pkmfe/optimize/spec.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

struct ModelFile;
struct SweepGrid;

/// The outcome of one design.
struct DesignEvaluation {
  std::vector<double> x;  ///< the design variables, OptimizeSpec::variables order (SI)
  /// ok: every quantity asked for was computed. failed, mechanism, ...: the design could not
  /// be analysed (unreachable pose, a mechanism, a failed solve, an invalid model): infeasible.
  Status status = Status::not_run;
  std::string message;
  bool ok() const { return status == Status::ok; }
  std::map<std::string, double> quantities;  ///< by name (mass in kg, f in Hz, k_min in N/m)
  /// The constraints' violations, OptimizeSpec::constraints order: max(0, g) with g the
  /// bound's excess relative to |bound| (1 when the bound is 0), so 0 means satisfied.
  std::vector<double> violations;
  bool feasible = false;  ///< ok and every violation 0
};

/// The grid with its steps divided by `k` >= 1 (the same bounds; k - 1 rotations inserted evenly
/// in each interval of rotations_z): how --refine checks the final designs on a finer grid.
SweepGrid refined_grid(const SweepGrid& grid, int k);

/// The measure of one cell of a sweep grid for `workspace_volume` (docs/optimisation.md
/// "Quantities"): the product of the steps of the coordinates with more than one value, x, y, z
/// in m and the platform rotation about z in rad (its values must then be evenly spaced; see
/// sweep_rotation_problem()); 1 for a grid of one pose. Unit: sweep_cell_unit().
double sweep_cell_measure(const SweepGrid& grid);
/// The unit of sweep_cell_measure(): "m", "m^2", "m^3", with " rad" when the rotation varies
/// ("rad" alone for a rotation-only grid, "-" for a grid of one pose).
std::string sweep_cell_unit(const SweepGrid& grid);
/// Why the grid's rotations have no step ("" when they have one: one value, or evenly spaced
/// values to 1e-9 of their range).
std::string sweep_rotation_problem(const SweepGrid& grid);

/// Total mass of a model, kg: beams (rho A L per element), moving rigid bodies, point masses
/// and joint masses. Fixed (ground) bodies are left out.
double model_mass(const class Model& model);

/// Evaluates designs of one model file (its text kept; re-read per design).
class DesignEvaluator {
 public:
  /// `yaml`, `source`: the file's text and name; `file`: the file as read (nominal design);
  /// `spec`: the optimize block. Throws InputError naming the objective or constraint when
  /// the file's analyses do not compute a quantity (f1 without modal analysis or sweep, k_min
  /// without cartesian_stiffness or sweep, a sweep index without a sweep, a kinematic index
  /// of a structure file, fK above the number of modes).
  DesignEvaluator(std::string yaml, std::string source, const ModelFile& file, OptimizeSpec spec);

  /// The quantities of design `x` (one value per variable). Never throws for a design that
  /// cannot be analysed: the status says so. `sweep_threads`: the threads of a sweep design's
  /// run_sweep() (the quantities do not depend on it: a pose's result is a function of the
  /// pose alone, whatever the schedule).
  /// `refine` >= 1 divides the sweep grid's steps by it (the same bounds; each rotation_z
  /// interval cut into `refine` equal ones): the final designs' check on a finer grid.
  DesignEvaluation evaluate(const std::vector<double>& x, int sweep_threads = 1,
                            int refine = 1) const;
  /// Whether the file's quantities come from a sweep grid (what `refine` acts on).
  bool has_sweep() const { return sweep_; }

  const OptimizeSpec& spec() const { return spec_; }
  /// The quantity names computed per design (objectives and constraints, no duplicates).
  const std::vector<std::string>& quantity_names() const { return names_; }

 private:
  std::string yaml_, source_;
  std::vector<std::pair<std::string, std::string>> base_set_;  ///< the command's --set
  OptimizeSpec spec_;
  std::vector<std::string> names_;
  bool sweep_ = false;  ///< the file has a sweep grid: quantities over the grid
};

}  // namespace pkmfe
