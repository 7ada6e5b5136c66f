#include <algorithm>
#include <cmath>
#include <map>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/solver/detail/system_impl.hpp>
#include <pkmfe/solver/system.hpp>
#include <utility>

namespace pkmfe {

namespace detail {

namespace {

const char* const kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
/// Joint rows in the joint frame (see joint_frame): translations and rotations along e1..e3.
const char* const kJointRowNames[6] = {"t1", "t2", "t3", "r1", "r2", "r3"};

}  // namespace

/// Orthonormal joint frame (rows e1, e2, e3): e1 along the first column of H that has a
/// direction (its rotation or translation part), e2 along the second one's component normal to
/// e1 if there is one, e3 = e1 x e2; identity for joints without a direction (fixed, spherical,
/// real flexure).
Mat3 joint_frame(const Mat6X& H) {
  Vec3 dirs[2];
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
  if (H.cols() == 3 && H.block<3, 3>(3, 0).isIdentity() && H.topRows<3>().isZero()) nd = 0;
  if (H.cols() == 6) nd = 0;
  if (nd == 0) return Mat3::Identity();
  const Vec3 e1 = dirs[0];
  Vec3 e2;
  if (nd == 2) {
    e2 = dirs[1];
  } else {
    const Vec3 ref = std::abs(e1.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    e2 = (ref - ref.dot(e1) * e1).normalized();
  }
  Mat3 Q;
  Q.row(0) = e1;
  Q.row(1) = e2;
  Q.row(2) = e1.cross(e2);
  return Q;
}

/// Joint coordinate stiffness (m x m, column-major) including elastic actuation.
void joint_stiffness(const Joint& j, int m, double* out) {
  for (int i = 0; i < m * m; ++i) out[i] = 0.0;
  if (j.stiffness.size() != 0)
    for (int c = 0; c < m; ++c)
      for (int r = 0; r < m; ++r) out[r + m * c] = j.stiffness(r, c);
  for (int k = 0; k < static_cast<int>(j.actuation.size()); ++k)
    if (j.actuation[k] == Actuation::elastic && k < static_cast<int>(j.actuator_stiffness.size()))
      out[k + m * k] += j.actuator_stiffness[k];
}

// ---- DOF map -------------------------------------------------------------------------------

void SystemImpl::build_dof_map() {
  const Model& m = *model;
  n_nodes = static_cast<int>(m.nodes().size());
  n_bodies = static_cast<int>(m.bodies().size());
  joint_offset.assign(m.joints().size() + 1, 0);
  joint_count.assign(m.joints().size(), 0);
  int off = 6 * (n_nodes + n_bodies);
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    joint_offset[j] = off;
    joint_count[j] = static_cast<int>(m.joint_matrix(static_cast<int>(j)).cols());
    off += joint_count[j];
  }
  joint_offset[m.joints().size()] = off;
  n_full = off;
  info.resize(n_full);
  for (int i = 0; i < n_nodes; ++i)
    for (int d = 0; d < 6; ++d) info[6 * i + d] = {DofInfo::Kind::node, i, d};
  for (int b = 0; b < n_bodies; ++b)
    for (int d = 0; d < 6; ++d) info[6 * (n_nodes + b) + d] = {DofInfo::Kind::body, b, d};
  for (std::size_t j = 0; j < m.joints().size(); ++j)
    for (int k = 0; k < joint_count[j]; ++k)
      info[joint_offset[j] + k] = {DofInfo::Kind::joint, static_cast<int>(j), k};
}

int SystemImpl::dof(const DofOwner& owner, int d) const {
  return owner.kind == DofOwner::Kind::node ? 6 * owner.index + d : 6 * (n_nodes + owner.index) + d;
}

std::string SystemImpl::describe(int i) const {
  const DofInfo& f = info.at(i);
  const Model& m = *model;
  switch (f.kind) {
    case DofInfo::Kind::node:
      return "node " + m.nodes()[f.index].name + " " + kDofNames[f.local];
    case DofInfo::Kind::body:
      return "body " + m.bodies()[f.index].name + " " + kDofNames[f.local];
    case DofInfo::Kind::joint: {
      const auto names = joint_coordinate_names(m.joint_matrix(f.index));
      return "joint " + m.joints()[f.index].name + " " + names.at(f.local);
    }
  }
  return "?";
}

// ---- constraints ---------------------------------------------------------------------------

void SystemImpl::build_constraint_rows() {
  const Model& m = *model;
  rows.clear();
  auto add_row = [&](ConstraintRow::Kind kind, int owner, int local, std::string what) {
    ConstraintRow r;
    r.kind = kind;
    r.owner = owner;
    r.local = local;
    r.what = std::move(what);
    rows.push_back(std::move(r));
    return &rows.back();
  };
  // The terms of every row are structural: a coefficient that happens to be zero at this pose
  // is kept, so that the same elimination replays at any pose (refill()).
  for (std::size_t s = 0; s < m.supports().size(); ++s) {
    const Support& sp = m.supports()[s];
    for (int d = 0; d < 6; ++d) {
      if (!sp.fixed[d]) continue;
      auto* r = add_row(ConstraintRow::Kind::support, static_cast<int>(s), d,
                        "support of node " + m.nodes()[sp.node].name + " " + kDofNames[d]);
      r->terms.push_back({6 * sp.node + d, 0.0});
    }
  }
  for (int b = 0; b < n_bodies; ++b) {
    if (!m.bodies()[b].fixed) continue;
    for (int d = 0; d < 6; ++d) {
      auto* r = add_row(ConstraintRow::Kind::fixed_body, b, d,
                        "fixed body " + m.bodies()[b].name + " " + kDofNames[d]);
      r->terms.push_back({dof(DofOwner::body(b), d), 0.0});
    }
  }
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    for (std::size_t k = 0; k < jt.actuation.size(); ++k) {
      if (jt.actuation[k] != Actuation::locked) continue;
      auto* r = add_row(ConstraintRow::Kind::locked, static_cast<int>(j), static_cast<int>(k),
                        "locked coordinate " + std::to_string(k + 1) + " of joint " + jt.name);
      r->terms.push_back({joint_offset[j] + static_cast<int>(k), 0.0});
    }
  }
  // Rigid attachments u_P - G_P u_G = 0 (Ch.5 eq 7): translation rows couple the body's
  // translation d and the two rotations of the lever-arm cross product.
  static const int kCross[3][2] = {{4, 5}, {3, 5}, {3, 4}};
  for (int b = 0; b < n_bodies; ++b) {
    const RigidBody& body = m.bodies()[b];
    for (int node : body.nodes) {
      for (int d = 0; d < 6; ++d) {
        auto* r = add_row(ConstraintRow::Kind::attachment, node, d,
                          "attachment of node " + m.nodes()[node].name + " to body " + body.name +
                              " " + kDofNames[d]);
        r->terms.push_back({6 * node + d, 0.0});
        r->terms.push_back({dof(DofOwner::body(b), d), 0.0});
        if (d < 3)
          for (int c : kCross[d]) r->terms.push_back({dof(DofOwner::body(b), c), 0.0});
      }
    }
  }
  // Joints u_a - u_b - H theta = 0 (Ch.5 eqs 1-3), written in the joint's own frame Q
  // (rows Q (u_a - u_b) - Q H theta for the translations and for the rotations), so that the
  // rows that are redundant in a loop (e.g. the out-of-plane rows of a planar loop) are the
  // same at every pose of the mechanism.
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    for (int d = 0; d < 6; ++d) {
      auto* r = add_row(ConstraintRow::Kind::joint, static_cast<int>(j), d,
                        "joint " + jt.name + " " + kJointRowNames[d]);
      const int g = d < 3 ? 0 : 3;
      for (int c = 0; c < 3; ++c) r->terms.push_back({6 * jt.node_a + g + c, 0.0});
      for (int c = 0; c < 3; ++c) r->terms.push_back({6 * jt.node_b + g + c, 0.0});
      for (int k = 0; k < joint_count[j]; ++k) r->terms.push_back({joint_offset[j] + k, 0.0});
    }
  }
  refresh_row_values();
}

