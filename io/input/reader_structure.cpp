#include <cmath>
#include <filesystem>
#include <pkmfe/io/input/detail/reader.hpp>
#include <set>

namespace pkmfe::detail {

void Reader::read_structure_file(const YAML::Node& root) {
  const bool mechanism = root["mechanism"].IsDefined();
  if (!mechanism) reject_family_keys(root);
  Names keys{"pkmfe",  "name",  "description",  "parameters", "materials", "sections",
             "nodes",  "beams", "rigid_bodies", "joints",     "springs",   "supports",
             "masses", "loads", "repeat",       "analysis",   "optimize"};
  if (mechanism) keys.insert(keys.end(), {"mechanism", "pose", "sweep", "trajectory"});
  check_keys(root, "", keys);
  if (const YAML::Node ps = root["parameters"]; ps.IsDefined() && !ps.IsNull())
    collect_parameters(ps, "parameters", false, {}, "");
  apply_overrides();
  resolve_parameters();
  if (const YAML::Node n = root["repeat"]; n.IsDefined()) read_repeats(n);

  if (const YAML::Node n = root["name"]; n.IsDefined()) {
    model().name = text(n, "name");
  } else {
    model().name = std::filesystem::path(file()).stem().string();
  }
  if (const YAML::Node n = root["description"]; n.IsDefined() && !n.IsScalar())
    fail(n, "description", "expected text, got " + describe(n));

  if (const YAML::Node n = root["materials"]; n.IsDefined()) read_materials(n);
  if (const YAML::Node n = root["sections"]; n.IsDefined()) read_sections(n);
  // Each kind of item: the file's own, then every repeat's copies (docs "Repetition").
  const YAML::Node nodes = required(root, "nodes", "");
  read_nodes(nodes);
  for_each_copy("nodes", [&](const YAML::Node& n) { read_nodes(n); });
  if (const YAML::Node n = root["beams"]; n.IsDefined()) read_beams(n);
  for_each_copy("beams", [&](const YAML::Node& n) { read_beams(n); });
  if (const YAML::Node n = root["rigid_bodies"]; n.IsDefined()) read_bodies(n);
  for_each_copy("rigid_bodies", [&](const YAML::Node& n) { read_bodies(n); });
  if (const YAML::Node n = root["joints"]; n.IsDefined()) read_joints(n);
  for_each_copy("joints", [&](const YAML::Node& n) { read_joints(n); });
  if (const YAML::Node n = root["springs"]; n.IsDefined()) read_springs(n);
  if (const YAML::Node n = root["supports"]; n.IsDefined()) read_supports(n);
  for_each_copy("supports", [&](const YAML::Node& n) { read_supports(n); });
  if (const YAML::Node n = root["masses"]; n.IsDefined()) read_masses(n);
  for_each_copy("masses", [&](const YAML::Node& n) { read_masses(n); });
  if (const YAML::Node n = root["loads"]; n.IsDefined()) read_loads(n);
  for_each_copy("loads", [&](const YAML::Node& n) { read_loads(n); });
  add_pending_loads(root);
  if (mechanism) read_mechanism_file(root);
  if (const YAML::Node n = root["analysis"]; n.IsDefined()) {
    read_analysis(n);
  } else if (!mechanism || !(out_.family->has_sweep || out_.family->trajectory)) {
    warn(root, "analysis",
         "nothing to solve: the file has no analysis block (pkmfe solve computes nothing; add "
         "'analysis: {static: ..., modal: ...}', or give pkmfe simulate --t-end)");
  }
  guarded(root, "model", [&] { model().validate(); });
  if (mechanism) follow_trajectory(*out_.family);
}

/// The keys of a family file are errors here, with a hint.
void Reader::reject_family_keys(const YAML::Node& root) const {
  for (const char* k : {"variables", "pose", "sweep", "trajectory"})
    for (auto it = root.begin(); it != root.end(); ++it)
      if (it->first.IsScalar() && it->first.Scalar() == k)
        fail(it->first, k,
             std::string("'") + k +
                 "' belongs to a family file (add 'family: NAME' and drop nodes, beams, ...) "
                 "or a mechanism file (add 'mechanism: {platform, task, actuated}'; "
                 "docs/model-format.md)");
}

// ---- structure ------------------------------------------------------------------------------
void Reader::read_materials(const YAML::Node& map) {
  expect_map(map, "materials", "a map of material names to {E, G or nu, rho}");
  for_each_named(map, "materials", "material",
                 [&](const std::string& name, const YAML::Node& key, const YAML::Node& m) {
                   const std::string p = "materials." + name;
                   expect_map(m, p, "a map {E, G or nu, rho}");
                   check_keys(m, p, {"E", "G", "nu", "rho"});
                   const double E = positive(required(m, "E", p), p + ".E");
                   const double rho = positive(required(m, "rho", p), p + ".rho");
                   warn_about_units(m, p, E, rho);
                   const YAML::Node G = m["G"], nu = m["nu"];
                   if (G.IsDefined() && nu.IsDefined())
                     fail(nu, p + ".nu", "give either G or nu, not both");
                   if (!G.IsDefined() && !nu.IsDefined())
                     fail(m, p + ".G", "missing required key 'G' (or 'nu')");
                   Material mat;
                   if (G.IsDefined()) {
                     mat.E = E;
                     mat.G = positive(G, p + ".G");
                     mat.rho = rho;
                   } else {
                     const double v = number(nu, p + ".nu");
                     if (!(v > -1.0 && v <= 0.5))
                       fail(nu, p + ".nu",
                            "Poisson's ratio must be in (-1, 0.5], got " + nu.Scalar());
                     mat = guarded(nu, p + ".nu", [&] { return Material::from_nu(E, v, rho); });
                   }
                   guarded(key, p, [&] { mat.validate("material '" + name + "'"); });
                   materials_[name] = mat;
                   material_names_.push_back(name);
                 });
}

void Reader::read_sections(const YAML::Node& map) {
  expect_map(map, "sections", "a map of section names to their properties");
  for_each_named(
      map, "sections", "section",
      [&](const std::string& name, const YAML::Node& key, const YAML::Node& s) {
        const std::string p = "sections." + name;
        expect_map(s, p, "a map {A, Iy, Iz, J} or {shape: circle|tube|rectangle, ...}");
        Section sec;
        if (const YAML::Node shape = s["shape"]; shape.IsDefined()) {
          const std::string kind = choice(shape, p + ".shape", {"circle", "tube", "rectangle"});
          if (kind == "circle") {
            check_keys(s, p, {"shape", "d", "Asy", "Asz"});
            const double d = positive(required(s, "d", p), p + ".d");
            sec = guarded(s, p, [&] { return Section::circle(d); });
          } else if (kind == "tube") {
            check_keys(s, p, {"shape", "d", "t", "Asy", "Asz"});
            const double d = positive(required(s, "d", p), p + ".d");
            const YAML::Node tn = required(s, "t", p);
            const double t = positive(tn, p + ".t");
            if (t > 0.5 * d) fail(tn, p + ".t", "wall thickness t must be at most d/2");
            sec = guarded(s, p, [&] { return Section::tube(d, t); });
          } else {
            check_keys(s, p, {"shape", "b", "h", "Asy", "Asz"});
            const double b = positive(required(s, "b", p), p + ".b");
            const double h = positive(required(s, "h", p), p + ".h");
            sec = guarded(s, p, [&] { return Section::rectangle(b, h); });
          }
        } else {
          check_keys(s, p, {"shape", "A", "Iy", "Iz", "J", "Asy", "Asz"});
          sec.A = positive(required(s, "A", p), p + ".A");
          sec.Iy = positive(required(s, "Iy", p), p + ".Iy");
          sec.Iz = positive(required(s, "Iz", p), p + ".Iz");
          sec.J = positive(required(s, "J", p), p + ".J");
        }
        if (const YAML::Node n = s["Asy"]; n.IsDefined()) sec.Asy = positive(n, p + ".Asy");
        if (const YAML::Node n = s["Asz"]; n.IsDefined()) sec.Asz = positive(n, p + ".Asz");
        guarded(key, p, [&] { sec.validate("section '" + name + "'"); });
        sections_[name] = sec;
        section_names_.push_back(name);
      });
}

void Reader::read_nodes(const YAML::Node& map) {
  expect_map(map, "nodes", "a map of node names to positions [x, y, z]");
  for_each_named(map, "nodes", "node",
                 [&](const std::string& name, const YAML::Node& key, const YAML::Node& x) {
                   const std::string p = "nodes." + name;
                   const Vec3 pos = place(node_position(x, p));
                   const std::string copy = defined_name(name);
                   guarded(key, p, [&] { return model().add_node(copy, pos); });
                   out_.user_nodes.push_back(copy);
                 });
}

Vec3 Reader::node_position(const YAML::Node& x, const std::string& p) {
  const Vec3 pos = vec3(x, p);
  for (int i = 0; i < 3; ++i) {
    const double c = pos[i];
    if (std::abs(c) > kMaxCoordinate)
      fail(x[i], item(p, static_cast<std::size_t>(i)),
           "coordinate " + short_number(c) + " m is out of range: coordinates must be within " +
               short_number(kMaxCoordinate) + " m of the origin (SI units: m)");
    if (std::abs(c) >= kWarnCoordinate && !warned_coordinates_) {
      warned_coordinates_ = true;
      warn(x[i], item(p, static_cast<std::size_t>(i)),
           "coordinate " + short_number(c) + " m: did you give mm? SI units are m");
    }
  }
  return pos;
}

void Reader::warn_about_units(const YAML::Node& m, const std::string& p, double E, double rho) {
  if (E < 1e6 && rho > 1000.0)
    warn(m["E"], p + ".E",
         "E = " + m["E"].Scalar() + " Pa with rho = " + m["rho"].Scalar() +
             " kg/m^3: did you give MPa? SI units are Pa (steel: E = 210e9 Pa)");
}

void Reader::read_beams(const YAML::Node& list) {
  expect_list(list, "beams", "a list of beams");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node b = list[i];
    std::string p = item("beams", i);
    expect_map(b, p, "a map {name, nodes, section, material, ...}");
    check_keys(b, p, {"name", "nodes", "section", "material", "elements", "up", "roll"});
    const std::string name = defined_name(b["name"].IsDefined() ? text(b["name"], p + ".name")
                                                                : "beam" + std::to_string(i + 1));
    if (!names.insert(name).second)
      fail(b["name"], p + ".name", "duplicate beam name '" + name + "'");
    const std::pair<int, int> ends = node_pair(required(b, "nodes", p), p + ".nodes");
    const int na = ends.first, nb = ends.second;
    const YAML::Node sn = required(b, "section", p);
    const std::string sname = text(sn, p + ".section");
    const auto sit = sections_.find(sname);
    if (sit == sections_.end())
      fail(sn, p + ".section",
           "unknown section '" + sname + "'" + suggestion(sname, section_names_));
    const YAML::Node mn = required(b, "material", p);
    const std::string mname = text(mn, p + ".material");
    const auto mit = materials_.find(mname);
    if (mit == materials_.end())
      fail(mn, p + ".material",
           "unknown material '" + mname + "'" + suggestion(mname, material_names_));
    int elements = 1;
    if (const YAML::Node e = b["elements"]; e.IsDefined()) {
      const long v = integer(e, p + ".elements");
      if (v < 1) fail(e, p + ".elements", "must be at least 1, got " + e.Scalar());
      if (v > kMaxElementsPerBeam)
        fail(e, p + ".elements",
             "at most " + std::to_string(kMaxElementsPerBeam) + " elements per beam, got " +
                 e.Scalar() + " (the stiffness matrix's conditioning degrades like n^4)");
      elements = static_cast<int>(v);
    }
    total_elements_ += elements;
    if (total_elements_ > kMaxElementsTotal)
      fail(b, p + ".elements",
           "more than " + std::to_string(kMaxElementsTotal) +
               " beam elements in the model (a solve needs about " +
               std::to_string(static_cast<long>(kBytesPerElement / 1e3)) +
               " kB per element: at least " + std::to_string(total_elements_) +
               " elements need about " +
               std::to_string(static_cast<long>(total_elements_ * kBytesPerElement / 1e9 + 0.5)) +
               " GB; the limit keeps a solve within about 8 GB)");
    BeamOrientation orientation;
    if (const YAML::Node u = b["up"]; u.IsDefined()) {
      orientation.up = turn(vec3(u, p + ".up"));
      if (orientation.up.norm() == 0.0) fail(u, p + ".up", "'up' has zero length");
    }
    if (const YAML::Node r = b["roll"]; r.IsDefined()) orientation.roll = number(r, p + ".roll");
    const Vec3 xa = model().nodes()[na].x, xb = model().nodes()[nb].x;
    if ((xb - xa).norm() <= 1e-12 * (1.0 + xa.norm()))
      fail(b["nodes"], p + ".nodes",
           "beam '" + name + "' has zero length (its nodes are at the same position)");
    guarded(b, p, [&] {
      return model().add_beam(name, na, nb, sit->second, mit->second, elements, orientation);
    });
  }
}

