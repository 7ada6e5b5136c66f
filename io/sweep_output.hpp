#pragma once
/// \file sweep_output.hpp
/// Writers for workspace maps (solver/sweep.hpp): CSV (one row per computed pose), JSON (grid,
/// family, parameters, points, global indices) and SVG heat maps of f1 per z-slice (like Fig. 13
/// of Ch.5), all written atomically (write_file_atomic); and the CSV reader used to resume.
#include <set>
#include <string>
#include <vector>

#include "models/family.hpp"
#include "solver/sweep.hpp"

namespace pkmfe {

/// CSV text: header "index,x,y,z,rot_z,reachable,singular,f1,...,fK,kmin,reason" (K =
/// result.modes; x, y, z in m, rot_z in rad, f in Hz, kmin in N/m), then one row per computed
/// (not skipped) pose in grid order. reachable/singular are 0/1; missing values are empty; the
/// reason (unreachability reason, or the failure/singularity message) is double-quoted.
std::string sweep_csv(const SweepResult& result);
/// Writes sweep_csv() to path atomically. Throws InputError on failure.
void write_sweep_csv(const std::string& path, const SweepResult& result);

/// Indices of the rows of a sweep CSV (the poses already computed), for SweepOptions::skip.
/// Throws InputError("PATH:LINE: ...") for a missing file, a bad header or a bad index.
std::set<int> read_sweep_csv_indices(const std::string& path);

/// JSON text: {"family": name, "parameters": {name: value}, "grid": {...}, "modes",
/// "omega_1" (Hz), "omega_k" (N/m), "summary", "points": [{index, position, rotation_z,
/// skipped, reachable, reason, ok, message, singular, frequencies_hz, kmin}]}. Non-finite numbers
/// are written as null.
std::string sweep_json(const Family& family, const SweepResult& result);
/// Writes sweep_json() to path atomically. Throws InputError on failure.
void write_sweep_json(const std::string& path, const Family& family, const SweepResult& result);

/// SVG heat map of f1 over the x-y cells of z-slice iz and rotation ir: a coloured rectangle
/// per reachable cell (linear scale between the slice's min and max f1), grey for unreachable,
/// white for skipped or failed cells, a black outline and hatching for singular cells, a colour
/// bar of 16 rectangles with min/max labels, axis labels in metres and a title with z and
/// Omega_1 of the whole sweep. Exactly nx*ny + 16 <rect> elements.
std::string sweep_svg(const SweepResult& result, int iz, int ir = 0);
/// Number of <rect> elements in the colour bar of sweep_svg().
constexpr int sweep_svg_colour_bar_cells = 16;

/// Writes one SVG per z value (and per rotation when there are several) into dir, named
/// STEM_z<iz>.svg (STEM_z<iz>_r<ir>.svg); returns the paths. Creates dir if missing.
std::vector<std::string> write_sweep_svgs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result);

/// Writes DIR/STEM.csv, DIR/STEM.json and the SVGs; returns all paths written.
std::vector<std::string> write_sweep(const std::string& dir, const std::string& stem,
                                     const Family& family, const SweepResult& result);

}  // namespace pkmfe
