#pragma once
/// \file checkpoint.hpp
/// The checkpoint of a stopped `pkmfe optimize` run, DIR/optimize.checkpoint.json: every
/// evaluation so far (design, status, quantities, violations) and the identity of the run (the
/// input's SHA-256, the --set overrides, the optimize block as read). `--resume` replays the
/// seeded algorithm over it (OptimizeOptions::replay) and continues.
#include <pkmfe/optimize/evaluate.hpp>
#include <string>
#include <vector>

namespace pkmfe {

struct ModelFile;

/// DIR/optimize.checkpoint.json.
std::string checkpoint_path(const std::string& dir);

/// Writes the checkpoint atomically.
void write_checkpoint(const std::string& path, const ModelFile& file, const OptimizeSpec& spec,
                      const std::vector<DesignEvaluation>& history);

/// Reads a checkpoint written for this file and block. Throws InputError "PATH: ..." for an
/// unreadable file or one made for another input, --set overrides or optimize block (naming
/// what differs).
std::vector<DesignEvaluation> read_checkpoint(const std::string& path, const ModelFile& file,
                                              const OptimizeSpec& spec);

}  // namespace pkmfe