void Reader::read_bodies(const YAML::Node& list) {
  expect_list(list, "rigid_bodies", "a list of rigid bodies");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node b = list[i];
    const std::string p = item("rigid_bodies", i);
    expect_map(b, p, "a map {name, mass, com, inertia, nodes, fixed}");
    check_keys(b, p, {"name", "mass", "com", "inertia", "nodes", "fixed"});
    RigidBody body;
    body.name = defined_name(text(required(b, "name", p), p + ".name"));
    if (contains(body_names_, body.name))
      fail(b["name"], p + ".name", "duplicate rigid body name '" + body.name + "'");
    if (const YAML::Node f = b["fixed"]; f.IsDefined()) body.fixed = boolean(f, p + ".fixed");
    if (const YAML::Node n = b["nodes"]; n.IsDefined()) {
      expect_list(n, p + ".nodes", "a list of node names");
      std::set<int> seen;
      for (std::size_t k = 0; k < n.size(); ++k) {
        const int node = node_ref(n[k], item(p + ".nodes", k));
        if (!seen.insert(node).second)
          fail(n[k], item(p + ".nodes", k), "node '" + n[k].Scalar() + "' is listed twice");
        body.nodes.push_back(node);
      }
    }
    if (const YAML::Node m = b["mass"]; m.IsDefined()) {
      body.mass = non_negative(m, p + ".mass");
    } else if (!body.fixed) {
      fail(b, p + ".mass", "missing required key 'mass' (only fixed bodies may omit it)");
    }
    if (const YAML::Node c = b["com"]; c.IsDefined()) {
      body.com = place(vec3(c, p + ".com"));
    } else if (!body.nodes.empty()) {
      Vec3 sum = Vec3::Zero();
      for (int node : body.nodes) sum += model().nodes()[node].x;
      body.com = sum / static_cast<double>(body.nodes.size());
    } else {
      fail(b, p + ".com", "missing required key 'com' (a body without nodes needs its com)");
    }
    if (const YAML::Node in = b["inertia"]; in.IsDefined())
      body.inertia = turn(inertia(in, p + ".inertia"));
    guarded(b, p, [&] { return model().add_rigid_body(body); });
    body_names_.push_back(body.name);
  }
}

