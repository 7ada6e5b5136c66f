#pragma once
/// \file optimizer.hpp
/// Design optimisation with pagmo2 (docs/optimisation.md): the optimize block's variables are
/// the decision vector (bounded box), its objectives the fitness (minimised; a maximised
/// quantity is negated), each objective divided by its magnitude at the file's nominal design.
/// Constraints are handled by the quadratic exterior penalty of Serial and Parallel Robot
/// Manipulators, ed. S. Kucuk, InTech 2012, Ch.16 eqs 3-5: FF = OF + R sum max(0, g_i)^2 with
/// g_i the relative violation of constraint i (none of the algorithms offered supports
/// constraints natively). A design that cannot be analysed gets a fitness worse than any
/// analysed one. Every evaluation is recorded; the best design is the best *feasible*
/// evaluation (exactly feasible, not penalised), the Pareto front the non-dominated feasible
/// evaluations.
///
/// Reproducible: the initial population and the algorithm are seeded, the batch evaluator
/// records a batch's evaluations in batch order whatever the number of threads, so a seed gives
/// the same history and result on any number of threads.
#include <functional>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/solver/status.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// After each generation.
struct OptimizeProgress {
  int generation = 0;   ///< generations done
  int generations = 0;  ///< generations asked for
  long evaluations = 0;
  double evaluations_per_s = 0.0;  ///< designs analysed (not replayed) per second of this run
  /// The best design so far: its objective values (user's sign), and whether it is feasible.
  std::vector<double> best_objectives;
  bool best_feasible = false;
};

struct OptimizeOptions {
  int threads = 0;  ///< batch evaluation threads; 0: std::thread::hardware_concurrency()
  /// Called after each generation (on the calling thread).
  std::function<void(const OptimizeProgress&)> progress;
  /// Polled after each generation: true stops the run (OptimizeResult::stopped).
  std::function<bool()> cancel;
  /// > 0: stop after this many generations that computed designs (replayed ones not counted),
  /// as if cancelled.
  int max_generations = 0;
  /// After each generation but the last, with every evaluation so far (e.g. to write a
  /// checkpoint); on the calling thread.
  std::function<void(const std::vector<DesignEvaluation>& history)> on_generation;
  /// The evaluations of an earlier, stopped run of the same block (its checkpoint): the run is
  /// replayed over them (each requested design must be the recorded one, else InputError)
  /// without analysing them again, which restores the seeded algorithm's population and random
  /// state exactly; it continues with new evaluations after them. So a stopped and resumed
  /// run gives the same result as an uninterrupted one.
  std::vector<DesignEvaluation> replay;
};

struct OptimizeResult {
  /// ok: the run completed (feasible or not: see best_feasible()). not_run: stopped early.
  Status status = Status::not_run;
  std::string message;
  bool ok() const { return status == Status::ok; }

  std::vector<DesignEvaluation> history;  ///< every evaluation, in evaluation order
  /// The history index of each generation's end (generation g ends before ends[g]).
  std::vector<long> generation_ends;
  /// The best design (history index): the feasible design with the lowest fitness (one
  /// objective) or, with several, the feasible design with the lowest sum of normalised
  /// objectives; without a feasible design, the analysed one of least total violation; -1 when
  /// nothing was evaluated.
  long best = -1;
  std::vector<long> pareto;    ///< history indices of the non-dominated feasible designs
  std::vector<double> scales;  ///< per objective: the normalisation |value at nominal| (or 1)
  int generations = 0;         ///< generations run
  bool stopped = false;        ///< OptimizeOptions::cancel stopped the run
  int threads = 1;
  double seconds = 0.0;

  /// The final designs on the refined grid (--refine): the best design, then the Pareto
  /// front's in the order of `pareto`; empty when not asked for. `refine`: the step divisor.
  std::vector<DesignEvaluation> refined;
  int refine = 1;
  long refined_poses = 0;  ///< poses of the refined grid

  bool best_feasible() const { return best >= 0 && history[best].feasible; }
};

/// Runs the block's algorithm on the evaluator's designs. Throws InputError for an option the
/// algorithm refuses (pagmo's message), NumericalError for a pagmo failure.
OptimizeResult run_optimization(const DesignEvaluator& evaluator, const OptimizeOptions& options);

/// The objective values of a design in minimisation form, normalised by `scales`: value /
/// scale (negated for a maximised quantity); +inf for a design not analysed.
std::vector<double> normalised_objectives(const OptimizeSpec& spec, const DesignEvaluation& e,
                                          const std::vector<double>& scales);

}  // namespace pkmfe
