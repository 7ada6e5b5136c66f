#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/optimize/distributed.hpp>
#include <pkmfe/optimize/optimizer.hpp>
#include <thread>

namespace pkmfe {

namespace {

/// The fitness of a design that could not be analysed (the normalised objectives are O(1)).
constexpr double kFailedFitness = 1e12;

/// Every evaluation, in the order the problem and the batch evaluator report them, and the
/// evaluations of an earlier run replayed instead of computed (OptimizeOptions::replay).
struct Recorder {
  std::mutex mutex;
  std::vector<DesignEvaluation> history;
  std::vector<DesignEvaluation> replay;

  /// The replayed evaluation number `index` if there is one; InputError when it is not of `x`
  /// (the checkpoint was made by another run).
  const DesignEvaluation* cached(std::size_t index, const std::vector<double>& x) const {
    if (index >= replay.size()) return nullptr;
    if (replay[index].x != x)
      throw InputError("the checkpoint does not match this run (evaluation " +
                       std::to_string(index + 1) + " was of another design)");
    return &replay[index];
  }
  void add(DesignEvaluation e) {
    std::lock_guard<std::mutex> lock(mutex);
    history.push_back(std::move(e));
  }
  long size() {
    std::lock_guard<std::mutex> lock(mutex);
    return static_cast<long>(history.size());
  }
};

/// The pagmo user-defined problem: box bounds, the penalised normalised objectives.
struct PagmoProblem {
  std::shared_ptr<const DesignEvaluator> evaluator;
  std::shared_ptr<Recorder> recorder;
  std::vector<double> scales;
  double penalty = 1.0;
  int threads = 1;  ///< for a design evaluated alone: the sweep's threads (evaluate_batch)

  /// Ch.16 eqs 3-5: FF = OF + R sum max(0, g_i)^2, per objective.
  pagmo::vector_double fitness_of(const DesignEvaluation& e) const {
    const OptimizeSpec& spec = evaluator->spec();
    if (!e.ok()) return pagmo::vector_double(spec.objectives.size(), kFailedFitness);
    double pf = 0.0;
    for (const double g : e.violations) pf += penalty * g * g;
    pagmo::vector_double f = normalised_objectives(spec, e, scales);
    for (double& v : f) v = std::min(v + pf, kFailedFitness);
    return f;
  }
  pagmo::vector_double fitness(const pagmo::vector_double& u) const {
    const std::vector<double> x = design_values(evaluator->spec(), u);
    const DesignEvaluation* c = recorder->cached(static_cast<std::size_t>(recorder->size()), x);
    // The algorithms that evaluate one design at a time (sga, de, cmaes, sa after the initial
    // population) give it every thread (and the processes of an MPI job).
    DesignEvaluation e = c ? *c : std::move(evaluate_batch(*evaluator, {x}, threads)[0]);
    pagmo::vector_double f = fitness_of(e);
    recorder->add(std::move(e));
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo, hi;
    for (const auto& v : evaluator->spec().variables)
      lo.push_back(v.search_min()), hi.push_back(v.search_max());
    return {lo, hi};
  }
  pagmo::vector_double::size_type get_nobj() const { return evaluator->spec().objectives.size(); }
  std::string get_name() const { return "pkmfe design"; }
};

/// A batch evaluator on `threads` threads (and the processes of an MPI job: distributed.hpp)
/// that records the batch in batch order (so the history does not depend on the number of
/// threads, processes or the schedule).
struct ParallelBfe {
  int threads = 1;
  pagmo::vector_double operator()(const pagmo::problem& p, const pagmo::vector_double& dvs) const {
    const auto* udp = p.extract<PagmoProblem>();
    if (udp == nullptr) throw NumericalError("pkmfe batch evaluator: not a pkmfe problem");
    const std::size_t nx = p.get_nx(), n = dvs.size() / nx;
    std::vector<DesignEvaluation> batch(n);
    std::vector<bool> done(n, false);
    const auto base = static_cast<std::size_t>(udp->recorder->size());
    const OptimizeSpec& spec = udp->evaluator->spec();
    std::vector<std::vector<double>> designs(n);  // the values (discrete variables mapped)
    for (std::size_t i = 0; i < n; ++i) {
      designs[i] = design_values(
          spec, std::vector<double>(dvs.begin() + i * nx, dvs.begin() + (i + 1) * nx));
      if (const DesignEvaluation* c = udp->recorder->cached(base + i, designs[i]))
        batch[i] = *c, done[i] = true;
    }
    std::vector<std::size_t> todo;
    std::vector<std::vector<double>> xs;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i]) todo.push_back(i), xs.push_back(designs[i]);
    auto computed = evaluate_batch(*udp->evaluator, xs, threads);
    for (std::size_t k = 0; k < todo.size(); ++k) batch[todo[k]] = std::move(computed[k]);
    pagmo::vector_double out;
    for (auto& e : batch) {
      const auto f = udp->fitness_of(e);
      out.insert(out.end(), f.begin(), f.end());
      udp->recorder->add(std::move(e));
    }
    p.increment_fevals(n);
    return out;
  }
};

