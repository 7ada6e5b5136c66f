#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/sweep_output.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>
#include <sstream>

namespace pkmfe {

namespace {

using ojson = nlohmann::ordered_json;

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string fmt(double v, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

ojson finite_or_null(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }

ojson range_json(const SweepRange& r) {
  return ojson{{"min", r.min}, {"max", r.max}, {"step", r.step}, {"count", r.count()}};
}

/// "#rrggbb" of sweep_colour(t).
std::string ramp(double t) {
  const Rgb c = sweep_colour(t);
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

/// Grid value k of a range for a label: round-off next to zero (2.8e-17 for -0.15 + 3 x 0.05)
/// printed as 0.
double tick_value(const SweepRange& r, int k) {
  const double v = r.value(k);
  return std::abs(v) < 1e-9 * r.step ? 0.0 : v;
}

/// Does the map show a value in this cell?
bool shown(const SweepMapField& F, const SweepPoint& p) {
  return p.valid() && std::isfinite(F.value(p));
}

/// " UNIT" or nothing.
std::string unit_suffix(const SweepMapField& F) { return F.unit.empty() ? "" : " " + F.unit; }

/// Minimum and maximum of the field over the shown cells of a slice; false if there are none.
bool slice_range(const SweepResult& result, const SweepMapField& F, int iz, int ir, double& lo,
                 double& hi) {
  const SweepGrid& g = result.grid;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const SweepPoint& p = result.points[g.index(ix, iy, iz, ir)];
      if (!shown(F, p)) continue;
      lo = std::min(lo, F.value(p));
      hi = std::max(hi, F.value(p));
    }
  if (lo <= hi) return true;
  lo = hi = 0.0;
  return false;
}

void check_slice(const SweepResult& result, int iz, int ir, const char* who) {
  const SweepGrid& g = result.grid;
  if (iz < 0 || iz >= g.nz() || ir < 0 || ir >= g.nr())
    throw InputError(std::string(who) + ": slice out of range");
  if (static_cast<int>(result.points.size()) != g.size())
    throw InputError(std::string(who) + ": result has " + std::to_string(result.points.size()) +
                     " points for a grid of " + std::to_string(g.size()));
}

std::string slice_name(const std::string& stem, const SweepGrid& g, int iz, int ir) {
  std::string name = stem + "_z" + std::to_string(iz);
  if (g.nr() > 1) name += "_r" + std::to_string(ir);
  return name;
}

ojson point_kinematics_json(const KinematicMeasures& m) {
  ojson j = ojson::object();
  for (const KinematicMeasureField& f : kinematic_measure_fields())
    j[f.name] = finite_or_null(m.*f.value);
  j["direct_singular"] = m.direct_singular;
  j["inverse_singular"] = m.inverse_singular;
  return j;
}

/// The sweep's kinematic summary: reference, GDI, uniformity, mean and worst of each index.
ojson sweep_kinematics_json(const SweepResult& result) {
  const KinematicReference& ref = result.kinematic_reference;
  ojson j{{"available", ref.ok()}};
  if (!ref.ok()) {
    j["message"] = ref.message;
    return j;
  }
  const SweepKinematicSummary s = sweep_kinematic_summary(result);
  j["homogenising_length"] = finite_or_null(ref.length);
  j["reference_position"] = {ref.pose.position.x(), ref.pose.position.y(), ref.pose.position.z()};
  j["gdi"] = finite_or_null(s.gdi);
  j["dexterity_uniformity"] = finite_or_null(s.uniformity);
  ojson indices = ojson::object();
  for (const SweepIndexStats& st : s.indices)
    indices[st.name] = {{"mean", finite_or_null(st.mean)},
                        {"worst", finite_or_null(st.worst)},
                        {"worst_is", st.larger_is_worse ? "max" : "min"}};
  j["indices"] = indices;
  j["direct_singular"] = s.direct_singular;
  j["inverse_singular"] = s.inverse_singular;
  j["constraint_singularities"] = "not available";
  return j;
}

/// The file stem of a field's maps: STEM for f1, STEM_<key> for the others.
std::string map_stem(const std::string& stem, const SweepMapField& F) {
  return F.key.empty() ? stem : stem + "_" + F.key;
}

}  // namespace

SweepMapField sweep_f1_field(const SweepResult& result) {
  SweepMapField F;
  F.name = "f1";
  F.unit = "Hz";
  F.svg_title = "f1 (Hz)";
  F.png_title = "f1 [Hz]";
  F.global_name = "Omega_1";
  F.global_value = global_index_f1(result);
  F.value = [](const SweepPoint& p) { return p.f1(); };
  F.flagged = [](const SweepPoint& p) { return p.singular; };
  return F;
}

SweepMapField sweep_dexterity_field(const SweepResult& result) {
  SweepMapField F;
  F.key = "dexterity";
  F.name = "1/kappa";
  F.svg_title = "1/kappa (-)";
  F.png_title = "1/kappa [-]";
  F.global_name = "GDI";
  F.global_value = sweep_kinematic_summary(result).gdi;
  F.value = [](const SweepPoint& p) { return p.kinematics.inverse_condition; };
  F.flagged = [](const SweepPoint& p) { return p.kinematics.singular(); };
  return F;
}

Rgb sweep_colour(double t) {
  t = std::min(1.0, std::max(0.0, std::isfinite(t) ? t : 0.0));
  static const double stops[5][3] = {
      {49, 54, 149}, {69, 180, 210}, {120, 198, 121}, {254, 224, 100}, {215, 48, 39}};
  const double s = t * 4.0;
  const int k = std::min(3, static_cast<int>(s));
  const double u = s - k;
  std::uint8_t c[3];
  for (int i = 0; i < 3; ++i)
    c[i] =
        static_cast<std::uint8_t>(std::lround(stops[k][i] + u * (stops[k + 1][i] - stops[k][i])));
  return Rgb{c[0], c[1], c[2]};
}

namespace {}  // namespace

std::string sweep_csv(const SweepResult& result) {
  std::ostringstream os;
  os << "index,x,y,z,rot_z,reachable,singular";
  for (int k = 1; k <= result.modes; ++k) os << ",f" << k;
  os << ",kmin";
  for (const KinematicMeasureField& f : kinematic_measure_fields()) os << ',' << f.name;
  os << ",direct_singular,inverse_singular,reason\n";
  for (const SweepPoint& p : result.points) {
    if (p.skipped) continue;
    os << p.index << ',' << num(p.pose.position.x()) << ',' << num(p.pose.position.y()) << ','
       << num(p.pose.position.z()) << ',' << num(p.rotation_z) << ',' << (p.reachable ? 1 : 0)
       << ',' << (p.singular ? 1 : 0);
    for (int k = 0; k < result.modes; ++k)
      os << ',' << (k < p.frequencies_hz.size() ? num(p.frequencies_hz(k)) : std::string());
    os << ',' << (p.reachable ? num(p.kmin) : std::string());
    for (const KinematicMeasureField& f : kinematic_measure_fields())
      os << ',' << num(p.kinematics.*f.value);
    os << ',' << (p.kinematics.direct_singular ? 1 : 0) << ','
       << (p.kinematics.inverse_singular ? 1 : 0) << ','
       << csv_quote(p.reachable ? p.message : p.reason) << '\n';
  }
  return os.str();
}

void write_sweep_csv(const std::string& path, const SweepResult& result) {
  write_file_atomic(path, sweep_csv(result));
}

std::set<int> read_sweep_csv_indices(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open sweep CSV");
  std::string line;
  if (!std::getline(in, line) || line.rfind("index,x,y,z,rot_z,reachable,singular", 0) != 0)
    throw InputError(path + ":1: not a sweep CSV (bad header)");
  std::set<int> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string field = line.substr(0, line.find(','));
    std::size_t used = 0;
    long v = -1;
    try {
      v = std::stol(field, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != field.size() || field.empty() || v < 0 || v > std::numeric_limits<int>::max())
      throw InputError(path + ":" + std::to_string(lineno) + ": bad index '" + field + "'");
    out.insert(static_cast<int>(v));
  }
  return out;
}

std::string sweep_json(const Family& family, const SweepResult& result,
                       const std::vector<std::pair<std::string, double>>& parameters) {
  const SweepGrid& g = result.grid;
  ojson params = ojson::object();
  for (const FamilyParameter& p : family.parameters()) params[p.name] = p.value;
  ojson orientation = ojson::array();
  for (int i = 0; i < 3; ++i)
    orientation.push_back({g.orientation(i, 0), g.orientation(i, 1), g.orientation(i, 2)});
  ojson grid{{"x", range_json(g.x)},
             {"y", range_json(g.y)},
             {"z", range_json(g.z)},
             {"rotations_z", g.rotations_z},
             {"orientation", orientation},
             {"size", g.size()},
             {"order", "index = ir + nr (ix + nx (iy + ny iz))"}};
  ojson points = ojson::array();
  for (const SweepPoint& p : result.points) {
    ojson f = ojson::array();
    for (int k = 0; k < p.frequencies_hz.size(); ++k)
      f.push_back(finite_or_null(p.frequencies_hz(k)));
    const Vec3& x = p.pose.position;
    points.push_back(ojson{{"index", p.index},
                           {"position", {x.x(), x.y(), x.z()}},
                           {"rotation_z", p.rotation_z},
                           {"skipped", p.skipped},
                           {"reachable", p.reachable},
                           {"reason", p.reason},
                           {"ok", p.ok()},
                           {"message", p.message},
                           {"singular", p.singular},
                           {"frequencies_hz", f},
                           {"kmin", finite_or_null(p.kmin)},
                           {"kinematics", point_kinematics_json(p.kinematics)}});
  }
  ojson j{{"family", family.name()},
          {"parameters", params},
          {"grid", grid},
          {"modes", result.modes},
          {"omega_1", finite_or_null(global_index_f1(result))},
          {"omega_k", finite_or_null(global_index_kmin(result))},
          {"max_f1", result.max_f1},
          {"max_kmin", result.max_kmin},
          {"computed", result.computed},
          {"reachable", result.reachable},
          {"failed", result.failed},
          {"singular", result.singular},
          {"kinematics", sweep_kinematics_json(result)},
          {"summary", result.summary()},
          {"points", points}};
  ojson resolved = ojson::object();  // the model file's parameters, SI units
  for (const auto& [name, value] : parameters) resolved[name] = value;
  j["meta"] = ojson{{"parameters", resolved}};
  return j.dump(1) + "\n";
}

void write_sweep_json(const std::string& path, const Family& family, const SweepResult& result,
                      const std::vector<std::pair<std::string, double>>& parameters) {
  write_file_atomic(path, sweep_json(family, result, parameters));
}

namespace {

/// The geometry of an SVG map: square cells, the colour bar right of the map (px).
struct SvgMapLayout {
  double cell = 0.0;
  double left = 70, top = 50, bar_gap = 30, bar_w = 20;
  double plot_w = 0.0, plot_h = 0.0, width = 0.0, height = 0.0;
};

SvgMapLayout svg_map_layout(int nx, int ny) {
  SvgMapLayout l;
  l.cell = std::max(8.0, std::min(40.0, 480.0 / std::max(nx, ny)));
  l.plot_w = nx * l.cell;
  l.plot_h = ny * l.cell;
  l.width = l.left + l.plot_w + l.bar_gap + l.bar_w + 80;
  l.height = l.top + l.plot_h + 60;
  return l;
}

/// The XML prolog, the <svg> element, the hatch pattern and the title line.
void svg_map_header(std::ostream& os, const SweepResult& result, const SweepMapField& F, int iz,
                    int ir, const SvgMapLayout& l) {
  const SweepGrid& g = result.grid;
  const double width = l.width, height = l.height, left = l.left;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(width, 6) << "\" height=\""
     << fmt(height, 6) << "\" viewBox=\"0 0 " << fmt(width, 6) << ' ' << fmt(height, 6)
     << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
     << "<defs><pattern id=\"hatch\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\">"
     << "<path d=\"M0,6 L6,0\" stroke=\"black\" stroke-width=\"1\"/></pattern></defs>\n";
  const double omega = F.global_value;
  os << "<text x=\"" << fmt(left, 6) << "\" y=\"20\" font-size=\"13\">"
     << xml_escape(F.svg_title + " at z = " + fmt(tick_value(g.z, iz), 6) + " m" +
                   (g.nr() > 1 ? ", rot_z = " + fmt(g.rotations_z[ir], 6) + " rad" : "") + ", " +
                   F.global_name + " = " +
                   (std::isfinite(omega) ? fmt(omega, 6) + unit_suffix(F) : "n/a"))
     << "</text>\n";
}

/// One cell (a pose) of the map, at (px, py), with its tooltip; singular cells hatched.
void svg_map_cell(std::ostream& os, const SweepMapField& F, const SweepPoint& p, double px,
                  double py, double cell, double lo, double hi) {
  std::string fill = "#bdbdbd";  // unreachable
  if (p.skipped || (p.reachable && !shown(F, p)))
    fill = "#ffffff";
  else if (p.valid())
    fill = ramp(hi > lo ? (F.value(p) - lo) / (hi - lo) : 0.5);
  const bool flagged = shown(F, p) && F.flagged(p);
  os << "<rect x=\"" << fmt(px, 8) << "\" y=\"" << fmt(py, 8) << "\" width=\"" << fmt(cell, 8)
     << "\" height=\"" << fmt(cell, 8) << "\" fill=\"" << fill << "\"";
  if (flagged)
    os << " stroke=\"black\" stroke-width=\"2\"";
  else
    os << " stroke=\"#ffffff\" stroke-width=\"0.5\"";
  os << "><title>"
     << xml_escape("x = " + fmt(p.pose.position.x(), 6) + " m, y = " + fmt(p.pose.position.y(), 6) +
                   " m: " +
                   (shown(F, p) ? F.name + " = " + fmt(F.value(p), 6) + unit_suffix(F) +
                                      (flagged ? " (singular)" : "")
                    : p.skipped   ? std::string("skipped")
                    : p.reachable ? "failed: " + (p.ok() ? "not computed" : p.message)
                                  : "unreachable: " + p.reason))
     << "</title></rect>\n";
  if (flagged)
    os << "<path d=\"M" << fmt(px, 8) << ',' << fmt(py, 8) << " h" << fmt(cell, 8) << " v"
       << fmt(cell, 8) << " h" << fmt(-cell, 8) << " z\" fill=\"url(#hatch)\"/>\n";
}

/// Axis labels and tick values (at most about 8 per axis).
void svg_map_axes(std::ostream& os, const SweepGrid& g, const SvgMapLayout& l) {
  const int nx = g.nx(), ny = g.ny();
  const double cell = l.cell, left = l.left, top = l.top, plot_w = l.plot_w, plot_h = l.plot_h;
  const int sx = std::max(1, nx / 8), sy = std::max(1, ny / 8);
  for (int ix = 0; ix < nx; ix += sx)
    os << "<text x=\"" << fmt(left + (ix + 0.5) * cell, 8) << "\" y=\"" << fmt(top + plot_h + 14, 8)
       << "\" text-anchor=\"middle\">" << fmt(tick_value(g.x, ix), 4) << "</text>\n";
  for (int iy = 0; iy < ny; iy += sy)
    os << "<text x=\"" << fmt(left - 4, 8) << "\" y=\""
       << fmt(top + (ny - 1 - iy + 0.5) * cell + 4, 8) << "\" text-anchor=\"end\">"
       << fmt(tick_value(g.y, iy), 4) << "</text>\n";
  os << "<text x=\"" << fmt(left + plot_w / 2, 8) << "\" y=\"" << fmt(top + plot_h + 34, 8)
     << "\" text-anchor=\"middle\">x (m)</text>\n";
  os << "<text x=\"16\" y=\"" << fmt(top + plot_h / 2, 8) << "\" text-anchor=\"middle\" "
     << "transform=\"rotate(-90 16 " << fmt(top + plot_h / 2, 8) << ")\">y (m)</text>\n";
}

/// The colour bar, min at the bottom, with the range's values (n/a when nothing is valid).
void svg_colour_bar(std::ostream& os, const SweepMapField& F, const SvgMapLayout& l, bool any,
                    double lo, double hi) {
  const double left = l.left, top = l.top, plot_w = l.plot_w, plot_h = l.plot_h;
  const double bar_gap = l.bar_gap, bar_w = l.bar_w;
  const double bx = left + plot_w + bar_gap;
  const double bh = plot_h / sweep_svg_colour_bar_cells;
  for (int k = 0; k < sweep_svg_colour_bar_cells; ++k) {
    const double t = (k + 0.5) / sweep_svg_colour_bar_cells;
    os << "<rect x=\"" << fmt(bx, 8) << "\" y=\"" << fmt(top + plot_h - (k + 1) * bh, 8)
       << "\" width=\"" << fmt(bar_w, 8) << "\" height=\"" << fmt(bh, 8) << "\" fill=\"" << ramp(t)
       << "\"/>\n";
  }
  os << "<text x=\"" << fmt(bx + bar_w + 4, 8) << "\" y=\"" << fmt(top + 10, 8) << "\">"
     << (any ? fmt(hi, 5) + unit_suffix(F) : std::string("n/a")) << "</text>\n";
  os << "<text x=\"" << fmt(bx + bar_w + 4, 8) << "\" y=\"" << fmt(top + plot_h, 8) << "\">"
     << (any ? fmt(lo, 5) + unit_suffix(F) : std::string("n/a")) << "</text>\n";
}

}  // namespace

std::string sweep_svg(const SweepResult& result, int iz, int ir) {
  return sweep_svg(result, sweep_f1_field(result), iz, ir);
}

std::string sweep_svg(const SweepResult& result, const SweepMapField& F, int iz, int ir) {
  const SweepGrid& g = result.grid;
  check_slice(result, iz, ir, "sweep_svg");
  const int nx = g.nx(), ny = g.ny();
  const SvgMapLayout l = svg_map_layout(nx, ny);
  double lo, hi;
  const bool any = slice_range(result, F, iz, ir, lo, hi);

  std::ostringstream os;
  svg_map_header(os, result, F, iz, ir, l);
  // Cells: y grows upwards.
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      svg_map_cell(os, F, result.points[g.index(ix, iy, iz, ir)], l.left + ix * l.cell,
                   l.top + (ny - 1 - iy) * l.cell, l.cell, lo, hi);
  svg_map_axes(os, g, l);
  svg_colour_bar(os, F, l, any, lo, hi);
  os << "</svg>\n";
  return os.str();
}

namespace {

/// One file per (z, rotation) slice: DIR/<slice_name>.<ext>, written by write(path, iz, ir).
template <class Write>
std::vector<std::string> write_slices(const std::string& dir, const std::string& stem,
                                      const SweepResult& result, const char* ext, Write write) {
  prepare_output_dir(dir);
  std::vector<std::string> paths;
  const SweepGrid& g = result.grid;
  for (int iz = 0; iz < g.nz(); ++iz)
    for (int ir = 0; ir < g.nr(); ++ir) {
      const std::string path = dir + "/" + slice_name(stem, g, iz, ir) + ext;
      write(path, iz, ir);
      paths.push_back(path);
    }
  return paths;
}

}  // namespace

std::vector<std::string> write_sweep_svgs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result) {
  return write_sweep_svgs(dir, stem, result, sweep_f1_field(result));
}

std::vector<std::string> write_sweep_svgs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result, const SweepMapField& F) {
  return write_slices(dir, map_stem(stem, F), result, ".svg",
                      [&](const std::string& path, int iz, int ir) {
                        write_file_atomic(path, sweep_svg(result, F, iz, ir));
                      });
}

