#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/io/input/sha256.hpp>
#include <pkmfe/io/input/trajectory_yaml.hpp>
#include <set>
#include <tuple>
#include <utility>

namespace pkmfe {

const char* formulation_name(Formulation f) { return f == Formulation::seed ? "seed" : "exact"; }

const char* mass_model_name(MassModel m) {
  switch (m) {
    case MassModel::lumped:
      return "lumped";
    case MassModel::lumped_translational:
      return "lumped_translational";
    default:
      return "consistent";
  }
}

const char* beam_theory_name(BeamTheory b) {
  return b == BeamTheory::timoshenko ? "timoshenko" : "euler-bernoulli";
}

const char* transient_method_name(TransientMethod m) {
  switch (m) {
    case TransientMethod::cvode:
      return "cvode";
    case TransientMethod::modal:
      return "modal";
    default:
      return "ida";
  }
}

int edit_distance(const std::string& a, const std::string& b) {
  // Optimal string alignment (Levenshtein plus adjacent transpositions: "roh" -> "rho" is 1).
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

namespace {

using Names = std::vector<std::string>;

/// " (did you mean 'x'?)" for the closest candidate within a plausible edit distance, or "".
std::string suggestion(const std::string& word, const Names& candidates) {
  int best = 1 << 30;
  std::string best_name;
  for (const auto& c : candidates) {
    const int d = edit_distance(word, c);
    if (d < best) {
      best = d;
      best_name = c;
    }
  }
  const int len = static_cast<int>(word.size());
  const int limit = std::max(1, len / 3);
  if (best_name.empty() || best > limit || best >= len) return "";
  return " (did you mean '" + best_name + "'?)";
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string quoted_excerpt(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out.push_back(c == '\n' || c == '\r' ? ' ' : c);
  if (s.size() > 40) out += "...";
  return "'" + out + "'";
}

std::string describe(const YAML::Node& n) {
  if (!n.IsDefined()) return "nothing";
  switch (n.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Scalar:
      return quoted_excerpt(n.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string item(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

bool contains(const Names& names, const std::string& s) {
  return std::find(names.begin(), names.end(), s) != names.end();
}

std::string list_names(const Names& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// One line: newlines in nested messages would break the "FILE:LINE: KEY: what" contract.
std::string one_line(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) c = ' ';
  }
  return s;
}

/// A user's key as it appears in a key path: one line, at most 40 characters.
std::string clean_key(const std::string& k) {
  std::string s = one_line(k.substr(0, 40));
  if (k.size() > 40) s += "...";
  return s;
}

/// The reader proper: a Model under construction plus the bookkeeping for messages.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  ModelFile read(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
      const std::string col =
          e.mark.column >= 0 ? " (column " + std::to_string(e.mark.column + 1) + ")" : "";
      throw InputError(file_ + ":" + std::to_string(line) +
                       ": yaml: malformed YAML: " + one_line(e.msg) + col);
    }
    try {
      read_root(root);
    } catch (const YAML::Exception& e) {
      // Backstop: yaml-cpp conversion errors that the checks above did not anticipate.
      const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
      throw InputError(file_ + ":" + std::to_string(line) + ": yaml: " + one_line(e.msg));
    }
    out_.source = file_;
    out_.sha256 = sha256_hex(text);
    return std::move(out_);
  }

 private:
  std::string file_;
  ModelFile out_;
  std::map<std::string, Material> materials_;
  std::map<std::string, Section> sections_;
  Names material_names_, section_names_, body_names_, load_names_;
  long total_elements_ = 0;
  bool has_trajectory_ = false;  ///< a family file's `trajectory` was read (before `analysis`)
  double move_duration_ = 0.0;   ///< its duration, s

  Model& model() { return out_.model; }

  // ---- messages -----------------------------------------------------------------------------
  std::string where(const YAML::Node& at, const std::string& key) const {
    int line = 1;
    if (at.IsDefined()) {
      const YAML::Mark m = at.Mark();
      if (m.line >= 0) line = m.line + 1;
    }
    return file_ + ":" + std::to_string(line) + ": " + key;
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    throw InputError(one_line(where(at, key) + ": " + what));
  }
  void warn(const YAML::Node& at, const std::string& key, const std::string& what) {
    out_.warnings.push_back(where(at, key) + ": " + what);
  }
  /// Runs f and prefixes its InputError (from the Model's own validation) with the location.
  template <class F>
  auto guarded(const YAML::Node& at, const std::string& key, F&& f) -> decltype(f()) {
    try {
      return f();
    } catch (const InputError& e) {
      fail(at, key, e.what());
    }
  }

  // ---- structure ----------------------------------------------------------------------------
  void expect_map(const YAML::Node& n, const std::string& key, const std::string& what) const {
    if (!n.IsMap()) fail(n, key, "expected " + what + ", got " + describe(n));
  }
  void expect_list(const YAML::Node& n, const std::string& key, const std::string& what) const {
    if (!n.IsSequence()) fail(n, key, "expected " + what + ", got " + describe(n));
  }

  /// Checks the keys of a map: plain scalar keys, no duplicates, none unknown (with a "did you
  /// mean"), and those of the contract that are not implemented yet named as such.
  void check_keys(const YAML::Node& map, const std::string& path, const Names& allowed,
                  const Names& later = {}) const {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) fail(key, path, "a key must be a plain name, got " + describe(key));
      const std::string k = key.Scalar();
      const std::string kp = join(path, clean_key(k));
      if (!seen.insert(k).second) fail(key, kp, "duplicate key '" + clean_key(k) + "'");
      if (contains(later, k))
        fail(key, kp, "'" + k + "' is part of the model format but not implemented yet");
      if (!contains(allowed, k)) {
        std::string hint = suggestion(k, allowed);
        if (hint.empty()) hint = " (expected one of: " + list_names(allowed) + ")";
        fail(key, kp, "unknown key '" + clean_key(k) + "'" + hint);
      }
    }
  }

  /// Iterates a map of user names (materials, nodes, ...), rejecting bad and duplicate names.
  template <class F>
  void for_each_named(const YAML::Node& map, const std::string& path, const std::string& kind,
                      F&& f) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar() || key.Scalar().empty())
        fail(key, path, "expected a " + kind + " name, got " + describe(key));
      const std::string name = key.Scalar();
      if (!seen.insert(name).second)
        fail(key, join(path, name), "duplicate " + kind + " name '" + name + "'");
      f(name, key, it->second);
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& key,
                      const std::string& path) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) fail(map, join(path, key), "missing required key '" + key + "'");
    return n;
  }

  // ---- scalars ------------------------------------------------------------------------------
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number, got " + describe(n));
    const std::string& s = n.Scalar();
    std::string low;
    for (char c : s) low.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (low == ".nan" || low == ".inf" || low == "+.inf" || low == "-.inf")
      fail(n, key, "must be a finite number, got '" + s + "'");
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
      fail(n, key, "expected a number, got " + describe(n));
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) fail(n, key, "expected a number, got " + describe(n));
    if (!std::isfinite(v)) fail(n, key, "must be a finite number, got '" + s + "'");
    return v;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(n, key, "must be positive, got " + n.Scalar());
    return v;
  }
  double non_negative(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v >= 0.0)) fail(n, key, "must not be negative, got " + n.Scalar());
    return v;
  }
  long integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected an integer, got " + describe(n));
    const std::string& s = n.Scalar();
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0])))
      fail(n, key, "expected an integer, got " + describe(n));
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end != s.c_str() + s.size()) fail(n, key, "expected an integer, got " + describe(n));
    if (errno == ERANGE || v > 1000000000LL || v < -1000000000LL)
      fail(n, key, "integer out of range: " + s);
    return static_cast<long>(v);
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
      fail(n, key, "expected true or false, got " + describe(n));
    return b;
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "expected a name, got " + describe(n));
    return n.Scalar();
  }
  /// One of `choices`, with a suggestion otherwise.
  std::string choice(const YAML::Node& n, const std::string& key, const Names& choices) const {
    const std::string s = text(n, key);
    if (!contains(choices, s)) {
      std::string hint = suggestion(s, choices);
      if (hint.empty()) hint = " (expected one of: " + list_names(choices) + ")";
      fail(n, key, "unknown value '" + s + "'" + hint);
    }
    return s;
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key,
                              std::size_t count) const {
    const std::string what = "a list of " + std::to_string(count) + " numbers";
    if (!n.IsSequence()) fail(n, key, "expected " + what + ", got " + describe(n));
    if (n.size() != count) fail(n, key, "expected " + what + ", got " + describe(n));
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i) v.push_back(number(n[i], item(key, i)));
    return v;
  }
  Vec3 vec3(const YAML::Node& n, const std::string& key) const {
    const auto v = numbers(n, key, 3);
    return Vec3(v[0], v[1], v[2]);
  }
  /// Inertia: [Ixx, Iyy, Izz] (principal, global axes) or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz];
  /// symmetric positive semi-definite.
  Mat3 inertia(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || (n.size() != 3 && n.size() != 6))
      fail(n, key,
           "expected [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], got " + describe(n));
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) v.push_back(number(n[i], item(key, i)));
    if (v.size() == 3) v.insert(v.end(), {0.0, 0.0, 0.0});
    const Mat3 I = inertia_tensor(v[0], v[1], v[2], v[3], v[4], v[5]);
    check_psd(I, n, key, "inertia");
    return I;
  }
  template <class M>
  void check_psd(const M& A, const YAML::Node& n, const std::string& key,
                 const std::string& what) const {
    const MatX dense = A;
    Eigen::SelfAdjointEigenSolver<MatX> es(dense);
    const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
    if (es.info() != Eigen::Success || es.eigenvalues().minCoeff() < -1e-12 * scale)
      fail(n, key, what + " must be positive semi-definite");
  }

  // ---- references ---------------------------------------------------------------------------
  int node_ref(const YAML::Node& n, const std::string& key) {
    const std::string name = text(n, key);
    const auto i = model().find_node(name);
    if (!i) {
      std::string hint = suggestion(name, out_.user_nodes);
      if (hint.empty() && model().find_body(name)) hint = " ('" + name + "' is a rigid body)";
      fail(n, key, "unknown node '" + name + "'" + hint);
    }
    return *i;
  }
  DofOwner owner_ref(const YAML::Node& n, const std::string& key, bool body_only) {
    const std::string name = text(n, key);
    if (!body_only) {
      if (const auto i = model().find_node(name)) return DofOwner::node(*i);
    }
    if (const auto b = model().find_body(name)) return DofOwner::body(*b);
    Names all = body_names_;
    if (!body_only) all.insert(all.end(), out_.user_nodes.begin(), out_.user_nodes.end());
    fail(n, key,
         std::string("unknown ") + (body_only ? "rigid body" : "node or rigid body") + " '" + name +
             "'" + suggestion(name, all));
  }
  /// Two distinct node references.
  std::pair<int, int> node_pair(const YAML::Node& n, const std::string& key) {
    if (!n.IsSequence() || n.size() != 2)
      fail(n, key, "expected a list of 2 node names, got " + describe(n));
    const int a = node_ref(n[0], item(key, 0));
    const int b = node_ref(n[1], item(key, 1));
    if (a == b) fail(n, key, "the two nodes must differ, got '" + n[0].Scalar() + "' twice");
    return {a, b};
  }

  // ---- sections of the file -----------------------------------------------------------------
  void read_root(const YAML::Node& root) {
    if (!root.IsMap())
      fail(root, "pkmfe",
           "a model file is a map with at least the key 'pkmfe: 1', got " + describe(root));
    const YAML::Node version = root["pkmfe"];
    if (!version.IsDefined())
      fail(root, "pkmfe", "missing required key 'pkmfe' (the format version, 'pkmfe: 1')");
    const long v = integer(version, "pkmfe");
    if (v != 1)
      fail(version, "pkmfe",
           "unsupported format version " + std::to_string(v) + " (this pkmfe reads version 1)");
    if (root["family"].IsDefined()) {
      read_family_file(root);
      return;
    }
    for (const char* k : {"parameters", "pose", "sweep", "trajectory"})
      for (auto it = root.begin(); it != root.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == k)
          fail(it->first, k,
               std::string("'") + k +
                   "' belongs to a family file: add 'family: NAME' and drop nodes, beams, ... "
                   "(docs/model-format.md)");
    check_keys(root, "",
               {"pkmfe", "name", "description", "materials", "sections", "nodes", "beams",
                "rigid_bodies", "joints", "springs", "supports", "masses", "loads", "analysis"});

    if (const YAML::Node n = root["name"]; n.IsDefined()) {
      model().name = text(n, "name");
    } else {
      model().name = std::filesystem::path(file_).stem().string();
    }
    if (const YAML::Node n = root["description"]; n.IsDefined() && !n.IsScalar())
      fail(n, "description", "expected text, got " + describe(n));

    if (const YAML::Node n = root["materials"]; n.IsDefined()) read_materials(n);
    if (const YAML::Node n = root["sections"]; n.IsDefined()) read_sections(n);
    const YAML::Node nodes = required(root, "nodes", "");
    read_nodes(nodes);
    if (const YAML::Node n = root["beams"]; n.IsDefined()) read_beams(n);
    if (const YAML::Node n = root["rigid_bodies"]; n.IsDefined()) read_bodies(n);
    if (const YAML::Node n = root["joints"]; n.IsDefined()) read_joints(n);
    if (const YAML::Node n = root["springs"]; n.IsDefined()) read_springs(n);
    if (const YAML::Node n = root["supports"]; n.IsDefined()) read_supports(n);
    if (const YAML::Node n = root["masses"]; n.IsDefined()) read_masses(n);
    if (const YAML::Node n = root["loads"]; n.IsDefined()) read_loads(n);
    if (const YAML::Node n = root["analysis"]; n.IsDefined()) read_analysis(n);
    guarded(root, "model", [&] { model().validate(); });
  }

  // ---- family files ------------------------------------------------------------------------
  /// `family: NAME`, `parameters: {name: value}`, `pose: {position, rotation_z | rpy}`,
  /// `analysis` and `sweep: {x, y, z: [min, max, step], rotation_z: value or list}`.
  void read_family_file(const YAML::Node& root) {
    check_keys(root, "",
               {"pkmfe", "name", "description", "family", "parameters", "pose", "analysis", "sweep",
                "trajectory"});
    FamilySpec spec;
    const YAML::Node fn = root["family"];
    const std::string fname = text(fn, "family");
    spec.family =
        guarded(fn, "family", [&] { return std::shared_ptr<Family>(make_family(fname)); });
    if (const YAML::Node ps = root["parameters"]; ps.IsDefined() && !ps.IsNull()) {
      expect_map(ps, "parameters", "a map of parameter names to numbers");
      Names known;
      for (const auto& q : spec.family->parameters()) known.push_back(q.name);
      for_each_named(ps, "parameters", "parameter",
                     [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
                       const std::string kp = "parameters." + name;
                       if (!contains(known, name))
                         fail(key, kp,
                              "unknown parameter '" + name + "' of family '" + fname + "'" +
                                  suggestion(name, known));
                       const double value = number(v, kp);
                       guarded(v, kp, [&] { spec.family->set_parameter(name, value); });
                     });
    }
    spec.pose = spec.family->home_pose();
    if (const YAML::Node pn = root["pose"]; pn.IsDefined()) {
      expect_map(pn, "pose", "a map {position: [x, y, z], rotation_z: rad} or {..., rpy: [...]}");
      check_keys(pn, "pose", {"position", "rotation_z", "rpy"});
      Vec3 pos = spec.pose.position;
      if (const YAML::Node x = pn["position"]; x.IsDefined()) pos = vec3(x, "pose.position");
      if (pn["rotation_z"].IsDefined() && pn["rpy"].IsDefined())
        fail(pn, "pose.rpy", "give either rotation_z or rpy, not both");
      if (const YAML::Node r = pn["rotation_z"]; r.IsDefined()) {
        spec.pose = Pose::from_rotation_z(pos, number(r, "pose.rotation_z"));
      } else if (const YAML::Node r = pn["rpy"]; r.IsDefined()) {
        const Vec3 a = vec3(r, "pose.rpy");
        spec.pose = Pose::from_rpy(pos, a.x(), a.y(), a.z());
      } else {
        spec.pose.position = pos;
      }
    }
    model() = guarded(root["pose"].IsDefined() ? root["pose"] : fn, "pose",
                      [&] { return spec.family->build(spec.pose); });
    if (const YAML::Node n = root["name"]; n.IsDefined()) model().name = text(n, "name");
    if (model().name.empty()) model().name = fname;
    for (const auto& lc : model().load_cases()) load_names_.push_back(lc.name);
    for (const auto& b : model().bodies()) body_names_.push_back(b.name);
    if (const YAML::Node sw = root["sweep"]; sw.IsDefined()) {
      expect_map(sw, "sweep", "a map {x, y, z: [min, max, step], rotation_z}");
      check_keys(sw, "sweep", {"x", "y", "z", "rotation_z"});
      auto range = [&](const char* k, double centre) {
        SweepRange r{centre, centre, 1.0};
        if (const YAML::Node v = sw[k]; v.IsDefined()) {
          const std::string kp = std::string("sweep.") + k;
          if (!v.IsSequence() || v.size() != 3)
            fail(v, kp, "expected [min, max, step], got " + describe(v));
          r = {number(v[0], item(kp, 0)), number(v[1], item(kp, 1)), number(v[2], item(kp, 2))};
        }
        return r;
      };
      spec.sweep.x = range("x", spec.pose.position.x());
      spec.sweep.y = range("y", spec.pose.position.y());
      spec.sweep.z = range("z", spec.pose.position.z());
      if (const YAML::Node r = sw["rotation_z"]; r.IsDefined()) {
        spec.sweep.rotations_z.clear();
        if (r.IsSequence()) {
          for (std::size_t k = 0; k < r.size(); ++k)
            spec.sweep.rotations_z.push_back(number(r[k], item("sweep.rotation_z", k)));
        } else {
          spec.sweep.rotations_z.push_back(number(r, "sweep.rotation_z"));
        }
      } else {
        spec.sweep.rotations_z = {spec.pose.rotation_z()};
      }
      spec.sweep.orientation = Mat3::Identity();
      guarded(sw, "sweep", [&] { spec.sweep.validate(); });
      if (spec.sweep.size() > 1000000) fail(sw, "sweep", "more than 1,000,000 poses");
      spec.has_sweep = true;
    }
    if (const YAML::Node tn = root["trajectory"]; tn.IsDefined()) read_trajectory_block(tn, spec);
    if (const YAML::Node n = root["analysis"]; n.IsDefined()) read_analysis(n);
    if (spec.trajectory) {
      TransientSettings& ts = out_.analysis.transient;
      ts.trajectory = true;
      ts.move_duration = move_duration_;
      if (!out_.analysis.has_transient) {
        // No analysis.transient: `pkmfe simulate` follows the trajectory with the defaults.
        ts.where = spec.trajectory_where;
        ts.modes_where = ts.where;
        ts.t_end = move_duration_ + ts.settle_window;
      }
    }
    out_.family = std::move(spec);
  }

  // ---- trajectory (family files) -------------------------------------------------------------
  /// `trajectory: {type, to, ..., law, ...}` (docs/trajectories.md): the keys, names and
  /// numbers are checked here (with suggestions), the rest by read_trajectory(); then every
  /// pose on the way must be reachable.
  void read_trajectory_block(const YAML::Node& n, FamilySpec& spec) {
    const std::string p = "trajectory";
    expect_map(
        n, p,
        "a map {type: line|circle|butterfly, law: trapezoid|scurve|kane|constant_speed, ...}");
    check_keys(n, p,
               {"type", "to", "radius", "normal", "start_angle", "turns", "size", "centre", "law",
                "duration", "vmax", "amax", "jmax"});
    if (const YAML::Node t = n["type"]; t.IsDefined())
      choice(t, p + ".type", {"line", "circle", "butterfly"});
    if (const YAML::Node l = n["law"]; l.IsDefined())
      choice(l, p + ".law", {"trapezoid", "scurve", "kane", "constant_speed"});
    if (const YAML::Node to = n["to"]; to.IsDefined()) {
      const std::string tp = p + ".to";
      expect_map(to, tp, "a map {position: [x, y, z], rotation_z: rad} or {..., rpy: [...]}");
      check_keys(to, tp, {"position", "rotation_z", "rpy"});
      if (const YAML::Node x = to["position"]; x.IsDefined()) vec3(x, tp + ".position");
      if (const YAML::Node x = to["rotation_z"]; x.IsDefined()) number(x, tp + ".rotation_z");
      if (const YAML::Node x = to["rpy"]; x.IsDefined()) vec3(x, tp + ".rpy");
    }
    for (const char* k :
         {"radius", "start_angle", "turns", "size", "duration", "vmax", "amax", "jmax"})
      if (const YAML::Node x = n[k]; x.IsDefined()) number(x, p + "." + k);
    for (const char* k : {"normal", "centre"})
      if (const YAML::Node x = n[k]; x.IsDefined()) vec3(x, p + "." + k);
    // Types are right: the spec, its consistency and the path (errors at the line of the key).
    std::unique_ptr<Trajectory> traj = read_trajectory(n, file_, spec.pose);
    const double T = traj->duration();
    const Family& fam = *spec.family;
    auto pose_text = [&](const Pose& q) {
      const Vec3 x = q.position;
      std::string r = "position [" + short_number(x.x()) + ", " + short_number(x.y()) + ", " +
                      short_number(x.z()) + "] m, ";
      if (fam.dof() < 6) {
        r += "rotation_z " + short_number(q.rotation_z()) + " rad";
      } else {
        const Vec3 a = q.rpy();
        r += "rpy [" + short_number(a.x()) + ", " + short_number(a.y()) + ", " +
             short_number(a.z()) + "] rad";
      }
      return r;
    };
    // The end first (the usual mistake), then the way there.
    const Pose end = traj->at(T).pose;
    if (const IkResult ik = fam.inverse_kinematics(end); !ik.reachable) {
      const YAML::Node to = n["to"];
      fail(to.IsDefined() ? to : n, to.IsDefined() ? p + ".to" : p,
           "the end pose (t = " + short_number(T) + " s: " + pose_text(end) +
               ") is unreachable: " + ik.reason);
    }
    const int samples = 400;
    for (int k = 1; k < samples && T > 0.0; ++k) {
      const double t = T * k / samples;
      const Pose q = traj->at(t).pose;
      if (const IkResult ik = fam.inverse_kinematics(q); !ik.reachable)
        fail(n, p,
             "the pose at t = " + short_number(t) + " s (" + pose_text(q) +
                 ") is unreachable: " + ik.reason);
    }
    move_duration_ = T;
    has_trajectory_ = true;
    spec.trajectory = std::move(traj);
    spec.trajectory_where = where(n, p);
  }

  void read_materials(const YAML::Node& map) {
    expect_map(map, "materials", "a map of material names to {E, G or nu, rho}");
    for_each_named(map, "materials", "material",
                   [&](const std::string& name, const YAML::Node& key, const YAML::Node& m) {
                     const std::string p = "materials." + name;
                     expect_map(m, p, "a map {E, G or nu, rho}");
                     check_keys(m, p, {"E", "G", "nu", "rho"});
                     const double E = positive(required(m, "E", p), p + ".E");
                     const double rho = positive(required(m, "rho", p), p + ".rho");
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

  void read_sections(const YAML::Node& map) {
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

  void read_nodes(const YAML::Node& map) {
    expect_map(map, "nodes", "a map of node names to positions [x, y, z]");
    for_each_named(map, "nodes", "node",
                   [&](const std::string& name, const YAML::Node& key, const YAML::Node& x) {
                     const std::string p = "nodes." + name;
                     const Vec3 pos = vec3(x, p);
                     guarded(key, p, [&] { return model().add_node(name, pos); });
                     out_.user_nodes.push_back(name);
                   });
  }

  void read_beams(const YAML::Node& list) {
    expect_list(list, "beams", "a list of beams");
    std::set<std::string> names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node b = list[i];
      std::string p = item("beams", i);
      expect_map(b, p, "a map {name, nodes, section, material, ...}");
      check_keys(b, p, {"name", "nodes", "section", "material", "elements", "up", "roll"});
      const std::string name =
          b["name"].IsDefined() ? text(b["name"], p + ".name") : "beam" + std::to_string(i + 1);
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
             "more than " + std::to_string(kMaxElementsTotal) + " beam elements in the model");
      BeamOrientation orientation;
      if (const YAML::Node u = b["up"]; u.IsDefined()) {
        orientation.up = vec3(u, p + ".up");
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

  void read_bodies(const YAML::Node& list) {
    expect_list(list, "rigid_bodies", "a list of rigid bodies");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node b = list[i];
      const std::string p = item("rigid_bodies", i);
      expect_map(b, p, "a map {name, mass, com, inertia, nodes, fixed}");
      check_keys(b, p, {"name", "mass", "com", "inertia", "nodes", "fixed"});
      RigidBody body;
      body.name = text(required(b, "name", p), p + ".name");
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
        body.com = vec3(c, p + ".com");
      } else if (!body.nodes.empty()) {
        Vec3 sum = Vec3::Zero();
        for (int node : body.nodes) sum += model().nodes()[node].x;
        body.com = sum / static_cast<double>(body.nodes.size());
      } else {
        fail(b, p + ".com", "missing required key 'com' (a body without nodes needs its com)");
      }
      if (const YAML::Node in = b["inertia"]; in.IsDefined())
        body.inertia = inertia(in, p + ".inertia");
      guarded(b, p, [&] { return model().add_rigid_body(body); });
      body_names_.push_back(body.name);
    }
  }

  /// Parses one actuation value: passive | locked | {stiffness: k}; returns k (0 otherwise).
  Actuation actuation_value(const YAML::Node& n, const std::string& key, double& k) const {
    k = 0.0;
    if (n.IsMap()) {
      check_keys(n, key, {"stiffness"});
      k = positive(required(n, "stiffness", key), key + ".stiffness");
      return Actuation::elastic;
    }
    if (!n.IsScalar())
      fail(n, key, "expected passive, locked or {stiffness: k}, got " + describe(n));
    const std::string s = choice(n, key, {"passive", "locked"});
    return s == "locked" ? Actuation::locked : Actuation::passive;
  }

  void read_joint_mass(const YAML::Node& n, const std::string& p, JointMass& a, JointMass& b) {
    expect_map(n, p, "a map {left: {m, J}, right: {m, J}}");
    check_keys(n, p, {"left", "right"});
    auto side = [&](const char* k, JointMass& jm) {
      const YAML::Node s = n[k];
      if (!s.IsDefined()) return;
      const std::string sp = join(p, k);
      expect_map(s, sp, "a map {m, J}");
      check_keys(s, sp, {"m", "J"});
      jm.m = non_negative(required(s, "m", sp), sp + ".m");
      if (const YAML::Node J = s["J"]; J.IsDefined()) jm.J = inertia(J, sp + ".J");
    };
    side("left", a);
    side("right", b);
  }

  void read_joints(const YAML::Node& list) {
    expect_list(list, "joints", "a list of joints");
    Names type_names;
    for (JointType t :
         {JointType::fixed, JointType::revolute, JointType::prismatic, JointType::cylindrical,
          JointType::universal, JointType::spherical, JointType::planar, JointType::flexure})
      type_names.push_back(to_string(t));
    Names joint_names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node j = list[i];
      const std::string p = item("joints", i);
      expect_map(j, p, "a map {name, type, nodes, ...}");
      check_keys(
          j, p,
          {"name", "type", "nodes", "axis", "axes", "actuation", "stiffness", "real", "mass"});
      Joint joint;
      joint.name = text(required(j, "name", p), p + ".name");
      if (contains(joint_names, joint.name))
        fail(j["name"], p + ".name", "duplicate joint name '" + joint.name + "'");
      const YAML::Node tn = required(j, "type", p);
      joint_type_from_string(choice(tn, p + ".type", type_names), joint.type);
      const bool flexure = joint.type == JointType::flexure;
      if (const YAML::Node r = j["real"]; r.IsDefined()) {
        if (!flexure) fail(r, p + ".real", "only flexure joints take 'real'");
        joint.flexure_real = boolean(r, p + ".real");
      }
      const YAML::Node nn = required(j, "nodes", p);
      std::tie(joint.node_a, joint.node_b) = node_pair(nn, p + ".nodes");
      const Vec3 xa = model().nodes()[joint.node_a].x, xb = model().nodes()[joint.node_b].x;
      if ((xa - xb).norm() > 1e-9 * (1.0 + xa.norm()))
        fail(nn, p + ".nodes",
             "joint '" + joint.name + "' connects nodes that do not coincide (distance " +
                 short_number((xa - xb).norm()) + " m)");

      // Axes.
      const YAML::Node axis = j["axis"], axes = j["axes"];
      if (axis.IsDefined() && axes.IsDefined()) fail(axes, p + ".axes", "give axis or axes");
      std::vector<YAML::Node> axis_nodes;
      std::vector<std::string> axis_keys;
      if (axis.IsDefined()) {
        axis_nodes.push_back(axis);
        axis_keys.push_back(p + ".axis");
      } else if (axes.IsDefined()) {
        expect_list(axes, p + ".axes", "a list of axes [[x, y, z], ...]");
        for (std::size_t k = 0; k < axes.size(); ++k) {
          axis_nodes.push_back(axes[k]);
          axis_keys.push_back(item(p + ".axes", k));
        }
      }
      const int need =
          joint.flexure_real ? static_cast<int>(axis_nodes.size()) : joint_axis_count(joint.type);
      if (joint.flexure_real && need > 1)
        fail(axes, p + ".axes", "a real flexure takes at most one axis");
      if (static_cast<int>(axis_nodes.size()) != need) {
        const std::string tname = to_string(joint.type);
        if (need == 0)
          fail(axis.IsDefined() ? axis : axes, axis.IsDefined() ? p + ".axis" : p + ".axes",
               "a " + tname + " joint takes no axis");
        fail(axes.IsDefined() ? axes : j, need == 1 ? p + ".axis" : p + ".axes",
             "a " + tname + " joint needs " +
                 (need == 1 ? std::string("one axis ('axis: [x, y, z]')")
                            : std::to_string(need) + " axes ('axes: [[x, y, z], [x, y, z]]')") +
                 ", got " + std::to_string(axis_nodes.size()));
      }
      for (std::size_t k = 0; k < axis_nodes.size(); ++k) {
        const Vec3 a = vec3(axis_nodes[k], axis_keys[k]);
        if (a.norm() < 1e-12) fail(axis_nodes[k], axis_keys[k], "joint axis has zero length");
        joint.axes.push_back(a);
      }
      if (joint.type == JointType::universal &&
          joint.axes[0].normalized().cross(joint.axes[1].normalized()).norm() < 1e-6)
        fail(axes, p + ".axes", "universal joint axes are parallel");
      const int m =
          static_cast<int>(guarded(j, p, [&] {
                             return joint_matrix(joint.type, joint.axes, joint.flexure_real,
                                                 "joint '" + joint.name + "'");
                           }).cols());

      // Stiffness: flexure only.
      MatX K = MatX::Zero(m, m);
      bool has_stiffness = false;
      if (const YAML::Node s = j["stiffness"]; s.IsDefined()) {
        if (!flexure)
          fail(s, p + ".stiffness",
               "only flexure joints take 'stiffness'; for an elastic actuator or transmission "
               "use 'actuation: {stiffness: k}'");
        if (!joint.flexure_real) {
          K(0, 0) = non_negative(s, p + ".stiffness");
        } else if (s.IsSequence() && s.size() == 6 && s[0].IsScalar()) {
          const auto d = numbers(s, p + ".stiffness", 6);
          for (int k = 0; k < 6; ++k) {
            if (d[k] < 0.0) fail(s[k], item(p + ".stiffness", k), "must not be negative");
            K(k, k) = d[k];
          }
        } else if (s.IsSequence() && s.size() == 6) {
          for (int r = 0; r < 6; ++r) {
            const auto row = numbers(s[r], item(p + ".stiffness", r), 6);
            for (int c = 0; c < 6; ++c) K(r, c) = row[c];
          }
          if (!K.isApprox(K.transpose(), 1e-12) &&
              (K - K.transpose()).cwiseAbs().maxCoeff() > 1e-12 * K.cwiseAbs().maxCoeff())
            fail(s, p + ".stiffness", "the 6x6 stiffness must be symmetric");
          check_psd(K, s, p + ".stiffness", "the 6x6 stiffness");
        } else {
          fail(s, p + ".stiffness",
               "a real flexure takes a 6x6 stiffness (list of 6 rows) or its diagonal (6 "
               "numbers), got " +
                   describe(s));
        }
        has_stiffness = true;
      } else if (flexure) {
        fail(j, p + ".stiffness",
             "missing required key 'stiffness' (a flexure's stiffness, N m/rad; 6x6 if real)");
      }

      // Actuation.
      if (const YAML::Node a = j["actuation"]; a.IsDefined()) {
        const std::string ap = p + ".actuation";
        std::vector<Actuation> act;
        std::vector<double> ks;
        if (a.IsSequence()) {
          if (static_cast<int>(a.size()) != m)
            fail(a, ap,
                 "a list of actuations needs one per joint coordinate (" + std::to_string(m) +
                     " for this " + to_string(joint.type) + " joint), got " +
                     std::to_string(a.size()));
          for (std::size_t k = 0; k < a.size(); ++k) {
            double kk = 0.0;
            act.push_back(actuation_value(a[k], item(ap, k), kk));
            ks.push_back(kk);
          }
        } else {
          double kk = 0.0;
          const Actuation v = actuation_value(a, ap, kk);
          if (m == 0 && v != Actuation::passive)
            fail(a, ap, "a fixed joint has no coordinate to actuate");
          act.assign(m, v);
          ks.assign(m, kk);
        }
        joint.actuation = act;
        if (std::find(act.begin(), act.end(), Actuation::elastic) != act.end())
          joint.actuator_stiffness = ks;
      }
      if (has_stiffness) joint.stiffness = K;
      if (const YAML::Node ms = j["mass"]; ms.IsDefined())
        read_joint_mass(ms, p + ".mass", joint.mass_a, joint.mass_b);
      guarded(j, p, [&] { return model().add_joint(joint); });
      joint_names.push_back(joint.name);
    }
  }

  void read_springs(const YAML::Node& list) {
    expect_list(list, "springs", "a list of springs");
    Names names;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node s = list[i];
      const std::string p = item("springs", i);
      expect_map(s, p, "a map {name, nodes, stiffness, axis}");
      check_keys(s, p, {"name", "nodes", "stiffness", "axis"});
      Spring spring;
      spring.name = text(required(s, "name", p), p + ".name");
      if (contains(names, spring.name))
        fail(s["name"], p + ".name", "duplicate spring name '" + spring.name + "'");
      const YAML::Node nn = required(s, "nodes", p);
      if (!nn.IsSequence() || nn.size() < 1 || nn.size() > 2)
        fail(nn, p + ".nodes",
             "expected [node] (to ground) or [node_a, node_b], got " + describe(nn));
      spring.node_a = node_ref(nn[0], p + ".nodes[0]");
      if (nn.size() == 2) {
        spring.node_b = node_ref(nn[1], p + ".nodes[1]");
        if (spring.node_b == spring.node_a) fail(nn, p + ".nodes", "the two nodes must differ");
      }
      const YAML::Node k = required(s, "stiffness", p);
      const std::string kp = p + ".stiffness";
      if (const YAML::Node ax = s["axis"]; ax.IsDefined()) {
        Vec3 n = vec3(ax, p + ".axis");
        if (n.norm() < 1e-12) fail(ax, p + ".axis", "spring axis has zero length");
        n.normalize();
        spring.k.block<3, 3>(0, 0) = positive(k, kp) * n * n.transpose();
      } else if (k.IsSequence() && k.size() == 6 && k[0].IsScalar()) {
        const auto d = numbers(k, kp, 6);
        for (int c = 0; c < 6; ++c) {
          if (d[c] < 0.0) fail(k[c], item(kp, c), "must not be negative");
          spring.k(c, c) = d[c];
        }
      } else if (k.IsSequence() && k.size() == 6) {
        for (int r = 0; r < 6; ++r) {
          const auto row = numbers(k[r], item(kp, r), 6);
          for (int c = 0; c < 6; ++c) spring.k(r, c) = row[c];
        }
        if ((spring.k - spring.k.transpose()).cwiseAbs().maxCoeff() >
            1e-12 * spring.k.cwiseAbs().maxCoeff())
          fail(k, kp, "the 6x6 stiffness must be symmetric");
        check_psd(spring.k, k, kp, "the 6x6 stiffness");
      } else {
        fail(k, kp,
             "expected 6 numbers (diagonal), a 6x6 matrix, or a number with 'axis', got " +
                 describe(k));
      }
      guarded(s, p, [&] { return model().add_spring(spring); });
      names.push_back(spring.name);
    }
  }

  void read_supports(const YAML::Node& map) {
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
          } else {
            fail(v, p,
                 "expected fixed, pinned or [ux, uy, uz, rx, ry, rz] of 0/1, got " + describe(v));
          }
          guarded(key, p, [&] { model().add_support(node, fixed); });
        });
  }

  void read_masses(const YAML::Node& map) {
    expect_map(map, "masses", "a map of node names to {m, J}");
    for_each_named(map, "masses", "mass",
                   [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
                     const std::string p = "masses." + name;
                     const int node = node_ref(key, p);
                     expect_map(v, p, "a map {m, J}");
                     check_keys(v, p, {"m", "J"});
                     const double m = non_negative(required(v, "m", p), p + ".m");
                     Mat3 J = Mat3::Zero();
                     if (const YAML::Node jn = v["J"]; jn.IsDefined()) J = inertia(jn, p + ".J");
                     guarded(key, p, [&] { model().add_point_mass(node, m, J); });
                   });
  }

  void read_loads(const YAML::Node& list) {
    expect_list(list, "loads", "a list of load cases");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node l = list[i];
      const std::string p = item("loads", i);
      expect_map(l, p, "a map {name, forces, gravity}");
      check_keys(l, p, {"name", "forces", "gravity"});
      LoadCase lc;
      lc.name = text(required(l, "name", p), p + ".name");
      if (contains(load_names_, lc.name))
        fail(l["name"], p + ".name", "duplicate load case name '" + lc.name + "'");
      if (const YAML::Node f = l["forces"]; f.IsDefined()) {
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
          pl.target = nn.IsDefined() ? owner_ref(nn, fp + ".node", false)
                                     : owner_ref(bn, fp + ".body", true);
          if (const YAML::Node F = e["F"]; F.IsDefined()) pl.F = vec3(F, fp + ".F");
          if (const YAML::Node M = e["M"]; M.IsDefined()) pl.M = vec3(M, fp + ".M");
          if (!e["F"].IsDefined() && !e["M"].IsDefined())
            fail(e, fp + ".F", "missing required key 'F' (or 'M')");
          lc.loads.push_back(pl);
        }
      }
      if (const YAML::Node g = l["gravity"]; g.IsDefined()) lc.gravity = vec3(g, p + ".gravity");
      guarded(l, p, [&] { return model().add_load_case(lc); });
      load_names_.push_back(lc.name);
    }
  }

  void read_analysis(const YAML::Node& a) {
    const std::string p = "analysis";
    expect_map(a, p, "a map {formulation, mass, beam, static, modal, cartesian_stiffness}");
    check_keys(
        a, p,
        {"formulation", "mass", "beam", "static", "modal", "cartesian_stiffness", "transient"});
    AnalysisSettings& s = out_.analysis;
    if (const YAML::Node f = a["formulation"]; f.IsDefined())
      s.formulation = choice(f, p + ".formulation", {"exact", "seed"}) == "seed"
                          ? Formulation::seed
                          : Formulation::exact;
    if (const YAML::Node m = a["mass"]; m.IsDefined()) {
      const std::string v =
          choice(m, p + ".mass", {"consistent", "lumped", "lumped_translational"});
      s.mass = v == "consistent" ? MassModel::consistent
               : v == "lumped"   ? MassModel::lumped
                                 : MassModel::lumped_translational;
    }
    if (const YAML::Node b = a["beam"]; b.IsDefined()) {
      s.beam = choice(b, p + ".beam", {"euler-bernoulli", "timoshenko"}) == "timoshenko"
                   ? BeamTheory::timoshenko
                   : BeamTheory::euler_bernoulli;
    }
    if (const YAML::Node st = a["static"]; st.IsDefined()) {
      const std::string sp = p + ".static";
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
    if (const YAML::Node mo = a["modal"]; mo.IsDefined()) {
      const std::string mp = p + ".modal";
      s.run_modal = true;
      s.modes_where = where(mo, mp);
      if (!mo.IsNull()) {
        expect_map(mo, mp, "a map {modes, shift}");
        check_keys(mo, mp, {"modes", "shift"});
        if (const YAML::Node k = mo["modes"]; k.IsDefined()) {
          const long v = integer(k, mp + ".modes");
          if (v <= 0) fail(k, mp + ".modes", "must be at least 1, got " + k.Scalar());
          s.modes = static_cast<int>(v);
          s.modes_where = where(k, mp + ".modes");
        }
        if (const YAML::Node sh = mo["shift"]; sh.IsDefined()) {
          s.shift = number(sh, mp + ".shift");
          s.has_shift = true;
        }
      }
    }
    if (const YAML::Node c = a["cartesian_stiffness"]; c.IsDefined()) {
      const std::string cp = p + ".cartesian_stiffness";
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
    if (const YAML::Node t = a["transient"]; t.IsDefined()) read_transient(t, p + ".transient");
  }

  // ---- analysis.transient -------------------------------------------------------------------
  void read_transient(const YAML::Node& t, const std::string& p) {
    AnalysisSettings& a = out_.analysis;
    TransientSettings& s = a.transient;
    a.has_transient = true;
    s.where = where(t, p);
    s.modes_where = s.where;
    if (t.IsNull()) fail(t, p, "expected a map {method, t_end, dt_out, loads, ...}, got nothing");
    expect_map(t, p, "a map {method, t_end, dt_out, loads, ...}");
    check_keys(t, p,
               {"method", "t_end", "dt_out", "rtol", "atol", "max_step", "control_velocities",
                "modes", "damping", "initial", "loads", "outputs", "snapshot_every",
                "settle_window", "update_interval", "gravity", "settle_tolerance"});
    if (has_trajectory_) {
      // Along a trajectory the time span, the load and the output follow from the move.
      if (const YAML::Node n = t["t_end"]; n.IsDefined())
        fail(n, p + ".t_end",
             "not allowed with a trajectory: the simulated time is the move (" +
                 short_number(move_duration_) +
                 " s) plus settle_window (default 0.5 s); set settle_window instead");
      for (const char* k : {"loads", "initial", "outputs", "snapshot_every", "control_velocities"})
        if (const YAML::Node n = t[k]; n.IsDefined())
          fail(n, p + "." + k,
               "not used along a trajectory (the load is the inertia of the rigid motion and "
               "gravity, the output the platform's deviation from the path)");
    } else {
      for (const char* k : {"settle_window", "update_interval", "gravity", "settle_tolerance"})
        if (const YAML::Node n = t[k]; n.IsDefined())
          fail(n, p + "." + k,
               "only along a trajectory (a family file's 'trajectory:', docs/model-format.md)");
    }
    if (const YAML::Node m = t["method"]; m.IsDefined()) {
      const std::string v = choice(m, p + ".method", {"ida", "cvode", "modal"});
      s.method = v == "cvode"   ? TransientMethod::cvode
                 : v == "modal" ? TransientMethod::modal
                                : TransientMethod::ida;
      if (has_trajectory_ && s.method == TransientMethod::modal)
        fail(m, p + ".method",
             "'modal' is not available along a trajectory (K and M change along the path): use "
             "ida or cvode");
    }
    if (has_trajectory_) {
      if (const YAML::Node n = t["settle_window"]; n.IsDefined())
        s.settle_window = non_negative(n, p + ".settle_window");
      s.t_end = move_duration_ + s.settle_window;
      if (!(s.t_end > 0.0))
        fail(t["settle_window"].IsDefined() ? t["settle_window"] : t, p + ".settle_window",
             "the move takes 0 s (its end is its start): settle_window must be positive");
      if (const YAML::Node n = t["gravity"]; n.IsDefined()) s.gravity = vec3(n, p + ".gravity");
      if (const YAML::Node n = t["settle_tolerance"]; n.IsDefined())
        s.settle_tolerance = positive(n, p + ".settle_tolerance");
    }
    if (const YAML::Node n = t["t_end"]; n.IsDefined()) s.t_end = positive(n, p + ".t_end");
    const std::string t_end_name =
        has_trajectory_ ? "the move plus settle_window" : std::string("t_end");
    if (const YAML::Node n = t["dt_out"]; n.IsDefined()) {
      s.dt_out = positive(n, p + ".dt_out");
      if (s.t_end > 0.0 && s.dt_out > s.t_end)
        fail(n, p + ".dt_out",
             "must not exceed " + t_end_name + " (" + short_number(s.t_end) + " s), got " +
                 n.Scalar());
    }
    if (const YAML::Node n = t["update_interval"]; n.IsDefined()) {
      s.update_interval = positive(n, p + ".update_interval");
      const double count = std::floor(s.t_end / s.update_interval) + 1.0;
      if (count > 1e6)
        fail(n, p + ".update_interval",
             "gives " + short_number(count) + " updates of K and M over " + short_number(s.t_end) +
                 " s (at most 1,000,000)");
    }
    if (s.t_end > 0.0) {
      const double dt = s.dt_out > 0.0 ? s.dt_out : s.t_end / 1000.0;
      const double count = std::floor(s.t_end / dt * (1.0 + 1e-12)) + 1.0;
      if (count > static_cast<double>(kMaxTransientOutputTimes))
        fail(t["dt_out"].IsDefined() ? t["dt_out"] : t, p + ".dt_out",
             "t_end / dt_out gives " + std::to_string(static_cast<long long>(count)) +
                 " output times (at most " + std::to_string(kMaxTransientOutputTimes) + ")");
    }
    if (const YAML::Node n = t["rtol"]; n.IsDefined()) {
      s.rtol = positive(n, p + ".rtol");
      if (!(s.rtol < 1.0)) fail(n, p + ".rtol", "must be below 1, got " + n.Scalar());
    }
    if (const YAML::Node n = t["atol"]; n.IsDefined()) s.atol = positive(n, p + ".atol");
    if (const YAML::Node n = t["max_step"]; n.IsDefined())
      s.max_step = non_negative(n, p + ".max_step");
    if (const YAML::Node n = t["control_velocities"]; n.IsDefined())
      s.control_velocities = boolean(n, p + ".control_velocities");
    if (const YAML::Node n = t["modes"]; n.IsDefined()) {
      const long v = integer(n, p + ".modes");
      if (v < 1) fail(n, p + ".modes", "must be at least 1, got " + n.Scalar());
      s.modes = static_cast<int>(v);
      s.modes_given = true;
      s.modes_where = where(n, p + ".modes");
    }
    if (const YAML::Node n = t["snapshot_every"]; n.IsDefined()) {
      const long v = integer(n, p + ".snapshot_every");
      if (v < 1) fail(n, p + ".snapshot_every", "must be at least 1, got " + n.Scalar());
      s.snapshot_every = static_cast<int>(v);
    }
    if (const YAML::Node n = t["damping"]; n.IsDefined()) s.damping = damping(n, p + ".damping");
    if (const YAML::Node n = t["initial"]; n.IsDefined()) {
      const std::string ip = p + ".initial";
      if (n.IsScalar()) {
        choice(n, ip, {"rest"});
      } else {
        expect_map(n, ip, "rest or {static: load case}");
        check_keys(n, ip, {"static"});
        const YAML::Node c = required(n, "static", ip);
        s.initial_static = load_case_ref(c, ip + ".static");
      }
    }
    if (const YAML::Node l = t["loads"]; l.IsDefined()) {
      const std::string lp = p + ".loads";
      expect_list(l, lp, "a list of {load, history}");
      for (std::size_t i = 0; i < l.size(); ++i) {
        const YAML::Node e = l[i];
        const std::string ep = item(lp, i);
        expect_map(e, ep, "a map {load: case, history: ...}");
        check_keys(e, ep, {"load", "history"});
        TransientLoadSpec spec;
        spec.load = load_case_ref(required(e, "load", ep), ep + ".load");
        if (const YAML::Node h = e["history"]; h.IsDefined())
          spec.history = history(h, ep + ".history");
        s.loads.push_back(std::move(spec));
      }
    }
    if (s.loads.empty() && s.initial_static.empty() && !has_trajectory_)
      fail(t, p + ".loads",
           "nothing would move: give 'loads' (a list of {load, history}) or 'initial: {static: "
           "case}'");
    for (std::size_t i = 0; i < s.loads.size(); ++i) {
      const LoadHistory& h = s.loads[i].history;
      const bool late = h.kind != LoadHistory::Kind::constant &&
                        h.kind != LoadHistory::Kind::table && s.t_end > 0.0 && h.t0 >= s.t_end;
      if (late)
        warn(t["loads"][i], item(p + ".loads", i),
             "the history starts at t0 = " + short_number(h.t0) +
                 " s, not before t_end = " + short_number(s.t_end) + " s: the load never acts");
      if (h.kind == LoadHistory::Kind::harmonic && s.t_end > 0.0) {
        const double dt = s.dt_out > 0.0 ? s.dt_out : s.t_end / 1000.0;
        if (h.frequency_hz * dt > 0.25)
          warn(t["loads"][i], item(p + ".loads", i),
               "dt_out = " + short_number(dt) +
                   " s gives fewer than 4 output points per period of " +
                   short_number(h.frequency_hz) +
                   " Hz (the integration is accurate, the record "
                   "is coarse)");
      }
    }
    if (const YAML::Node o = t["outputs"]; o.IsDefined()) {
      const std::string op = p + ".outputs";
      expect_list(o, op, "a list of node or rigid body names");
      if (o.size() == 0) fail(o, op, "give at least one node or rigid body");
      for (std::size_t i = 0; i < o.size(); ++i) {
        const std::string kp = item(op, i);
        const DofOwner owner = owner_ref(o[i], kp, false);
        const std::string name = o[i].Scalar();
        if (contains(s.outputs, name)) fail(o[i], kp, "'" + name + "' listed twice");
        s.outputs.push_back(name);
        s.output_owners.push_back(owner);
      }
    } else if (!has_trajectory_) {
      default_outputs(s);
    }
    if (s.t_end > 0.0) {
      const double dt = s.dt_out > 0.0 ? s.dt_out : s.t_end / 1000.0;
      const double times = std::floor(s.t_end / dt * (1.0 + 1e-12)) + 1.0;
      const double values = 6.0 * static_cast<double>(s.outputs.size()) * times;
      if (values > static_cast<double>(kMaxTransientRecordedValues))
        fail(t["outputs"].IsDefined() ? t["outputs"] : t, p + ".outputs",
             std::to_string(s.outputs.size()) + " outputs at " +
                 std::to_string(static_cast<long long>(times)) + " output times are " +
                 short_number(values) + " recorded values (at most " +
                 std::to_string(kMaxTransientRecordedValues) +
                 "; fewer outputs or a larger dt_out)");
    }
  }

  /// The nodes and bodies loaded by the transient loads and the initial case (in order of
  /// appearance); the named nodes when the loads are gravity only.
  void default_outputs(TransientSettings& s) {
    auto add = [&](const std::string& case_name) {
      const auto idx = model().find_load_case(case_name);
      if (!idx) return;
      for (const PointLoad& pl : model().load_cases()[*idx].loads) {
        const std::string n = model().owner_name(pl.target);
        if (!contains(s.outputs, n)) {
          s.outputs.push_back(n);
          s.output_owners.push_back(pl.target);
        }
      }
    };
    if (!s.initial_static.empty()) add(s.initial_static);
    for (const auto& l : s.loads) add(l.load);
    if (s.outputs.empty()) {
      for (const auto& n : out_.user_nodes) {
        s.outputs.push_back(n);
        s.output_owners.push_back(DofOwner::node(*model().find_node(n)));
      }
      for (const auto& b : body_names_) {
        s.outputs.push_back(b);
        s.output_owners.push_back(DofOwner::body(*model().find_body(b)));
      }
    }
  }

  std::string load_case_ref(const YAML::Node& n, const std::string& key) const {
    const std::string name = text(n, key);
    if (!contains(load_names_, name)) {
      std::string hint = suggestion(name, load_names_);
      if (hint.empty())
        hint = load_names_.empty() ? " (the model has no load cases: add them under 'loads')"
                                   : " (load cases: " + list_names(load_names_) + ")";
      fail(n, key, "unknown load case '" + name + "'" + hint);
    }
    return name;
  }

  Damping damping(const YAML::Node& n, const std::string& key) const {
    Damping d;
    if (n.IsScalar()) {
      choice(n, key, {"none"});
      return d;
    }
    expect_map(n, key, "none, {rayleigh: [alpha, beta]} or {modal: ratio}");
    check_keys(n, key, {"rayleigh", "modal"});
    if (n.size() != 1) fail(n, key, "give one of 'rayleigh' or 'modal'");
    if (const YAML::Node r = n["rayleigh"]; r.IsDefined()) {
      const std::string rp = key + ".rayleigh";
      const auto v = numbers(r, rp, 2);
      if (v[0] < 0.0) fail(r[0], item(rp, 0), "alpha (1/s) must not be negative");
      if (v[1] < 0.0) fail(r[1], item(rp, 1), "beta (s) must not be negative");
      d.kind = Damping::Kind::rayleigh;
      d.alpha = v[0];
      d.beta = v[1];
    } else {
      const YAML::Node m = n["modal"];
      const double z = number(m, key + ".modal");
      if (!(z >= 0.0 && z < 10.0))
        fail(m, key + ".modal", "the damping ratio must be in [0, 10), got " + m.Scalar());
      d.kind = Damping::Kind::modal;
      d.ratio = z;
    }
    return d;
  }

  /// A start time t0 >= 0.
  double start_time(const YAML::Node& n, const std::string& key) const {
    const double v = non_negative(n, key);
    return v;
  }

  LoadHistory history(const YAML::Node& n, const std::string& key) const {
    LoadHistory h;
    const Names kinds = {"step", "constant", "ramp", "harmonic", "impulse", "table"};
    if (n.IsScalar()) {
      if (contains({"ramp", "harmonic", "impulse", "table"}, n.Scalar()))
        fail(n, key,
             "'" + n.Scalar() +
                 "' needs its parameters: {ramp: duration}, {harmonic: {f_hz, "
                 "phase, t0}}, {impulse: duration}, {table: file.csv}");
      const std::string v = choice(n, key, {"step", "constant"});
      h.kind = v == "constant" ? LoadHistory::Kind::constant : LoadHistory::Kind::step;
      return h;
    }
    expect_map(n, key, "step, constant, or a map {step|ramp|harmonic|impulse|table: ...}");
    check_keys(n, key, kinds);
    if (n.size() != 1)
      fail(n, key, "give one history kind (step, constant, ramp, harmonic, impulse or table)");
    const std::string kind = n.begin()->first.Scalar();
    const YAML::Node v = n.begin()->second;
    const std::string kp = join(key, kind);
    if (kind == "constant") {
      fail(v, kp, "'constant' takes no value: write 'history: constant'");
    } else if (kind == "step") {
      h.kind = LoadHistory::Kind::step;
      h.t0 = start_time(v, kp);
    } else if (kind == "ramp" || kind == "impulse") {
      h.kind = kind == "ramp" ? LoadHistory::Kind::ramp : LoadHistory::Kind::impulse;
      const std::string what = kind == "ramp" ? "the rise time" : "the pulse length";
      if (v.IsMap()) {
        check_keys(v, kp, {"duration", "t0"});
        h.duration = positive(required(v, "duration", kp), kp + ".duration");
        if (const YAML::Node t0 = v["t0"]; t0.IsDefined()) h.t0 = start_time(t0, kp + ".t0");
      } else {
        if (!v.IsScalar())
          fail(v, kp, "expected " + what + " in s, or {duration, t0}, got " + describe(v));
        h.duration = positive(v, kp);
      }
    } else if (kind == "harmonic") {
      h.kind = LoadHistory::Kind::harmonic;
      expect_map(v, kp, "a map {f_hz, phase, t0}");
      check_keys(v, kp, {"f_hz", "phase", "t0"});
      h.frequency_hz = positive(required(v, "f_hz", kp), kp + ".f_hz");
      if (const YAML::Node ph = v["phase"]; ph.IsDefined()) h.phase = number(ph, kp + ".phase");
      if (const YAML::Node t0 = v["t0"]; t0.IsDefined()) h.t0 = start_time(t0, kp + ".t0");
    } else {
      h.kind = LoadHistory::Kind::table;
      const std::string name = text(v, kp);
      read_table(v, kp, name, h);
    }
    return h;
  }

  /// Reads a history table: rows "t, factor" (comma separated), '#' starts a comment, blank
  /// lines skipped, one header line allowed before the first row; t strictly increasing.
  void read_table(const YAML::Node& at, const std::string& key, const std::string& name,
                  LoadHistory& h) const {
    namespace fs = std::filesystem;
    fs::path path(name);
    if (path.is_relative()) path = fs::path(file_).parent_path() / path;
    const std::string shown = path.lexically_normal().string();
    std::error_code ec;
    if (fs::is_directory(path, ec)) fail(at, key, "cannot read table '" + shown + "': a directory");
    if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
      fail(at, key, "cannot read table '" + shown + "': not a regular file");
    std::FILE* f = std::fopen(path.string().c_str(), "rb");
    if (!f) fail(at, key, "cannot read table '" + shown + "': " + std::strerror(errno));
    std::string data;
    char buffer[65536];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0 && data.size() < (64u << 20))
      data.append(buffer, got);
    const bool bad = std::ferror(f) != 0;
    std::fclose(f);
    if (bad) fail(at, key, "cannot read table '" + shown + "': read error");
    if (data.size() >= (64u << 20)) fail(at, key, "table '" + shown + "' is larger than 64 MB");

    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t\r");
      if (b == std::string::npos) return std::string();
      const auto e = s.find_last_not_of(" \t\r");
      return s.substr(b, e - b + 1);
    };
    auto parse = [](const std::string& s, double& out) {
      if (s.empty()) return false;
      char* end = nullptr;
      out = std::strtod(s.c_str(), &end);
      return end == s.c_str() + s.size() && std::isfinite(out);
    };
    std::size_t pos = 0;
    int line = 0;
    bool header_allowed = true;
    while (pos <= data.size()) {
      std::size_t nl = data.find('\n', pos);
      if (nl == std::string::npos) nl = data.size();
      std::string l = data.substr(pos, nl - pos);
      pos = nl + 1;
      ++line;
      if (const auto c = l.find('#'); c != std::string::npos) l.erase(c);
      l = trim(l);
      if (l.empty()) {
        if (nl == data.size()) break;
        continue;
      }
      const std::string at_line = shown + ":" + std::to_string(line) + ": ";
      const auto comma = l.find(',');
      std::string a = trim(l.substr(0, comma)), b;
      if (comma != std::string::npos) b = trim(l.substr(comma + 1));
      double t = 0.0, g = 0.0;
      const bool first_ok = parse(a, t);
      if (header_allowed && !first_ok && !parse(b, g)) {
        header_allowed = false;  // a header line ("t, factor"): no field is a number
        continue;
      }
      header_allowed = false;
      if (comma == std::string::npos || b.find(',') != std::string::npos)
        fail(at, key, at_line + "expected two values 't, factor', got " + quoted_excerpt(l));
      if (!first_ok) fail(at, key, at_line + "expected a finite time, got " + quoted_excerpt(a));
      if (!parse(b, g))
        fail(at, key, at_line + "expected a finite factor, got " + quoted_excerpt(b));
      if (!h.table_t.empty() && !(t > h.table_t.back()))
        fail(at, key,
             at_line + "times must increase strictly (" + short_number(t) + " after " +
                 short_number(h.table_t.back()) + ")");
      if (h.table_t.size() >= static_cast<std::size_t>(kMaxTransientOutputTimes))
        fail(at, key, at_line + "more than " + std::to_string(kMaxTransientOutputTimes) + " rows");
      h.table_t.push_back(t);
      h.table_g.push_back(g);
      if (nl == data.size()) break;
    }
    if (h.table_t.size() < 2)
      fail(at, key,
           shown + ": a table needs at least 2 rows 't, factor', got " +
               std::to_string(h.table_t.size()));
    h.source = shown;
  }
};

}  // namespace

ModelFile read_model_string(const std::string& yaml, const std::string& name_for_errors) {
  Reader reader(name_for_errors);
  return reader.read(yaml);
}

ModelFile read_model_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": cannot read model file: it is a directory");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path + ": cannot read model file: " + std::strerror(errno));
  std::string data;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) data.append(buffer, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw InputError(path + ": cannot read model file: read error");
  return read_model_string(data, path);
}

}  // namespace pkmfe