void SystemImpl::refresh_row_values() {
  const Model& m = *model;
  static const std::string no_context;
  for (auto& r : rows) {
    switch (r.kind) {
      case ConstraintRow::Kind::support:
      case ConstraintRow::Kind::fixed_body:
      case ConstraintRow::Kind::locked:
        r.terms[0].second = 1.0;
        break;
      case ConstraintRow::Kind::attachment: {
        const int node = r.owner;
        const RigidBody& body = m.bodies()[m.body_of_node(node)];
        const Mat6 G = rigid_transfer(m.nodes()[node].x, body.com);
        const int body_base = r.terms[1].first - r.local;
        for (auto& t : r.terms)
          t.second = t.first == 6 * node + r.local ? 1.0 : -G(r.local, t.first - body_base);
        break;
      }
      case ConstraintRow::Kind::joint: {
        const Joint& jt = m.joints()[r.owner];
        const Mat6X H = pkmfe::joint_matrix(jt.type, jt.axes, jt.flexure_real, no_context);
        const Mat3 Q = joint_frame(H);
        const int d = r.local % 3, g = r.local < 3 ? 0 : 3;
        for (int c = 0; c < 3; ++c) {
          r.terms[c].second = Q(d, c);
          r.terms[3 + c].second = -Q(d, c);
        }
        for (int k = 0; k < H.cols(); ++k)
          r.terms[6 + k].second = -Q.row(d).dot(H.col(k).segment<3>(g));
        break;
      }
    }
  }
}

