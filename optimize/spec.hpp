#pragma once
/// \file spec.hpp
/// The `optimize` block of a model file (docs/optimisation.md): the design variables (parameters
/// of the file with their bounds), the objectives and constraints on computed quantities, and
/// the algorithm with its options. read_optimize_spec() reads and validates it; every problem is
/// an InputError "FILE:LINE: optimize.KEY: what".
#include <cstdint>
#include <string>
#include <vector>

namespace pkmfe {

struct ModelFile;

/// One design variable: a parameter of the file (a structure file's `parameters`, a family
/// file's `variables` or `parameters`) and its closed range, SI units.
///
/// A discrete variable (`NAME: {values: [v1, v2, ...]}`: a catalogue of tube walls, standard
/// diameters) takes one of `values` (at least two, distinct, ascending as stored; min and max
/// are the smallest and largest). The optimiser searches it as a continuous index u in
/// [0, n] (every algorithm handles that), and the design's value is values[min(floor(u), n-1)]:
/// each value owns an interval of length 1 of the search space.
struct DesignVariable {
  std::string name;
  double min = 0.0;
  double max = 0.0;
  double nominal = 0.0;  ///< the file's resolved value (recorded; not required inside the range)
  std::string where;     ///< "FILE:LINE: optimize.variables.NAME"
  std::vector<double> values;  ///< the discrete set, ascending; empty: the range [min, max]

  bool discrete() const { return !values.empty(); }
  /// Bounds of the search space the optimiser sees: [min, max], or [0, n] when discrete.
  double search_min() const { return discrete() ? 0.0 : min; }
  double search_max() const { return discrete() ? static_cast<double>(values.size()) : max; }
  /// The design's value at the search coordinate u (u itself for a range).
  double value_at(double u) const;
};

/// A quantity computed for a design (docs/optimisation.md "Quantities"): "mass", "f1".."fK",
/// "k_min", the sweep's global indices ("omega_1", "omega_k", "gdi", "dexterity_uniformity"),
/// its reach ("workspace_volume", "reachable_fraction") and the kinematic indices by their
/// names (docs/indices.md).
///
/// A weighted sum `{maximize: {Q1: w1, Q2: w2, ...}}` is one objective: `terms` holds the
/// quantities with their weights, and `quantity` the sum's name "w1*Q1 + w2*Q2" (the weights as
/// written), under which the evaluator records its value sum_i w_i Q_i.
struct ObjectiveTerm {
  std::string quantity;
  double weight = 1.0;
  /// The weight is this parameter of the file (a family file's `variables` or parameters, a
  /// structure file's `parameters`), taken from each design as read; "": `weight`.
  std::string weight_parameter;
};

struct Objective {
  std::string quantity;
  bool maximize = false;
  std::string where;
  std::vector<ObjectiveTerm> terms;  ///< a weighted sum's; empty otherwise
  std::string unit;                  ///< where it depends on the file: workspace_volume's
};

/// QUANTITY >= bound (lower = true) or QUANTITY <= bound.
struct Constraint {
  std::string quantity;
  bool lower = true;
  double bound = 0.0;
  std::string where;
  std::string unit;  ///< as Objective::unit
};

/// optimize.algorithm. `population` individuals over `generations` generations; `seed` seeds
/// the initial population and the algorithm; `penalty` is R of the quadratic penalty (relative
/// to the nominal design's objective magnitudes, docs/optimisation.md "Constraints").
struct AlgorithmSpec {
  std::string name = "pso";  ///< sga, pso, sa, de, cmaes, nsga2
  int population = 24;
  int generations = 60;
  std::uint32_t seed = 1;
  double penalty = 1e3;
  std::string where;
};

struct OptimizeSpec {
  std::vector<DesignVariable> variables;
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  AlgorithmSpec algorithm;
  std::string where;  ///< "FILE:LINE: optimize"
};

/// The design's values at the optimiser's search coordinates `u` (one per variable).
std::vector<double> design_values(const OptimizeSpec& spec, const std::vector<double>& u);

/// The algorithm names accepted by optimize.algorithm.name.
const std::vector<std::string>& optimize_algorithm_names();

/// Whether `quantity` is a name the optimiser knows (whether the file computes it is
/// checked by the evaluator, see quantity_available()).
bool is_known_quantity(const std::string& quantity);

/// Reads the `optimize` block of the model file text `yaml` (named `source` in messages) and
/// checks it against the file as read (`file`: its parameters, its kind). Throws InputError
/// "FILE:LINE: optimize...: what" for a missing or malformed block, an unknown key, variable
/// (with a suggestion) or quantity, empty or inverted bounds, a bad constraint text, an
/// unknown algorithm or an option out of range (population too small for the algorithm,
/// nsga2 with one objective or another algorithm with several).
OptimizeSpec read_optimize_spec(const std::string& yaml, const std::string& source,
                                const ModelFile& file);

}  // namespace pkmfe
