/// \file reader_repeat.cpp
/// Repetition (docs/model-format.md "Repetition"): `repeat: [{name, copies, index, about,
/// each, nodes, beams, rigid_bodies, joints, supports, masses, loads}]`, groups of items
/// written once and read once per copy, turned about an axis and with per-copy variables.
#include <Eigen/Geometry>
#include <cmath>
#include <pkmfe/io/input/detail/reader.hpp>

namespace pkmfe::detail {

namespace {

constexpr int kMaxCopies = 10000;
constexpr double kPi = 3.14159265358979323846;

const Names kRepeatKeys = {"name",  "copies",       "index",  "about",    "each",   "nodes",
                           "beams", "rigid_bodies", "joints", "supports", "masses", "loads"};

}  // namespace

void Reader::read_repeats(const YAML::Node& list) {
  expect_list(list, "repeat", "a list of groups {name, copies, about, each, nodes, beams, ...}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string p = item("repeat", i);
    RepeatGroup g = read_repeat(list[i], p);
    for (const RepeatGroup& other : repeats_)
      if (other.name == g.name)
        fail(list[i]["name"], p + ".name", "duplicate repeat name '" + g.name + "'");
    repeats_.push_back(std::move(g));
  }
}

RepeatGroup Reader::read_repeat(const YAML::Node& g, const std::string& p) {
  expect_map(g, p, "a map {name, copies, about, each, nodes, beams, ...}");
  check_keys(g, p, kRepeatKeys);
  RepeatGroup group;
  group.node.reset(g);  // reset(): operator= would assign into the tree
  group.path = p;
  group.name = text(required(g, "name", p), p + ".name");
  if (const YAML::Node x = g["index"]; x.IsDefined()) {
    group.index = text(x, p + ".index");
    if (!is_identifier(group.index) || contains(expression_builtins(), group.index))
      fail(x, p + ".index", "expected a name for the copy index (an identifier, not a built-in)");
  }
  if (variables().count(group.index))
    fail(g["index"].IsDefined() ? g["index"] : g, p + ".index",
         "the copy index '" + group.index +
             "' is also a parameter; name the index otherwise ('index: i')");
  if (const YAML::Node e = g["each"]; e.IsDefined()) read_repeat_each(e, p + ".each", group);
  if (const YAML::Node c = g["copies"]; c.IsDefined()) {
    const long n = integer(c, p + ".copies");
    if (n < 1 || n > kMaxCopies)
      fail(c, p + ".copies",
           "must be in [1, " + std::to_string(kMaxCopies) + "], got " + shown(c, double(n)));
    if (group.copies != 0 && n != group.copies)
      fail(c, p + ".copies",
           std::to_string(n) + " copies but the lists of 'each' have " +
               std::to_string(group.copies) + " values");
    group.copies = static_cast<int>(n);
  }
  if (group.copies == 0) fail(g, p + ".copies", "missing required key 'copies' (or 'each')");
  if (const YAML::Node a = g["about"]; a.IsDefined()) read_repeat_about(a, p + ".about", group);
  if (const YAML::Node n = g["nodes"]; n.IsDefined() && n.IsMap())
    for (auto it = n.begin(); it != n.end(); ++it)
      if (it->first.IsScalar()) group.nodes.push_back(it->first.Scalar());
  if (const YAML::Node b = g["rigid_bodies"]; b.IsDefined() && b.IsSequence())
    for (const YAML::Node& x : b)
      if (x.IsMap() && x["name"].IsDefined() && x["name"].IsScalar())
        group.bodies.push_back(x["name"].Scalar());
  return group;
}

void Reader::read_repeat_about(const YAML::Node& a, const std::string& p, RepeatGroup& group) {
  expect_map(a, p, "a map {axis: [x, y, z], point: [x, y, z], angle}");
  check_keys(a, p, {"axis", "point", "angle"});
  const YAML::Node ax = required(a, "axis", p);
  group.axis = vec3(ax, p + ".axis");
  if (group.axis.norm() < 1e-12) fail(ax, p + ".axis", "the axis has zero length");
  group.axis.normalize();
  if (const YAML::Node x = a["point"]; x.IsDefined()) group.point = vec3(x, p + ".point");
  if (a["angle"].IsDefined()) {
    group.angle.reset(a["angle"]);
    group.has_angle = true;
  }
  group.rotate = true;
}

void Reader::read_repeat_each(const YAML::Node& e, const std::string& p, RepeatGroup& group) {
  expect_map(e, p, "a map of variable names to lists of per-copy values");
  for_each_named(e, p, "variable",
                 [&](const std::string& name, const YAML::Node& key, const YAML::Node& v) {
                   const std::string kp = join(p, clean_key(name));
                   if (!is_identifier(name) || contains(expression_builtins(), name) ||
                       variables().count(name) || name == group.index)
                     fail(key, kp,
                          "expected a new variable name (an identifier that is not a built-in, "
                          "a parameter or the copy index), got " +
                              quoted_excerpt(name));
                   expect_list(v, kp, "a list of per-copy values");
                   const int n = static_cast<int>(v.size());
                   if (n == 0) fail(v, kp, "the list is empty");
                   if (group.copies != 0 && n != group.copies)
                     fail(v, kp,
                          "has " + std::to_string(n) + " values, the other lists of 'each' " +
                              std::to_string(group.copies));
                   group.copies = n;
                   group.each.emplace_back(name, v);
                 });
}

CopyContext Reader::enter_copy(const RepeatGroup& g, int k) {
  CopyContext c;
  c.group = &g;
  c.k = k;
  variables()[g.index] = k;
  for (const auto& [name, list] : g.each) {
    const YAML::Node v = list[static_cast<std::size_t>(k - 1)];
    variables()[name] = number(v, item(g.path + ".each." + name, static_cast<std::size_t>(k - 1)));
  }
  if (g.rotate) {
    const double angle =
        g.has_angle ? number(g.angle, g.path + ".about.angle") : 2.0 * kPi * (k - 1) / g.copies;
    c.R = Eigen::AngleAxisd(angle, g.axis).toRotationMatrix();
    c.point = g.point;
  }
  return c;
}

void Reader::for_each_copy(const char* key, const std::function<void(const YAML::Node&)>& read) {
  for (const RepeatGroup& g : repeats_) {
    const YAML::Node part = g.node[key];
    if (!part.IsDefined()) continue;
    for (int k = 1; k <= g.copies; ++k) {
      const Variables saved = variables();
      set_context(" (in copy " + std::to_string(k) + " of " + std::to_string(g.copies) +
                  " of repeat '" + g.name + "', " + g.path + "." + key + ")");
      const CopyContext c = enter_copy(g, k);
      copy_ = &c;
      read(part);
      copy_ = nullptr;
      set_context("");
      variables() = saved;
    }
  }
}

std::string Reader::defined_name(const std::string& written) const {
  if (!copy_) return written;
  const std::string k = std::to_string(copy_->k);
  const std::string holder = "{" + copy_->group->index + "}";
  if (written.find(holder) == std::string::npos) return written + "_" + k;
  std::string out = written;
  for (std::size_t at = 0; (at = out.find(holder, at)) != std::string::npos; at += k.size())
    out.replace(at, holder.size(), k);
  return out;
}

std::string Reader::node_name(const std::string& written) const {
  if (copy_ && contains(copy_->group->nodes, written)) return defined_name(written);
  return written;
}

std::string Reader::body_name(const std::string& written) const {
  if (copy_ && contains(copy_->group->bodies, written)) return defined_name(written);
  return written;
}

bool Reader::rotated() const { return copy_ && copy_->group->rotate; }

Vec3 Reader::place(const Vec3& x) const {
  return copy_ ? Vec3(copy_->R * (x - copy_->point) + copy_->point) : x;
}

Vec3 Reader::turn(const Vec3& v) const { return copy_ ? Vec3(copy_->R * v) : v; }

Mat3 Reader::turn(const Mat3& J) const {
  return copy_ ? Mat3(copy_->R * J * copy_->R.transpose()) : J;
}

void Reader::check_mask_turns(const std::array<bool, 6>& fixed, const YAML::Node& at,
                              const std::string& key) const {
  if (!rotated()) return;
  for (int block = 0; block < 2; ++block) {
    // The fixed directions span a subspace; R must map it onto itself.
    for (int i = 0; i < 3; ++i) {
      if (!fixed[3 * block + i]) continue;
      const Vec3 r = copy_->R.col(i);
      for (int j = 0; j < 3; ++j)
        if (!fixed[3 * block + j] && std::abs(r[j]) > 1e-12)
          fail(at, key,
               "this restraint mask is not turned with the copy (the fixed directions are global "
               "axes that the rotation does not map onto themselves); use fixed or pinned, or "
               "write the support outside the repeat");
    }
  }
}

}  // namespace pkmfe::detail