namespace {

/// One entry of a sparse combination during elimination: its value slot on the tape and the
/// sum of the absolute values of the terms that formed it (to tell round-off from a genuine
/// coefficient).
struct Entry {
  int slot = -1;
  double magnitude = 0.0;
};
using Expr = std::map<int, Entry>;

int preference(const DofInfo& f) {
  switch (f.kind) {
    case DofInfo::Kind::node:
      return 0;
    case DofInfo::Kind::body:
      return 1;
    case DofInfo::Kind::joint:
      return 2;
  }
  return 3;
}

}  // namespace

void SystemImpl::eliminate() {
  // Gaussian elimination of the constraint rows in order, with threshold pivoting and rank
  // detection, recorded on a tape of scalar operations so that refill() can replay it at a new
  // pose without allocating. Slots [0, n_coef) of `slots` hold the row coefficients.
  tape.clear();
  slots.clear();
  for (const auto& r : rows)
    for (const auto& t : r.terms) slots.push_back(t.second);
  n_coef = static_cast<int>(slots.size());
  auto new_slot = [&]() {
    slots.push_back(0.0);
    return static_cast<int>(slots.size()) - 1;
  };
  std::vector<Expr> expr(n_full);  // x_s = sum_j value(slot) x_j over masters j
  std::vector<char> is_slave(n_full, 0);
  std::vector<std::vector<int>> users(n_full);  // master -> slaves whose expr contain it
  summary = ConstraintSummary{};
  summary.rows = static_cast<int>(rows.size());
  pivots.assign(rows.size(), -1);
  int coef = 0;
  for (std::size_t ri = 0; ri < rows.size(); ++ri) {
    ConstraintRow& row = rows[ri];
    // Substitute the slaves: the row over masters only, in contiguous slots.
    Expr r;
    const int row_begin = static_cast<int>(slots.size());
    for (const auto& t : row.terms) {
      const int cslot = coef++;
      if (is_slave[t.first]) {
        for (const auto& e : expr[t.first]) {
          auto it = r.find(e.first);
          if (it == r.end()) it = r.emplace(e.first, Entry{new_slot(), 0.0}).first;
          tape.push_back({TapeOp::Kind::add_product, it->second.slot, cslot, e.second.slot});
          it->second.magnitude +=
              std::abs(slots[cslot]) * (e.second.magnitude + std::abs(slots[e.second.slot]));
          slots[it->second.slot] += slots[cslot] * slots[e.second.slot];
        }
      } else {
        auto it = r.find(t.first);
        if (it == r.end()) it = r.emplace(t.first, Entry{new_slot(), 0.0}).first;
        tape.push_back({TapeOp::Kind::add, it->second.slot, cslot, -1});
        it->second.magnitude += std::abs(slots[cslot]);
        slots[it->second.slot] += slots[cslot];
      }
    }
    const int row_end = static_cast<int>(slots.size());
    double vmax = 0.0, mmax = 0.0;
    for (const auto& e : r) {
      vmax = std::max(vmax, std::abs(slots[e.second.slot]));
      mmax = std::max(mmax, e.second.magnitude);
    }
    int pivot = -1;
    if (mmax > 0.0 && vmax >= options.rank_tolerance * mmax) {
      int best_pref = 99;
      double best = 0.0;
      for (const auto& e : r) {
        const double a = std::abs(slots[e.second.slot]);
        if (a < options.pivot_threshold * vmax) continue;
        const int p = preference(info[e.first]);
        if (p < best_pref || (p == best_pref && a > best * (1.0 + 1e-12))) {
          best_pref = p;
          best = a;
          pivot = e.first;
        }
      }
    }
    pivots[ri] = pivot;
    if (pivot < 0) {
      ++summary.redundant;
      summary.redundant_rows.push_back(row.what);
      row.independent = false;
      // On replay the row must stay dependent.
      tape.push_back(
          {TapeOp::Kind::check_redundant, row_begin, row_end, -1, std::max(mmax, 1e-300)});
      continue;
    }
    row.independent = true;
    const int pslot = r[pivot].slot;
    tape.push_back({TapeOp::Kind::check_pivot, row_begin, row_end, pslot,
                    std::abs(slots[pslot]) / std::max(vmax, 1e-300)});
    // x_p = -(1/c_p) sum_{j != p} c_j x_j
    const double cp = slots[pslot];
    Expr e;
    for (const auto& t : r) {
      if (t.first == pivot) continue;
      const int s_new = new_slot();
      tape.push_back({TapeOp::Kind::neg_div, s_new, t.second.slot, pslot});
      slots[s_new] = -slots[t.second.slot] / cp;
      e[t.first] = {s_new, t.second.magnitude / std::abs(cp)};
    }
    // Substitute x_p into the slaves that use it.
    for (int s : users[pivot]) {
      auto it = expr[s].find(pivot);
      if (it == expr[s].end()) continue;
      const Entry c = it->second;
      expr[s].erase(it);
      for (const auto& t : e) {
        auto jt = expr[s].find(t.first);
        if (jt == expr[s].end()) {
          jt = expr[s].emplace(t.first, Entry{new_slot(), 0.0}).first;
          users[t.first].push_back(s);
        }
        tape.push_back({TapeOp::Kind::add_product, jt->second.slot, c.slot, t.second.slot});
        jt->second.magnitude +=
            std::abs(slots[c.slot]) * (t.second.magnitude + std::abs(slots[t.second.slot])) +
            c.magnitude * std::abs(slots[t.second.slot]);
        slots[jt->second.slot] += slots[c.slot] * slots[t.second.slot];
      }
    }
    users[pivot].clear();
    for (const auto& t : e) users[t.first].push_back(pivot);
    expr[pivot] = std::move(e);
    is_slave[pivot] = 1;
  }
  summary.eliminated = summary.rows - summary.redundant;

  // Masters are numbered in increasing full index.
  z_of_x.assign(n_full, -1);
  n_reduced = 0;
  for (int i = 0; i < n_full; ++i)
    if (!is_slave[i]) z_of_x[i] = n_reduced++;

  // T as CSR rows (x -> list of (z, value)), entries sorted by z; each remembers its slot.
  // Entries that are round-off at this pose are kept: they are structural.
  t_row_start.assign(n_full + 1, 0);
  t_col.clear();
  t_val.clear();
  t_slot.clear();
  for (int i = 0; i < n_full; ++i) {
    t_row_start[i] = static_cast<int>(t_col.size());
    if (!is_slave[i]) {
      t_col.push_back(z_of_x[i]);
      t_val.push_back(1.0);
      t_slot.push_back(-1);
      continue;
    }
    std::vector<std::pair<int, int>> entries;
    for (const auto& t : expr[i]) entries.push_back({z_of_x[t.first], t.second.slot});
    std::sort(entries.begin(), entries.end());
    for (const auto& en : entries) {
      t_col.push_back(en.first);
      t_val.push_back(slots[en.second]);
      t_slot.push_back(en.second);
    }
  }
  t_row_start[n_full] = static_cast<int>(t_col.size());
}

