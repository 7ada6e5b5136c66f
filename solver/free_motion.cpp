#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <pkmfe/solver/free_motion.hpp>
#include <set>
#include <stdexcept>

namespace pkmfe {

namespace {

/// The thresholds for a mode of relative error `noise`.
struct Thresholds {
  double moving;      ///< an entity or coordinate moves above this of the largest motion
  double same_twist;  ///< two entities share a twist to this of the largest motion
  double rigid;       ///< a group is rigid below this relative fit residual
  explicit Thresholds(double noise)
      : moving(std::max(1e-6, 10 * noise)),
        same_twist(std::max(1e-7, 10 * noise)),
        rigid(std::max(1e-6, 10 * noise)) {}
};
constexpr std::size_t kMaxGroups = 64;  ///< beyond, the motion is not described by groups

/// A node or a free rigid body: its position and its displacement and rotation in the mode.
struct Entity {
  bool body = false;
  int index = -1;
  Vec3 p, u, theta;
};

/// Bounding-box diagonal of the nodes (1 when it is zero), m.
double model_size(const Model& m) {
  if (m.nodes().empty()) return 1.0;
  Vec3 lo = m.nodes()[0].x, hi = lo;
  for (const auto& n : m.nodes()) {
    lo = lo.cwiseMin(n.x);
    hi = hi.cwiseMax(n.x);
  }
  const double L = (hi - lo).norm();
  return L > 0.0 ? L : 1.0;
}

std::vector<Entity> entities(const System& s, const VecX& x) {
  std::vector<Entity> out;
  auto add = [&](bool body, int i, const Vec3& p) {
    const DofOwner o = body ? DofOwner::body(i) : DofOwner::node(i);
    Entity e{body, i, p, Vec3::Zero(), Vec3::Zero()};
    for (int d = 0; d < 3; ++d) {
      e.u(d) = x(s.dof(o, d));
      e.theta(d) = x(s.dof(o, d + 3));
    }
    out.push_back(e);
  };
  const Model& m = s.model();
  for (int i = 0; i < static_cast<int>(m.nodes().size()); ++i) add(false, i, m.nodes()[i].x);
  for (int b = 0; b < static_cast<int>(m.bodies().size()); ++b)
    if (!m.bodies()[b].fixed) add(true, b, m.bodies()[b].com);
  return out;
}

/// True when joint coordinate i (full index) is a translation (its H column).
bool joint_translation(const System& s, int i) {
  const DofInfo& f = s.dof_info(i);
  const Mat6X H = s.model().joint_matrix(f.index);
  return H.col(f.local).head<3>().squaredNorm() > H.col(f.local).tail<3>().squaredNorm();
}

/// Least-squares rigid twist (v at the centroid, w) of the group's members, and its residual.
void fit_twist(const std::vector<const Entity*>& members, double L, RigidGroupMotion& g) {
  g.centroid.setZero();
  for (const Entity* e : members) g.centroid += e->p;
  g.centroid /= static_cast<double>(members.size());
  // Unknowns (v / L, w): u / L = v / L - [r]x w / L, theta = w, r = p - c.
  Eigen::Matrix<double, 6, 6> N = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  auto rows = [&](const Entity& e) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    const Vec3 r = (e.p - g.centroid) / L;
    A.block<3, 3>(0, 0).setIdentity();
    A.block<3, 3>(0, 3) << 0, r(2), -r(1), -r(2), 0, r(0), r(1), -r(0), 0;  // -[r]x
    A.block<3, 3>(3, 3).setIdentity();
    Eigen::Matrix<double, 6, 1> b;
    b << e.u / L, e.theta;
    return std::make_pair(A, b);
  };
  for (const Entity* e : members) {
    const auto [A, b] = rows(*e);
    N += A.transpose() * A;
    rhs += A.transpose() * b;
  }
  const Eigen::Matrix<double, 6, 1> t = N.ldlt().solve(rhs);
  g.v = t.head<3>() * L;
  g.w = t.tail<3>();
  double res = 0.0, mag = 0.0;
  for (const Entity* e : members) {
    const auto [A, b] = rows(*e);
    res += (A * t - b).squaredNorm();
    mag += b.squaredNorm();
  }
  g.fit_residual = mag > 0.0 ? std::sqrt(res / mag) : 0.0;
}

/// The axis direction with its largest component positive (a line has no sense).
Vec3 canonical_direction(const Vec3& a) {
  Eigen::Index k = 0;
  a.cwiseAbs().maxCoeff(&k);
  return a(k) < 0.0 ? Vec3(-a) : a;
}

/// Axis, point and pitch of a fitted twist (L: model size, to tell a rotation from a
/// translation). The point is the first member's position that lies on the axis (a pin), else the
/// point of the axis closest to the centroid.
void axis_of_twist(const std::vector<const Entity*>& members, double L, RigidGroupMotion& g) {
  const double wn = g.w.norm();
  g.rotation = wn * L > 1e-6 * g.v.norm() && wn > 0.0;
  if (!g.rotation) {
    g.axis = canonical_direction(g.v.normalized());
    g.point = g.centroid;
    g.pitch = 0.0;
    return;
  }
  g.axis = canonical_direction(g.w / wn);
  g.point = g.centroid + g.w.cross(g.v) / (wn * wn);
  g.pitch = g.w.dot(g.v) / (wn * wn);
  if (std::abs(g.pitch) < 1e-6 * L) g.pitch = 0.0;
  const Entity* on_axis = nullptr;  // the first (in model order) on the axis
  for (const Entity* e : members)
    if (!on_axis && (e->p - g.point).cross(g.axis).norm() < 1e-6 * L) on_axis = e;
  if (on_axis) g.point += (on_axis->p - g.point).dot(g.axis) * g.axis;
}

/// Greedy grouping of the moving entities by their twist about the model's centre c0.
std::vector<std::vector<const Entity*>> group_by_twist(const std::vector<Entity>& ents,
                                                       const Thresholds& th, double L, double scale,
                                                       const Vec3& c0) {
  std::vector<std::vector<const Entity*>> groups;
  std::vector<Eigen::Matrix<double, 6, 1>> twists;
  for (const Entity& e : ents) {
    if (std::max(e.u.norm() / L, e.theta.norm()) < th.moving * scale) continue;  // at rest
    Eigen::Matrix<double, 6, 1> t;
    t << (e.u - e.theta.cross(e.p - c0)) / L, e.theta;
    std::size_t k = 0;
    while (k < twists.size() && (twists[k] - t).norm() > th.same_twist * scale) ++k;
    if (k == twists.size()) {
      if (groups.size() == kMaxGroups) throw std::length_error("too many groups");
      twists.push_back(t);
      groups.emplace_back();
    }
    groups[k].push_back(&e);
  }
  return groups;
}

}  // namespace

