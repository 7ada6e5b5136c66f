#pragma once
/// \file output.hpp
/// The files of `pkmfe optimize` (docs/optimisation.md "Outputs"): optimize.json, best.yaml,
/// history.csv, pareto.csv (several objectives), and the plots history.svg/.png and
/// pareto.svg/.png (the PNGs through io/output/png.hpp).
#include <nlohmann/json_fwd.hpp>
#include <pkmfe/optimize/optimizer.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// optimize.json: {"best", "pareto", "history", "evaluations", "generations", "stopped",
/// "algorithm", "variables", "objectives", "constraints", "scales"}; each design as
/// {"parameters", "objectives", "constraints", "feasible", "status"[, "message"]}. Holds no
/// timing or thread count: the same seed gives the same file.
nlohmann::json optimize_json(const OptimizeSpec& spec, const OptimizeResult& result);

/// The model file text `yaml` with the values of the design variables replaced by `x` (written
/// exactly, %.17g) where they are written (a structure file's `parameters`, a family file's
/// `variables` or `parameters`), comments and layout kept, and a first comment line naming
/// the origin.
std::string best_yaml(const std::string& yaml, const std::string& source, const OptimizeSpec& spec,
                      const std::vector<double>& x);

/// history.csv: evaluation, generation, the variables, the quantities, feasible, status.
std::string history_csv(const OptimizeSpec& spec, const OptimizeResult& result,
                        const std::vector<std::string>& quantities);

/// pareto.csv: the front's designs (same columns without evaluation, generation).
std::string pareto_csv(const OptimizeSpec& spec, const OptimizeResult& result,
                       const std::vector<std::string>& quantities);

/// history.svg: the first objective of every analysed design against the evaluation number
/// (feasible dark, infeasible light) and the best feasible value so far (line).
std::string history_svg(const OptimizeSpec& spec, const OptimizeResult& result);

/// pareto.svg: the first two objectives of the feasible designs (grey) and of the front.
std::string pareto_svg(const OptimizeSpec& spec, const OptimizeResult& result);

/// Writes every file into `dir` (created); returns their paths.
std::vector<std::string> write_optimize_files(const std::string& dir, const std::string& yaml,
                                              const std::string& source, const OptimizeSpec& spec,
                                              const OptimizeResult& result,
                                              const std::vector<std::string>& quantities);

}  // namespace pkmfe