namespace {

constexpr Rgb kBlack{0, 0, 0};

/// Tick labels every `step` cells so that labels of width `w` px do not overlap.
int tick_step(int label_extent, int cell, int n) {
  const int s = (label_extent + 8 + cell - 1) / cell;
  return std::max(1, std::min(s, std::max(1, n)));
}

std::string png_title(const SweepResult& result, const SweepMapField& F, int iz, int ir) {
  const SweepGrid& g = result.grid;
  return F.png_title + ", z = " + fmt(tick_value(g.z, iz), 6) + " m" +
         (g.nr() > 1 ? ", rot_z = " + fmt(g.rotations_z[ir], 6) + " rad" : "");
}

std::string png_omega(const SweepMapField& F) {
  const double omega = F.global_value;
  return F.global_name + " = " +
         (std::isfinite(omega) ? fmt(omega, 6) + unit_suffix(F) : std::string("n/a")) +
         " (all slices)";
}

void png_bar_labels(const SweepResult& result, const SweepMapField& F, int iz, int ir,
                    std::string& top, std::string& bottom) {
  double lo, hi;
  const bool any = slice_range(result, F, iz, ir, lo, hi);
  top = any ? fmt(hi, 5) + unit_suffix(F) : "n/a";
  bottom = any ? fmt(lo, 5) + unit_suffix(F) : "n/a";
}

}  // namespace

