#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/info.hpp>
#include <pkmfe/io/pipelines/solve.hpp>
#include <pkmfe/kinematics/mechanism_family.hpp>

namespace pkmfe {

CommandOutcome info_command(const std::string& model, const Console& console) {
  return info_command(model, ReadOptions{}, console);
}

CommandOutcome info_command(const std::string& model, const ReadOptions& read,
                            const Console& console) {
  const ModelFile file = read_model_file(model, read);
  console.warn(file.warnings);
  const ModelSummary summary = inspect_model(file);
  console.print(format_info(summary, file.analysis));
  console.print(format_mobility_count(summary.mobility_count));
  if (file.family)
    if (const auto* m = dynamic_cast<const MechanismFamily*>(file.family->family.get()))
      console.print(mechanism_summary(*m));
  return CommandOutcome::done;
}

}  // namespace pkmfe
