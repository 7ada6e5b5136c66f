#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/output_lock.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <pkmfe/io/pipelines/detail/sweep_share.hpp>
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
  so.reuse_stiffness_factor = file.analysis.modal.reuse_stiffness_factor;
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
  if (sig == SIGUSR1) return "stopped by SIGUSR1";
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

/// What rank 0 (or the one process) sets up before the computation: the sweep options, the
/// output directory locked, the partial file's rows of an earlier run and its writer.
struct SweepSetup {
  SweepOptions so;
  std::string stem;
  std::string partial_path;
  std::unique_ptr<OutputLock> lock;  ///< one run at a time in a.out
  SweepPartialHeader header;
  std::vector<SweepPoint> earlier;
  std::unique_ptr<SweepPartialWriter> writer;
};

/// Every check of the command and file before any work; the partial file opened (its earlier
/// rows read back with --resume).
SweepSetup set_up_sweep(const SweepCommand& a, const Console& c, const ModelFile& file) {
  SweepSetup s;
  s.so = sweep_options(a, file);
  s.so.validate();
  check_sweep_modes(a, file, s.so);
  s.stem = sweep_stem(file.model.name);
  s.lock = std::make_unique<OutputLock>(a.out);
  s.partial_path = a.out + "/" + s.stem + ".partial.csv";
  s.header = partial_header(a, file, s.so.modes);
  s.earlier = earlier_points(a, c, s.partial_path, file.family->sweep, s.header);
  for (const SweepPoint& p : s.earlier) s.so.skip.insert(p.index);
  s.writer = std::make_unique<SweepPartialWriter>(s.partial_path, s.header, s.earlier);
  return s;
}

/// What a sweep computes, as one line: the processes of a job must agree on it.
std::string sweep_check(const SweepPartialHeader& h) {
  return h.input_sha256 + "\n" + h.parameters + "\n" + h.grid + "\n" + std::to_string(h.modes) +
         "\n" + h.formulation + "\n" + h.mass + "\n" + h.beam;
}

/// The share of a rank that failed with the exception in flight.
detail::SweepShare failed_share() {
  detail::SweepShare share;
  try {
    throw;
  } catch (const InputError& e) {
    share.exit_code = 2;
    share.error = e.what();
  } catch (const std::exception& e) {
    share.exit_code = 1;
    share.error = e.what();
  } catch (...) {
    share.exit_code = 1;
    share.error = "unknown error";
  }
  return share;
}

/// Runs `compute` in the command's guard (signal handlers), or directly without one.
void guarded(const SweepCommand& a, const std::function<void()>& compute) {
  if (a.guard)
    a.guard(compute);
  else
    compute();
}

/// A rank > 0 of a job: computes its share of the poses not in `earlier` into `share` (the
/// points as computed; an error in it, with the points computed before).
void compute_share(const SweepCommand& a, const ModelFile& file, const std::vector<int>& earlier,
                   SweepOptions so, detail::SweepShare& share) {
  try {
    const SweepGrid& grid = file.family->sweep;
    so.skip = detail::poses_not_of_rank(grid.size(), {earlier.begin(), earlier.end()}, a.max_poses,
                                        a.processes.rank, a.processes.count);
    so.max_poses = 0;  // the share is the limit
    so.on_point = [&share](const SweepPoint& p) { share.points.push_back(p); };
    if (a.stop_signal) so.cancel = [&a] { return a.stop_signal() != 0; };
    const SweepResult r = run_sweep(*file.family->family, grid, so);
    share.threads = r.threads;
    share.systems_built = r.systems_built;
    share.rebuilds = r.rebuilds;
  } catch (...) {
    std::vector<SweepPoint> done = std::move(share.points);  // kept: rank 0 writes them
    share = failed_share();
    share.points = std::move(done);
  }
}

