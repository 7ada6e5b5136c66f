// pkmfe: the command-line front end. Parses the arguments, runs the command's pipeline
// (io/pipelines/), and maps its outcome or error to the exit code: 0 success, 1 numerical
// failure (for optimize: no feasible design), 2 bad input, 130 a sweep or an optimisation
// stopped early.
#include <CLI/CLI.hpp>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <limits>
#include <new>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <pkmfe/io/pipelines/info.hpp>
#include <pkmfe/io/pipelines/simulate.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/io/pipelines/sweep.hpp>
#include <pkmfe/optimize/command.hpp>
#include <pkmfe/optimize/distributed.hpp>
#include <pkmfe/solver/blas_threads.hpp>
#include <pkmfe/version.hpp>
#include <string>

namespace {

constexpr int kExitNumerical = 1;
constexpr int kExitInput = 2;
constexpr int kExitStopped = 130;  ///< a sweep stopped with poses left (signal or --max-poses)

/// Set by SIGINT/SIGTERM during a sweep; polled by the workers (SweepCommand::stop_signal).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

/// A CLI11 check of a number option: a finite decimal number, > 0 (or >= 0 with `zero_ok`),
/// its message short ("must be positive, got -1"), the user's text cut after 40 characters.
CLI::Validator number_check(bool zero_ok) {
  return CLI::Validator(
      [zero_ok](std::string& s) -> std::string {
        const std::string shown = "'" + s.substr(0, 40) + (s.size() > 40 ? "...'" : "'");
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || end != s.c_str() + s.size() || s.find_first_of("xX") != s.npos ||
            !std::isfinite(v))
          return "expected a finite decimal number, got " + shown;
        if (zero_ok ? !(v >= 0.0) : !(v > 0.0))
          return std::string(zero_ok ? "must not be negative" : "must be positive") + ", got " +
                 shown;
        return std::string();
      },
      zero_ok ? "NONNEGATIVE" : "POSITIVE");
}
const CLI::Validator kPositive = number_check(false);
const CLI::Validator kNonNegative = number_check(true);

extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

/// SIGINT/SIGTERM outside a sweep's computation: remove the temporaries being written (no
/// hidden .tmp file stays in --out), then die of the signal at once (SA_RESETHAND: default
/// action; unblocked here so that the process ends inside the handler, not after it returns:
/// when the signal came to another thread, e.g. a BLAS thread, the writing thread would
/// otherwise go on and could create a temporary after the removal).
extern "C" void on_fatal_signal(int sig) {
  pkmfe::remove_own_temporaries();
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
}

/// Installs on_fatal_signal for SIGINT and SIGTERM for the whole run.
void install_cleanup_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

/// Upper bounds of the options, checked before any work (each far above any sensible run, low
/// enough that no buffer sized by it can exhaust memory).
constexpr int kMaxModes = 100000;  ///< --modes
constexpr int kMaxThreads = 1024;  ///< --threads
// --t-end and --dt-out: positive finite numbers here; their ranges (the longest simulated time,
// the most output times) are checked with the model file, before any work.

