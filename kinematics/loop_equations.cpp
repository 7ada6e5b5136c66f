#include <cmath>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/loop_equations.hpp>

namespace pkmfe::detail {

namespace {

/// Unit t1, t2 with (n, t1, t2) right-handed and orthonormal (deterministic).
void perpendiculars(const Vec3& n, Vec3& t1, Vec3& t2) {
  const Vec3 ref = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  t1 = n.cross(ref).normalized();
  t2 = n.cross(t1);
}

/// Inverse right Jacobian of SO(3): log(exp(phi) exp(e)) = phi + Jr^-1(phi) e + O(e^2).
Mat3 inverse_right_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  const Mat3 P = skew(phi);
  if (t < 1e-6) return Mat3::Identity() + 0.5 * P + P * P / 12.0;
  const double k = 1.0 / (t * t) - (1.0 + std::cos(t)) / (2.0 * t * std::sin(t));
  return Mat3::Identity() + 0.5 * P + k * P * P;
}

RowValue positional(const LoopRow& row, const LinkGraph& g, const LinkState& s, bool carried) {
  RowValue out;
  const Vec3 xa = point_at(g, s, row.link_a, row.xa);
  const Vec3 xb = point_at(g, s, row.link_b, row.xb);
  const Vec3 d = carried ? Vec3(s.rotation[row.link_b] * row.u) : row.u;
  out.r = d.dot(xa - xb) - row.c;
  out.ga << d, (xa - s.origin[row.link_a]).cross(d);
  out.gb << -d, -(xb - s.origin[row.link_b]).cross(d);
  if (carried) out.gb.tail<3>() += d.cross(xa - xb);
  return out;
}

RowValue angle(const LoopRow& row, const LinkState& s) {
  RowValue out;
  const Vec3 a = s.rotation[row.link_a] * row.u;
  const Vec3 b1 = s.rotation[row.link_b] * row.u;
  const Vec3 b2 = s.rotation[row.link_b] * row.v;
  const double cc = a.dot(b1), ss = a.dot(b2);
  out.r = std::atan2(ss, cc) - row.c;
  const Vec3 g = (cc * a.cross(b2) - ss * a.cross(b1)) / (cc * cc + ss * ss);
  out.ga.tail<3>() = g;
  out.gb.tail<3>() = -g;
  return out;
}

}  // namespace

LinkState written_state(const LinkGraph& g) {
  LinkState s;
  s.origin = g.centre;
  s.rotation.assign(g.centre.size(), Mat3::Identity());
  return s;
}

Vec3 point_at(const LinkGraph& g, const LinkState& s, int link, const Vec3& X) {
  return s.origin[link] + s.rotation[link] * (X - g.centre[link]);
}