/// A rank > 0 of a job: reads the file, takes rank 0's start, computes its share of the poses
/// and sends it to rank 0 (its errors included). Writes and prints nothing.
void sweep_as_rank(const SweepCommand& a) {
  std::ostream null(nullptr);
  const Console quiet{null, null, true, false};
  const SweepProcesses& pr = a.processes;
  detail::SweepShare share;
  std::optional<ModelFile> file;
  SweepOptions so;
  std::string check;
  try {
    file = read_family_file(a, quiet);
    so = sweep_options(a, *file);
    so.validate();
    check_sweep_modes(a, *file, so);
    check = sweep_check(partial_header(a, *file, so.modes));
  } catch (...) {
    share = failed_share();
  }
  const detail::SweepStart start = detail::unpack_start(pr.broadcast({}));
  if (!start.ok) return;  // rank 0 reports its error
  if (share.exit_code == 0 && check != start.check) {
    share.exit_code = 2;
    share.error = a.model +
                  ": the file or the options differ from those of process 0 (the "
                  "same file on every host?)";
  }
  guarded(a, [&] {
    if (share.exit_code == 0) compute_share(a, *file, start.earlier, so, share);
    pr.gather(detail::pack_share(share));
  });
}

/// Rank 0 of a job: the other ranks' shares (shares[0] is its own, without points) put into
/// its result, which then holds this run's points as skipped placeholders and the totals of
/// the job; returns the points computed by the job (as computed, rank 0's `own` first).
/// Their rows are appended to the partial file. Throws the first error of a rank (InputError
/// for bad input), "process R: ...", after the rows of the others are written.
std::vector<SweepPoint> combine_shares(const std::vector<std::vector<std::uint8_t>>& shares,
                                       std::vector<SweepPoint> own, SweepPartialWriter& writer,
                                       SweepResult& result) {
  std::vector<SweepPoint> points = std::move(own);
  int failed_rank = 0;
  detail::SweepShare failure;
  for (std::size_t r = 1; r < shares.size(); ++r) {
    detail::SweepShare s = detail::unpack_share(shares[r], result.grid);
    if (s.exit_code != 0 && failed_rank == 0) {
      failed_rank = static_cast<int>(r);
      failure = s;
    }
    for (const SweepPoint& p : s.points) writer.append(p);
    points.insert(points.end(), s.points.begin(), s.points.end());
    result.threads += s.threads;
    result.systems_built += s.systems_built;
    result.rebuilds += s.rebuilds;
  }
  if (failed_rank != 0) {
    const std::string what = "process " + std::to_string(failed_rank) + ": " + failure.error;
    if (failure.exit_code == 2) throw InputError(what);
    throw NumericalError(what);
  }
  for (SweepPoint& p : result.points) p.skipped = true;  // merged back from `points`
  return points;
}

/// The totals of a job's result before its points are merged: `computed` poses this run of
/// `total`, `earlier` from the partial file, in `seconds` of wall time.
void set_job_totals(SweepResult& result, int computed, int earlier, int total, double seconds) {
  result.computed = computed;
  result.pending = total - earlier - computed;
  result.stopped = result.pending > 0;
  result.seconds = seconds;
  result.poses_per_s = seconds > 0.0 ? computed / seconds : 0.0;
}

/// Rank 0 (or the one process): reads the file into `file` and sets the sweep up; in a job,
/// tells the other ranks (even when this failed: they then stop) what the sweep computes and
/// which poses are done. Throws what the set-up threw.
SweepSetup start_sweep(const SweepCommand& a, const Console& c, std::optional<ModelFile>& file) {
  const SweepProcesses& pr = a.processes;
  if (pr.count <= 1) {
    file = read_family_file(a, c);
    return set_up_sweep(a, c, *file);
  }
  SweepSetup s;
  std::exception_ptr error;
  try {
    file = read_family_file(a, c);
    s = set_up_sweep(a, c, *file);
  } catch (...) {
    error = std::current_exception();
  }
  detail::SweepStart start;
  start.ok = !error;
  if (start.ok) start.check = sweep_check(s.header);
  for (const SweepPoint& p : s.earlier) start.earlier.push_back(p.index);
  std::sort(start.earlier.begin(), start.earlier.end());
  pr.broadcast(detail::pack_start(start));
  if (error) std::rethrow_exception(error);
  return s;
}