void Reader::read_supports(const YAML::Node& map) {
  expect_map(map, "supports", "a map of node names to restraints");
  for_each_named(
      map, "supports", "support",
      [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
        const std::string p = "supports." + name;
        const int node = node_ref(key, p);
        std::array<bool, 6> fixed{};
        if (v.IsScalar() && (v.Scalar() == "fixed" || v.Scalar() == "pinned")) {
          const bool all = v.Scalar() == "fixed";
          for (int d = 0; d < 6; ++d) fixed[d] = d < 3 || all;
        } else if (v.IsSequence() && v.size() == 6) {
          for (std::size_t d = 0; d < 6; ++d) {
            const long f = integer(v[d], item(p, d));
            if (f != 0 && f != 1) fail(v[d], item(p, d), "expected 0 or 1");
            fixed[d] = f == 1;
          }
          check_mask_turns(fixed, v, p);
        } else {
          fail(v, p,
               "expected fixed, pinned or [ux, uy, uz, rx, ry, rz] of 0/1, got " + describe(v));
        }
        guarded(key, p, [&] { model().add_support(node, fixed); });
      });
}

void Reader::read_masses(const YAML::Node& map) {
  expect_map(map, "masses", "a map of node names to {m, J}");
  for_each_named(map, "masses", "mass",
                 [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
                   const std::string p = "masses." + name;
                   const int node = node_ref(key, p);
                   expect_map(v, p, "a map {m, J}");
                   check_keys(v, p, {"m", "J"});
                   const double m = non_negative(required(v, "m", p), p + ".m");
                   Mat3 J = Mat3::Zero();
                   if (const YAML::Node jn = v["J"]; jn.IsDefined())
                     J = turn(inertia(jn, p + ".J"));
                   guarded(key, p, [&] { model().add_point_mass(node, m, J); });
                 });
}

