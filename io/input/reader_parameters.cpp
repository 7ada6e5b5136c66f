/// \file reader_parameters.cpp
/// A model file's parameters (docs/model-format.md "Parameters and expressions"): the
/// `parameters` block of a structure file, the `parameters` and `variables` blocks of a family
/// file, the --set overrides, and their resolution in dependency order.
#include <algorithm>
#include <cstdio>
#include <deque>
#include <pkmfe/io/input/detail/reader.hpp>

namespace pkmfe::detail {

void Reader::collect_parameters(const YAML::Node& block, const std::string& path, bool family,
                                const Names& family_names, const std::string& family_name) {
  expect_map(block, path, "a map of parameter names to numbers or expressions");
  for_each_named(
      block, path, "parameter",
      [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
        const std::string kp = join(path, clean_key(name));
        if (family && !contains(family_names, name))
          fail(key, kp,
               "unknown parameter '" + name + "' of family '" + family_name + "'" +
                   suggestion(name, family_names));
        if (!is_identifier(name))
          fail(key, kp,
               "a parameter name is an identifier (a letter or '_', then letters, digits or "
               "'_'), got " +
                   quoted_excerpt(name));
        if (contains(expression_builtins(), name))
          fail(key, kp,
               "'" + name +
                   "' is a built-in function or constant of expressions; choose "
                   "another name");
        for (const ParameterEntry& e : params_)
          if (e.name == name) fail(key, kp, "parameter '" + name + "' is also given as " + e.key);
        if (!v.IsScalar()) fail(v, kp, "expected a number or an expression, got " + describe(v));
        params_.push_back({name, v, kp, family, true});
      });
}

void Reader::add_family_defaults(const Family& family) {
  for (const FamilyParameter& q : family.parameters()) {
    bool given = false;
    for (const ParameterEntry& e : params_) given = given || e.name == q.name;
    if (given) continue;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", q.value);
    params_.push_back({q.name, YAML::Node(std::string(buf)), "parameters." + q.name, true, false});
  }
}

void Reader::apply_overrides() {
  Names known;
  for (const ParameterEntry& e : params_) known.push_back(e.name);
  for (const ParameterOverride& o : options_.set) {
    const std::string key = "--set " + clean_key(o.name);
    auto it = std::find_if(params_.begin(), params_.end(),
                           [&](const ParameterEntry& e) { return e.name == o.name; });
    if (it == params_.end()) {
      std::string hint = suggestion(o.name, known);
      if (known.empty()) hint = " (the file has no parameters)";
      // A command-line key: no line of the file is at fault ("FILE: --set NAME: ...").
      fail(YAML::Node(), key, "unknown parameter '" + clean_key(o.name) + "'" + hint);
    }
    it->value.reset(YAML::Node(o.value));      // operator= would assign into the tree
    it->key = key + "=" + clean_key(o.value);  // its errors: "FILE: --set L=2*: ..."
    it->written = true;
  }
}

std::vector<std::size_t> Reader::parameter_dependencies(std::size_t i) {
  const ParameterEntry& e = params_[i];
  check_number_form(e.value, e.key);
  if (!is_expression(e.value)) return {};
  std::vector<std::string> names;
  try {
    names = expression_names(e.value.Scalar());
  } catch (const ExpressionError& x) {
    fail(e.value, e.key, "expression " + quoted_excerpt(e.value.Scalar()) + ": " + x.what());
  }
  std::vector<std::size_t> deps;
  for (const std::string& u : names) {
    const auto it = std::find_if(params_.begin(), params_.end(),
                                 [&](const ParameterEntry& q) { return q.name == u; });
    if (it == params_.end()) {
      for (const ParameterEntry& q : params_) variables()[q.name] = 0.0;
      number(e.value, e.key);  // the unknown-name message (with a suggestion), as anywhere
      fail(e.value, e.key, "unknown name '" + u + "'");
    }
    deps.push_back(static_cast<std::size_t>(it - params_.begin()));
  }
  return deps;
}

std::vector<std::size_t> Reader::parameter_order() {
  const std::size_t n = params_.size();
  std::vector<std::vector<std::size_t>> deps(n), users(n);
  for (std::size_t i = 0; i < n; ++i) {
    deps[i] = parameter_dependencies(i);
    for (std::size_t d : deps[i]) users[d].push_back(i);
  }
  std::vector<std::size_t> missing(n), order;
  std::deque<std::size_t> ready;  // Kahn's algorithm, in file order where free
  for (std::size_t i = 0; i < n; ++i)
    if ((missing[i] = deps[i].size()) == 0) ready.push_back(i);
  while (!ready.empty()) {
    const std::size_t i = ready.front();
    ready.pop_front();
    order.push_back(i);
    for (std::size_t u : users[i])
      if (--missing[u] == 0) ready.push_back(u);
  }
  if (order.size() != n) report_cycle(deps, missing);
  return order;
}

void Reader::report_cycle(const std::vector<std::vector<std::size_t>>& deps,
                          const std::vector<std::size_t>& missing) const {
  // Follow unresolved dependencies from the first unresolved entry until one repeats.
  std::size_t at = 0;
  while (missing[at] == 0) ++at;
  std::vector<std::size_t> path;
  std::vector<int> seen(params_.size(), -1);
  while (seen[at] < 0) {
    seen[at] = static_cast<int>(path.size());
    path.push_back(at);
    for (std::size_t d : deps[at])
      if (missing[d] != 0) {
        at = d;
        break;
      }
  }
  std::string cycle;
  for (std::size_t k = static_cast<std::size_t>(seen[at]); k < path.size(); ++k)
    cycle += params_[path[k]].name + " -> ";
  const ParameterEntry& first = params_[at];
  fail(first.value, first.key,
       "expression " + quoted_excerpt(first.value.Scalar()) + ": the parameters depend on each " +
           "other in a cycle: " + cycle + first.name);
}

void Reader::resolve_parameters() {
  const std::vector<std::size_t> order = parameter_order();
  variables().clear();
  for (std::size_t i : order) {
    const ParameterEntry& e = params_[i];
    variables()[e.name] = number(e.value, e.key);
  }
  for (const ParameterEntry& e : params_)
    if (e.written) out_.parameters.emplace_back(e.name, variables()[e.name]);
}

}  // namespace pkmfe::detail
