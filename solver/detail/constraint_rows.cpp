#include <cmath>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/solver/detail/constraint_rows.hpp>
#include <string>
#include <utility>

namespace pkmfe::detail {

namespace {

/// Joint rows in the joint frame (see joint_frame): translations and rotations along e1..e3.
const char* const kJointRowNames[6] = {"t1", "t2", "t3", "r1", "r2", "r3"};

ConstraintRow& add_row(std::vector<ConstraintRow>& rows, ConstraintRow::Kind kind, int owner,
                       int local, std::string what) {
  ConstraintRow r;
  r.kind = kind;
  r.owner = owner;
  r.local = local;
  r.what = std::move(what);
  rows.push_back(std::move(r));
  return rows.back();
}

// The terms of every row are structural: a coefficient that happens to be zero at this pose
// is kept, so that the same elimination replays at any pose (refill()).

void add_support_rows(const Model& m, std::vector<ConstraintRow>& rows) {
  for (std::size_t s = 0; s < m.supports().size(); ++s) {
    const Support& sp = m.supports()[s];
    for (int d = 0; d < 6; ++d) {
      if (!sp.fixed[d]) continue;
      auto& r = add_row(rows, ConstraintRow::Kind::support, static_cast<int>(s), d,
                        "support of node " + m.nodes()[sp.node].name + " " + dof_name(d));
      r.terms.push_back({6 * sp.node + d, 0.0});
    }
  }
}

void add_fixed_body_rows(const Model& m, const DofMap& dofs, std::vector<ConstraintRow>& rows) {
  for (int b = 0; b < dofs.n_bodies; ++b) {
    if (!m.bodies()[b].fixed) continue;
    for (int d = 0; d < 6; ++d) {
      auto& r = add_row(rows, ConstraintRow::Kind::fixed_body, b, d,
                        "fixed body " + m.bodies()[b].name + " " + dof_name(d));
      r.terms.push_back({dofs.dof(DofOwner::body(b), d), 0.0});
    }
  }
}

void add_locked_rows(const Model& m, const DofMap& dofs, std::vector<ConstraintRow>& rows) {
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    for (std::size_t k = 0; k < jt.actuation.size(); ++k) {
      if (jt.actuation[k] != Actuation::locked) continue;
      auto& r = add_row(rows, ConstraintRow::Kind::locked, static_cast<int>(j), static_cast<int>(k),
                        "locked coordinate " + std::to_string(k + 1) + " of joint " + jt.name);
      r.terms.push_back({dofs.joint_offset[j] + static_cast<int>(k), 0.0});
    }
  }
}

/// Rigid attachments u_P - G_P u_G = 0 (Ch.5 eq 7): translation rows couple the body's
/// translation d and the two rotations of the lever-arm cross product.
void add_attachment_rows(const Model& m, const DofMap& dofs, std::vector<ConstraintRow>& rows) {
  static const int kCross[3][2] = {{4, 5}, {3, 5}, {3, 4}};
  for (int b = 0; b < dofs.n_bodies; ++b) {
    const RigidBody& body = m.bodies()[b];
    for (int node : body.nodes) {
      for (int d = 0; d < 6; ++d) {
        auto& r = add_row(rows, ConstraintRow::Kind::attachment, node, d,
                          "attachment of node " + m.nodes()[node].name + " to body " + body.name +
                              " " + dof_name(d));
        r.terms.push_back({6 * node + d, 0.0});
        r.terms.push_back({dofs.dof(DofOwner::body(b), d), 0.0});
        if (d < 3)
          for (int c : kCross[d]) r.terms.push_back({dofs.dof(DofOwner::body(b), c), 0.0});
      }
    }
  }
}

/// Joints u_a - u_b - H theta = 0 (Ch.5 eqs 1-3), written in the joint's own frame Q
/// (rows Q (u_a - u_b) - Q H theta for the translations and for the rotations), so that the
/// rows that are redundant in a loop (e.g. the out-of-plane rows of a planar loop) are the
/// same at every pose of the mechanism.
void add_joint_rows(const Model& m, const DofMap& dofs, std::vector<ConstraintRow>& rows) {
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    for (int d = 0; d < 6; ++d) {
      auto& r = add_row(rows, ConstraintRow::Kind::joint, static_cast<int>(j), d,
                        "joint " + jt.name + " " + kJointRowNames[d]);
      const int g = d < 3 ? 0 : 3;
      for (int c = 0; c < 3; ++c) r.terms.push_back({6 * jt.node_a + g + c, 0.0});
      for (int c = 0; c < 3; ++c) r.terms.push_back({6 * jt.node_b + g + c, 0.0});
      for (int k = 0; k < dofs.joint_count[j]; ++k)
        r.terms.push_back({dofs.joint_offset[j] + k, 0.0});
    }
  }
}

/// u_P - G_P u_G: 1 on the node's dof, -G_P(local, .) on the body's dofs.
void set_attachment_coefficients(const Model& m, ConstraintRow& r) {
  const int node = r.owner;
  const RigidBody& body = m.bodies()[m.body_of_node(node)];
  const Mat6 G = rigid_transfer(m.nodes()[node].x, body.com);
  const int body_base = r.terms[1].first - r.local;
  for (auto& t : r.terms)
    t.second = t.first == 6 * node + r.local ? 1.0 : -G(r.local, t.first - body_base);
}

/// Row d of Q (u_a - u_b) - Q H theta (translation or rotation part) for the joint's H and frame
/// Q.
void set_joint_coefficients(const Mat6X& H, const Mat3& Q, ConstraintRow& r) {
  const int d = r.local % 3, g = r.local < 3 ? 0 : 3;
  for (int c = 0; c < 3; ++c) {
    r.terms[c].second = Q(d, c);
    r.terms[3 + c].second = -Q(d, c);
  }
  for (int k = 0; k < H.cols(); ++k) r.terms[6 + k].second = -Q.row(d).dot(H.col(k).segment<3>(g));
}