/// A complete sweep: every point (`computed` as computed, with the earlier ones) merged into
/// `result`, the final files written, the partial file removed, the summary printed.
void finish_complete_sweep(const SweepCommand& a, const Console& c, const ModelFile& file,
                           const SweepSetup& s, SweepResult& result,
                           std::vector<SweepPoint> computed) {
  computed.insert(computed.end(), s.earlier.begin(), s.earlier.end());
  merge_sweep_points(result, computed, s.so.singular_ratio);
  const std::vector<std::string> written = write_sweep(a.out, s.stem, *file.family->family, result,
                                                       sweep_images(a.images), file.parameters);
  std::error_code ec;
  std::filesystem::remove(s.partial_path, ec);  // every result is in the final files now
  for (const auto& p : written) c.note("wrote " + p);
  const int n_earlier = static_cast<int>(s.earlier.size());
  print_sweep_summary(a, c, result, n_earlier, written.size());
  if (a.processes.count > 1) c.print("processes: " + std::to_string(a.processes.count) + "\n");
  check_some_pose_succeeded(a, result);
}

}  // namespace

CommandOutcome sweep_command(const SweepCommand& a, const Console& c) {
  const SweepProcesses& pr = a.processes;
  if (pr.count > 1 && pr.rank > 0) {
    sweep_as_rank(a);
    return CommandOutcome::done;
  }
  const bool job = pr.count > 1;
  std::optional<ModelFile> file_read;
  SweepSetup s = start_sweep(a, c, file_read);
  const FamilySpec& spec = *file_read->family;
  SweepOptions& so = s.so;
  const int total = spec.sweep.size();
  const int n_earlier = static_cast<int>(s.earlier.size());
  std::vector<SweepPoint> own;  // as computed, in a job
  if (job) {
    so.skip = detail::poses_not_of_rank(total, so.skip, a.max_poses, 0, pr.count);
    so.max_poses = 0;  // the share is the limit
  }
  so.on_point = [&](const SweepPoint& p) {
    s.writer->append(p);
    if (job) own.push_back(p);
  };
  if (a.stop_signal) so.cancel = [&a] { return a.stop_signal() != 0; };

  SweepProgressBar bar(c.err);
  if (!c.quiet) so.progress = [&bar](int done, int n, double rate) { bar.update(done, n, rate); };
  c.note("sweeping " + std::to_string(total - n_earlier) + " of " + std::to_string(total) +
         " poses of " + spec.family->name() +
         (job ? " on " + std::to_string(pr.count) + " processes" : std::string()));
  SweepResult result;
  std::vector<std::vector<std::uint8_t>> shares;
  std::exception_ptr error;
  const auto t0 = Clock::now();
  guarded(a, [&] {
    try {
      result = run_sweep(*spec.family, spec.sweep, so);
    } catch (...) {
      if (!job) throw;
      error = std::current_exception();  // thrown once the other ranks have sent theirs
    }
    if (job) shares = pr.gather(detail::pack_share({}));
  });
  if (error) std::rethrow_exception(error);
  std::vector<SweepPoint> computed;
  if (job) {
    computed = combine_shares(shares, std::move(own), *s.writer, result);
    set_job_totals(result, static_cast<int>(computed.size()), n_earlier, total,
                   std::chrono::duration<double>(Clock::now() - t0).count());
  }
  s.writer->close();
  bar.finish();
  c.note("systems built: " + std::to_string(result.systems_built) +
         ", tape rebuilds: " + std::to_string(result.rebuilds));
  if (result.stopped) {
    report_stopped(a, c, result, n_earlier, total, s.partial_path);
    return CommandOutcome::stopped;
  }
  finish_complete_sweep(a, c, *file_read, s, result, std::move(computed));
  return CommandOutcome::done;
}

}  // namespace pkmfe