SweepPngLayout sweep_png_layout(const SweepResult& result, int iz, int ir) {
  return sweep_png_layout(result, sweep_f1_field(result), iz, ir);
}

SweepPngLayout sweep_png_layout(const SweepResult& result, const SweepMapField& F, int iz, int ir) {
  check_slice(result, iz, ir, "sweep_png");
  const SweepGrid& g = result.grid;
  constexpr int S = sweep_png_text_scale;
  const int th = Canvas::text_height(S);
  SweepPngLayout L;
  L.ny = g.ny();
  L.cell = std::max(8, std::min(40, 480 / std::max(g.nx(), g.ny())));
  int ylab = Canvas::text_width("y [m]", S) / 2;
  for (int iy = 0; iy < g.ny(); ++iy)
    ylab = std::max(ylab, Canvas::text_width(fmt(tick_value(g.y, iy), 4), S));
  L.left = 10 + ylab + 8;
  L.top = 10 + th + 6 + th + 12 + th + 8;  // title, Omega_1 line, "y [m]"
  L.plot_w = g.nx() * L.cell;
  L.plot_h = g.ny() * L.cell;
  L.bar_x = L.left + L.plot_w + 24;
  L.bar_w = 20;
  std::string top, bottom;
  png_bar_labels(result, F, iz, ir, top, bottom);
  const int bar_lab = std::max(Canvas::text_width(top, S), Canvas::text_width(bottom, S));
  L.width = std::max({L.bar_x + L.bar_w + 6 + bar_lab + 10,
                      10 + Canvas::text_width(png_title(result, F, iz, ir), S) + 10,
                      10 + Canvas::text_width(png_omega(F), S) + 10});
  L.height = L.top + L.plot_h + 6 + th + 8 + th + 10;  // ticks, "x [m]"
  return L;
}

