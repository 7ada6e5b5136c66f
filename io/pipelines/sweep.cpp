#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <pkmfe/io/pipelines/sweep.hpp>
#include <pkmfe/io/pipelines/sweep_partial.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <pkmfe/version.hpp>
#include <system_error>
#include <utility>
#include <vector>

namespace pkmfe {

namespace {

using Clock = std::chrono::steady_clock;

/// Reads the model file and checks that it is a family file with a sweep grid.
ModelFile read_family_file(const SweepCommand& a, const Console& c) {
  ModelFile file = read_model_file(a.model, a.read);
  c.warn(file.warnings);
  if (!file.family)
    throw InputError(a.model +
                     ": pkmfe sweep needs a family file ('family:' with a 'sweep:' grid, "
                     "docs/model-format.md); this is an explicit model: use pkmfe solve");
  if (!file.family->has_sweep)
    throw InputError(a.model + ": sweep: the family file has no 'sweep:' grid");
  return file;
}

/// The sweep options of the command and the file's analysis settings (no callbacks yet).
SweepOptions sweep_options(const SweepCommand& a, const ModelFile& file) {
  SweepOptions so;
  so.threads = a.threads;
  so.modes = a.modes > 0 ? a.modes : (file.analysis.run_modal ? file.analysis.modal.modes : 3);
  so.shift = file.analysis.modal.shift;  // analysis.modal.shift, as `pkmfe solve`
  so.max_poses = a.max_poses;
  so.system = file.analysis.system;
  return so;
}

/// The file-name stem of the sweep's files: a file-safe form of the model's name (letters,
/// digits, '-', '_'), "sweep" if nothing of it is left; never a path.
std::string sweep_stem(const std::string& name) {
  const std::string safe = file_safe_name(name);
  return safe.find_first_not_of('_') == std::string::npos ? std::string("sweep") : safe;
}

/// Throws InputError when the sweep asks for more frequencies than the structure has
/// independent dofs (the same at every pose: checked once on the file's Model, as `pkmfe
/// solve` does, before any pose is computed).
void check_sweep_modes(const SweepCommand& a, const ModelFile& file, const SweepOptions& so) {
  int dofs = 0;
  try {
    dofs = System(file.model, so.system).reduced_dofs();
  } catch (const std::exception&) {
    return;  // the poses will report why the structure cannot be built
  }
  if (so.modes <= dofs) return;
  const std::string where = a.modes > 0 || file.analysis.modes_where.empty()
                                ? file.source + ": --modes"
                                : file.analysis.modes_where;
  throw InputError(where + ": " + std::to_string(so.modes) +
                   " modes requested but the model has only " + std::to_string(dofs) +
                   " independent dofs (modes must be at most the number of independent dofs)");
}

SweepImages sweep_images(const std::string& images) {
  return parse_sweep_images(images).value_or(SweepImages::both);
}

/// What this run computes, as recorded in (and checked against) the partial file.
SweepPartialHeader partial_header(const SweepCommand& a, const ModelFile& file, int modes) {
  SweepPartialHeader header;
  header.version = version_string;
  header.input = a.model;
  header.input_sha256 = file.sha256;
  for (const FamilyParameter& p : file.family->family->parameters())
    header.parameters +=
        (header.parameters.empty() ? "" : " ") + p.name + "=" + format_exact(p.value);
  // The file's variables count too (the family's parameters are above, --set included).
  const auto& family_parameters = file.family->family->parameters();
  for (const auto& entry : file.parameters) {
    const std::string& name = entry.first;  // (a structured binding cannot be captured in C++17)
    if (std::none_of(family_parameters.begin(), family_parameters.end(),
                     [&](const FamilyParameter& q) { return q.name == name; }))
      header.parameters += " " + name + "=" + format_exact(entry.second);
  }
  header.grid = sweep_grid_signature(file.family->sweep);
  header.modes = modes;
  header.formulation = to_string(file.analysis.system.formulation);
  header.mass = to_string(file.analysis.system.mass);
  header.beam = to_string(file.analysis.system.beam);
  return header;
}

/// The points of an earlier run kept in the partial file (none without one). Throws
/// InputError for a partial file without --resume, or one made for another input or grid.
std::vector<SweepPoint> earlier_points(const SweepCommand& a, const Console& c,
                                       const std::string& partial_path, const SweepGrid& grid,
                                       const SweepPartialHeader& header) {
  struct stat st {};
  const bool have_partial = ::lstat(partial_path.c_str(), &st) == 0;  // a dangling link too
  if (have_partial && !a.resume)
    throw InputError(partial_path +
                     ": an interrupted sweep is kept here: add --resume to continue it, "
                     "or delete the file to start again");
  if (a.resume && have_partial) {
    SweepPartial partial = read_sweep_partial(partial_path, grid, header.modes);
    check_sweep_partial_header(partial_path, partial.header, header);
    if (partial.bad_rows > 0)
      c.warn({partial_path + ": " + std::to_string(partial.bad_rows) +
              " bad rows skipped, their poses are computed again (first: " + partial.first_bad +
              ")"});
    if (partial.truncated_tail)
      c.note(partial_path + ": ignored an incomplete last row (the run was killed while writing)");
    if (!c.quiet)
      c.err << "pkmfe: resuming " << partial_path << ": " << partial.points.size() << " of "
            << grid.size() << " poses already computed\n";
    return std::move(partial.points);
  }
  if (a.resume && !c.quiet)
    c.err << "pkmfe: " << partial_path << " not found: nothing to resume, starting the sweep\n";
  return {};
}

/// The progress bar of `pkmfe sweep`: "\rpkmfe sweep [###...] D/N poses, R poses/s".
class SweepProgressBar {
 public:
  explicit SweepProgressBar(std::ostream& err) : line_(err, "sweep") {}
  void update(int done, int n, double rate) {
    line_.draw(done, n, done == n, [&] {
      return "] " + std::to_string(done) + "/" + std::to_string(n) + " poses, " +
             std::to_string(static_cast<int>(rate)) + " poses/s";
    });
  }
  void finish() { line_.finish(); }

