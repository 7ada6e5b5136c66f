#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/io/input/trajectory_yaml.hpp>
#include <vector>

namespace pkmfe {

namespace {

const std::vector<std::string> kKeys = {"type",  "to",   "radius", "normal", "start_angle",
                                        "turns", "size", "centre", "law",    "duration",
                                        "vmax",  "amax", "jmax"};
const std::vector<std::string> kToKeys = {"position", "rotation_z", "rpy"};

int line_of(const YAML::Node& n) {
  if (!n.IsDefined()) return 1;
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? m.line + 1 : 1;
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& k : v) s += (s.empty() ? "" : ", ") + k;
  return s;
}

class SpecReader {
 public:
  explicit SpecReader(std::string file, TrajectoryNumber number = {})
      : file_(std::move(file)), number_(std::move(number)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_of(at)) + ": " + key + ": " + what);
  }

  void check_keys(const YAML::Node& map, const std::string& path,
                  const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a map");
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      if (!key.IsScalar()) fail(key, path, "a key must be a plain name");
      if (std::find(allowed.begin(), allowed.end(), key.Scalar()) == allowed.end())
        fail(key, path + "." + key.Scalar(),
             "unknown key '" + key.Scalar() + "' (expected one of: " + list(allowed) + ")");
    }
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    if (number_) return number_(n, key);
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
  }

  std::string word(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a name");
    return n.Scalar();
  }

  Vec3 vec3(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) fail(n, key, "expected a list of 3 numbers [x, y, z]");
    return Vec3(number(n[0], key + "[0]"), number(n[1], key + "[1]"), number(n[2], key + "[2]"));
  }

  TrajectorySpec read(const YAML::Node& node) const {
    const std::string p = "trajectory";
    check_keys(node, p, kKeys);
    TrajectorySpec s;
    const auto opt_number = [&](const char* k, std::optional<double>& out) {
      if (node[k]) out = number(node[k], p + "." + k);
    };
    const auto opt_vec = [&](const char* k, std::optional<Vec3>& out) {
      if (node[k]) out = vec3(node[k], p + "." + k);
    };
    if (node["type"]) s.type = word(node["type"], p + ".type");
    if (node["law"]) s.law = word(node["law"], p + ".law");
    if (const YAML::Node to = node["to"]) {
      check_keys(to, p + ".to", kToKeys);
      if (to["position"]) s.to_position = vec3(to["position"], p + ".to.position");
      if (to["rotation_z"]) s.to_rotation = number(to["rotation_z"], p + ".to.rotation_z");
      if (to["rpy"]) s.to_rpy = vec3(to["rpy"], p + ".to.rpy");
    }
    opt_number("radius", s.radius);
    opt_vec("normal", s.normal);
    opt_number("start_angle", s.start_angle);
    opt_number("turns", s.turns);
    opt_number("size", s.size);
    opt_vec("centre", s.centre);
    opt_number("duration", s.duration);
    opt_number("vmax", s.vmax);
    opt_number("amax", s.amax);
    opt_number("jmax", s.jmax);
    return s;
  }

  std::unique_ptr<Trajectory> build(const YAML::Node& node, const Pose& start) const {
    const TrajectorySpec spec = read(node);
    try {
      return trajectory_from_spec(spec, start);
    } catch (const InputError& e) {
      // "trajectory.KEY: what" -> the line of KEY (or of the deepest node of it that exists)
      const std::string msg = e.what();
      const std::string prefix = "trajectory.";
      const std::size_t colon = msg.find(": ");
      if (msg.compare(0, prefix.size(), prefix) != 0 || colon == std::string::npos)
        fail(node, "trajectory", msg);
      const std::string key = msg.substr(prefix.size(), colon - prefix.size());
      YAML::Node at;  // rebinds with reset(): operator= would assign into the tree
      at.reset(node);
      std::size_t b = 0;
      while (b <= key.size()) {
        const std::size_t dot = std::min(key.find('.', b), key.size());
        const YAML::Node& cur = at;  // const access never inserts
        if (!cur.IsMap()) break;
        const YAML::Node next = cur[key.substr(b, dot - b)];
        if (!next.IsDefined()) break;
        at.reset(next);
        b = dot + 1;
      }
      fail(at, msg.substr(0, colon), msg.substr(colon + 2));
    }
  }

 private:
  std::string file_;
  TrajectoryNumber number_;
};

}  // namespace

TrajectorySpec read_trajectory_spec(const YAML::Node& node, const std::string& file) {
  return SpecReader(file).read(node);
}

std::unique_ptr<Trajectory> read_trajectory(const YAML::Node& node, const std::string& file,
                                            const Pose& start) {
  return SpecReader(file).build(node, start);
}

std::unique_ptr<Trajectory> read_trajectory(const YAML::Node& node, const std::string& file,
                                            const Pose& start, const TrajectoryNumber& number) {
  return SpecReader(file, number).build(node, start);
}

std::unique_ptr<Trajectory> read_trajectory_text(const std::string& text, const std::string& file,
                                                 const Pose& start) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line >= 0 ? e.mark.line + 1 : 1;
    throw InputError(file + ":" + std::to_string(line) + ": yaml: malformed YAML: " + e.msg);
  }
  const SpecReader r(file);
  if (!root.IsMap() || !root["trajectory"]) r.fail(root, "trajectory", "missing");
  return r.build(root["trajectory"], start);
}

}  // namespace pkmfe