bool SystemImpl::replay() {
  // Coefficients into [0, n_coef), everything else from zero.
  int c = 0;
  for (const auto& r : rows)
    for (const auto& t : r.terms) slots[c++] = t.second;
  std::fill(slots.begin() + n_coef, slots.end(), 0.0);
  for (const TapeOp& op : tape) {
    switch (op.kind) {
      case TapeOp::Kind::add:
        slots[op.dst] += slots[op.a];
        break;
      case TapeOp::Kind::add_product:
        slots[op.dst] += slots[op.a] * slots[op.b];
        break;
      case TapeOp::Kind::neg_div:
        slots[op.dst] = -slots[op.a] / slots[op.b];
        break;
      case TapeOp::Kind::check_pivot: {
        // The recorded pivot must remain a good pivot of its row (within a factor 100 of
        // its relative size when it was chosen, and above the rank tolerance).
        double vmax = 0.0;
        for (int k = op.dst; k < op.a; ++k) vmax = std::max(vmax, std::abs(slots[k]));
        const double p = std::abs(slots[op.b]);
        if (!(p > 0.0) || p < 0.01 * op.ref * vmax) return false;
        break;
      }
      case TapeOp::Kind::check_redundant: {
        double vmax = 0.0;
        for (int k = op.dst; k < op.a; ++k) vmax = std::max(vmax, std::abs(slots[k]));
        if (vmax > 1e3 * options.rank_tolerance * op.ref) return false;
        break;
      }
    }
  }
  for (std::size_t k = 0; k < t_val.size(); ++k)
    if (t_slot[k] >= 0) t_val[k] = slots[t_slot[k]];
  return true;
}

void SystemImpl::build_T_matrix() {
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(t_col.size());
  for (int i = 0; i < n_full; ++i)
    for (int k = t_row_start[i]; k < t_row_start[i + 1]; ++k)
      trip.emplace_back(i, t_col[k], t_val[k]);
  T.resize(n_full, n_reduced);
  T.setFromTriplets(trip.begin(), trip.end());
  T.makeCompressed();
  // CSC position of each CSR entry, to refresh T's values in place.
  t_csc_pos.assign(t_col.size(), -1);
  const int* outer = T.outerIndexPtr();
  const int* inner = T.innerIndexPtr();
  for (int i = 0; i < n_full; ++i)
    for (int k = t_row_start[i]; k < t_row_start[i + 1]; ++k) {
      const int col = t_col[k];
      const int* it = std::lower_bound(inner + outer[col], inner + outer[col + 1], i);
      t_csc_pos[k] = static_cast<int>(it - inner);
    }
}

// ---- blocks --------------------------------------------------------------------------------

