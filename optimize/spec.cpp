#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/kinematic_indices.hpp>
#include <pkmfe/optimize/evaluate.hpp>
#include <pkmfe/optimize/spec.hpp>
#include <pkmfe/studies/sweep_kinematics.hpp>

namespace pkmfe {

namespace {

constexpr int kMaxPopulation = 10000;
constexpr int kMaxGenerations = 100000;

/// "FILE:LINE: KEY" of a node.
std::string where(const std::string& source, const YAML::Node& n, const std::string& key) {
  return source + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& n, const std::string& key,
                       const std::string& what) {
  throw InputError(where(source, n, key) + ": " + what);
}

/// " (did you mean 'X'?)" for the closest of `names`, or "".
std::string suggestion(const std::string& name, const std::vector<std::string>& names) {
  std::string best;
  int best_d = 3;
  for (const auto& n : names) {
    const int d = edit_distance(name, n);
    if (d < best_d) best_d = d, best = n;
  }
  return best.empty() ? std::string() : " (did you mean '" + best + "'?)";
}

void check_keys(const std::string& source, const YAML::Node& map, const std::string& key,
                const std::vector<std::string>& allowed) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      fail(source, it->first, key + "." + k, "unknown key" + suggestion(k, allowed));
  }
}

/// A plain decimal number (the whole scalar), else InputError.
double number(const std::string& source, const YAML::Node& n, const std::string& key) {
  const std::string s = n.IsScalar() ? n.Scalar() : std::string();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) ||
      s.find_first_of("xX") != std::string::npos)
    fail(source, n, key, "expected a finite number, got '" + s + "'");
  return v;
}

int integer(const std::string& source, const YAML::Node& n, const std::string& key, int lo,
            int hi) {
  const double v = number(source, n, key);
  if (v != std::floor(v) || v < lo || v > hi)
    fail(source, n, key,
         "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (got " +
             n.Scalar() + ")");
  return static_cast<int>(v);
}

