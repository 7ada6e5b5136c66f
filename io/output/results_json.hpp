#pragma once
/// \file results_json.hpp
/// results.json (docs/model-format.md "Results"): model summary and mobility, static
/// displacements, reactions and joint coordinates per load case, frequencies and optional mode
/// shapes, the Cartesian stiffness, and meta (version, formulation, input hash, timings).
#include <pkmfe/io/pipelines/report.hpp>
#include <string>

namespace pkmfe {

/// The JSON text of a report (2-space indent). `include_modes` adds "modal.modes" (the mode
/// shapes, when the report holds them).
std::string results_json(const SolveReport& report, bool include_modes = false);

/// Writes DIR/results.json atomically; returns its path.
std::string write_results_json(const SolveReport& report, const std::string& dir,
                               bool include_modes = false);

}  // namespace pkmfe