/// Installs the SIGINT/SIGTERM handlers for the lifetime of the object (and SIGUSR1 in a job of
/// several processes: OpenMPI's mpirun forwards it to every rank without ending the job).
/// SA_RESETHAND: a second signal takes the default action (the partial file keeps every
/// completed row anyway).
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
    if (pkmfe::process_count() > 1) sigaction(SIGUSR1, &sa, &old_usr1_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    if (pkmfe::process_count() > 1) sigaction(SIGUSR1, &old_usr1_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
  struct sigaction old_usr1_ {};
};

/// The parsed command line: the global flags and each subcommand's arguments.
struct Arguments {
  bool quiet = false;
  bool verbose = false;
  pkmfe::SolveCommand solve;
  pkmfe::SimulateCommand simulate;
  std::string info_model;
  pkmfe::SweepCommand sweep;
  pkmfe::OptimizeCommand optimize;
  std::vector<std::string> set;  ///< --set NAME=VALUE of the chosen subcommand
  CLI::App* solve_cmd = nullptr;
  CLI::App* simulate_cmd = nullptr;
  CLI::App* info_cmd = nullptr;
  CLI::App* sweep_cmd = nullptr;
  CLI::App* optimize_cmd = nullptr;
};

void describe_app(CLI::App& app) {
  app.set_version_flag("--version", std::string("pkmfe ") + pkmfe::version_string);
  app.footer(
      "Examples:\n"
      "  pkmfe solve examples/cantilever.yaml\n"
      "  pkmfe solve examples/tripod_3rps.yaml --out out/tripod --vtk --modes 10\n"
      "  pkmfe solve model.yaml --out results --format json\n"
      "  pkmfe info examples/four_bar.yaml\n"
      "  pkmfe simulate examples/cantilever_step.yaml --out out/step --vtk\n"
      "  pkmfe simulate examples/schonflies_move.yaml --out out/move\n"
      "  pkmfe sweep examples/schonflies_sweep.yaml --out out/sweep --threads 2\n"
      "  pkmfe sweep examples/schonflies_sweep.yaml --out out/sweep --resume\n"
      "  pkmfe optimize examples/optimize_cantilever.yaml --out out/opt\n"
      "\n"
      "Model files: docs/model-format.md. Exit codes: 0 success, 1 numerical failure\n"
      "(mechanism, not converged), 2 bad input (file, option or output directory),\n"
      "130 a sweep stopped with poses left (SIGINT, SIGTERM or --max-poses; --resume) or an\n"
      "optimisation stopped early (SIGINT, SIGTERM or --max-generations; --resume).");
  app.require_subcommand(1);
  app.fallthrough();
}

/// `--set NAME=VALUE` (repeatable) on a subcommand, collected into `set`.
void add_set(CLI::App* sub, std::vector<std::string>& set) {
  sub->add_option("--set", set,
                  "override the parameter NAME of the file with VALUE (a number or an "
                  "expression; repeatable)")
      ->type_name("NAME=VALUE")
      ->expected(1)
      ->take_all();
}

/// The `solve` subcommand, parsing into the given arguments.
CLI::App* add_solve(CLI::App& app, pkmfe::SolveCommand& sa) {
  CLI::App* solve = app.add_subcommand("solve", "run the analyses of a model file");
  solve->add_option("MODEL", sa.model, "model file (YAML, docs/model-format.md)")->required();
  CLI::Option* out =
      solve->add_option("-o,--out", sa.out, "write result files into DIR (created if missing)")
          ->type_name("DIR");
  solve->add_option("--format", sa.formats, "json and/or csv (default: both; needs --out)")
      ->delimiter(',')
      ->check(CLI::IsMember({"json", "csv"}))
      ->type_name("json|csv")
      ->needs(out);
  solve->add_flag("--vtk", sa.vtk, "also write mode shapes and static deflections for ParaView")
      ->needs(out);
  solve->add_flag("--mode-shapes", sa.mode_shapes, "include the mode shapes in results.json")
      ->needs(out);
  solve->add_option("--modes", sa.modes, "compute the K lowest modes (overrides the file)")
      ->check(kPositive)
      ->check(CLI::Range(1, kMaxModes))
      ->type_name("K");
  solve->add_option("--threads", sa.threads, "threads (recorded; the solve is single-threaded)")
      ->check(kPositive)
      ->check(CLI::Range(1, kMaxThreads))
      ->type_name("N");

  return solve;
}

/// The `simulate` subcommand, parsing into the given arguments.
CLI::App* add_simulate(CLI::App& app, pkmfe::SimulateCommand& ma) {
  CLI::App* simulate = app.add_subcommand(
      "simulate",
      "time integration of the file's analysis.transient (options override it), or of a family "
      "file's trajectory");
  simulate->add_option("MODEL", ma.model, "model file (YAML, docs/model-format.md)")->required();
  CLI::Option* sim_out =
      simulate->add_option("-o,--out", ma.out, "write result files into DIR (created if missing)")
          ->type_name("DIR");
  simulate
      ->add_option("--format", ma.formats, "json, csv and/or svg (default: all three; needs --out)")
      ->delimiter(',')
      ->check(CLI::IsMember({"json", "csv", "svg"}))
      ->type_name("json|csv|svg")
      ->needs(sim_out);
  simulate->add_option("--method", ma.method, "integrator (overrides analysis.transient.method)")
      ->check(CLI::IsMember({"ida", "cvode", "modal"}))
      ->type_name("ida|cvode|modal");
  simulate->add_option("--t-end", ma.t_end, "end time in s (overrides t_end)")
      ->check(kPositive)
      ->type_name("T");
  simulate->add_option("--dt-out", ma.dt_out, "output interval in s (overrides dt_out)")
      ->check(kPositive)
      ->type_name("DT");
  simulate->add_option("--modes", ma.modes, "modes for modal superposition or modal damping")
      ->check(kPositive)
      ->check(CLI::Range(1, kMaxModes))
      ->type_name("K");
  simulate->add_flag("--vtk", ma.vtk, "also write the deformed shape over time (transient.pvd)")
      ->needs(sim_out);

  return simulate;
}

/// The `info` subcommand, parsing into the given arguments.
CLI::App* add_info(CLI::App& app, std::string& info_model) {
  CLI::App* info =
      app.add_subcommand("info", "counts, mobility, joints and their free coordinates");
  info->add_option("MODEL", info_model, "model file (YAML)")->required();
  return info;
}

/// The `sweep` subcommand, parsing into the given arguments.
CLI::App* add_sweep(CLI::App& app, pkmfe::SweepCommand& wa) {
  CLI::App* sweep = app.add_subcommand(
      "sweep", "workspace map of a family file: frequencies and stiffness at every grid pose");
  sweep->add_option("MODEL", wa.model, "family file with a 'sweep' grid")->required();
  sweep->add_option("-o,--out", wa.out, "output directory (CSV, JSON, heat maps, the partial file)")
      ->type_name("DIR");
  sweep->add_option("--threads", wa.threads, "worker threads (default: all cores)")
      ->check(kNonNegative)
      ->check(CLI::Range(0, kMaxThreads))
      ->type_name("N");
  sweep->add_option("--modes", wa.modes, "frequencies per pose (default: analysis.modal or 3)")
      ->check(kPositive)
      ->check(CLI::Range(1, kMaxModes))
      ->type_name("K");
  sweep->add_flag("--resume", wa.resume,
                  "continue an interrupted sweep from DIR/NAME.partial.csv (same file, grid and "
                  "options; starts afresh if there is none)");
  sweep
      ->add_option("--max-poses", wa.max_poses,
                   "compute at most N new poses, then stop as if interrupted (exit 130; for "
                   "time-sliced batch jobs, with --resume)")
      ->check(kPositive)
      ->type_name("N");
  sweep
      ->add_option("--images", wa.images,
                   "heat maps of f1 and 1/kappa per z-slice: svg, png or both")
      ->check(CLI::IsMember({"svg", "png", "both"}))
      ->type_name("svg|png|both")
      ->capture_default_str();

  return sweep;
}

/// The `optimize` subcommand, parsing into the given arguments.
CLI::App* add_optimize(CLI::App& app, pkmfe::OptimizeCommand& oa) {
  CLI::App* opt = app.add_subcommand(
      "optimize", "design optimisation of a model file's parameters (its 'optimize' block)");
  opt->add_option("MODEL", oa.model, "model file with an 'optimize' block")->required();
  opt->add_option("-o,--out", oa.out,
                  "output directory (optimize.json, best.yaml, history and front as CSV, SVG)")
      ->type_name("DIR")
      ->capture_default_str();
  opt->add_option("--threads", oa.threads, "threads evaluating a population (default: all cores)")
      ->check(kNonNegative)
      ->check(CLI::Range(0, kMaxThreads))
      ->type_name("N");
  opt->add_flag("--resume", oa.resume,
                "continue a stopped run from DIR/optimize.checkpoint.json (same file and block; "
                "starts afresh if there is none)");
  opt->add_option("--max-generations", oa.max_generations,
                  "run at most N new generations, then stop as if interrupted (exit 130; with "
                  "--resume)")
      ->check(kPositive)
      ->type_name("N");
  opt->add_option("--refine", oa.refine,
                  "evaluate the final designs again on the sweep grid with its steps divided by "
                  "K (default 1: not again)")
      ->check(CLI::Range(1, 64))
      ->type_name("K");
  return opt;
}

/// Runs the chosen subcommand's pipeline; the exit code of its outcome.
int run_command(Arguments a) {
  const pkmfe::Console console{std::cout, std::cerr, a.quiet, a.verbose};
  pkmfe::ReadOptions read;
  for (const std::string& s : a.set) read.set.push_back(pkmfe::parse_parameter_override(s));
  a.solve.read = a.simulate.read = a.sweep.read = a.optimize.read = read;
  pkmfe::CommandOutcome outcome = pkmfe::CommandOutcome::done;
  if (*a.solve_cmd) outcome = pkmfe::solve_command(a.solve, console);
  if (*a.info_cmd) outcome = pkmfe::info_command(a.info_model, read, console);
  if (*a.simulate_cmd) outcome = pkmfe::simulate_command(a.simulate, console);
  if (*a.sweep_cmd) outcome = pkmfe::sweep_command(a.sweep, console);
  if (*a.optimize_cmd) {
    StopSignals signals;  // SIGINT/SIGTERM: stop after the generation, write the files, exit 130
    outcome = pkmfe::optimize_command(a.optimize, console);
  }
  if (outcome == pkmfe::CommandOutcome::failed) return kExitNumerical;
  return outcome == pkmfe::CommandOutcome::stopped ? kExitStopped : 0;
}

/// run_command() with the errors mapped to exit codes and one "pkmfe: error: ..." line.
int run_reporting_errors(const Arguments& a) {
  try {
    return run_command(a);
  } catch (const pkmfe::InputError& e) {
    std::cerr << "pkmfe: error: " << e.what() << "\n";
    return kExitInput;
  } catch (const pkmfe::NumericalError& e) {
    std::cerr << "pkmfe: error: " << e.what() << "\n";
    return kExitNumerical;
  } catch (const std::bad_alloc&) {
    std::cerr << "pkmfe: error: out of memory\n";
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::cerr << "pkmfe: error: internal: " << e.what() << "\n";
    return kExitNumerical;
  }
}

/// Ranks > 0 of an MPI job (`mpirun -np N pkmfe ...`): for optimize, evaluate rank 0's
/// batches; for sweep, compute this rank's share of the poses; for the other commands (run by
/// rank 0 alone), wait. Rank 0's exit code.
int serve_as_worker(Arguments a) {
  if (!*a.optimize_cmd && !*a.sweep_cmd) return pkmfe::serve_batches(nullptr, 1);
  try {
    for (const std::string& s : a.set) {
      a.optimize.read.set.push_back(pkmfe::parse_parameter_override(s));
      a.sweep.read.set.push_back(a.optimize.read.set.back());
    }
  } catch (const std::exception&) {
    return pkmfe::serve_batches(nullptr, 1);  // rank 0 reports the bad --set
  }
  if (*a.optimize_cmd) return pkmfe::optimize_worker(a.optimize);
  std::ostream null(nullptr);  // a rank > 0 prints nothing: rank 0 reports its errors
  try {
    pkmfe::sweep_command(a.sweep, pkmfe::Console{null, null, true, false});
  } catch (const std::exception&) {
    // Not expected: sweep_command() sends a rank's errors to rank 0, which prints them.
  }
  return pkmfe::serve_batches(nullptr, 1);
}

}  // namespace