FreeMotion analyse_free_motion(const System& system, const VecX& x, double noise) {
  const Thresholds th(noise);
  FreeMotion fm;
  const Model& m = system.model();
  const double L = model_size(m);
  const std::vector<Entity> ents = entities(system, x);
  double scale = 0.0;
  Vec3 c0 = Vec3::Zero();
  for (const Entity& e : ents) {
    scale = std::max({scale, e.u.norm() / L, e.theta.norm()});
    c0 += e.p / static_cast<double>(ents.size());
  }
  for (int i = 0; i < system.full_dofs(); ++i)
    if (system.dof_info(i).kind == DofInfo::Kind::joint)
      scale = std::max(scale, std::abs(x(i)) / (joint_translation(system, i) ? L : 1.0));
  if (!(scale > 0.0)) return fm;
  for (int i = 0; i < system.full_dofs(); ++i)
    if (system.dof_info(i).kind == DofInfo::Kind::joint &&
        std::abs(x(i)) / (joint_translation(system, i) ? L : 1.0) >= th.moving * scale)
      fm.joint_coordinates.push_back(i);
  std::vector<std::vector<const Entity*>> grouped;
  try {
    grouped = group_by_twist(ents, th, L, scale, c0);
  } catch (const std::length_error&) {
    fm.piecewise_rigid = false;
    return fm;
  }
  for (const auto& members : grouped) {
    RigidGroupMotion g;
    for (const Entity* e : members) (e->body ? g.bodies : g.nodes).push_back(e->index);
    fit_twist(members, L, g);
    axis_of_twist(members, L, g);
    fm.groups.push_back(std::move(g));
  }
  std::stable_sort(fm.groups.begin(), fm.groups.end(), [](const auto& a, const auto& b) {
    return a.nodes.size() + a.bodies.size() > b.nodes.size() + b.bodies.size();
  });
  return fm;
}

namespace {

/// "(0, 0, 1)": components to 4 significant digits, those below 1e-9 of `unit` as 0.
std::string vec(const Vec3& v, double unit) {
  char buf[96];
  double c[3];
  for (int d = 0; d < 3; ++d) c[d] = std::abs(v(d)) < 1e-9 * unit ? 0.0 : v(d);
  std::snprintf(buf, sizeof buf, "(%.4g, %.4g, %.4g)", c[0], c[1], c[2]);
  return buf;
}

/// "a", "a and b", "a, b and c".
std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (std::size_t k = 0; k < parts.size(); ++k)
    s += (k == 0 ? "" : k + 1 == parts.size() ? " and " : ", ") + parts[k];
  return s;
}