namespace {

/// One cell (a pose) of the map at (x, y), px; singular cells hatched and outlined.
void png_map_cell(Canvas& c, const SweepMapField& F, const SweepPoint& p, int x, int y,
                  const SweepPngLayout& L, double lo, double hi) {
  Rgb fill = sweep_unreachable_colour;
  if (p.skipped || (p.reachable && !shown(F, p)))
    fill = sweep_missing_colour;
  else if (p.valid())
    fill = sweep_colour(hi > lo ? (F.value(p) - lo) / (hi - lo) : 0.5);
  c.fill_rect(x, y, L.cell, L.cell, fill);
  if (shown(F, p) && F.flagged(p)) {
    for (int d = 6; d < 2 * L.cell; d += 6)  // hatching "/" every 6 px, inside the cell
      for (int k = 0; k < L.cell; ++k) {
        const int j = d - k;
        if (j >= 0 && j < L.cell) c.set(x + k, y + j, kBlack);
      }
    c.outline_rect(x, y, L.cell, L.cell, kBlack, 2);
  }
}

/// Ticks and values: x below the cells, y on their left; the axis labels.
void png_map_axes(Canvas& c, const SweepGrid& g, const SweepPngLayout& L) {
  constexpr int S = sweep_png_text_scale;
  const int th = Canvas::text_height(S);
  int xlab = 0;
  for (int ix = 0; ix < g.nx(); ++ix)
    xlab = std::max(xlab, Canvas::text_width(fmt(tick_value(g.x, ix), 4), S));
  const int bottom = L.top + L.plot_h;
  for (int ix = 0; ix < g.nx(); ix += tick_step(xlab, L.cell, g.nx())) {
    const int cx = L.cell_x(ix) + L.cell / 2;
    const std::string s = fmt(tick_value(g.x, ix), 4);
    c.line(cx, bottom, cx, bottom + 4, kBlack);
    c.text(cx - Canvas::text_width(s, S) / 2, bottom + 6, s, kBlack, S);
  }
  for (int iy = 0; iy < g.ny(); iy += tick_step(th, L.cell, g.ny())) {
    const int cy = L.cell_y(iy) + L.cell / 2;
    const std::string s = fmt(tick_value(g.y, iy), 4);
    c.line(L.left - 5, cy, L.left - 1, cy, kBlack);
    c.text(L.left - 8 - Canvas::text_width(s, S), cy - th / 2, s, kBlack, S);
  }
  const std::string xl = "x [m]", yl = "y [m]";
  c.text(L.left + L.plot_w / 2 - Canvas::text_width(xl, S) / 2, bottom + 6 + th + 8, xl, kBlack, S);
  c.text(std::max(2, L.left - Canvas::text_width(yl, S) / 2), L.top - 8 - th, yl, kBlack, S);
}

/// The colour bar, max at the top, with its labels.
void png_colour_bar(Canvas& c, const SweepResult& result, const SweepMapField& F, int iz, int ir,
                    const SweepPngLayout& L) {
  constexpr int S = sweep_png_text_scale;
  const int th = Canvas::text_height(S);
  const int bottom = L.top + L.plot_h;
  for (int j = 0; j < L.plot_h; ++j)
    c.fill_rect(L.bar_x, L.top + j, L.bar_w, 1, sweep_colour(1.0 - (j + 0.5) / L.plot_h));
  c.outline_rect(L.bar_x - 1, L.top - 1, L.bar_w + 2, L.plot_h + 2, kBlack);
  std::string top_label, bottom_label;
  png_bar_labels(result, F, iz, ir, top_label, bottom_label);
  c.text(L.bar_x + L.bar_w + 6, L.top, top_label, kBlack, S);
  c.text(L.bar_x + L.bar_w + 6, bottom - th, bottom_label, kBlack, S);
}

}  // namespace

