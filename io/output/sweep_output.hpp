#pragma once
/// \file sweep_output.hpp
/// Writers for workspace maps (studies/sweep.hpp): CSV (one row per computed pose), JSON (grid,
/// family, parameters, points, global indices) and SVG and PNG heat maps of f1 per z-slice
/// (like Fig. 13 of Ch.5), all written atomically (write_file_atomic); and a CSV index reader.
/// (Resuming an interrupted sweep uses the partial file of io/pipelines/sweep_partial.hpp.)
#include <functional>
#include <optional>
#include <pkmfe/io/output/png.hpp>
#include <pkmfe/models/family.hpp>
#include <pkmfe/studies/sweep.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

/// CSV text: header "index,x,y,z,rot_z,reachable,singular,f1,...,fK,kmin,manipulability,
/// condition_number,inverse_condition,dexterity,displacement_sensitivity,rotation_sensitivity,
/// direct_distance,inverse_distance,direct_singular,inverse_singular,reason" (K =
/// result.modes; x, y, z in m, rot_z in rad, f in Hz, kmin in N/m; the kinematic indices of
/// docs/indices.md), then one row per computed (not skipped) pose in grid order.
/// reachable/singular and the two kinematic singularity flags are 0/1; missing (or unbounded)
/// values are empty; the reason (unreachability reason, or the failure/singularity message) is
/// double-quoted.
std::string sweep_csv(const SweepResult& result);
/// Writes sweep_csv() to path atomically. Throws InputError on failure.
void write_sweep_csv(const std::string& path, const SweepResult& result);

/// Indices of the rows of a sweep CSV (the poses already computed), for SweepOptions::skip.
/// Throws InputError("PATH:LINE: ...") for a missing file, a bad header or a bad index.
std::set<int> read_sweep_csv_indices(const std::string& path);

/// JSON text: {"family": name, "parameters": {name: value}, "grid": {...}, "modes",
/// "omega_1" (Hz), "omega_k" (N/m), "summary", "points": [{index, position, rotation_z,
/// skipped, reachable, reason, ok, message, singular, frequencies_hz, kmin, kinematics}]},
/// "kinematics": the sweep's kinematic summary (homogenising_length, gdi,
/// dexterity_uniformity, per index {mean, worst}, singular counts; studies/
/// sweep_kinematics.hpp), "meta": {"parameters": {name: value}} (`parameters`: the model
/// file's resolved parameters, SI units, as in results.json's meta.parameters). Non-finite
/// numbers are written as null.
std::string sweep_json(const Family& family, const SweepResult& result,
                       const std::vector<std::pair<std::string, double>>& parameters = {});
/// Writes sweep_json() to path atomically. Throws InputError on failure.
void write_sweep_json(const std::string& path, const Family& family, const SweepResult& result,
                      const std::vector<std::pair<std::string, double>>& parameters = {});

/// The colour map of the heat maps (SVG and PNG): t in [0, 1] (clamped, NaN as 0) on a blue -
/// cyan - green - yellow - red ramp (low f1 blue), linear between 5 stops.
Rgb sweep_colour(double t);
/// Cells of unreachable poses (grey) and of skipped or failed ones (white).
inline constexpr Rgb sweep_unreachable_colour{189, 189, 189};
inline constexpr Rgb sweep_missing_colour{255, 255, 255};

/// What a heat map shows: f1 (sweep_f1_field(), the maps STEM_z<iz>.*) or the local
/// dexterity 1/kappa (sweep_dexterity_field(), STEM_dexterity_z<iz>.*, docs/indices.md).
struct SweepMapField {
  std::string key;          ///< "" for f1, else the file name part ("dexterity")
  std::string name;         ///< in tooltips: "f1", "1/kappa"
  std::string unit;         ///< "Hz", "" (dimensionless)
  std::string svg_title;    ///< "f1 (Hz)"
  std::string png_title;    ///< "f1 [Hz]"
  std::string global_name;  ///< "Omega_1", "GDI"
  double global_value = 0.0;
  /// The cell's value (a cell is shown when the point is valid and this is finite).
  std::function<double(const SweepPoint&)> value;
  /// Outlined and hatched: the elastic `singular` for f1, a kinematic singularity for 1/kappa.
  std::function<bool(const SweepPoint&)> flagged;
};
/// f1 in Hz, Omega_1, the elastic singular flag.
SweepMapField sweep_f1_field(const SweepResult& result);
/// 1/kappa (SweepPoint::kinematics.inverse_condition), the GDI, the kinematic singular flags.
SweepMapField sweep_dexterity_field(const SweepResult& result);