/// "beam arm", "bodies platform, link and nodes n3, n9": whole beams (every node of the member
/// in the group), bodies, then the other nodes (up to 6 named).
std::string members_of(const Model& m, const RigidGroupMotion& g, std::string& single_beam,
                       bool& plural) {
  const std::set<int> in(g.nodes.begin(), g.nodes.end());
  std::map<std::string, bool> whole;  // member -> every node in the group
  std::vector<std::string> order;
  for (const auto& e : m.beams()) {
    const bool both = in.count(e.node_a) && in.count(e.node_b);
    auto [it, fresh] = whole.emplace(e.member, both);
    if (fresh) order.push_back(e.member);
    it->second = it->second && both;
  }
  std::vector<std::string> beams, bodies, nodes;
  std::set<int> covered;
  for (const auto& name : order)
    if (whole[name]) beams.push_back(name);
  for (const auto& e : m.beams())
    if (whole[e.member]) covered.insert({e.node_a, e.node_b});
  for (int b : g.bodies) bodies.push_back(m.bodies()[b].name);
  for (int b : g.bodies) covered.insert(m.bodies()[b].nodes.begin(), m.bodies()[b].nodes.end());
  int others = 0;
  for (int n : g.nodes)
    if (!covered.count(n)) (nodes.size() < 6 ? nodes.push_back(m.nodes()[n].name) : void(++others));
  if (others > 0) nodes.push_back(std::to_string(others) + " more");
  plural = beams.size() + bodies.size() + nodes.size() > 1;
  single_beam = beams.size() == 1 && bodies.empty() && nodes.empty() ? beams[0] : "";
  std::vector<std::string> parts;
  auto add = [&](const char* one, const char* many, const std::vector<std::string>& names) {
    if (names.empty()) return;
    std::string list = names[0];
    for (std::size_t k = 1; k < names.size(); ++k) list += ", " + names[k];
    parts.push_back((names.size() == 1 ? one : many) + list);
  };
  add("beam ", "beams ", beams);
  add("body ", "bodies ", bodies);
  add("node ", "nodes ", nodes);
  return join(parts);
}

/// Whether the group is one beam turning about its own line (a leg's idle spin).
bool idle_spin(const Model& m, const RigidGroupMotion& g, const std::string& beam, double L) {
  if (beam.empty() || !g.rotation || g.pitch != 0.0) return false;
  for (const auto& e : m.beams())
    if (e.member == beam) {
      const Vec3 a = m.nodes()[e.node_a].x, b = m.nodes()[e.node_b].x;
      const Vec3 ta = (a - g.point).cross(g.axis), tb = (b - g.point).cross(g.axis);
      if (ta.norm() > 1e-6 * L || tb.norm() > 1e-6 * L) return false;
    }
  return true;
}

std::string describe_group(const Model& m, const RigidGroupMotion& g, double L,
                           const Thresholds& th) {
  std::string beam;
  bool many = false;
  const std::string who = members_of(m, g, beam, many);
  const std::string through = " about axis " + vec(g.axis, 1.0) + " through " + vec(g.point, L);
  if (idle_spin(m, g, beam, L)) return who + " spins (idle spin)" + through;
  std::string s = who + (g.fit_residual > th.rigid ? " move" + std::string(many ? "" : "s") +
                                                         " (not rigidly, fit residual " +
                                                         std::to_string(g.fit_residual) + ")"
                                                   : "");
  const char* verb_t = many ? " translate rigidly along " : " translates rigidly along ";
  const char* verb_r = many ? " rotate rigidly" : " rotates rigidly";
  const char* verb_s = many ? " move rigidly on a screw" : " moves rigidly on a screw";
  if (!g.rotation) return s + verb_t + vec(g.axis, 1.0);
  if (g.pitch == 0.0) return s + verb_r + through;
  char p[48];
  std::snprintf(p, sizeof p, ", pitch %.4g m/rad", g.pitch);
  return s + verb_s + through + p;
}

std::string describe_joints(const System& s, const std::vector<int>& coords) {
  std::vector<std::string> names;
  const Model& m = s.model();
  for (int i : coords) {
    const DofInfo& f = s.dof_info(i);
    const std::string& j = m.joints()[f.index].name;
    names.push_back(s.joint_dof_count(f.index) == 1 ? j : s.describe(i).substr(6));
  }
  const bool slides = coords.size() == 1 && joint_translation(s, coords[0]);
  if (names.size() == 1) return "joint " + names[0] + (slides ? " slides" : " turns") + " freely";
  return "joints " + join(names) + " move together";
}

}  // namespace

std::string describe_free_motion(const System& system, const VecX& x, double noise) {
  const FreeMotion fm = analyse_free_motion(system, x, noise);
  const Thresholds th(noise);
  const double L = model_size(system.model());
  std::vector<std::string> parts;
  if (!fm.joint_coordinates.empty()) parts.push_back(describe_joints(system, fm.joint_coordinates));
  for (const auto& g : fm.groups) parts.push_back(describe_group(system.model(), g, L, th));
  if (!fm.piecewise_rigid) parts.push_back("nodes move in more than 64 different ways");
  std::string s;
  for (std::size_t k = 0; k < parts.size(); ++k) s += (k ? "; " : "") + parts[k];
  if (noise > 1e-3) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  " (nearly singular model: this direction is known to about %.1g only)", noise);
    s += buf;
  }
  return s;
}

}  // namespace pkmfe