void Reader::read_loads(const YAML::Node& list) {
  expect_list(list, "loads", "a list of load cases");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node l = list[i];
    const std::string p = item("loads", i);
    expect_map(l, p, "a map {name, forces, gravity}");
    check_keys(l, p, {"name", "forces", "gravity"});
    const std::string name = text(required(l, "name", p), p + ".name");
    LoadCase* lc = nullptr;
    for (LoadCase& c : pending_loads_)
      if (c.name == name) lc = &c;
    if (lc && !copy_) fail(l["name"], p + ".name", "duplicate load case name '" + name + "'");
    if (!lc) {
      // A repeat's case of a new name is created once, its copies' forces added to it.
      pending_loads_.push_back(LoadCase{});
      lc = &pending_loads_.back();
      lc->name = name;
    }
    if (const YAML::Node f = l["forces"]; f.IsDefined()) read_point_loads(f, p, *lc);
    if (const YAML::Node g = l["gravity"]; g.IsDefined()) {
      if (copy_)
        fail(g, p + ".gravity",
             "gravity is global: give it in the load case '" + name + "' outside the repeat");
      lc->gravity = vec3(g, p + ".gravity");
    }
  }
}

/// `forces: [{node | body, F, M}]` of a load case, added to `lc` (turned in a rotated copy).
void Reader::read_point_loads(const YAML::Node& f, const std::string& p, LoadCase& lc) {
  expect_list(f, p + ".forces", "a list of {node, F, M}");
  for (std::size_t k = 0; k < f.size(); ++k) {
    const YAML::Node e = f[k];
    const std::string fp = item(p + ".forces", k);
    expect_map(e, fp, "a map {node, F, M}");
    check_keys(e, fp, {"node", "body", "F", "M"});
    PointLoad pl;
    const YAML::Node nn = e["node"], bn = e["body"];
    if (nn.IsDefined() == bn.IsDefined())
      fail(e, fp + ".node", "give exactly one of 'node' or 'body'");
    pl.target =
        nn.IsDefined() ? owner_ref(nn, fp + ".node", false) : owner_ref(bn, fp + ".body", true);
    if (const YAML::Node F = e["F"]; F.IsDefined()) pl.F = turn(vec3(F, fp + ".F"));
    if (const YAML::Node M = e["M"]; M.IsDefined()) pl.M = turn(vec3(M, fp + ".M"));
    if (!e["F"].IsDefined() && !e["M"].IsDefined())
      fail(e, fp + ".F", "missing required key 'F' (or 'M')");
    lc.loads.push_back(pl);
  }
}

