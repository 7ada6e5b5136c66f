#include <algorithm>
#include <cstddef>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <pkmfe/io/pipelines/report.hpp>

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

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace pkmfe