/// Whether setting `name` to a non-integer value makes the file unreadable because an
/// integer is needed there (an element count, a number of modes, ...).
bool used_as_integer(const std::string& yaml, const std::string& source, const ModelFile& file,
                     const DesignVariable& v) {
  ReadOptions read;
  read.set = file.overrides;
  const double x = v.min + 0.3819660112501051 * (v.max - v.min);
  const double probe = x == std::floor(x) ? x + 0.5 : x;
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", probe);
  read.set.push_back({v.name, text});
  try {
    read_model_string(yaml, source, read);
  } catch (const InputError& e) {
    return std::string(e.what()).find("expected an integer") != std::string::npos;
  }
  return false;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

/// [min, max], min < max.
void read_range(const std::string& source, const YAML::Node& b, const std::string& k,
                DesignVariable& v) {
  if (!b.IsSequence() || b.size() != 2)
    fail(source, b, k, "expected [min, max] or {values: [v1, v2, ...]}");
  v.min = number(source, b[0], k);
  v.max = number(source, b[1], k);
  if (!(v.min < v.max))
    fail(source, b, k,
         "empty or inverted bounds: min must be below max (got [" + b[0].Scalar() + ", " +
             b[1].Scalar() + "])");
}

/// {values: [v1, v2, ...]}: at least two distinct finite numbers, stored ascending.
void read_discrete_set(const std::string& source, const YAML::Node& b, const std::string& k,
                       DesignVariable& v) {
  check_keys(source, b, k, {"values"});
  const YAML::Node vs = b["values"];
  if (!vs || !vs.IsSequence() || vs.size() < 2)
    fail(source, vs ? vs : b, k + ".values", "expected a list of at least two numbers");
  for (const auto& e : vs) v.values.push_back(number(source, e, k + ".values"));
  std::sort(v.values.begin(), v.values.end());
  for (std::size_t i = 1; i < v.values.size(); ++i)
    if (v.values[i] == v.values[i - 1])
      fail(source, vs, k + ".values",
           "the value " + format_number(v.values[i]) + " appears twice (the values must differ)");
  v.min = v.values.front();
  v.max = v.values.back();
}

std::vector<DesignVariable> read_variables(const std::string& yaml, const std::string& source,
                                           const YAML::Node& n, const ModelFile& file) {
  const std::string key = "optimize.variables";
  if (!n.IsMap() || n.size() == 0)
    fail(source, n, key, "expected a non-empty map {parameter: [min, max]}");
  std::vector<std::string> names;
  for (const auto& [name, value] : file.parameters) names.push_back(name);
  std::vector<DesignVariable> out;
  for (auto it = n.begin(); it != n.end(); ++it) {
    DesignVariable v;
    v.name = it->first.Scalar();
    const std::string k = key + "." + v.name;
    v.where = where(source, it->first, k);
    const auto p = std::find_if(file.parameters.begin(), file.parameters.end(),
                                [&](const auto& q) { return q.first == v.name; });
    if (p == file.parameters.end())
      fail(source, it->first, k,
           "unknown parameter '" + v.name + "'" + suggestion(v.name, names) +
               (names.empty() ? "; the file has no parameters" : ""));
    v.nominal = p->second;
    const YAML::Node b = it->second;
    if (b.IsMap())
      read_discrete_set(source, b, k, v);
    else
      read_range(source, b, k, v);
    if (used_as_integer(yaml, source, file, v))
      fail(source, it->first, k,
           "'" + v.name +
               "' is used where an integer is needed (an element count, a number of modes): "
               "integers are not design variables");
    out.push_back(v);
  }
  return out;
}

/// A weighted sum {Q1: w1, Q2: w2, ...} into ob.terms and its name "w1*Q1 + w2*Q2": at least
/// one term, no quantity twice, each weight a finite number or a parameter of the file.
void read_weighted_sum(const std::string& source, const YAML::Node& n, const std::string& key,
                       const ModelFile& file, Objective& ob) {
  if (n.size() == 0) fail(source, n, key, "expected {QUANTITY: weight, ...} with one term or more");
  std::vector<std::string> names;
  for (const auto& [name, value] : file.parameters) names.push_back(name);
  ob.quantity.clear();
  for (auto it = n.begin(); it != n.end(); ++it) {
    ObjectiveTerm t;
    t.quantity = it->first.Scalar();
    const std::string k = key + "." + t.quantity, w = it->second.Scalar();
    for (const auto& u : ob.terms)
      if (u.quantity == t.quantity) fail(source, it->first, k, "quantity given twice");
    if (std::find(names.begin(), names.end(), w) != names.end() && !w.empty())
      t.weight_parameter = w;
    else if (!w.empty() && (std::isalpha(static_cast<unsigned char>(w[0])) || w[0] == '_'))
      fail(source, it->second, k,
           "the weight '" + w + "' is no number and no parameter of the file" +
               suggestion(w, names));
    else
      t.weight = number(source, it->second, k);
    ob.terms.push_back(t);
    ob.quantity += (ob.quantity.empty() ? "" : " + ") + w + "*" + t.quantity;
  }
}

/// {minimize: Q}, {maximize: Q} or a weighted sum {minimize|maximize: {Q1: w1, ...}}.
std::vector<Objective> read_objectives(const std::string& source, const YAML::Node& n,
                                       const ModelFile& file) {
  const std::string key = "optimize.objectives";
  if (!n.IsSequence() || n.size() == 0)
    fail(source, n, key, "expected a non-empty list of {minimize|maximize: QUANTITY}");
  std::vector<Objective> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node o = n[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!o.IsMap() || o.size() != 1) fail(source, o, k, "expected {minimize|maximize: QUANTITY}");
    check_keys(source, o, k, {"minimize", "maximize"});
    const auto it = o.begin();
    Objective ob;
    ob.maximize = it->first.Scalar() == "maximize";
    ob.quantity = it->second.IsScalar() ? it->second.Scalar() : std::string();
    ob.where = where(source, it->second, k + "." + it->first.Scalar());
    if (it->second.IsMap())
      read_weighted_sum(source, it->second, k + "." + it->first.Scalar(), file, ob);
    out.push_back(ob);
  }
  return out;
}