 private:
  ProgressLine line_;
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

/// The command line that continues a stopped sweep with the same options.
std::string resume_command(const SweepCommand& a) {
  std::string cmd = shell_word(a.program) + " sweep " + shell_word(a.model) + " --out " +
                    shell_word(a.out) + " --resume";
  if (a.modes > 0) cmd += " --modes " + std::to_string(a.modes);
  if (a.threads > 0) cmd += " --threads " + std::to_string(a.threads);
  if (a.images != "both") cmd += " --images " + a.images;
  for (const ParameterOverride& o : a.read.set)
    cmd += " --set " + shell_word(o.name + "=" + o.value);
  return cmd;
}

/// Why the sweep stopped: the signal, or --max-poses.
std::string stop_reason(int sig, int max_poses) {
  if (sig == SIGINT) return "interrupted by SIGINT";
  if (sig == SIGTERM) return "terminated by SIGTERM";
  return "--max-poses " + std::to_string(max_poses) + " reached";
}

/// The two stderr lines of a stopped sweep: what is done, and how to resume.
void report_stopped(const SweepCommand& a, const Console& c, const SweepResult& result, int earlier,
                    int total, const std::string& partial_path) {
  const int sig = a.stop_signal ? a.stop_signal() : 0;
  const int done = earlier + result.computed;
  c.err << "pkmfe: sweep stopped (" << stop_reason(sig, a.max_poses) << "): " << done << " of "
        << total << " poses done (" << result.computed << " in this run), " << result.pending
        << " left, kept in " << partial_path << "\n"
        << "pkmfe: resume with: " << resume_command(a) << "\n";
}

/// The summary of a complete sweep on console.out.
void print_sweep_summary(const SweepCommand& a, const Console& c, const SweepResult& result,
                         int earlier, std::size_t files) {
  if (c.quiet) return;
  c.out << result.summary() << "\n";
  if (result.failed > 0)
    c.out << "failed: " << result.failed << " reachable poses (see the reason column)\n";
  if (earlier > 0)
    c.out << "resumed: " << earlier << " poses from the partial file, " << result.computed - earlier
          << " computed now\n";
  c.out << "Omega_1 (mean f1 over reachable cells, Ch.5 eq 51): " << global_index_f1(result)
        << " Hz\n";
  c.out << "results in " << a.out << "/ (" << files << " files)\n";
}

/// A sweep without one valid pose is no answer: every reachable pose failed (NumericalError,
/// with the first failure's message) or no pose was reachable (InputError: the grid lies
/// outside the workspace). The files are written first, for the per-pose reasons.
void check_some_pose_succeeded(const SweepCommand& a, const SweepResult& result) {
  for (const SweepPoint& p : result.points)
    if (p.valid()) return;
  if (result.reachable == 0)
    throw InputError(a.model + ": sweep: no pose of the grid is reachable (" +
                     std::to_string(result.computed) + " poses; see " + a.out + ")");
  std::string first;
  for (const SweepPoint& p : result.points)
    if (!p.skipped && p.reachable && !p.ok()) {
      first = p.message;
      break;
    }
  throw NumericalError(a.model + ": sweep: all " + std::to_string(result.failed) +
                       " reachable poses failed (first: " + first + "; see " + a.out + ")");
}

}  // namespace

CommandOutcome sweep_command(const SweepCommand& a, const Console& c) {
  const ModelFile file = read_family_file(a, c);
  const FamilySpec& spec = *file.family;
  SweepOptions so = sweep_options(a, file);
  so.validate();
  check_sweep_modes(a, file, so);
  const int total = spec.sweep.size();
  const std::string stem = sweep_stem(file.model.name);

  // The partial file: what this run computes, and the rows of an earlier run to resume.
  const OutputLock lock(a.out);  // one run at a time in a.out
  const std::string partial_path = a.out + "/" + stem + ".partial.csv";
  const SweepPartialHeader header = partial_header(a, file, so.modes);
  const std::vector<SweepPoint> earlier = earlier_points(a, c, partial_path, spec.sweep, header);
  const int n_earlier = static_cast<int>(earlier.size());
  for (const SweepPoint& p : earlier) so.skip.insert(p.index);
  SweepPartialWriter writer(partial_path, header, earlier);
  so.on_point = [&writer](const SweepPoint& p) { writer.append(p); };
  if (a.stop_signal) so.cancel = [&a] { return a.stop_signal() != 0; };

  SweepProgressBar bar(c.err);
  if (!c.quiet) so.progress = [&bar](int done, int n, double rate) { bar.update(done, n, rate); };
  c.note("sweeping " + std::to_string(total - n_earlier) + " of " + std::to_string(total) +
         " poses of " + spec.family->name());
  SweepResult result;
  const auto compute = [&] { result = run_sweep(*spec.family, spec.sweep, so); };
  if (a.guard)
    a.guard(compute);
  else
    compute();
  writer.close();
  bar.finish();
  c.note("systems built: " + std::to_string(result.systems_built) +
         ", tape rebuilds: " + std::to_string(result.rebuilds));

  if (result.stopped) {
    report_stopped(a, c, result, n_earlier, total, partial_path);
    return CommandOutcome::stopped;
  }
  merge_sweep_points(result, earlier, so.singular_ratio);
  const std::vector<std::string> written =
      write_sweep(a.out, stem, *spec.family, result, sweep_images(a.images), file.parameters);
  std::error_code ec;
  std::filesystem::remove(partial_path, ec);  // every result is in the final files now
  for (const auto& p : written) c.note("wrote " + p);
  print_sweep_summary(a, c, result, n_earlier, written.size());
  check_some_pose_succeeded(a, result);
  return CommandOutcome::done;
}

}  // namespace pkmfe