int main(int argc, char** argv) {
  const pkmfe::ProcessGroup processes(argc, argv);  // MPI_Init/Finalize in an MPI build
  // BLAS threads: all cores for one process's factorisations, one per process under MPI (the
  // sweeps and design batches set one per worker thread themselves: solver/blas_threads.hpp).
  if (pkmfe::process_count() > 1) {
    pkmfe::set_blas_threads(1);
  } else {
    pkmfe::use_all_cores_for_blas();
  }
  CLI::App app{"pkmfe " + std::string(pkmfe::version_string) +
               ": finite-element stiffness and elastodynamics of parallel kinematic machines"};
  Arguments args;
  describe_app(app);
  app.add_flag("-q,--quiet", args.quiet, "print only errors");
  app.add_flag("-v,--verbose", args.verbose, "progress and timings on stderr");
  args.solve_cmd = add_solve(app, args.solve);
  args.simulate_cmd = add_simulate(app, args.simulate);
  args.info_cmd = add_info(app, args.info_model);
  args.sweep_cmd = add_sweep(app, args.sweep);
  args.optimize_cmd = add_optimize(app, args.optimize);
  for (CLI::App* sub :
       {args.solve_cmd, args.simulate_cmd, args.info_cmd, args.sweep_cmd, args.optimize_cmd})
    add_set(sub, args.set);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (pkmfe::process_rank() != 0)
      return e.get_exit_code() == 0 ? 0 : kExitInput;  // rank 0 prints
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }
  if (args.quiet) args.verbose = false;
  args.sweep.program = argc > 0 ? argv[0] : "pkmfe";
  args.sweep.stop_signal = [] { return g_stop_signal.load(); };
  args.sweep.guard = [](const std::function<void()>& compute) {
    StopSignals signals;
    compute();
  };
  args.optimize.cancel = [] { return g_stop_signal.load() != 0; };
  args.optimize.program = args.sweep.program;
  if (pkmfe::process_count() > 1)
    args.sweep.processes = {pkmfe::process_rank(), pkmfe::process_count(), pkmfe::broadcast_bytes,
                            pkmfe::gather_bytes};
  if (pkmfe::process_rank() != 0) return serve_as_worker(args);
  install_cleanup_handlers();
  const int rc = run_reporting_errors(args);
  pkmfe::release_processes(rc);
  return rc;
}