Canvas sweep_png(const SweepResult& result, int iz, int ir) {
  return sweep_png(result, sweep_f1_field(result), iz, ir);
}

Canvas sweep_png(const SweepResult& result, const SweepMapField& F, int iz, int ir) {
  const SweepPngLayout L = sweep_png_layout(result, F, iz, ir);
  const SweepGrid& g = result.grid;
  constexpr int S = sweep_png_text_scale;
  const int th = Canvas::text_height(S);
  Canvas c(L.width, L.height);
  double lo, hi;
  slice_range(result, F, iz, ir, lo, hi);

  c.text(10, 10, png_title(result, F, iz, ir), kBlack, S);
  c.text(10, 10 + th + 6, png_omega(F), kBlack, S);
  // Cells, y upwards.
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix)
      png_map_cell(c, F, result.points[g.index(ix, iy, iz, ir)], L.cell_x(ix), L.cell_y(iy), L, lo,
                   hi);
  c.outline_rect(L.left - 1, L.top - 1, L.plot_w + 2, L.plot_h + 2, kBlack);
  png_map_axes(c, g, L);
  png_colour_bar(c, result, F, iz, ir, L);
  return c;
}

std::vector<std::string> write_sweep_pngs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result) {
  return write_sweep_pngs(dir, stem, result, sweep_f1_field(result));
}