/// {QUANTITY: ">= v"} or {QUANTITY: "<= v"}.
std::vector<Constraint> read_constraints(const std::string& source, const YAML::Node& n) {
  const std::string key = "optimize.constraints";
  if (!n.IsSequence()) fail(source, n, key, "expected a list of {QUANTITY: \">= v\" | \"<= v\"}");
  std::vector<Constraint> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node c = n[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    if (!c.IsMap() || c.size() != 1) fail(source, c, k, "expected {QUANTITY: \">= v\" | \"<= v\"}");
    const auto it = c.begin();
    Constraint ct;
    ct.quantity = it->first.Scalar();
    ct.where = where(source, it->first, k + "." + ct.quantity);
    const std::string text = it->second.IsScalar() ? it->second.Scalar() : std::string();
    const std::string op = text.substr(0, std::min<std::size_t>(2, text.size()));
    if (op != ">=" && op != "<=")
      fail(source, it->second, k + "." + ct.quantity,
           "expected \">= v\" or \"<= v\", got '" + text + "'");
    ct.lower = op == ">=";
    std::string rest = text.substr(2);
    rest.erase(0, rest.find_first_not_of(' '));
    char* end = nullptr;
    ct.bound = std::strtod(rest.c_str(), &end);
    if (rest.empty() || end != rest.c_str() + rest.size() || !std::isfinite(ct.bound))
      fail(source, it->second, k + "." + ct.quantity,
           "expected a finite number after '" + op + "', got '" + rest + "'");
    out.push_back(ct);
  }
  return out;
}

/// The smallest population each algorithm accepts.
int min_population(const std::string& name) {
  if (name == "de" || name == "cmaes") return 5;
  if (name == "nsga2") return 8;
  if (name == "sa") return 1;
  return 2;
}

AlgorithmSpec read_algorithm(const std::string& source, const YAML::Node& n) {
  const std::string key = "optimize.algorithm";
  AlgorithmSpec a;
  if (!n.IsDefined()) return a;
  if (!n.IsMap()) fail(source, n, key, "expected a map {name, population, generations, seed}");
  a.where = where(source, n, key);
  check_keys(source, n, key, {"name", "population", "generations", "seed", "penalty"});
  if (const YAML::Node m = n["name"]) {
    a.name = m.IsScalar() ? m.Scalar() : std::string();
    const auto& names = optimize_algorithm_names();
    if (std::find(names.begin(), names.end(), a.name) == names.end())
      fail(source, m, key + ".name",
           "unknown algorithm '" + a.name + "'" + suggestion(a.name, names) +
               " (one of sga, pso, sa, de, cmaes, nsga2)");
  }
  if (const YAML::Node m = n["population"])
    a.population = integer(source, m, key + ".population", min_population(a.name), kMaxPopulation);
  if (a.name == "nsga2" && a.population % 4 != 0)
    fail(source, n["population"] ? n["population"] : n, key + ".population",
         "nsga2 needs a multiple of 4 (got " + std::to_string(a.population) + ")");
  if (const YAML::Node m = n["generations"])
    a.generations = integer(source, m, key + ".generations", 1, kMaxGenerations);
  if (const YAML::Node m = n["seed"])
    a.seed = static_cast<std::uint32_t>(integer(source, m, key + ".seed", 0, 2147483647));
  if (const YAML::Node m = n["penalty"]) {
    a.penalty = number(source, m, key + ".penalty");
    if (!(a.penalty > 0.0))
      fail(source, m, key + ".penalty", "must be positive (got " + m.Scalar() + ")");
  }
  return a;
}

/// The quantities of fixed names (the others: fK and the kinematic indices).
const std::vector<std::string>& fixed_quantities() {
  static const std::vector<std::string> names{"mass",
                                              "k_min",
                                              "omega_1",
                                              "omega_k",
                                              "gdi",
                                              "dexterity_uniformity",
                                              "workspace_volume",
                                              "reachable_fraction"};
  return names;
}

/// The unit of a quantity where it depends on the file (workspace_volume: the sweep grid's
/// cell unit), "" otherwise (the fixed units of docs/optimisation.md "Quantities").
std::string quantity_unit(const std::string& q, const ModelFile& file) {
  if (q == "workspace_volume" && file.family && file.family->has_sweep)
    return sweep_cell_unit(file.family->sweep);
  return "";
}

