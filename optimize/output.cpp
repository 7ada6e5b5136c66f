#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <pkmfe/io/output/output.hpp>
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

json design_json(const OptimizeSpec& spec, const DesignEvaluation& e) {
  json d;
  d["parameters"] = json::object();
  for (std::size_t i = 0; i < spec.variables.size() && i < e.x.size(); ++i)
    d["parameters"][spec.variables[i].name] = e.x[i];
  d["objectives"] = json::object();
  for (const auto& o : spec.objectives) {
    const auto it = e.quantities.find(o.quantity);
    d["objectives"][o.quantity] = it == e.quantities.end() ? json() : json(it->second);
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

/// A scatter plot (and optional polyline per series).
struct Series {
  std::vector<std::pair<double, double>> points;
  std::string colour;
  bool line = false;
};

std::string scatter_svg(const std::string& title, const std::string& xlabel,
                        const std::string& ylabel, const std::vector<Series>& series) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series)
    for (const auto& [x, y] : s.points)
      if (std::isfinite(x) && std::isfinite(y))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  if (!(x0 <= x1)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 <= 0) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 <= 0)
    y0 -= 0.5 * std::max(1.0, std::abs(y0)), y1 += 0.5 * std::max(1.0, std::abs(y1));
  const double W = 640, H = 420, L = 80, R = 20, T = 40, B = 50;
  auto px = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - R); };
  auto py = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
       "fill=\"white\"/>\n<text x=\""
    << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << xml_escape(title)
    << "</text>\n<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\""
    << H - T - B << "\" fill=\"none\" stroke=\"black\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">"
    << xml_escape(xlabel) << " [" << x0 << ", " << x1 << "]</text>\n<text x=\"14\" y=\"" << H / 2
    << "\" transform=\"rotate(-90 14 " << H / 2 << ")\" text-anchor=\"middle\">"
    << xml_escape(ylabel) << " [" << y0 << ", " << y1 << "]</text>\n";
  for (const auto& s : series) {
    if (s.line) {
      o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" points=\"";
      for (const auto& [x, y] : s.points)
        if (std::isfinite(x) && std::isfinite(y)) o << px(x) << "," << py(y) << " ";
      o << "\"/>\n";
      continue;
    }
    for (const auto& [x, y] : s.points)
      if (std::isfinite(x) && std::isfinite(y))
        o << "<circle cx=\"" << px(x) << "\" cy=\"" << py(y) << "\" r=\"2.5\" fill=\"" << s.colour
          << "\"/>\n";
  }
  o << "</svg>\n";
  return o.str();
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
  j["pareto"] = json::array();
  for (const long i : r.pareto) j["pareto"].push_back(design_json(spec, r.history[i]));
  j["history"] = json::array();
  for (long i = 0; i < static_cast<long>(r.history.size()); ++i) {
    json d = design_json(spec, r.history[i]);
    d["generation"] = generation_of(r, i);
    j["history"].push_back(std::move(d));
  }
  j["evaluations"] = r.history.size();
  j["generations"] = r.generations;
  j["stopped"] = r.stopped;
  const AlgorithmSpec& a = spec.algorithm;
  j["algorithm"] = {{"name", a.name}, {"population", a.population}, {"generations", a.generations},
                    {"seed", a.seed}, {"penalty", a.penalty},       {"library", "pagmo2"}};
  for (const auto& v : spec.variables)
    j["variables"][v.name] = {{"min", v.min}, {"max", v.max}, {"nominal", v.nominal}};
  j["objectives"] = json::array();
  for (std::size_t k = 0; k < spec.objectives.size(); ++k)
    j["objectives"].push_back({{"quantity", spec.objectives[k].quantity},
                               {"sense", spec.objectives[k].maximize ? "maximize" : "minimize"},
                               {"scale", k < r.scales.size() ? r.scales[k] : 1.0}});
  j["constraints"] = json::array();
  for (const auto& c : spec.constraints)
    j["constraints"].push_back(
        {{"quantity", c.quantity}, {"op", c.lower ? ">=" : "<="}, {"bound", c.bound}});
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

std::string history_svg(const OptimizeSpec& spec, const OptimizeResult& r) {
  const Objective& o = spec.objectives.front();
  Series feas{{}, "#1f4e9c", false}, infeas{{}, "#c8c8c8", false}, best{{}, "#d62728", true};
  double so_far = std::nan("");
  for (long i = 0; i < static_cast<long>(r.history.size()); ++i) {
    const DesignEvaluation& e = r.history[i];
    const double v = quantity(e, o.quantity);
    (e.feasible ? feas : infeas).points.push_back({i + 1.0, v});
    if (e.feasible && (std::isnan(so_far) || (o.maximize ? v > so_far : v < so_far))) so_far = v;
    if (!std::isnan(so_far)) best.points.push_back({i + 1.0, so_far});
  }
  return scatter_svg((o.maximize ? "maximize " : "minimize ") + o.quantity + " (" +
                         spec.algorithm.name + "): every evaluation, best feasible so far",
                     "evaluation", o.quantity, {infeas, feas, best});
}

std::string pareto_svg(const OptimizeSpec& spec, const OptimizeResult& r) {
  const std::string a = spec.objectives[0].quantity, b = spec.objectives[1].quantity;
  Series all{{}, "#c8c8c8", false}, front{{}, "#d62728", false};
  for (const auto& e : r.history)
    if (e.feasible) all.points.push_back({quantity(e, a), quantity(e, b)});
  for (const long i : r.pareto)
    front.points.push_back({quantity(r.history[i], a), quantity(r.history[i], b)});
  return scatter_svg("Pareto front (red) of the feasible designs (grey)", a, b, {all, front});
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
  if (spec.objectives.size() > 1) {
    put("pareto.csv", pareto_csv(spec, r, quantities));
    put("pareto.svg", pareto_svg(spec, r));
  }
  return paths;
}

}  // namespace pkmfe
