#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/optimize/checkpoint.hpp>
#include <pkmfe/optimize/command.hpp>
#include <pkmfe/optimize/distributed.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/optimize/optimizer.hpp>
#include <pkmfe/optimize/output.hpp>
#include <pkmfe/optimize/spec.hpp>
#include <sstream>
#include <thread>

namespace pkmfe {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// "mass = 0.123 kg" style list of a design's objectives and constraints.
std::string describe_design(const OptimizeSpec& spec, const DesignEvaluation& e) {
  std::ostringstream o;
  o.precision(6);
  for (std::size_t i = 0; i < spec.variables.size(); ++i)
    o << (i ? ", " : "  parameters: ") << spec.variables[i].name << " = " << e.x[i];
  o << "\n";
  for (std::size_t k = 0; k < spec.objectives.size(); ++k) {
    const auto it = e.quantities.find(spec.objectives[k].quantity);
    o << (k ? ", " : "  objectives: ") << spec.objectives[k].quantity << " = "
      << (it == e.quantities.end() ? std::nan("") : it->second);
  }
  o << "\n";
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const Constraint& c = spec.constraints[k];
    const auto it = e.quantities.find(c.quantity);
    o << (k ? ", " : "  constraints: ") << c.quantity << " = "
      << (it == e.quantities.end() ? std::nan("") : it->second) << (c.lower ? " >= " : " <= ")
      << c.bound;
  }
  if (!spec.constraints.empty()) o << "\n";
  return o.str();
}

std::string progress_tail(const OptimizeSpec& spec, const OptimizeProgress& p) {
  std::ostringstream o;
  o.precision(5);
  o << "] gen " << p.generation << "/" << p.generations << ", " << p.evaluations << " evaluations, "
    << std::lround(p.evaluations_per_s * 10) / 10.0 << "/s, best ";
  for (std::size_t k = 0; k < p.best_objectives.size(); ++k)
    o << (k ? ", " : "") << spec.objectives[k].quantity << " " << p.best_objectives[k];
  o << (p.best_feasible ? "" : " (infeasible)");
  return o.str();
}

/// --refine: the best design and the Pareto front again on the grid with steps / k.
void refine_final_designs(const DesignEvaluator& ev, const ModelFile& file, int k, int threads,
                          OptimizeResult& r) {
  if (k <= 1 || r.best < 0) return;
  r.refine = k;
  r.refined_poses = refined_grid(file.family->sweep, k).size();
  const int t = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  r.refined.push_back(ev.evaluate(r.history[r.best].x, std::max(1, t), k));
  for (const long i : r.pareto) r.refined.push_back(ev.evaluate(r.history[i].x, std::max(1, t), k));
}

}  // namespace

CommandOutcome optimize_command(const OptimizeCommand& c, const Console& console) {
  // The block is checked before the output directory is touched (locked, created).
  CommandStart start = start_command(c.model, c.read, "", console);
  const std::string yaml = read_text(c.model);
  const OptimizeSpec spec = read_optimize_spec(yaml, start.file.source, start.file);
  const DesignEvaluator evaluator(yaml, start.file.source, start.file, spec);
  if (c.refine > 1 && !evaluator.has_sweep())
    throw InputError(start.file.source + ": --refine " + std::to_string(c.refine) +
                     ": the file has no sweep grid to refine");
  const OutputLock lock(c.out);
  prepare_output_dir(c.out);
  OptimizeOptions opt;
  opt.threads = c.threads;
  opt.cancel = c.cancel;
  opt.max_generations = c.max_generations;
  const std::string cp = checkpoint_path(c.out);
  if (std::filesystem::exists(cp)) {
    if (!c.resume)
      throw InputError(cp +
                       ": a stopped run's checkpoint is there: continue it with --resume "
                       "(or remove it to start afresh)");
    opt.replay = read_checkpoint(cp, start.file, spec);
    console.note("resuming: " + std::to_string(opt.replay.size()) + " evaluations replayed");
  }
  opt.on_generation = [&](const std::vector<DesignEvaluation>& h) {
    write_checkpoint(cp, start.file, spec, h);
  };
  ProgressLine line(console.err, "optimize");
  if (!console.quiet)
    opt.progress = [&](const OptimizeProgress& p) {
      line.draw(p.generation, p.generations, p.generation >= p.generations,
                [&] { return progress_tail(spec, p); });
    };
  OptimizeResult r = run_optimization(evaluator, opt);
  line.finish();
  if (!r.stopped) {
    if (c.refine > 1 && !console.quiet)
      console.err << "pkmfe: evaluating the final designs on the grid with steps / " << c.refine
                  << "\n";
    refine_final_designs(evaluator, start.file, c.refine, c.threads, r);
    if (!r.refined.empty() && r.best_feasible() && !r.refined[0].feasible)
      console.err << "pkmfe: warning: the best design is infeasible on the refined grid ("
                  << (r.refined[0].ok() ? "a constraint is violated" : r.refined[0].message)
                  << "): search on a finer grid\n";
  }
  if (r.stopped) {
    write_checkpoint(cp, start.file, spec, r.history);
    if (!console.quiet)
      console.err << "pkmfe: optimize stopped after " << r.generations << " of "
                  << spec.algorithm.generations << " generations (" << r.history.size()
                  << " evaluations); continue with: " << c.program << " optimize " << c.model
                  << " --out " << c.out << " --resume\n";
  } else {
    std::filesystem::remove(cp);
  }
  for (const auto& p :
       write_optimize_files(c.out, yaml, start.file.source, spec, r, evaluator.quantity_names()))
    console.note("wrote " + p);
  std::ostringstream s;
  s << "optimize: " << spec.algorithm.name << ", " << r.history.size() << " evaluations in "
    << r.generations << " generations (" << r.seconds << " s on " << r.threads << " threads"
    << (process_count() > 1 ? " x " + std::to_string(process_count()) + " processes" : "") << ")"
    << (r.stopped ? ", stopped" : "") << "\n";
  if (r.best >= 0)
    s << (r.best_feasible() ? "best feasible design:\n" : "no feasible design; least infeasible:\n")
      << describe_design(spec, r.history[r.best]);
  if (spec.objectives.size() > 1) s << "pareto front: " << r.pareto.size() << " designs\n";
  if (!r.refined.empty())
    s << "best design on the refined grid (steps / " << r.refine << ", " << r.refined_poses
      << " poses)" << (r.refined[0].feasible ? "" : ", infeasible") << ":\n"
      << describe_design(spec, r.refined[0]);
  console.print(s.str());
  if (r.stopped) return CommandOutcome::stopped;
  return r.best_feasible() ? CommandOutcome::done : CommandOutcome::failed;
}

int optimize_worker(const OptimizeCommand& c) {
  std::unique_ptr<DesignEvaluator> evaluator;
  std::ostringstream sink;  // rank 0 prints; this rank's notes and warnings are its copies
  try {
    const Console quiet{sink, sink, true, false};
    CommandStart start = start_command(c.model, c.read, "", quiet);
    const std::string yaml = read_text(c.model);
    const OptimizeSpec spec = read_optimize_spec(yaml, start.file.source, start.file);
    evaluator = std::make_unique<DesignEvaluator>(yaml, start.file.source, start.file, spec);
  } catch (const std::exception&) {
    evaluator.reset();  // rank 0 reads the same file and reports the error
  }
  const int threads = c.threads > 0
                          ? c.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return serve_batches(evaluator.get(), threads);
}

}  // namespace pkmfe
