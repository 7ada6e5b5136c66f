#pragma once
/// \file vtk.hpp
/// VTK XML output for ParaView: one ASCII UnstructuredGrid (.vtu) per mode shape or static load
/// case, and .pvd collections listing them.
///
/// Points: every node (Model::nodes() order), then every rigid body's reference point (its
/// centre of mass). Cells: a VTK_LINE (3) per beam element; a VTK_VERTEX (1) per body
/// reference; a VTK_LINE from each body reference to each of its attached nodes. PointData:
/// "displacement" and "rotation" (3 components each: [ux uy uz], [rx ry rz]). CellData "part":
/// 0 beam element, 1 body reference, 2 body-to-node link. Mode shapes are mass-normalised.
#include <pkmfe/io/pipelines/report.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// The .vtu text of the model with nodal values `nodes` (per node) and `bodies` (per body).
std::string vtu_string(const Model& model, const std::vector<Vec6>& nodes,
                       const std::vector<Vec6>& bodies);

/// A .pvd collection: one DataSet per (timestep, file).
std::string pvd_string(const std::vector<std::pair<double, std::string>>& datasets);

/// Writes mode_001.vtu ... and modes.pvd (timestep = the mode's frequency in Hz) when the report
/// has mode shapes, and static_<case>.vtu with static.pvd (timestep = the case's index) for the
/// static cases, into `dir`; returns the paths written.
std::vector<std::string> write_vtk(const Model& model, const SolveReport& report,
                                   const std::string& dir);

}  // namespace pkmfe