void check_quantity(const std::string& q, const std::string& at) {
  if (is_known_quantity(q)) return;
  std::vector<std::string> names{"mass", "f1", "f2", "f3"};
  for (const auto& n : fixed_quantities())
    if (n != "mass") names.push_back(n);
  for (const auto& f : kinematic_measure_fields()) names.push_back(f.name);
  std::string s;
  for (const auto& n : names) {
    const int d = edit_distance(q, n);
    if (d <= 2 && s.empty()) s = " (did you mean '" + n + "'?)";
  }
  throw InputError(at + ": unknown quantity '" + q + "'" + s +
                   " (mass, f1..fK, k_min, omega_1, omega_k, gdi, dexterity_uniformity, "
                   "workspace_volume, reachable_fraction or a kinematic index of docs/indices.md)");
}

}  // namespace

double DesignVariable::value_at(double u) const {
  if (!discrete()) return u;
  const double n = static_cast<double>(values.size());
  const double i = std::floor(std::min(std::max(u, 0.0), n - 1.0));
  return values[static_cast<std::size_t>(i)];
}

std::vector<double> design_values(const OptimizeSpec& spec, const std::vector<double>& u) {
  std::vector<double> x(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    x[i] = i < spec.variables.size() ? spec.variables[i].value_at(u[i]) : u[i];
  return x;
}

const std::vector<std::string>& optimize_algorithm_names() {
  static const std::vector<std::string> names{"sga", "pso", "sa", "de", "cmaes", "nsga2"};
  return names;
}

bool is_known_quantity(const std::string& q) {
  const auto& fixed = fixed_quantities();
  if (std::find(fixed.begin(), fixed.end(), q) != fixed.end()) return true;
  if (q.size() >= 2 && q[0] == 'f' && q.find_first_not_of("0123456789", 1) == std::string::npos &&
      q[1] != '0')
    return q.size() <= 6;
  for (const auto& f : kinematic_measure_fields())
    if (q == f.name) return true;
  return false;
}

OptimizeSpec read_optimize_spec(const std::string& yaml, const std::string& source,
                                const ModelFile& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const YAML::Node n = root.IsMap() ? root["optimize"] : YAML::Node();
  if (!n.IsDefined())
    throw InputError(source +
                     ":1: optimize: missing (pkmfe optimize needs an 'optimize' block: "
                     "variables, objectives, constraints, algorithm)");
  OptimizeSpec spec;
  spec.where = where(source, n, "optimize");
  if (!n.IsMap()) fail(source, n, "optimize", "expected a map {variables, objectives, ...}");
  check_keys(source, n, "optimize", {"variables", "objectives", "constraints", "algorithm"});
  if (!n["variables"]) fail(source, n, "optimize.variables", "missing");
  if (!n["objectives"]) fail(source, n, "optimize.objectives", "missing");
  spec.variables = read_variables(yaml, source, n["variables"], file);
  spec.objectives = read_objectives(source, n["objectives"], file);
  if (n["constraints"]) spec.constraints = read_constraints(source, n["constraints"]);
  spec.algorithm = read_algorithm(source, n["algorithm"]);
  for (auto& o : spec.objectives) {
    if (o.terms.empty()) check_quantity(o.quantity, o.where);
    for (const auto& t : o.terms) check_quantity(t.quantity, o.where + "." + t.quantity);
    o.unit = quantity_unit(o.quantity, file);
  }
  for (auto& c : spec.constraints) {
    check_quantity(c.quantity, c.where);
    c.unit = quantity_unit(c.quantity, file);
  }
  const bool multi = spec.objectives.size() > 1;
  if (multi != (spec.algorithm.name == "nsga2"))
    throw InputError(
        (spec.algorithm.where.empty() ? spec.where + ".algorithm" : spec.algorithm.where) +
        ".name: " +
        (multi ? "several objectives need nsga2 (got '" + spec.algorithm.name + "')"
               : "nsga2 is for several objectives; with one use sga, pso, sa, de or cmaes"));
  return spec;
}

}  // namespace pkmfe