void SystemImpl::build_blocks() {
  const Model& m = *model;
  blocks.clear();
  auto node_dofs = [](Block& b, int node) {
    for (int d = 0; d < 6; ++d) b.dofs.push_back(6 * node + d);
  };
  for (std::size_t e = 0; e < m.beams().size(); ++e) {
    Block b;
    b.kind = Block::Kind::beam;
    b.item = static_cast<int>(e);
    node_dofs(b, m.beams()[e].node_a);
    node_dofs(b, m.beams()[e].node_b);
    blocks.push_back(std::move(b));
  }
  for (int i = 0; i < n_bodies; ++i) {
    Block b;
    b.kind = Block::Kind::body_mass;
    b.item = i;
    for (int d = 0; d < 6; ++d) b.dofs.push_back(dof(DofOwner::body(i), d));
    blocks.push_back(std::move(b));
  }
  for (std::size_t i = 0; i < m.point_masses().size(); ++i) {
    Block b;
    b.kind = Block::Kind::point_mass;
    b.item = static_cast<int>(i);
    node_dofs(b, m.point_masses()[i].node);
    blocks.push_back(std::move(b));
  }
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    if (jt.mass_a.m > 0.0 || jt.mass_a.J.norm() > 0.0) {
      Block b;
      b.kind = Block::Kind::joint_mass_a;
      b.item = static_cast<int>(j);
      node_dofs(b, jt.node_a);
      blocks.push_back(std::move(b));
    }
    if (jt.mass_b.m > 0.0 || jt.mass_b.J.norm() > 0.0) {
      Block b;
      b.kind = Block::Kind::joint_mass_b;
      b.item = static_cast<int>(j);
      node_dofs(b, jt.node_b);
      blocks.push_back(std::move(b));
    }
    bool stiff = jt.stiffness.size() != 0;
    for (auto a : jt.actuation) stiff = stiff || a == Actuation::elastic;
    if (stiff && joint_count[j] > 0) {
      Block b;
      b.kind = Block::Kind::joint_stiffness;
      b.item = static_cast<int>(j);
      for (int k = 0; k < joint_count[j]; ++k) b.dofs.push_back(joint_offset[j] + k);
      blocks.push_back(std::move(b));
    }
  }
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    Block b;
    b.kind = Block::Kind::spring;
    b.item = static_cast<int>(s);
    node_dofs(b, m.springs()[s].node_a);
    if (m.springs()[s].node_b >= 0) node_dofs(b, m.springs()[s].node_b);
    blocks.push_back(std::move(b));
  }
  max_block_dofs = 0;
  for (const auto& b : blocks)
    max_block_dofs = std::max(max_block_dofs, static_cast<int>(b.dofs.size()));
}

bool SystemImpl::block_has_stiffness(const Block& b) {
  return b.kind == Block::Kind::beam || b.kind == Block::Kind::spring ||
         b.kind == Block::Kind::joint_stiffness;
}
bool SystemImpl::block_has_mass(const Block& b) {
  return b.kind != Block::Kind::spring && b.kind != Block::Kind::joint_stiffness;
}

void SystemImpl::build_reduced_pattern() {
  // Local z sets and T-entry references per block.
  std::vector<Eigen::Triplet<double>> kt, mt;
  for (auto& b : blocks) {
    b.z.clear();
    b.row_start.assign(b.dofs.size() + 1, 0);
    b.entry_local_z.clear();
    b.entry_t_index.clear();
    for (std::size_t i = 0; i < b.dofs.size(); ++i) {
      const int x = b.dofs[i];
      for (int k = t_row_start[x]; k < t_row_start[x + 1]; ++k) b.z.push_back(t_col[k]);
    }
    std::sort(b.z.begin(), b.z.end());
    b.z.erase(std::unique(b.z.begin(), b.z.end()), b.z.end());
    for (std::size_t i = 0; i < b.dofs.size(); ++i) {
      b.row_start[i] = static_cast<int>(b.entry_local_z.size());
      const int x = b.dofs[i];
      for (int k = t_row_start[x]; k < t_row_start[x + 1]; ++k) {
        const auto it = std::lower_bound(b.z.begin(), b.z.end(), t_col[k]);
        b.entry_local_z.push_back(static_cast<int>(it - b.z.begin()));
        b.entry_t_index.push_back(k);
      }
    }
    b.row_start[b.dofs.size()] = static_cast<int>(b.entry_local_z.size());
    auto& trip = block_has_stiffness(b) ? kt : mt;
    for (int zi : b.z)
      for (int zj : b.z) trip.emplace_back(zi, zj, 1.0);
  }
  // A common pattern for K and M keeps K - sigma M's pattern equal to both (one symbolic
  // analysis serves statics and the shifted eigenproblem).
  std::vector<Eigen::Triplet<double>> all = kt;
  all.insert(all.end(), mt.begin(), mt.end());
  // Diagonal always present (a dof with no stiffness still gets a stored zero).
  for (int i = 0; i < n_reduced; ++i) all.emplace_back(i, i, 1.0);
  K.resize(n_reduced, n_reduced);
  K.setFromTriplets(all.begin(), all.end());
  K.makeCompressed();
  M = K;
  // Positions in the CSC value array for every (local zi, local zj) of every block.
  const int* outer = K.outerIndexPtr();
  const int* inner = K.innerIndexPtr();
  for (auto& b : blocks) {
    const int nz = static_cast<int>(b.z.size());
    b.pos.assign(static_cast<std::size_t>(nz) * nz, -1);
    for (int c = 0; c < nz; ++c) {
      const int col = b.z[c];
      const int* begin = inner + outer[col];
      const int* end = inner + outer[col + 1];
      for (int r = 0; r < nz; ++r) {
        const int* it = std::lower_bound(begin, end, b.z[r]);
        b.pos[static_cast<std::size_t>(c) * nz + r] = static_cast<int>(it - inner);
      }
    }
  }
  max_block_z = 0;
  for (const auto& b : blocks) max_block_z = std::max(max_block_z, static_cast<int>(b.z.size()));
}

