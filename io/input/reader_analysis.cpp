#include <algorithm>
#include <pkmfe/io/input/detail/reader.hpp>

namespace pkmfe::detail {

void Reader::validated(const YAML::Node& map, const std::string& path,
                       const std::function<void()>& check) const {
  try {
    check();
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::size_t colon = m.find(": ");
    if (colon == std::string::npos) fail(map, path, m);
    const std::string key = m.substr(0, colon);
    // The deepest node of KEY's dotted path the file gives (reset() rebinds; = would assign).
    YAML::Node at;
    at.reset(map);
    for (std::size_t b = 0; b <= key.size();) {
      const std::size_t dot = std::min(key.find('.', b), key.size());
      if (!at.IsMap()) break;
      const YAML::Node& parent = at;
      const YAML::Node child = parent[key.substr(b, dot - b)];
      if (!child.IsDefined()) break;
      at.reset(child);
      b = dot + 1;
    }
    fail(at, join(path, key), m.substr(colon + 2));
  }
}

/// `analysis: {formulation, mass, beam, static, modal, cartesian_stiffness, transient}`.
void Reader::read_analysis(const YAML::Node& a) {
  const std::string p = "analysis";
  expect_map(a, p, "a map {formulation, mass, beam, static, modal, cartesian_stiffness}");
  check_keys(
      a, p, {"formulation", "mass", "beam", "static", "modal", "cartesian_stiffness", "transient"});
  read_analysis_models(a, p);
  if (const YAML::Node st = a["static"]; st.IsDefined()) read_static(st, p + ".static");
  if (const YAML::Node mo = a["modal"]; mo.IsDefined()) read_modal(mo, p + ".modal");
  if (const YAML::Node c = a["cartesian_stiffness"]; c.IsDefined())
    read_cartesian(c, p + ".cartesian_stiffness");
  if (const YAML::Node t = a["transient"]; t.IsDefined()) read_transient(t, p + ".transient");
}

/// formulation, mass and beam: the choices of the element models.
void Reader::read_analysis_models(const YAML::Node& a, const std::string& p) {
  SystemOptions& s = out_.analysis.system;
  if (const YAML::Node f = a["formulation"]; f.IsDefined())
    s.formulation = *parse_formulation(choice(f, p + ".formulation", {"exact", "seed"}));
  if (const YAML::Node m = a["mass"]; m.IsDefined())
    s.mass =
        *parse_mass_model(choice(m, p + ".mass", {"consistent", "lumped", "lumped_translational"}));
  if (const YAML::Node b = a["beam"]; b.IsDefined())
    s.beam = *parse_beam_theory(choice(b, p + ".beam", {"euler-bernoulli", "timoshenko"}));
  validated(a, p, [&] { s.validate(); });
}

/// `static: {loads: [case, ...]}` (all load cases without `loads`).
void Reader::read_static(const YAML::Node& st, const std::string& sp) {
  AnalysisSettings& s = out_.analysis;
  s.run_static = true;
  if (!st.IsNull()) {
    expect_map(st, sp, "a map {loads: [load case names]}");
    check_keys(st, sp, {"loads"});
  }
  const YAML::Node loads = st.IsMap() ? st["loads"] : YAML::Node();
  if (loads.IsDefined()) {
    expect_list(loads, sp + ".loads", "a list of load case names");
    for (std::size_t k = 0; k < loads.size(); ++k) {
      const std::string name = text(loads[k], item(sp + ".loads", k));
      if (!contains(load_names_, name))
        fail(loads[k], item(sp + ".loads", k),
             "unknown load case '" + name + "'" + suggestion(name, load_names_));
      if (contains(s.static_loads, name))
        fail(loads[k], item(sp + ".loads", k), "load case '" + name + "' listed twice");
      s.static_loads.push_back(name);
    }
  } else {
    s.static_loads = load_names_;
  }
  if (s.static_loads.empty())
    fail(st, sp, "static analysis requested but there is no load case ('loads')");
}

/// `modal: {modes, shift}`, checked by EigenOptions::validate().
void Reader::read_modal(const YAML::Node& mo, const std::string& mp) {
  AnalysisSettings& s = out_.analysis;
  EigenOptions& e = s.modal;
  s.run_modal = true;
  s.modes_where = where(mo, mp);
  if (mo.IsNull()) return;
  expect_map(mo, mp, "a map {modes, shift}");
  check_keys(mo, mp, {"modes", "shift"});
  if (const YAML::Node k = mo["modes"]; k.IsDefined()) {
    e.modes = static_cast<int>(integer(k, mp + ".modes"));  // >= 1: EigenOptions::validate
    s.modes_where = where(k, mp + ".modes");
  }
  // Without a shift of the file's own, a positive definite K's factor serves the modes at
  // shift 0 (EigenOptions::reuse_stiffness_factor); a given shift is used as is.
  e.reuse_stiffness_factor = true;
  if (const YAML::Node sh = mo["shift"]; sh.IsDefined()) {
    e.shift = number(sh, mp + ".shift");
    e.reuse_stiffness_factor = false;
  }
  validated(mo, mp, [&] { e.validate(); });
}

/// `cartesian_stiffness: {node: name}` or `{body: name}`.
void Reader::read_cartesian(const YAML::Node& c, const std::string& cp) {
  AnalysisSettings& s = out_.analysis;
  expect_map(c, cp, "a map {node: name} or {body: name}");
  check_keys(c, cp, {"node", "body"});
  const YAML::Node nn = c["node"], bn = c["body"];
  if (nn.IsDefined() == bn.IsDefined())
    fail(c, cp + ".node", "give exactly one of 'node' or 'body'");
  const std::string kp = nn.IsDefined() ? cp + ".node" : cp + ".body";
  const YAML::Node tn = nn.IsDefined() ? nn : bn;
  s.run_cartesian = true;
  s.cartesian_owner = owner_ref(tn, kp, bn.IsDefined());
  s.cartesian_target = tn.Scalar();
  s.cartesian_where = where(tn, kp);
}

}  // namespace pkmfe::detail
