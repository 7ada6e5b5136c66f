#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <pkmfe/io/output/output.hpp>
#include <pkmfe/io/output/png.hpp>
#include <pkmfe/optimize/output.hpp>
#include <sstream>

namespace pkmfe {

namespace {

using nlohmann::json;

std::string exact(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

/// The objectives' and constraints' units that depend on the file (Objective::unit).
std::map<std::string, std::string> file_units(const OptimizeSpec& spec) {
  std::map<std::string, std::string> out;
  for (const auto& o : spec.objectives)
    if (!o.unit.empty()) out[o.quantity] = o.unit;
  for (const auto& c : spec.constraints)
    if (!c.unit.empty()) out[c.quantity] = c.unit;
  return out;
}

json design_json(const OptimizeSpec& spec, const DesignEvaluation& e) {
  json d;
  d["parameters"] = json::object();
  for (std::size_t i = 0; i < spec.variables.size() && i < e.x.size(); ++i)
    d["parameters"][spec.variables[i].name] = e.x[i];
  d["objectives"] = json::object();
  for (const auto& o : spec.objectives) {
    const auto it = e.quantities.find(o.quantity);
    d["objectives"][o.quantity] = it == e.quantities.end() ? json() : json(it->second);
    for (const auto& t : o.terms) {  // a weighted sum's quantities
      const auto q = e.quantities.find(t.quantity);
      d["terms"][t.quantity] = q == e.quantities.end() ? json() : json(q->second);
    }
  }
  d["constraints"] = json::object();
  for (const auto& c : spec.constraints) {
    const auto it = e.quantities.find(c.quantity);
    d["constraints"][c.quantity] = it == e.quantities.end() ? json() : json(it->second);
  }
  d["feasible"] = e.feasible;
  d["status"] = to_string(e.status);
  if (!e.message.empty()) d["message"] = e.message;
  return d;
}

/// Generation of history entry i (0: the initial population).
int generation_of(const OptimizeResult& r, long i) {
  const auto it = std::upper_bound(r.generation_ends.begin(), r.generation_ends.end(), i);
  return static_cast<int>(it - r.generation_ends.begin());
}

/// Offset of the first byte of line `line` (0-based) in `text`.
std::size_t line_offset(const std::string& text, int line) {
  std::size_t pos = 0;
  for (int k = 0; k < line && pos != std::string::npos; ++k) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  return pos;
}

/// The length of the scalar written at `at` (a quoted or a plain scalar), 0 if it is not
/// `scalar` as written.
std::size_t written_length(const std::string& text, std::size_t at, const YAML::Node& n) {
  if (at >= text.size()) return 0;
  const char q = text[at];
  if (q == '"' || q == '\'') {
    const std::size_t end = text.find(q, at + 1);
    return end == std::string::npos ? 0 : end - at + 1;
  }
  const std::string& s = n.Scalar();
  return text.compare(at, s.size(), s) == 0 ? s.size() : 0;
}

/// The node of parameter `name` in the file (structure `parameters`, family `variables` or
/// `parameters`), null if not written.
YAML::Node parameter_node(const YAML::Node& root, const std::string& name) {
  for (const char* block : {"parameters", "variables"}) {
    const YAML::Node b = root[block];
    if (b && b.IsMap() && b[name]) return b[name];
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

/// One series of a plot: dots, or a polyline.
struct Series {
  std::vector<std::pair<double, double>> points;
  Rgb colour;
  bool line = false;
};

/// A scatter plot with its data bounds (the finite points of every series).
struct Plot {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
};

constexpr int kW = 640, kH = 420, kL = 80, kR = 20, kT = 40, kB = 50;  ///< size, margins (px)

Plot make_plot(std::string title, std::string xlabel, std::string ylabel,
               std::vector<Series> series) {
  Plot p{std::move(title), std::move(xlabel), std::move(ylabel), std::move(series)};
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : p.series)
    for (const auto& [x, y] : s.points)
      if (std::isfinite(x) && std::isfinite(y))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  if (!(x0 <= x1)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 <= 0)
    y0 -= 0.5 * std::max(1.0, std::abs(y0)), y1 += 0.5 * std::max(1.0, std::abs(y1));
  p.x0 = x0, p.x1 = x1, p.y0 = y0, p.y1 = y1;
  return p;
}

double px(const Plot& p, double x) { return kL + (x - p.x0) / (p.x1 - p.x0) * (kW - kL - kR); }
double py(const Plot& p, double y) { return kH - kB - (y - p.y0) / (p.y1 - p.y0) * (kH - kT - kB); }

std::string hex(Rgb c) {
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c.r, c.g, c.b);
  return s;
}

std::string range(const std::string& label, double a, double b) {
  std::ostringstream o;
  o.precision(5);
  o << label << " [" << a << ", " << b << "]";
  return o.str();
}

std::string plot_svg(const Plot& p) {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kW << "\" height=\"" << kH
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n<text x=\""
    << kW / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << xml_escape(p.title)
    << "</text>\n<rect x=\"" << kL << "\" y=\"" << kT << "\" width=\"" << kW - kL - kR
    << "\" height=\"" << kH - kT - kB << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << kW / 2 << "\" y=\"" << kH - 12 << "\" text-anchor=\"middle\">"
    << xml_escape(range(p.xlabel, p.x0, p.x1)) << "</text>\n<text x=\"14\" y=\"" << kH / 2
    << "\" transform=\"rotate(-90 14 " << kH / 2 << ")\" text-anchor=\"middle\">"
    << xml_escape(range(p.ylabel, p.y0, p.y1)) << "</text>\n";
  for (const auto& s : p.series) {
    if (s.line) o << "<polyline fill=\"none\" stroke=\"" << hex(s.colour) << "\" points=\"";
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      if (s.line)
        o << px(p, x) << "," << py(p, y) << " ";
      else
        o << "<circle cx=\"" << px(p, x) << "\" cy=\"" << py(p, y) << "\" r=\"2.5\" fill=\""
          << hex(s.colour) << "\"/>\n";
    }
    if (s.line) o << "\"/>\n";
  }
  return o.str() + "</svg>\n";
}

/// The same plot as a raster (the project's PNG writer, its embedded font).
Canvas plot_canvas(const Plot& p) {
  Canvas c(kW, kH);
  const Rgb black{0, 0, 0};
  c.text((kW - Canvas::text_width(p.title)) / 2, 14, p.title, black);
  c.outline_rect(kL, kT, kW - kL - kR, kH - kT - kB, black);
  const std::string xl = range(p.xlabel, p.x0, p.x1), yl = range(p.ylabel, p.y0, p.y1);
  c.text((kW - Canvas::text_width(xl)) / 2, kH - 24, xl, black);
  c.text(kL, kT - 14, yl, black);
  for (const auto& s : p.series) {
    bool have = false;
    int lx = 0, ly = 0;
    for (const auto& [x, y] : s.points) {
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      const int ix = static_cast<int>(std::lround(px(p, x)));
      const int iy = static_cast<int>(std::lround(py(p, y)));
      if (s.line && have) c.line(lx, ly, ix, iy, s.colour);
      if (!s.line) c.fill_rect(ix - 2, iy - 2, 5, 5, s.colour);
      have = true, lx = ix, ly = iy;
    }
  }
  return c;
}

double quantity(const DesignEvaluation& e, const std::string& q) {
  const auto it = e.quantities.find(q);
  return e.ok() && it != e.quantities.end() ? it->second : std::nan("");
}

/// One CSV row of a design: variables, quantities, feasible, status.
std::string csv_row(const DesignEvaluation& e, const std::vector<std::string>& quantities) {
  std::string row;
  for (const double v : e.x) row += format_exact(v) + ",";
  for (const auto& q : quantities) {
    const double v = quantity(e, q);
    row += (std::isfinite(v) ? format_exact(v) : std::string()) + ",";
  }
  return row + (e.feasible ? "1," : "0,") + to_string(e.status) + "\n";
}

std::string csv_header(const OptimizeSpec& spec, const std::vector<std::string>& quantities) {
  std::string h;
  for (const auto& v : spec.variables) h += v.name + ",";  // identifiers: no quoting needed
  for (const auto& q : quantities) h += q + ",";
  return h + "feasible,status\n";
}

}  // namespace

json optimize_json(const OptimizeSpec& spec, const OptimizeResult& r) {
  json j;
  j["best"] = r.best >= 0 ? design_json(spec, r.history[r.best]) : json();
  if (r.best >= 0)  // the units that depend on the file, next to the best design's values
    for (const auto& [q, unit] : file_units(spec)) j["best"]["units"][q] = unit;
  j["pareto"] = json::array();
  for (const long i : r.pareto) j["pareto"].push_back(design_json(spec, r.history[i]));
  j["history"] = json::array();
  for (long i = 0; i < static_cast<long>(r.history.size()); ++i) {
    json d = design_json(spec, r.history[i]);
    d["generation"] = generation_of(r, i);
    j["history"].push_back(std::move(d));
  }
  if (!r.refined.empty()) {
    json& f = j["refined"];
    f["factor"] = r.refine;
    f["grid_poses"] = r.refined_poses;
    f["best"] = design_json(spec, r.refined[0]);
    f["pareto"] = json::array();
    for (std::size_t i = 1; i < r.refined.size(); ++i)
      f["pareto"].push_back(design_json(spec, r.refined[i]));
  }
  j["evaluations"] = r.history.size();
  j["generations"] = r.generations;
  j["stopped"] = r.stopped;
  const AlgorithmSpec& a = spec.algorithm;
  j["algorithm"] = {{"name", a.name}, {"population", a.population}, {"generations", a.generations},
                    {"seed", a.seed}, {"penalty", a.penalty},       {"library", "pagmo2"}};
  for (const auto& v : spec.variables) {
    j["variables"][v.name] = {{"min", v.min}, {"max", v.max}, {"nominal", v.nominal}};
    if (v.discrete()) j["variables"][v.name]["values"] = v.values;
  }
  j["objectives"] = json::array();
  for (std::size_t k = 0; k < spec.objectives.size(); ++k) {
    json o = {{"quantity", spec.objectives[k].quantity},
              {"sense", spec.objectives[k].maximize ? "maximize" : "minimize"},
              {"scale", k < r.scales.size() ? r.scales[k] : 1.0}};
    if (!spec.objectives[k].unit.empty()) o["unit"] = spec.objectives[k].unit;
    j["objectives"].push_back(std::move(o));
  }
  j["constraints"] = json::array();
  for (const auto& c : spec.constraints) {
    json o = {{"quantity", c.quantity}, {"op", c.lower ? ">=" : "<="}, {"bound", c.bound}};
    if (!c.unit.empty()) o["unit"] = c.unit;
    j["constraints"].push_back(std::move(o));
  }
  return j;
}

std::string best_yaml(const std::string& yaml, const std::string& source, const OptimizeSpec& spec,
                      const std::vector<double>& x) {
  const YAML::Node root = YAML::Load(yaml);
  std::vector<std::pair<std::size_t, std::pair<std::size_t, std::string>>> edits;
  bool in_place = true;
  for (std::size_t i = 0; i < spec.variables.size() && i < x.size(); ++i) {
    const YAML::Node n = parameter_node(root, spec.variables[i].name);
    const std::size_t line = n ? line_offset(yaml, n.Mark().line) : std::string::npos;
    const std::size_t at = line == std::string::npos ? line : line + n.Mark().column;
    const std::size_t len = n && n.IsScalar() ? written_length(yaml, at, n) : 0;
    if (len == 0) in_place = false;
    edits.push_back({at, {len, exact(x[i])}});
  }
  const std::string head = "# pkmfe optimize: the best design of " +
                           std::filesystem::path(source).filename().string() + " (optimize.json)\n";
  if (!in_place) {  // a layout not understood: write the file through yaml-cpp (comments lost)
    YAML::Node copy = YAML::Clone(root);
    for (std::size_t i = 0; i < spec.variables.size() && i < x.size(); ++i) {
      YAML::Node n = parameter_node(copy, spec.variables[i].name);
      const char* block = copy["variables"] && copy["variables"][spec.variables[i].name]
                              ? "variables"
                              : "parameters";
      if (!n) n = copy[block][spec.variables[i].name];
      copy[block][spec.variables[i].name] = exact(x[i]);
    }
    YAML::Emitter out;
    out << copy;
    return head + out.c_str() + "\n";
  }
  std::sort(edits.begin(), edits.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string text = yaml;
  for (const auto& [at, e] : edits) text.replace(at, e.first, e.second);
  return head + text;
}

std::string history_csv(const OptimizeSpec& spec, const OptimizeResult& r,
                        const std::vector<std::string>& quantities) {
  std::string s = "evaluation,generation," + csv_header(spec, quantities);
  for (long i = 0; i < static_cast<long>(r.history.size()); ++i)
    s += std::to_string(i + 1) + "," + std::to_string(generation_of(r, i)) + "," +
         csv_row(r.history[i], quantities);
  return s;
}

std::string pareto_csv(const OptimizeSpec& spec, const OptimizeResult& r,
                       const std::vector<std::string>& quantities) {
  std::string s = csv_header(spec, quantities);
  for (const long i : r.pareto) s += csv_row(r.history[i], quantities);
  return s;
}

namespace {

const Rgb kDark{31, 78, 156}, kLight{200, 200, 200}, kRed{214, 39, 40};

Plot history_plot(const OptimizeSpec& spec, const OptimizeResult& r) {
  const Objective& o = spec.objectives.front();
  Series feas{{}, kDark, false}, infeas{{}, kLight, false}, best{{}, kRed, true};
  double so_far = std::nan("");
  for (long i = 0; i < static_cast<long>(r.history.size()); ++i) {
    const DesignEvaluation& e = r.history[i];
    const double v = quantity(e, o.quantity);
    (e.feasible ? feas : infeas).points.push_back({i + 1.0, v});
    if (e.feasible && (std::isnan(so_far) || (o.maximize ? v > so_far : v < so_far))) so_far = v;
    if (!std::isnan(so_far)) best.points.push_back({i + 1.0, so_far});
  }
  return make_plot((o.maximize ? "maximize " : "minimize ") + o.quantity + " (" +
                       spec.algorithm.name + "): every evaluation, best feasible so far",
                   "evaluation", o.quantity, {infeas, feas, best});
}

Plot pareto_plot(const OptimizeSpec& spec, const OptimizeResult& r) {
  const std::string a = spec.objectives[0].quantity, b = spec.objectives[1].quantity;
  Series all{{}, kLight, false}, front{{}, kRed, false};
  for (const auto& e : r.history)
    if (e.feasible) all.points.push_back({quantity(e, a), quantity(e, b)});
  for (const long i : r.pareto)
    front.points.push_back({quantity(r.history[i], a), quantity(r.history[i], b)});
  return make_plot("Pareto front (red) of the feasible designs (grey)", a, b, {all, front});
}

}  // namespace

std::string history_svg(const OptimizeSpec& spec, const OptimizeResult& r) {
  return plot_svg(history_plot(spec, r));
}

std::string pareto_svg(const OptimizeSpec& spec, const OptimizeResult& r) {
  return plot_svg(pareto_plot(spec, r));
}

std::vector<std::string> write_optimize_files(const std::string& dir, const std::string& yaml,
                                              const std::string& source, const OptimizeSpec& spec,
                                              const OptimizeResult& r,
                                              const std::vector<std::string>& quantities) {
  prepare_output_dir(dir);
  std::vector<std::string> paths;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string p = (std::filesystem::path(dir) / name).string();
    write_file_atomic(p, text);
    paths.push_back(p);
  };
  put("optimize.json", optimize_json(spec, r).dump(2) + "\n");
  if (r.best >= 0) put("best.yaml", best_yaml(yaml, source, spec, r.history[r.best].x));
  put("history.csv", history_csv(spec, r, quantities));
  put("history.svg", history_svg(spec, r));
  const std::string hp = (std::filesystem::path(dir) / "history.png").string();
  write_png(hp, plot_canvas(history_plot(spec, r)));
  paths.push_back(hp);
  if (spec.objectives.size() > 1) {
    put("pareto.csv", pareto_csv(spec, r, quantities));
    put("pareto.svg", pareto_svg(spec, r));
    const std::string pp = (std::filesystem::path(dir) / "pareto.png").string();
    write_png(pp, plot_canvas(pareto_plot(spec, r)));
    paths.push_back(pp);
  }
  return paths;
}

}  // namespace pkmfe