// ---- element matrices ----------------------------------------------------------------------

void SystemImpl::element_matrices(const Block& b, Mat12& Ke, Mat12& Me, int& n) const {
  const Model& m = *model;
  Ke.setZero();
  Me.setZero();
  n = static_cast<int>(b.dofs.size());
  switch (b.kind) {
    case Block::Kind::beam: {
      const BeamElement& e = m.beams()[b.item];
      const Vec3& xa = m.nodes()[e.node_a].x;
      const Vec3& xb = m.nodes()[e.node_b].x;
      const Mat3 R = beam_frame(xa, xb, e.orientation);
      const Mat12 Tb = beam_transformation(R);
      const double L = (xb - xa).norm();
      Ke.noalias() =
          Tb.transpose() * beam_stiffness_local(L, e.section, e.material, options.beam) * Tb;
      Me.noalias() = Tb.transpose() *
                     beam_mass_local(L, e.section, e.material, options.mass, options.beam) * Tb;
      break;
    }
    case Block::Kind::body_mass: {
      const RigidBody& body = m.bodies()[b.item];
      Me.topLeftCorner<6, 6>() = mass_dyad(body.mass, body.inertia);
      break;
    }
    case Block::Kind::point_mass: {
      const PointMass& pm = m.point_masses()[b.item];
      Me.topLeftCorner<6, 6>() = mass_dyad(pm.m, pm.J);
      break;
    }
    case Block::Kind::joint_mass_a: {
      const JointMass& jm = m.joints()[b.item].mass_a;
      Me.topLeftCorner<6, 6>() = mass_dyad(jm.m, jm.J);
      break;
    }
    case Block::Kind::joint_mass_b: {
      const JointMass& jm = m.joints()[b.item].mass_b;
      Me.topLeftCorner<6, 6>() = mass_dyad(jm.m, jm.J);
      break;
    }
    case Block::Kind::joint_stiffness: {
      const Joint& jt = m.joints()[b.item];
      double buf[36];
      joint_stiffness(jt, n, buf);
      for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) Ke(r, c) = buf[r + n * c];
      break;
    }
    case Block::Kind::spring: {
      const Spring& s = m.springs()[b.item];
      Ke.topLeftCorner<6, 6>() = s.k;
      if (s.node_b >= 0) {
        Ke.block<6, 6>(0, 6) = -s.k;
        Ke.block<6, 6>(6, 0) = -s.k;
        Ke.block<6, 6>(6, 6) = s.k;
      }
      break;
    }
  }
}

void SystemImpl::deformation_gram(const Block& b, double member_length, Mat12& Ge) const {
  // Unit-stiffness Gram matrix B'B with the same null space as the element stiffness:
  // for a beam, B u = [(u_b - u_a - r_a x (x_b - x_a)) / Lm ; r_b - r_a] (relative
  // deformation). Lm is the length of the whole member, not of the element: then a smooth
  // bending of a member cut into n elements has a Gram eigenvalue ~ 1/(4 n^2) (with the element
  // length it would be ~ 1/n^3), far from the round-off of a true zero mode.
  const Model& m = *model;
  Ge.setZero();
  switch (b.kind) {
    case Block::Kind::beam: {
      const BeamElement& e = m.beams()[b.item];
      const Vec3 d = m.nodes()[e.node_b].x - m.nodes()[e.node_a].x;
      const double L = member_length > 0.0 ? member_length : d.norm();
      Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
      B.block<3, 3>(0, 0) = -Mat3::Identity() / L;
      B.block<3, 3>(0, 3) = skew(d) / L;  // -(r_a x d) = d x r_a = [d]x r_a
      B.block<3, 3>(0, 6) = Mat3::Identity() / L;
      B.block<3, 3>(3, 3) = -Mat3::Identity();
      B.block<3, 3>(3, 9) = Mat3::Identity();
      Ge.noalias() = B.transpose() * B;
      break;
    }
    case Block::Kind::spring:
    case Block::Kind::joint_stiffness: {
      Mat12 Me;
      int n = 0;
      element_matrices(b, Ge, Me, n);
      const double s = Ge.cwiseAbs().maxCoeff();
      if (s > 0.0) Ge /= s;
      break;
    }
    default:
      break;
  }
}

