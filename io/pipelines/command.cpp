#include <algorithm>
#include <cstddef>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <pkmfe/io/pipelines/report.hpp>
#include <pkmfe/io/pipelines/solve.hpp>

namespace pkmfe {

void Console::note(const std::string& what) const {
  if (verbose) err << "pkmfe: " << what << "\n";
}

void Console::warn(const std::vector<std::string>& warnings) const {
  if (quiet) return;
  for (const auto& w : warnings) err << "pkmfe: warning: " << w << "\n";
}

void Console::print(const std::string& text) const {
  if (!quiet) out << text;
}

void print_solver_notes(const Console& console, const ModelFile& file, const SolveReport& report) {
  const auto skip =
      static_cast<std::ptrdiff_t>(std::min(file.warnings.size(), report.warnings.size()));
  console.warn(std::vector<std::string>(report.warnings.begin() + skip, report.warnings.end()));
  for (const auto& [name, sec] : report.timings_s)
    console.note("  " + name + ": " + std::to_string(sec) + " s");
}

CommandStart start_command(const std::string& model, const ReadOptions& read,
                           const std::string& out, const Console& console) {
  const auto t0 = std::chrono::steady_clock::now();
  console.note("reading " + model);
  CommandStart start{read_model_file(model, read), 0.0, nullptr};
  start.read_s = seconds_since(t0);
  console.warn(start.file.warnings);
  if (!out.empty()) start.lock = std::make_unique<OutputLock>(out);
  return start;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

CommandOutcome finish_command(const Console& console, const ModelFile& file, SolveReport& report,
                              double read_s,
                              const std::function<std::vector<std::string>()>& write_files) {
  report.timings_s.insert(report.timings_s.begin(), {"read", read_s});
  print_solver_notes(console, file, report);
  if (write_files) {
    const auto t1 = std::chrono::steady_clock::now();
    for (const auto& p : write_files()) console.note("wrote " + p);
    console.note("writing: " + std::to_string(seconds_since(t1)) + " s");
  }
  console.print(format_summary(report));
  return CommandOutcome::done;
}

void ProgressLine::draw(double part, double whole, bool done,
                        const std::function<std::string()>& tail) {
  if (!done && seconds_since(last_) < 0.1) return;
  last_ = std::chrono::steady_clock::now();
  const int width = 40;
  const int filled =
      whole > 0.0 ? std::min(width, std::max(0, static_cast<int>(width * part / whole))) : width;
  err_ << "\rpkmfe " << what_ << " [" << std::string(filled, '#')
       << std::string(width - filled, '.') << tail() << (done ? "\n" : "") << std::flush;
  open_ = !done;
}

void ProgressLine::finish() {
  if (open_) err_ << "\n";
  open_ = false;
}

}  // namespace pkmfe