/// The pagmo algorithm of one generation (`sa`: the whole run, see docs/optimisation.md).
pagmo::algorithm make_algorithm(const AlgorithmSpec& a, const pagmo::bfe& bfe, int dim) {
  const unsigned s = a.seed;
  if (a.name == "sga")
    return pagmo::algorithm{
        pagmo::sga(1u, .90, 1., .02, 1., 2u, "exponential", "polynomial", "tournament", s)};
  if (a.name == "de") return pagmo::algorithm{pagmo::de(1u, .8, .9, 2u, 0., 0., s)};
  if (a.name == "cmaes")
    return pagmo::algorithm{pagmo::cmaes(1u, -1, -1, -1, -1, .3, 0., 0., true, true, s)};
  if (a.name == "pso") {
    pagmo::pso_gen p(1u, .7298, 2.05, 2.05, .5, 5u, 2u, 4u, true, s);
    p.set_bfe(bfe);
    return pagmo::algorithm{p};
  }
  if (a.name == "nsga2") {
    pagmo::nsga2 p(1u, .95, 10., 1. / dim, 50., s);
    p.set_bfe(bfe);
    return pagmo::algorithm{p};
  }
  if (a.name == "sa")
    return pagmo::algorithm{pagmo::simulated_annealing(1e-1, 1e-6,
                                                       static_cast<unsigned>(a.generations), 1u,
                                                       static_cast<unsigned>(a.population), 1., s)};
  throw InputError(a.where + ".name: unknown algorithm '" + a.name + "'");
}

/// |value| of each objective at the nominal design (1 when it is zero or not computed).
std::vector<double> objective_scales(const DesignEvaluator& ev) {
  std::vector<double> x;
  for (const auto& v : ev.spec().variables) x.push_back(v.nominal);
  const DesignEvaluation e = ev.evaluate(x);
  std::vector<double> s;
  for (const auto& o : ev.spec().objectives) {
    const auto it = e.quantities.find(o.quantity);
    const double v = e.ok() && it != e.quantities.end() ? std::abs(it->second) : 0.0;
    s.push_back(std::isfinite(v) && v > 0.0 ? v : 1.0);
  }
  return s;
}

double total_violation(const DesignEvaluation& e) {
  double s = 0.0;
  for (const double g : e.violations) s += g;
  return s;
}

/// The best design of the history (OptimizeResult::best).
long pick_best(const OptimizeSpec& spec, const std::vector<DesignEvaluation>& h,
               const std::vector<double>& scales) {
  long best = -1;
  auto key = [&](const DesignEvaluation& e) {
    const auto f = normalised_objectives(spec, e, scales);
    double sum = 0.0;
    for (const double v : f) sum += v;
    return std::make_tuple(e.feasible ? 0
                           : e.ok()   ? 1
                                      : 2,
                           e.feasible ? 0.0 : total_violation(e), sum);
  };
  for (long i = 0; i < static_cast<long>(h.size()); ++i)
    if (best < 0 || key(h[i]) < key(h[best])) best = i;
  return best;
}

/// The non-dominated feasible designs (distinct designs, history order).
std::vector<long> pick_pareto(const OptimizeSpec& spec, const std::vector<DesignEvaluation>& h,
                              const std::vector<double>& scales) {
  std::vector<long> idx;
  std::vector<pagmo::vector_double> pts;
  for (long i = 0; i < static_cast<long>(h.size()); ++i) {
    if (!h[i].feasible) continue;
    if (std::any_of(idx.begin(), idx.end(), [&](long j) { return h[j].x == h[i].x; })) continue;
    idx.push_back(i);
    pts.push_back(normalised_objectives(spec, h[i], scales));
  }
  if (pts.size() < 2) return idx;
  const auto fronts = std::get<0>(pagmo::fast_non_dominated_sorting(pts));
  std::vector<long> out;
  for (const auto k : fronts.front()) out.push_back(idx[k]);
  std::sort(out.begin(), out.end());
  return out;
}