void SystemImpl::scatter(const Block& b, const Mat12& Ae, double* values) const {
  const int n = static_cast<int>(b.dofs.size());
  const int nz = static_cast<int>(b.z.size());
  for (int i = 0; i < n; ++i) {
    for (int l = 0; l < n; ++l) {
      const double a = Ae(i, l);
      if (a == 0.0) continue;
      for (int p = b.row_start[i]; p < b.row_start[i + 1]; ++p) {
        const double ti = t_val[b.entry_t_index[p]] * a;
        const int zi = b.entry_local_z[p];
        for (int q = b.row_start[l]; q < b.row_start[l + 1]; ++q) {
          const int zl = b.entry_local_z[q];
          values[b.pos[static_cast<std::size_t>(zl) * nz + zi]] += ti * t_val[b.entry_t_index[q]];
        }
      }
    }
  }
}

void SystemImpl::fill_numeric() {
  double* kv = K.valuePtr();
  double* mv = M.valuePtr();
  std::fill(kv, kv + K.nonZeros(), 0.0);
  std::fill(mv, mv + M.nonZeros(), 0.0);
  Mat12 Ke, Me;
  for (const auto& b : blocks) {
    int n = 0;
    element_matrices(b, Ke, Me, n);
    if (block_has_stiffness(b)) scatter(b, Ke, kv);
    if (block_has_mass(b)) scatter(b, Me, mv);
  }
  factor_current = false;
}

SparseMat SystemImpl::assemble_full(int which) const {
  std::vector<Eigen::Triplet<double>> trip;
  Mat12 Ke, Me;
  for (const auto& b : blocks) {
    int n = 0;
    element_matrices(b, Ke, Me, n);
    const Mat12& A = which == 0 ? Ke : Me;
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < n; ++l)
        if (A(i, l) != 0.0) trip.emplace_back(b.dofs[i], b.dofs[l], A(i, l));
  }
  SparseMat S(n_full, n_full);
  S.setFromTriplets(trip.begin(), trip.end());
  return S;
}

SparseMat SystemImpl::assemble_gram() const {
  SparseMat G = K;
  double* gv = G.valuePtr();
  std::fill(gv, gv + G.nonZeros(), 0.0);
  std::map<std::string, double> member_length;
  const Model& m = *model;
  for (const auto& e : m.beams())
    member_length[e.member] += (m.nodes()[e.node_b].x - m.nodes()[e.node_a].x).norm();
  Mat12 Ge;
  for (const auto& b : blocks) {
    if (!block_has_stiffness(b)) continue;
    const double lm = b.kind == Block::Kind::beam ? member_length[m.beams()[b.item].member] : 0.0;
    deformation_gram(b, lm, Ge);
    scatter(b, Ge, gv);
  }
  return G;
}

void SystemImpl::check_conditioning() {
  // The condition number of an Euler beam's stiffness grows like (member length / element
  // length)^4 (DESIGN.md, measured: 2,000 elements on a 1 m cantilever lose 2e-4 on f1).
  warnings.clear();
  std::map<std::string, int> per_member;
  for (const auto& e : model->beams()) ++per_member[e.member];
  for (const auto& [name, n] : per_member) {
    const double loss = std::pow(static_cast<double>(n), 4) * 1.4e-17;
    if (loss > 1e-5)
      warnings.push_back("beam '" + name + "' is cut into " + std::to_string(n) +
                         " elements: K's conditioning grows like n^4, expect a relative error "
                         "of about " +
                         std::to_string(loss) + " on the lowest frequencies");
  }
}

void SystemImpl::build_all() {
  if (!(options.rank_tolerance > 0.0 && options.rank_tolerance < 1e-3))
    throw InputError("SystemOptions: rank_tolerance must be in (0, 1e-3)");
  if (!(options.pivot_threshold > 0.0 && options.pivot_threshold <= 1.0))
    throw InputError("SystemOptions: pivot_threshold must be in (0, 1]");
  model->validate();
  check_conditioning();
  build_dof_map();
  build_constraint_rows();
  eliminate();
  build_T_matrix();
  build_blocks();
  build_reduced_pattern();
  fill_numeric();
  if (seed()) build_seed();
  factor = CholmodFactor(CholmodFactor::Kind::llt);
  shifted = CholmodFactor(CholmodFactor::Kind::llt);
}

}  // namespace detail