std::vector<std::string> write_sweep_pngs(const std::string& dir, const std::string& stem,
                                          const SweepResult& result, const SweepMapField& F) {
  return write_slices(dir, map_stem(stem, F), result, ".png",
                      [&](const std::string& path, int iz, int ir) {
                        write_png(path, sweep_png(result, F, iz, ir));
                      });
}

std::vector<std::string> write_sweep(
    const std::string& dir, const std::string& name, const Family& family,
    const SweepResult& result, SweepImages images,
    const std::vector<std::pair<std::string, double>>& parameters) {
  prepare_output_dir(dir);
  const std::string stem = file_safe_name(name);  // never a path: every file inside dir
  std::vector<std::string> paths{dir + "/" + stem + ".csv", dir + "/" + stem + ".json"};
  write_sweep_csv(paths[0], result);
  write_sweep_json(paths[1], family, result, parameters);
  std::vector<SweepMapField> fields{sweep_f1_field(result)};
  if (result.kinematic_reference.ok()) fields.push_back(sweep_dexterity_field(result));
  for (const SweepMapField& F : {sweep_f1_field(result), sweep_dexterity_field(result)}) {
    remove_series(dir, map_stem(stem, F) + "_z", ".svg");  // the maps of an earlier run
    remove_series(dir, map_stem(stem, F) + "_z", ".png");
  }
  if (images != SweepImages::png)
    for (const SweepMapField& F : fields)
      for (const std::string& p : write_sweep_svgs(dir, stem, result, F)) paths.push_back(p);
  if (images != SweepImages::svg)
    for (const SweepMapField& F : fields)
      for (const std::string& p : write_sweep_pngs(dir, stem, result, F)) paths.push_back(p);
  return paths;
}

const char* to_string(SweepImages images) {
  switch (images) {
    case SweepImages::svg:
      return "svg";
    case SweepImages::png:
      return "png";
    case SweepImages::both:
      return "both";
  }
  return "?";
}

std::optional<SweepImages> parse_sweep_images(const std::string& name) {
  for (const SweepImages i : {SweepImages::svg, SweepImages::png, SweepImages::both})
    if (name == to_string(i)) return i;
  return std::nullopt;
}

}  // namespace pkmfe