/// The load cases read (with the repeats' forces), added to the Model in file order.
void Reader::add_pending_loads(const YAML::Node& root) {
  const YAML::Node list = root["loads"];
  for (std::size_t i = 0; i < pending_loads_.size(); ++i) {
    const LoadCase& lc = pending_loads_[i];
    const YAML::Node at = list.IsDefined() && list.IsSequence() && i < list.size() ? list[i] : root;
    guarded(at, item("loads", i), [&] { return model().add_load_case(lc); });
    load_names_.push_back(lc.name);
  }
}

// ---- references -----------------------------------------------------------------------------
int Reader::node_ref(const YAML::Node& n, const std::string& key) {
  const std::string name = node_name(text(n, key));
  const auto i = model().find_node(name);
  if (!i) {
    std::string hint = suggestion(name, out_.user_nodes);
    if (hint.empty() && model().find_body(name)) hint = " ('" + name + "' is a rigid body)";
    fail(n, key, "unknown node '" + name + "'" + hint);
  }
  return *i;
}
DofOwner Reader::owner_ref(const YAML::Node& n, const std::string& key, bool body_only) {
  const std::string name = text(n, key);
  if (!body_only) {
    if (const auto i = model().find_node(node_name(name))) return DofOwner::node(*i);
  }
  if (const auto b = model().find_body(body_name(name))) return DofOwner::body(*b);
  Names all = body_names_;
  if (!body_only) all.insert(all.end(), out_.user_nodes.begin(), out_.user_nodes.end());
  fail(n, key,
       std::string("unknown ") + (body_only ? "rigid body" : "node or rigid body") + " '" + name +
           "'" + suggestion(name, all));
}
/// Two distinct node references.
std::pair<int, int> Reader::node_pair(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2)
    fail(n, key, "expected a list of 2 node names, got " + describe(n));
  const int a = node_ref(n[0], item(key, 0));
  const int b = node_ref(n[1], item(key, 1));
  if (a == b) fail(n, key, "the two nodes must differ, got '" + n[0].Scalar() + "' twice");
  return {a, b};
}

}  // namespace pkmfe::detail