/// SVG heat map of f1 over the x-y cells of z-slice iz and rotation ir: a coloured rectangle
/// per reachable cell (linear scale between the slice's min and max f1), grey for unreachable,
/// white for skipped or failed cells, a black outline and hatching for singular cells, a colour
/// bar of 16 rectangles with min/max labels, axis labels in metres and a title with z and
/// Omega_1 of the whole sweep. Exactly nx*ny + 16 <rect> elements.
std::string sweep_svg(const SweepResult& result, int iz, int ir = 0);
/// The same map of another field (title "<svg_title> at z = ..., <global_name> = ...").
std::string sweep_svg(const SweepResult& result, const SweepMapField& field, int iz, int ir = 0);
/// Number of <rect> elements in the colour bar of sweep_svg().
constexpr int sweep_svg_colour_bar_cells = 16;

/// Writes one SVG per z value (and per rotation when there are several) into dir, named
/// STEM_z<iz>.svg (STEM_z<iz>_r<ir>.svg); returns the paths. Creates dir if missing.
std::vector<std::string> write_sweep_svgs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result);
/// The maps of a field: STEM_z<iz>.svg for f1, STEM_<key>_z<iz>.svg for the others.
std::vector<std::string> write_sweep_svgs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result, const SweepMapField& field);

/// Pixel layout of sweep_png() for a grid: square cells of `cell` pixels, y upwards.
struct SweepPngLayout {
  int cell = 0;                ///< cell size, px
  int left = 0, top = 0;       ///< top-left corner of the cell area
  int plot_w = 0, plot_h = 0;  ///< nx cell, ny cell
  int bar_x = 0, bar_w = 0;    ///< colour bar: from top to top + plot_h, max at the top
  int width = 0, height = 0;   ///< image size
  int ny = 0;
  /// Top-left pixel of cell (ix, iy).
  int cell_x(int ix) const { return left + ix * cell; }
  int cell_y(int iy) const { return top + (ny - 1 - iy) * cell; }
};
/// Text scale of sweep_png() (font pixels per glyph pixel).
inline constexpr int sweep_png_text_scale = 2;
/// The layout sweep_png() uses for slice (iz, ir) of a result (depends on its labels).
SweepPngLayout sweep_png_layout(const SweepResult& result, int iz, int ir = 0);
SweepPngLayout sweep_png_layout(const SweepResult& result, const SweepMapField& field, int iz,
                                int ir = 0);

/// PNG heat map of f1 over the x-y cells of z-slice iz and rotation ir, the raster twin of
/// sweep_svg(): each cell filled with sweep_colour((f1 - min) / (max - min)) over the slice
/// (t = 0.5 when all equal), sweep_unreachable_colour for unreachable cells,
/// sweep_missing_colour for skipped or failed ones; singular cells with a 2-pixel black
/// outline and black diagonal hatching; a frame, tick values of x and y (m) and the labels
/// "x [m]", "y [m]"; a continuous colour bar with the min and max labels in Hz; the title
/// "f1 [Hz], z = Z m" (", rot_z = R rad" with several rotations) and a line with Omega_1.
Canvas sweep_png(const SweepResult& result, int iz, int ir = 0);
/// The same map of another field (its titles, its unit on the colour bar).
Canvas sweep_png(const SweepResult& result, const SweepMapField& field, int iz, int ir = 0);

/// Writes one PNG per z value (and rotation), named like the SVGs (STEM_z<iz>[_r<ir>].png);
/// returns the paths. Creates dir if missing.
std::vector<std::string> write_sweep_pngs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result);
std::vector<std::string> write_sweep_pngs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result, const SweepMapField& field);

/// Which heat maps write_sweep() writes.
enum class SweepImages { svg, png, both };

/// The spelling of `pkmfe sweep --images`: "svg", "png", "both".
const char* to_string(SweepImages images);
/// The SweepImages spelled `name` (to_string's inverse); empty for an unknown name.
std::optional<SweepImages> parse_sweep_images(const std::string& name);

/// Writes DIR/STEM.csv, DIR/STEM.json and the SVG and/or PNG maps, STEM = file_safe_name(name)
/// (never a path: every file is inside dir): of f1, then of 1/kappa when the sweep has
/// kinematic indices (result.kinematic_reference ok); the heat maps of an earlier run
/// (STEM_z*, STEM_dexterity_z* .svg, .png) are removed first. Returns all paths written (csv,
/// json, then the SVGs, then the PNGs, f1's before 1/kappa's).
/// `parameters` go to the JSON's meta.parameters.
std::vector<std::string> write_sweep(
    const std::string& dir, const std::string& name, const Family& family,
    const SweepResult& result, SweepImages images = SweepImages::both,
    const std::vector<std::pair<std::string, double>>& parameters = {});

}  // namespace pkmfe