OptimizeProgress progress_of(const OptimizeSpec& spec, const OptimizeResult& r,
                             const std::vector<DesignEvaluation>& h, long replayed, int g,
                             double secs) {
  OptimizeProgress p;
  p.generation = g;
  p.generations = spec.algorithm.generations;
  p.evaluations = static_cast<long>(h.size());
  const long fresh = std::max(0L, p.evaluations - replayed);
  p.evaluations_per_s = secs > 0.0 ? fresh / secs : 0.0;
  const long b = pick_best(spec, h, r.scales);
  if (b >= 0) {
    p.best_feasible = h[b].feasible;
    for (const auto& o : spec.objectives) {
      const auto it = h[b].quantities.find(o.quantity);
      p.best_objectives.push_back(it == h[b].quantities.end() ? std::nan("") : it->second);
    }
  }
  return p;
}

}  // namespace

std::vector<double> normalised_objectives(const OptimizeSpec& spec, const DesignEvaluation& e,
                                          const std::vector<double>& scales) {
  std::vector<double> f;
  for (std::size_t k = 0; k < spec.objectives.size(); ++k) {
    const auto it = e.quantities.find(spec.objectives[k].quantity);
    if (!e.ok() || it == e.quantities.end()) {
      f.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    const double v = it->second / (k < scales.size() ? scales[k] : 1.0);
    f.push_back(spec.objectives[k].maximize ? -v : v);
  }
  return f;
}

OptimizeResult run_optimization(const DesignEvaluator& evaluator, const OptimizeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const OptimizeSpec& spec = evaluator.spec();
  OptimizeResult r;
  r.threads =
      options.threads > 0 ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  r.scales = objective_scales(evaluator);
  auto rec = std::make_shared<Recorder>();
  rec->replay = options.replay;
  PagmoProblem udp{std::shared_ptr<const DesignEvaluator>(&evaluator, [](const auto*) {}), rec,
                   r.scales, spec.algorithm.penalty};
  udp.threads = r.threads;
  const pagmo::bfe bfe{ParallelBfe{r.threads}};
  try {
    const pagmo::problem prob{udp};
    pagmo::population pop{prob, bfe,
                          static_cast<pagmo::population::size_type>(spec.algorithm.population),
                          spec.algorithm.seed};
    r.generation_ends.push_back(rec->size());
    pagmo::algorithm algo =
        make_algorithm(spec.algorithm, bfe, static_cast<int>(spec.variables.size()));
    const int stages = spec.algorithm.name == "sa" ? 1 : spec.algorithm.generations;
    int fresh = 0;  // generations that computed a design (not all replayed)
    for (int g = 0; g < stages; ++g) {
      pop = algo.evolve(pop);
      r.generation_ends.push_back(rec->size());
      r.generations = spec.algorithm.name == "sa" ? spec.algorithm.generations : g + 1;
      if (rec->size() > static_cast<long>(rec->replay.size())) ++fresh;
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(rec->mutex);
      if (options.progress)
        options.progress(progress_of(spec, r, rec->history, static_cast<long>(rec->replay.size()),
                                     r.generations, secs));
      const bool last = g + 1 == stages;
      if (!last && options.on_generation) options.on_generation(rec->history);
      if (!last && ((options.cancel && options.cancel()) ||
                    (options.max_generations > 0 && fresh >= options.max_generations))) {
        r.stopped = true;
        break;
      }
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw InputError(spec.algorithm.where + ": " + e.what());
  } catch (const NumericalError&) {
    throw;
  } catch (const std::exception& e) {
    throw NumericalError(std::string("optimisation failed: ") + e.what());
  }
  r.history = std::move(rec->history);
  r.best = pick_best(spec, r.history, r.scales);
  if (spec.objectives.size() > 1) r.pareto = pick_pareto(spec, r.history, r.scales);
  r.status = r.stopped ? Status::not_run : Status::ok;
  r.message = r.stopped ? "stopped" : "";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pkmfe
