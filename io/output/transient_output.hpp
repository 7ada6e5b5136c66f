#pragma once
/// \file transient_output.hpp
/// Files of a transient analysis (`pkmfe simulate`, docs/model-format.md "Transient results"),
/// all written atomically (write_file_atomic):
///   transient.csv        t, <name>_ux ... <name>_rz per output, kinetic, strain (s, m, rad, J)
///   transient_<name>.svg ux, uy, uz of one output against time (axes, ticks, labels, legend)
///   transient_<name>.png the same plot as a PNG (io/output/png.hpp)
///   transient_NNNNN.vtu  deformed shape at each snapshot time, and transient.pvd (the time in s
///                        as the time step), for ParaView
/// and along a family file's trajectory:
///   trajectory.csv       t, x, y, z (the rigid path), ux ... rz (the platform's deviation),
///                        kinetic, strain
///   trajectory.svg/.png  ux, uy, uz of the deviation against time, the stop marked
#include <pkmfe/io/output/output.hpp>  // file_safe_name
#include <pkmfe/io/pipelines/report.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// CSV text (header row, then one row per output time; numbers with 17 significant digits).
std::string transient_csv(const TransientReport& report);

/// SVG plot of ux, uy, uz of output `index` against time: a polyline per component (long
/// histories decimated to their min/max envelope per pixel column), axes with 1-2-5 ticks and
/// numeric labels, "t (s)" and "displacement (m)" axis labels, a title and a legend.
std::string transient_svg(const TransientReport& report, std::size_t index,
                          const std::string& title);

/// The same plot as a PNG (io/output/png.hpp raster: 1-pixel lines, the embedded bitmap font).
std::string transient_png(const TransientReport& report, std::size_t index,
                          const std::string& title);

/// CSV text of a trajectory response: t, x, y, z, ux, uy, uz, rx, ry, rz, kinetic, strain.
std::string trajectory_csv(const TrajectoryReport& report);

/// SVG plot of the deviation ux, uy, uz against time with a dashed line at the stop (the same
/// plot as transient_svg()).
std::string trajectory_svg(const TrajectoryReport& report, const std::string& title);

/// The same plot as a PNG.
std::string trajectory_png(const TrajectoryReport& report, const std::string& title);

/// Writes transient.csv (if `csv`), one SVG (and PNG) per output (if `plots`), and with `vtk` the
/// snapshots and transient.pvd into `dir`; for a trajectory response trajectory.csv and the
/// trajectory plots instead. Returns the paths written.
std::vector<std::string> write_transient(const Model& model, const SolveReport& report,
                                         const std::string& dir, bool csv, bool plots, bool vtk);

}  // namespace pkmfe
