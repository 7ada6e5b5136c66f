#pragma once
/// \file info.hpp
/// The pipeline behind `pkmfe info MODEL`: the counts, mobility, joints and free coordinates of
/// a model file (inspect_model(), format_info() in solve.hpp), without any solve.
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/pipelines/command.hpp>
#include <string>

namespace pkmfe {

/// `pkmfe info`: reads the model file, builds its System and prints format_info() on
/// console.out (unless quiet). Throws InputError for an unreadable or invalid model.
CommandOutcome info_command(const std::string& model, const Console& console);
/// The same with --set overrides of the file's parameters.
CommandOutcome info_command(const std::string& model, const ReadOptions& read,
                            const Console& console);

}  // namespace pkmfe