Vec3 rotation_log(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Mat3 rotation_exp(const Vec3& w) {
  const double t = w.norm();
  if (t == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(t, w / t).toRotationMatrix();
}

RowValue evaluate(const LoopRow& row, const LinkGraph& g, const LinkState& s, const Mat3& target,
                  bool rates) {
  RowValue out;
  switch (row.kind) {
    case RowKind::coincide:
      return positional(row, g, s, false);
    case RowKind::carried:
      return positional(row, g, s, true);
    case RowKind::pair: {
      const Vec3 a = s.rotation[row.link_a] * row.u;
      const Vec3 b = s.rotation[row.link_b] * row.v;
      out.r = a.dot(b) - row.c;
      out.ga.tail<3>() = a.cross(b);
      out.gb.tail<3>() = b.cross(a);
      return out;
    }
    case RowKind::angle:
      return angle(row, s);
    case RowKind::task_position: {
      const Vec3 x = point_at(g, s, row.link_a, row.xa);
      out.r = row.u.dot(x) - row.c;
      out.ga << row.u, (x - s.origin[row.link_a]).cross(row.u);
      return out;
    }
    case RowKind::task_rotation: {
      const Vec3 phi = rotation_log(target * s.rotation[row.link_a].transpose());
      out.r = phi(row.axis);
      if (rates)
        out.ga(3 + row.axis) = 1.0;
      else
        out.ga.tail<3>() = -inverse_right_jacobian(phi).row(row.axis).transpose();
      return out;
    }
  }
  return out;
}

std::vector<LoopRow> joint_rows(const Model& m, const LinkGraph& g, int j) {
  const Joint& jt = m.joints()[j];
  LoopRow base;
  base.joint = j;
  base.link_a = g.link_of_node[jt.node_a];
  base.link_b = g.link_of_node[jt.node_b];
  base.xa = m.nodes()[jt.node_a].x;
  base.xb = m.nodes()[jt.node_b].x;
  std::vector<LoopRow> rows;
  if (base.link_a == base.link_b || (g.ground[base.link_a] && g.ground[base.link_b])) return rows;
  auto add = [&](RowKind kind, const Vec3& u, const Vec3& v = Vec3::Zero(), double c = 0.0) {
    LoopRow r = base;
    r.kind = kind;
    r.u = u;
    r.v = v;
    r.c = c;
    rows.push_back(r);
  };
  const Vec3 n = jt.axes.empty() ? Vec3::UnitZ() : Vec3(jt.axes[0].normalized());
  Vec3 t1, t2;
  perpendiculars(n, t1, t2);
  const JointType type = jt.type == JointType::flexure
                             ? (jt.flexure_real ? JointType::fixed : JointType::revolute)
                             : jt.type;
  const bool slides = type == JointType::prismatic || type == JointType::cylindrical;
  if (slides) {
    add(RowKind::carried, t1);
    add(RowKind::carried, t2);
  } else if (type == JointType::planar) {
    add(RowKind::carried, n);
  } else {
    for (int k = 0; k < 3; ++k) add(RowKind::coincide, Vec3::Unit(k));
  }
  if (type == JointType::fixed || type == JointType::prismatic) {
    for (int k = 0; k < 3; ++k) add(RowKind::pair, Vec3::Unit(k), Vec3::Unit((k + 1) % 3));
  } else if (type == JointType::revolute || type == JointType::cylindrical ||
             type == JointType::planar) {
    add(RowKind::pair, n, t1);
    add(RowKind::pair, n, t2);
  } else if (type == JointType::universal) {
    const Vec3 n1 = jt.axes[0].normalized(), n2 = jt.axes[1].normalized();
    add(RowKind::pair, n2, n1, n1.dot(n2));  // axis 1 turns with node_b's link, 2 with node_a's
  }
  return rows;
}

LoopRow coordinate_row(const Model& m, const LinkGraph& g, int j) {
  const Joint& jt = m.joints()[j];
  LoopRow r;
  r.joint = j;
  r.link_a = g.link_of_node[jt.node_a];
  r.link_b = g.link_of_node[jt.node_b];
  r.xa = m.nodes()[jt.node_a].x;
  r.xb = m.nodes()[jt.node_b].x;
  const bool ideal_flexure = jt.type == JointType::flexure && !jt.flexure_real;
  if (jt.type == JointType::prismatic) {
    r.kind = RowKind::carried;
    r.u = jt.axes[0].normalized();
  } else if (jt.type == JointType::revolute || ideal_flexure) {
    r.kind = RowKind::angle;
    Vec3 t2;
    perpendiculars(jt.axes[0].normalized(), r.u, t2);
    r.v = t2;
  } else {
    throw InputError("joint '" + jt.name + "' is " + to_string(jt.type) +
                     ": only a joint with one coordinate (revolute, prismatic, flexure with one "
                     "axis) can be an actuator or have limits");
  }
  return r;
}

void assemble(const std::vector<LoopRow>& rows, const LinkGraph& g, const LinkState& s,
              const Mat3& target, bool rates, VecX& r, MatX& J) {
  const double L = g.length;
  r.resize(static_cast<Eigen::Index>(rows.size()));
  J.setZero(static_cast<Eigen::Index>(rows.size()), 6 * g.moving);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LoopRow& row = rows[i];
    const RowValue v = evaluate(row, g, s, target, rates);
    const double sr = row.positional() ? 1.0 / L : 1.0;
    r(i) = sr * v.r;
    auto scatter = [&](int link, const Vec6& grad) {
      if (link < 0 || g.column[link] < 0) return;
      const int c = g.column[link];
      J.block<1, 3>(i, c) += (sr * L) * grad.head<3>().transpose();
      J.block<1, 3>(i, c + 3) += sr * grad.tail<3>().transpose();
    };
    scatter(row.link_a, v.ga);
    if (row.kind != RowKind::task_position && row.kind != RowKind::task_rotation)
      scatter(row.link_b, v.gb);
  }
}

void apply_increment(const LinkGraph& g, const VecX& dz, LinkState& s) {
  for (std::size_t k = 0; k < g.column.size(); ++k) {
    const int c = g.column[k];
    if (c < 0) continue;
    s.origin[k] += g.length * dz.segment<3>(c);
    s.rotation[k] = rotation_exp(dz.segment<3>(c + 3)) * s.rotation[k];
  }
}

}  // namespace pkmfe::detail
