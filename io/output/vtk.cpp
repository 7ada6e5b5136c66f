#include <cmath>
#include <cstdio>
#include <filesystem>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/vtk.hpp>
#include <set>

namespace pkmfe {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) v = 0.0;  // VTK's ASCII reader does not take nan/inf
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// The VTK cells of a model: beams as lines, body references as vertices, and a line from
/// each body reference to each of its nodes; per cell a part (0 beam, 1 body, 2 body link).
struct VtkCells {
  std::vector<int> conn, offsets, types, parts;
};

VtkCells vtk_cells(const Model& model) {
  const std::size_t nn = model.nodes().size(), nb = model.bodies().size();
  VtkCells c;
  for (const auto& e : model.beams()) {
    c.conn.push_back(e.node_a);
    c.conn.push_back(e.node_b);
    c.offsets.push_back(static_cast<int>(c.conn.size()));
    c.types.push_back(3);  // VTK_LINE
    c.parts.push_back(0);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    c.conn.push_back(static_cast<int>(nn + b));
    c.offsets.push_back(static_cast<int>(c.conn.size()));
    c.types.push_back(1);  // VTK_VERTEX
    c.parts.push_back(1);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    for (int n : model.bodies()[b].nodes) {
      c.conn.push_back(static_cast<int>(nn + b));
      c.conn.push_back(n);
      c.offsets.push_back(static_cast<int>(c.conn.size()));
      c.types.push_back(3);
      c.parts.push_back(2);
    }
  }
  return c;
}

/// The displacement and rotation arrays of the points (nodes, then body references).
void vtu_point_data(std::string& s, const Model& model, const std::vector<Vec6>& nodes,
                    const std::vector<Vec6>& bodies) {
  const std::size_t nn = model.nodes().size(), nb = model.bodies().size();
  auto value = [&](std::size_t p, int k) {
    if (p < nn) return p < nodes.size() ? nodes[p](k) : 0.0;
    const std::size_t b = p - nn;
    return b < bodies.size() ? bodies[b](k) : 0.0;
  };
  s += "      <PointData Vectors=\"displacement\">\n";
  for (int block = 0; block < 2; ++block) {
    s += std::string("        <DataArray type=\"Float64\" Name=\"") +
         (block == 0 ? "displacement" : "rotation") +
         "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (std::size_t p = 0; p < nn + nb; ++p)
      s += "          " + num(value(p, 3 * block)) + " " + num(value(p, 3 * block + 1)) + " " +
           num(value(p, 3 * block + 2)) + "\n";
    s += "        </DataArray>\n";
  }
  s += "      </PointData>\n";
}

/// The point coordinates (undeformed): nodes, then body references (centres of mass).
void vtu_points(std::string& s, const Model& model) {
  s += "      <Points>\n";
  s += "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& n : model.nodes())
    s += "          " + num(n.x.x()) + " " + num(n.x.y()) + " " + num(n.x.z()) + "\n";
  for (const auto& b : model.bodies())
    s += "          " + num(b.com.x()) + " " + num(b.com.y()) + " " + num(b.com.z()) + "\n";
  s += "        </DataArray>\n";
  s += "      </Points>\n";
}

/// The part of each cell (CellData).
void vtu_cell_data(std::string& s, const VtkCells& c) {
  s += "      <CellData Scalars=\"part\">\n";
  s += "        <DataArray type=\"Int32\" Name=\"part\" format=\"ascii\">\n";
  for (int p : c.parts) s += "          " + std::to_string(p) + "\n";
  s += "        </DataArray>\n";
  s += "      </CellData>\n";
}

/// The connectivity, offsets and types of the cells.
void vtu_cell_arrays(std::string& s, const VtkCells& c) {
  s += "      <Cells>\n";
  s += "        <DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < c.offsets.size(); ++i) {
    const int begin = i == 0 ? 0 : c.offsets[i - 1];
    s += "         ";
    for (int k = begin; k < c.offsets[i]; ++k) s += " " + std::to_string(c.conn[k]);
    s += "\n";
  }
  s += "        </DataArray>\n";
  s += "        <DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n";
  for (int o : c.offsets) s += "          " + std::to_string(o) + "\n";
  s += "        </DataArray>\n";
  s += "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int t : c.types) s += "          " + std::to_string(t) + "\n";
  s += "        </DataArray>\n";
  s += "      </Cells>\n";
}

}  // namespace

std::string vtu_string(const Model& model, const std::vector<Vec6>& nodes,
                       const std::vector<Vec6>& bodies) {
  const std::size_t nn = model.nodes().size(), nb = model.bodies().size();
  const VtkCells c = vtk_cells(model);
  std::string s;
  s += "<?xml version=\"1.0\"?>\n";
  s += "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  s += "  <UnstructuredGrid>\n";
  s += "    <Piece NumberOfPoints=\"" + std::to_string(nn + nb) + "\" NumberOfCells=\"" +
       std::to_string(c.types.size()) + "\">\n";
  vtu_point_data(s, model, nodes, bodies);
  vtu_cell_data(s, c);
  vtu_points(s, model);
  vtu_cell_arrays(s, c);
  s += "    </Piece>\n";
  s += "  </UnstructuredGrid>\n";
  s += "</VTKFile>\n";
  return s;
}

std::string pvd_string(const std::vector<std::pair<double, std::string>>& datasets) {
  std::string s;
  s += "<?xml version=\"1.0\"?>\n";
  s += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  s += "  <Collection>\n";
  for (const auto& [t, file] : datasets)
    s += "    <DataSet timestep=\"" + num(t) + "\" group=\"\" part=\"0\" file=\"" +
         xml_escape(file) + "\"/>\n";
  s += "  </Collection>\n";
  s += "</VTKFile>\n";
  return s;
}

std::vector<std::string> write_vtk(const Model& model, const SolveReport& report,
                                   const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (fs::path(dir) / name).string();
    write_file_atomic(path, text);
    paths.push_back(path);
  };
  // The series of an earlier run (e.g. more modes) must not stay beside this run's.
  if (report.modal && !report.modal->shapes.empty()) remove_series(dir, "mode_", ".vtu");
  if (!report.statics.empty()) remove_series(dir, "static_", ".vtu");
  if (report.modal && !report.modal->shapes.empty()) {
    std::vector<std::pair<double, std::string>> sets;
    for (std::size_t k = 0; k < report.modal->shapes.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "mode_%03zu.vtu", k + 1);
      const ModeShape& m = report.modal->shapes[k];
      put(name, vtu_string(model, m.nodes, m.bodies));
      const double f =
          k < report.modal->frequencies_hz.size() ? report.modal->frequencies_hz[k] : 0.0;
      sets.emplace_back(f, name);
    }
    put("modes.pvd", pvd_string(sets));
  }
  if (!report.statics.empty()) {
    std::vector<std::pair<double, std::string>> sets;
    std::set<std::string> used;
    for (std::size_t k = 0; k < report.statics.size(); ++k) {
      const StaticCaseReport& c = report.statics[k];
      std::string name = "static_" + file_safe_name(c.name);
      if (!used.insert(name).second) name += "_" + std::to_string(k + 1);
      name += ".vtu";
      std::vector<Vec6> nodes, bodies;
      for (const auto& d : c.displacements) nodes.push_back(d.value);
      for (const auto& b : c.bodies) bodies.push_back(b.value);
      put(name, vtu_string(model, nodes, bodies));
      sets.emplace_back(static_cast<double>(k), name);
    }
    put("static.pvd", pvd_string(sets));
  }
  return paths;
}

}  // namespace pkmfe