/// Smallest sine of the angle between a joint's axis e1 and the link-fixed direction its frame's
/// second axis is taken from (below it the next candidate is tried): e2 is that direction's
/// component normal to e1, normalised, so at most 1 / 0.25 = 4 times its round-off.
constexpr double kMinReferenceSine = 0.25;

/// True (and ref = c) if c is a direction at least kMinReferenceSine away from e1.
bool accept_reference(const Vec3& c, const Vec3& e1, Vec3& ref) {
  const double n = c.norm();
  if (!(n > 0.0) || !std::isfinite(n) || e1.cross(c).norm() < kMinReferenceSine * n) return false;
  ref = c / n;
  return true;
}

/// A direction fixed in the link that `node` belongs to, not within kMinReferenceSine of e1:
/// the axis of each beam element at the node (from the node to the element's other end), then
/// the direction to each other node and to the centre of mass of the node's rigid body, then the
/// `up` vector of each beam element at the node that has one. False if none qualifies.
bool link_reference(const Model& m, int node, const Vec3& e1, Vec3& ref) {
  const Vec3& x = m.nodes()[node].x;
  for (const BeamElement& be : m.beams()) {
    if (be.node_a != node && be.node_b != node) continue;
    const int other = be.node_a == node ? be.node_b : be.node_a;
    if (accept_reference(m.nodes()[other].x - x, e1, ref)) return true;
  }
  const int b = m.body_of_node(node);
  if (b >= 0) {
    const RigidBody& body = m.bodies()[b];
    for (int k : body.nodes)
      if (k != node && accept_reference(m.nodes()[k].x - x, e1, ref)) return true;
    if (accept_reference(body.com - x, e1, ref)) return true;
  }
  for (const BeamElement& be : m.beams())
    if ((be.node_a == node || be.node_b == node) && accept_reference(be.orientation.up, e1, ref))
      return true;
  return false;
}

/// Directions of H (rotation-only or translation-only columns): the first one, then the second
/// one's component normal to it if there is one. Returns their count (0 for joints without a
/// direction: fixed, spherical, real flexure).
int joint_directions(const Mat6X& H, Vec3 dirs[2]) {
  if (H.cols() == 6) return 0;
  if (H.cols() == 3 && H.block<3, 3>(3, 0).isIdentity() && H.topRows<3>().isZero()) return 0;
  int nd = 0;
  for (int k = 0; k < H.cols() && nd < 2; ++k) {
    const Vec3 t = H.col(k).head<3>(), w = H.col(k).tail<3>();
    const bool t_only = t.norm() > 0.5 && w.norm() < 1e-12;
    const bool w_only = w.norm() > 0.5 && t.norm() < 1e-12;
    if (!(t_only || w_only)) continue;
    Vec3 v = t_only ? t : w;
    if (nd == 1) {
      v -= v.dot(dirs[0]) * dirs[0];
      if (v.norm() < 1e-6) continue;
    }
    dirs[nd++] = v.normalized();
  }
  return nd;
}

/// The frame of joint `j` with matrix H at the model's pose (see joint_frame).
Mat3 frame_of(const Model& m, const Joint& jt, const Mat6X& H) {
  Vec3 dirs[2];
  const int nd = joint_directions(H, dirs);
  if (nd == 0) return Mat3::Identity();
  const Vec3 e1 = dirs[0];
  Vec3 e2 = dirs[1];
  if (nd == 1) {
    Vec3 ref;
    if (!link_reference(m, jt.node_a, e1, ref) && !link_reference(m, jt.node_b, e1, ref))
      ref = std::abs(e1.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e2 = (ref - ref.dot(e1) * e1).normalized();
  }
  Mat3 Q;
  Q.row(0) = e1;
  Q.row(1) = e2;
  Q.row(2) = e1.cross(e2);
  return Q;
}

}  // namespace

Mat3 joint_frame(const Model& m, int j) {
  const Joint& jt = m.joints()[j];
  return frame_of(m, jt, m.joint_matrix(j));
}

std::vector<ConstraintRow> build_constraint_rows(const Model& m, const DofMap& dofs) {
  std::vector<ConstraintRow> rows;
  add_support_rows(m, rows);
  add_fixed_body_rows(m, dofs, rows);
  add_locked_rows(m, dofs, rows);
  add_attachment_rows(m, dofs, rows);
  add_joint_rows(m, dofs, rows);
  refresh_row_values(m, rows);
  return rows;
}

void refresh_row_values(const Model& m, std::vector<ConstraintRow>& rows) {
  static const std::string no_context;
  int joint = -1;  // the joint whose H and frame are current (its rows are consecutive)
  Mat6X H;
  Mat3 Q;
  for (auto& r : rows) {
    switch (r.kind) {
      case ConstraintRow::Kind::support:
      case ConstraintRow::Kind::fixed_body:
      case ConstraintRow::Kind::locked:
        r.terms[0].second = 1.0;
        break;
      case ConstraintRow::Kind::attachment:
        set_attachment_coefficients(m, r);
        break;
      case ConstraintRow::Kind::joint:
        if (r.owner != joint) {
          const Joint& jt = m.joints()[r.owner];
          H = pkmfe::joint_matrix(jt.type, jt.axes, jt.flexure_real, no_context);
          Q = frame_of(m, jt, H);
          joint = r.owner;
        }
        set_joint_coefficients(H, Q, r);
        break;
    }
  }
}

}  // namespace pkmfe::detail
