// pkmfe: the command-line front end. Parses arguments, calls the library (io/run.hpp), prints a
// summary, and maps errors to exit codes: 0 success, 1 numerical failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/results_csv.hpp>
#include <pkmfe/io/output/results_json.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <pkmfe/io/output/transient_output.hpp>
#include <pkmfe/io/output/vtk.hpp>
#include <pkmfe/io/pipelines/simulate.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/io/pipelines/sweep_partial.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/version.hpp>
#include <string>
#include <system_error>
#include <vector>

namespace {

constexpr int kExitNumerical = 1;
constexpr int kExitInput = 2;

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Common {
  bool quiet = false;
  bool verbose = false;
};

void note(const Common& c, const std::string& what) {
  if (c.verbose) std::cerr << "pkmfe: " << what << "\n";
}

void print_warnings(const Common& c, const std::vector<std::string>& warnings) {
  if (c.quiet) return;
  for (const auto& w : warnings) std::cerr << "pkmfe: warning: " << w << "\n";
}

/// After a run: the solver's warnings (those of the reader were printed when it read the file)
/// and, with --verbose, the timings.
void print_solver_notes(const Common& c, const pkmfe::ModelFile& file,
                        const pkmfe::SolveReport& report) {
  const auto skip =
      static_cast<std::ptrdiff_t>(std::min(file.warnings.size(), report.warnings.size()));
  print_warnings(c,
                 std::vector<std::string>(report.warnings.begin() + skip, report.warnings.end()));
  for (const auto& [name, sec] : report.timings_s)
    note(c, "  " + name + ": " + std::to_string(sec) + " s");
}

struct SolveArgs {
  std::string model;
  std::string out;
  std::vector<std::string> formats;
  bool vtk = false;
  bool mode_shapes = false;
  int modes = 0;
  int threads = 1;
};

int run_solve(const Common& c, const SolveArgs& a) {
  auto t0 = Clock::now();
  note(c, "reading " + a.model);
  const pkmfe::ModelFile file = pkmfe::read_model_file(a.model);
  const double read_s = since(t0);
  print_warnings(c, file.warnings);
  note(c, "read " + std::to_string(file.model.nodes().size()) + " nodes, " +
              std::to_string(file.model.beams().size()) + " beam elements in " +
              std::to_string(read_s) + " s");
  if (!a.out.empty()) pkmfe::prepare_output_dir(a.out);

  pkmfe::RunOptions ro;
  ro.modes = a.modes;
  ro.threads = a.threads;
  ro.mode_shapes = a.vtk || a.mode_shapes;
  if (a.threads > 1)
    note(c, "--threads " + std::to_string(a.threads) +
                " recorded; the solve is single-threaded for now");
  note(c, "solving");
  pkmfe::SolveReport report = pkmfe::run_analyses(file, ro);
  report.timings_s.insert(report.timings_s.begin(), {"read", read_s});
  print_solver_notes(c, file, report);

  if (!a.out.empty()) {
    const auto t1 = Clock::now();
    std::vector<std::string> formats = a.formats;
    if (formats.empty()) formats = {"json", "csv"};
    std::vector<std::string> written;
    for (const auto& f : formats) {
      if (f == "json") {
        written.push_back(pkmfe::write_results_json(report, a.out, a.mode_shapes));
      } else if (f == "csv") {
        for (const auto& p : pkmfe::write_csv(report, a.out)) written.push_back(p);
      }
    }
    if (a.vtk)
      for (const auto& p : pkmfe::write_vtk(file.model, report, a.out)) written.push_back(p);
    for (const auto& p : written) note(c, "wrote " + p);
    note(c, "writing: " + std::to_string(since(t1)) + " s");
  }
  if (!c.quiet) std::cout << pkmfe::format_summary(report);
  return 0;
}

struct SimulateArgs {
  std::string model;
  std::string out;
  std::vector<std::string> formats;
  std::string method;
  double t_end = 0.0;
  double dt_out = 0.0;
  int modes = 0;
  bool vtk = false;
};

/// `pkmfe simulate FILE`: the file's analysis.transient, options overriding it.
int run_simulate(const Common& c, const SimulateArgs& a) {
  auto t0 = Clock::now();
  note(c, "reading " + a.model);
  const pkmfe::ModelFile file = pkmfe::read_model_file(a.model);
  const double read_s = since(t0);
  print_warnings(c, file.warnings);
  if (!a.out.empty()) pkmfe::prepare_output_dir(a.out);

  pkmfe::SimulateOptions so;
  if (a.method == "ida") so.method = pkmfe::TransientMethod::ida;
  if (a.method == "cvode") so.method = pkmfe::TransientMethod::cvode;
  if (a.method == "modal") so.method = pkmfe::TransientMethod::modal;
  so.t_end = a.t_end;
  so.dt_out = a.dt_out;
  so.modes = a.modes;
  so.snapshots = a.vtk;
  // Fails early (before building anything) for a missing t_end or a bad --dt-out.
  const pkmfe::TransientSettings ts = pkmfe::effective_transient(file, so);
  if (ts.trajectory)
    note(c, std::string("simulating ") + pkmfe::transient_method_name(ts.method) +
                " along the trajectory: the move (" + std::to_string(ts.move_duration) +
                " s) and " + std::to_string(ts.settle_window) + " s after the stop");
  else
    note(c, std::string("simulating ") + pkmfe::transient_method_name(ts.method) +
                " to t = " + std::to_string(ts.t_end) + " s, " + std::to_string(ts.loads.size()) +
                " loads, " + std::to_string(ts.outputs.size()) + " outputs");
  bool bar_open = false;
  auto last = Clock::now();
  if (!c.quiet)
    so.progress = [&](double t, double t_end) {
      // Progress bar on stderr (like `pkmfe sweep`), at most ten updates a second.
      const bool done = t >= t_end * (1.0 - 1e-12);
      if (!done && since(last) < 0.1) return;
      last = Clock::now();
      const int width = 40;
      const int filled =
          t_end > 0.0 ? std::min(width, std::max(0, static_cast<int>(width * t / t_end))) : width;
      char buf[64];
      std::snprintf(buf, sizeof buf, "] t = %-10.4g/ %.4g s", t, t_end);
      std::cerr << "\rpkmfe simulate [" << std::string(filled, '#')
                << std::string(width - filled, '.') << buf << (done ? "\n" : "") << std::flush;
      bar_open = !done;
    };
  pkmfe::SolveReport report;
  try {
    report = pkmfe::run_simulation(file, so);
  } catch (...) {
    if (bar_open) std::cerr << "\n";
    throw;
  }
  if (bar_open) std::cerr << "\n";
  report.timings_s.insert(report.timings_s.begin(), {"read", read_s});
  print_solver_notes(c, file, report);

  if (!a.out.empty()) {
    const auto t1 = Clock::now();
    std::vector<std::string> formats = a.formats;
    if (formats.empty()) formats = {"json", "csv", "svg"};
    auto has = [&](const char* f) {
      return std::find(formats.begin(), formats.end(), f) != formats.end();
    };
    std::vector<std::string> written;
    if (has("json")) written.push_back(pkmfe::write_results_json(report, a.out));
    for (const auto& p :
         pkmfe::write_transient(file.model, report, a.out, has("csv"), has("svg"), a.vtk))
      written.push_back(p);
    for (const auto& p : written) note(c, "wrote " + p);
    note(c, "writing: " + std::to_string(since(t1)) + " s");
  }
  if (!c.quiet) std::cout << pkmfe::format_summary(report);
  return 0;
}

int run_info(const Common& c, const std::string& model) {
  const pkmfe::ModelFile file = pkmfe::read_model_file(model);
  print_warnings(c, file.warnings);
  const pkmfe::ModelSummary s = pkmfe::inspect_model(file);
  if (!c.quiet) std::cout << pkmfe::format_info(s, file.analysis);
  return 0;
}

struct SweepArgs {
  std::string model;
  std::string out = "sweep";
  int threads = 0;
  int modes = 0;
  bool resume = false;
  int max_poses = 0;
  std::string images = "both";
  std::string program = "pkmfe";  ///< argv[0], for the resume command
};

constexpr int kExitStopped = 130;  ///< a sweep stopped with poses left (signal or --max-poses)

/// Set by SIGINT/SIGTERM during a sweep; polled by the workers (SweepOptions::cancel).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "used from a signal handler");

extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

/// Installs the SIGINT/SIGTERM handlers for the lifetime of the object. SA_RESETHAND: a second
/// signal takes the default action (the partial file keeps every completed row anyway).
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
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

/// A word for a POSIX shell: unchanged if it has only safe characters, else single-quoted.
std::string shell_word(const std::string& s) {
  const bool safe = !s.empty() && s.find_first_not_of(
                                      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRS"
                                      "TUVWXYZ0123456789_-+./=:,@%") == std::string::npos;
  if (safe) return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

/// `pkmfe sweep FILE`: the workspace map of a family file's `sweep` grid (Ch.5 eq 51). Every
/// computed pose is appended to DIR/STEM.partial.csv at once; the final files are written when
/// the grid is complete, and the partial file is then removed.
int run_sweep(const Common& c, const SweepArgs& a) {
  const pkmfe::ModelFile file = pkmfe::read_model_file(a.model);
  print_warnings(c, file.warnings);
  if (!file.family)
    throw pkmfe::InputError(a.model +
                            ": pkmfe sweep needs a family file ('family:' with a 'sweep:' grid, "
                            "docs/model-format.md); this is an explicit model: use pkmfe solve");
  if (!file.family->has_sweep)
    throw pkmfe::InputError(a.model + ": sweep: the family file has no 'sweep:' grid");
  const pkmfe::FamilySpec& spec = *file.family;
  pkmfe::SweepOptions so;
  so.threads = a.threads;
  so.modes = a.modes > 0 ? a.modes : (file.analysis.run_modal ? file.analysis.modes : 3);
  so.max_poses = a.max_poses;
  so.system.formulation = file.analysis.formulation;
  so.system.mass = file.analysis.mass;
  so.system.beam = file.analysis.beam;
  const pkmfe::SweepImages images = a.images == "svg"   ? pkmfe::SweepImages::svg
                                    : a.images == "png" ? pkmfe::SweepImages::png
                                                        : pkmfe::SweepImages::both;
  const int total = spec.sweep.size();
  const std::string stem = file.model.name;

  // The partial file: what this run computes, and the rows of an earlier run to resume.
  pkmfe::prepare_output_dir(a.out);
  const std::string partial_path = a.out + "/" + stem + ".partial.csv";
  pkmfe::SweepPartialHeader header;
  header.input = a.model;
  header.input_sha256 = file.sha256;
  header.grid = pkmfe::sweep_grid_signature(spec.sweep);
  header.modes = so.modes;
  header.formulation = pkmfe::formulation_name(file.analysis.formulation);
  header.mass = pkmfe::mass_model_name(file.analysis.mass);
  header.beam = pkmfe::beam_theory_name(file.analysis.beam);
  std::vector<pkmfe::SweepPoint> earlier;
  std::error_code ec;
  const bool have_partial = std::filesystem::exists(partial_path, ec);
  if (have_partial && !a.resume)
    throw pkmfe::InputError(partial_path +
                            ": an interrupted sweep is kept here: add --resume to continue it, "
                            "or delete the file to start again");
  if (a.resume && have_partial) {
    pkmfe::SweepPartial partial = pkmfe::read_sweep_partial(partial_path, spec.sweep);
    pkmfe::check_sweep_partial_header(partial_path, partial.header, header);
    if (partial.truncated_tail)
      note(c, partial_path + ": ignored an incomplete last row (the run was killed while writing)");
    earlier = std::move(partial.points);
    for (const pkmfe::SweepPoint& p : earlier) so.skip.insert(p.index);
    if (!c.quiet)
      std::cerr << "pkmfe: resuming " << partial_path << ": " << earlier.size() << " of " << total
                << " poses already computed\n";
  } else if (a.resume && !c.quiet) {
    std::cerr << "pkmfe: " << partial_path << " not found: nothing to resume, starting the sweep\n";
  }
  pkmfe::SweepPartialWriter writer(partial_path, header, earlier);
  so.on_point = [&writer](const pkmfe::SweepPoint& p) { writer.append(p); };
  so.cancel = [] { return g_stop_signal.load() != 0; };

  auto last = Clock::now();
  bool bar_open = false;  // a progress line without its '\n'
  if (!c.quiet)
    so.progress = [&](int done, int n, double rate) {
      // Progress bar on stderr, at most ten updates a second.
      if (done != n && since(last) < 0.1) return;
      last = Clock::now();
      const int width = 40, filled = n > 0 ? width * done / n : width;
      std::cerr << "\rpkmfe sweep [" << std::string(filled, '#') << std::string(width - filled, '.')
                << "] " << done << "/" << n << " poses, " << static_cast<int>(rate) << " poses/s"
                << (done == n ? "\n" : "") << std::flush;
      bar_open = done != n;
    };
  note(c, "sweeping " + std::to_string(total - static_cast<int>(earlier.size())) + " of " +
              std::to_string(total) + " poses of " + spec.family->name());
  pkmfe::SweepResult result;
  {
    StopSignals signals;
    result = pkmfe::run_sweep(*spec.family, spec.sweep, so);
  }
  writer.close();
  if (bar_open) std::cerr << "\n";

  if (result.stopped) {
    const int sig = g_stop_signal.load();
    const int done = static_cast<int>(earlier.size()) + result.computed;
    std::string cmd = shell_word(a.program) + " sweep " + shell_word(a.model) + " --out " +
                      shell_word(a.out) + " --resume";
    if (a.modes > 0) cmd += " --modes " + std::to_string(a.modes);
    if (a.threads > 0) cmd += " --threads " + std::to_string(a.threads);
    if (a.images != "both") cmd += " --images " + a.images;
    std::cerr << "pkmfe: sweep stopped ("
              << (sig == SIGINT    ? std::string("interrupted by SIGINT")
                  : sig == SIGTERM ? std::string("terminated by SIGTERM")
                                   : "--max-poses " + std::to_string(a.max_poses) + " reached")
              << "): " << done << " of " << total << " poses done (" << result.computed
              << " in this run), " << result.pending << " left, kept in " << partial_path << "\n"
              << "pkmfe: resume with: " << cmd << "\n";
    return kExitStopped;
  }

  pkmfe::merge_sweep_points(result, earlier, so.singular_ratio);
  const std::vector<std::string> written =
      pkmfe::write_sweep(a.out, stem, *spec.family, result, images);
  std::filesystem::remove(partial_path, ec);  // every result is in the final files now
  for (const auto& p : written) note(c, "wrote " + p);
  if (!c.quiet) {
    std::cout << result.summary() << "\n";
    if (!earlier.empty())
      std::cout << "resumed: " << earlier.size() << " poses from the partial file, "
                << result.computed - static_cast<int>(earlier.size()) << " computed now\n";
    std::cout << "Omega_1 (mean f1 over reachable cells, Ch.5 eq 51): "
              << pkmfe::global_index_f1(result) << " Hz\n";
    std::cout << "results in " << a.out << "/ (" << written.size() << " files)\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pkmfe " + std::string(pkmfe::version_string) +
               ": finite-element stiffness and elastodynamics of parallel kinematic machines"};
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
      "\n"
      "Model files: docs/model-format.md. Exit codes: 0 success, 1 numerical failure\n"
      "(mechanism, not converged), 2 bad input (file, option or output directory),\n"
      "130 a sweep stopped with poses left (SIGINT, SIGTERM or --max-poses; --resume).");
  app.require_subcommand(1);
  app.fallthrough();
  Common common;
  app.add_flag("-q,--quiet", common.quiet, "print only errors");
  app.add_flag("-v,--verbose", common.verbose, "progress and timings on stderr");

  SolveArgs sa;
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
      ->check(CLI::PositiveNumber)
      ->type_name("K");
  solve->add_option("--threads", sa.threads, "threads (recorded; the solve is single-threaded)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");

  SimulateArgs ma;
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
      ->check(CLI::PositiveNumber)
      ->type_name("T");
  simulate->add_option("--dt-out", ma.dt_out, "output interval in s (overrides dt_out)")
      ->check(CLI::PositiveNumber)
      ->type_name("DT");
  simulate->add_option("--modes", ma.modes, "modes for modal superposition or modal damping")
      ->check(CLI::PositiveNumber)
      ->type_name("K");
  simulate->add_flag("--vtk", ma.vtk, "also write the deformed shape over time (transient.pvd)")
      ->needs(sim_out);

  std::string info_model;
  CLI::App* info =
      app.add_subcommand("info", "counts, mobility, joints and their free coordinates");
  info->add_option("MODEL", info_model, "model file (YAML)")->required();

  SweepArgs wa;
  CLI::App* sweep = app.add_subcommand(
      "sweep", "workspace map of a family file: frequencies and stiffness at every grid pose");
  sweep->add_option("MODEL", wa.model, "family file with a 'sweep' grid")->required();
  sweep->add_option("-o,--out", wa.out, "output directory (CSV, JSON, heat maps, the partial file)")
      ->type_name("DIR");
  sweep->add_option("--threads", wa.threads, "worker threads (default: all cores)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  sweep->add_option("--modes", wa.modes, "frequencies per pose (default: analysis.modal or 3)")
      ->check(CLI::PositiveNumber)
      ->type_name("K");
  sweep->add_flag("--resume", wa.resume,
                  "continue an interrupted sweep from DIR/NAME.partial.csv (same file, grid and "
                  "options; starts afresh if there is none)");
  sweep
      ->add_option("--max-poses", wa.max_poses,
                   "compute at most N new poses, then stop as if interrupted (exit 130; for "
                   "time-sliced batch jobs, with --resume)")
      ->check(CLI::PositiveNumber)
      ->type_name("N");
  sweep->add_option("--images", wa.images, "heat maps of f1 per z-slice: svg, png or both")
      ->check(CLI::IsMember({"svg", "png", "both"}))
      ->type_name("svg|png|both")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }
  if (common.quiet) common.verbose = false;
  wa.program = argc > 0 ? argv[0] : "pkmfe";

  try {
    if (*solve) return run_solve(common, sa);
    if (*info) return run_info(common, info_model);
    if (*simulate) return run_simulate(common, ma);
    if (*sweep) return run_sweep(common, wa);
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
  return 0;
}