// ---- System --------------------------------------------------------------------------------

System::System(const Model& model, const SystemOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->options = options;
  impl_->build_all();
}

System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

void System::refill(const Model& model) {
  Impl& s = *impl_;
  const Model& old = *s.model;
  if (model.nodes().size() != old.nodes().size() || model.beams().size() != old.beams().size() ||
      model.bodies().size() != old.bodies().size() ||
      model.joints().size() != old.joints().size() ||
      model.supports().size() != old.supports().size() ||
      model.springs().size() != old.springs().size() ||
      model.point_masses().size() != old.point_masses().size())
    throw InputError("System::refill: the model's structure differs from the one analysed");
  for (std::size_t j = 0; j < model.joints().size(); ++j)
    if (model.joints()[j].type != old.joints()[j].type ||
        model.joints()[j].node_a != old.joints()[j].node_a ||
        model.joints()[j].node_b != old.joints()[j].node_b ||
        model.joints()[j].actuation != old.joints()[j].actuation)
      throw InputError("System::refill: joint " + model.joints()[j].name + " differs");
  s.model = &model;
  model.validate();
  // Constraint coefficients depend on positions and axes: recompute T with the recorded pivots.
  s.refresh_row_values();
  if (!s.replay()) {
    // Pivots or pattern changed (e.g. near a singular pose): full symbolic rebuild.
    ++s.rebuilds;
    s.build_all();
    return;
  }
  double* tv = s.T.valuePtr();
  for (std::size_t k = 0; k < s.t_val.size(); ++k) tv[s.t_csc_pos[k]] = s.t_val[k];
  s.fill_numeric();
  if (s.seed()) s.build_seed();  // the condensation is recomputed (and allocates)
}

const SystemOptions& System::options() const { return impl_->options; }
int System::full_dofs() const { return impl_->n_full; }
int System::reduced_dofs() const {
  return impl_->seed() ? static_cast<int>(impl_->seed_r.size()) : impl_->n_reduced;
}
const ConstraintSummary& System::constraints() const { return impl_->summary; }
const SparseMat& System::K() const { return impl_->active_K(); }
const SparseMat& System::M() const { return impl_->active_M(); }
const SparseMat& System::T() const { return impl_->active_T(); }
SparseMat System::K_full() const { return impl_->assemble_full(0); }
SparseMat System::M_full() const { return impl_->assemble_full(1); }
int System::dof(const DofOwner& owner, int d) const { return impl_->dof(owner, d); }
int System::joint_dof(int joint, int k) const { return impl_->joint_offset.at(joint) + k; }
int System::joint_dof_count(int joint) const { return impl_->joint_count.at(joint); }
const DofInfo& System::dof_info(int i) const { return impl_->info.at(i); }
std::string System::describe(int i) const { return impl_->describe(i); }
const Model& System::model() const { return *impl_->model; }

VecX System::load_vector(const LoadCase& lc) const {
  const Impl& s = *impl_;
  VecX f = VecX::Zero(s.n_full);
  for (const auto& l : lc.loads) {
    const int base = s.dof(l.target, 0);
    f.segment<3>(base) += l.F;
    f.segment<3>(base + 3) += l.M;
  }
  if (lc.gravity.squaredNorm() > 0.0) {
    VecX g = VecX::Zero(s.n_full);
    for (int i = 0; i < s.n_nodes + s.n_bodies; ++i) g.segment<3>(6 * i) = lc.gravity;
    f += s.assemble_full(1) * g;
  }
  return f;
}

VecX System::reduce(const VecX& f) const { return impl_->active_T().transpose() * f; }
VecX System::expand(const VecX& z) const { return impl_->active_T() * z; }

MatX System::static_response(const MatX& F) {
  Impl& s = *impl_;
  CholmodFactor& fac = stiffness_factor();
  const MatX Fz = s.T.transpose() * F;  // exact reduced loads
  if (!s.seed()) return s.T * fac.solve(Fz);
  const MatX zr = fac.solve(MatX(s.Psi.transpose() * Fz));
  MatX z = s.Psi * zr;
  for (int c = 0; c < F.cols(); ++c) z.col(c) += s.seed_correction(Fz.col(c));
  return s.T * z;
}

CholmodFactor& System::stiffness_factor() {
  Impl& s = *impl_;
  if (!s.factor_current) {
    const SparseMat& K = s.active_K();
    if (!s.factor.analyzed() || s.factor.rows() != K.rows()) s.factor.analyze(K);
    s.factor.factorize(K);
    s.factor_current = true;
  }
  return s.factor;
}

int System::rebuilds() const { return impl_->rebuilds; }
const std::vector<std::string>& System::warnings() const { return impl_->warnings; }
CholmodFactor& System::shifted_factor() { return impl_->shifted; }

}  // namespace pkmfe
