#include <algorithm>
#include <cmath>
#include <map>
#include <pkmfe/solver/detail/elimination_tape.hpp>
#include <utility>

namespace pkmfe::detail {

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

/// The working state of one recorded elimination: the expression of every slave over the
/// masters and, per master, the slaves whose expression contains it.
class Recorder {
 public:
  Recorder(EliminationTape& t, const DofMap& dofs, const SystemOptions& o)
      : t_(t),
        dofs_(dofs),
        o_(o),
        expr_(dofs.n_full),
        is_slave_(dofs.n_full, 0),
        users_(dofs.n_full) {}

  /// Eliminates one row: returns false if it is redundant.
  bool eliminate_row(const ConstraintRow& row, int& pivot) {
    const int row_begin = static_cast<int>(t_.slots.size());
    Expr r = substitute_slaves(row);
    const int row_end = static_cast<int>(t_.slots.size());
    double vmax = 0.0, mmax = 0.0;
    for (const auto& e : r) {
      vmax = std::max(vmax, std::abs(t_.slots[e.second.slot]));
      mmax = std::max(mmax, e.second.magnitude);
    }
    pivot = choose_pivot(r, vmax, mmax);
    if (pivot < 0) {
      // On replay the row must stay dependent.
      t_.tape.push_back(
          {TapeOp::Kind::check_redundant, row_begin, row_end, -1, std::max(mmax, 1e-300)});
      return false;
    }
    const int pslot = r[pivot].slot;
    t_.tape.push_back({TapeOp::Kind::check_pivot, row_begin, row_end, pslot,
                       std::abs(t_.slots[pslot]) / std::max(vmax, 1e-300)});
    Expr e = solve_for_pivot(r, pivot, pslot);
    substitute_pivot(pivot, e);
    users_[pivot].clear();
    for (const auto& en : e) users_[en.first].push_back(pivot);
    expr_[pivot] = std::move(e);
    is_slave_[pivot] = 1;
    return true;
  }

  /// Masters numbered in increasing full index; T's CSR entries.
  void number_masters_and_list_T();

 private:
  int new_slot() {
    t_.slots.push_back(0.0);
    return static_cast<int>(t_.slots.size()) - 1;
  }
  Expr substitute_slaves(const ConstraintRow& row);
  int choose_pivot(const Expr& r, double vmax, double mmax) const;
  Expr solve_for_pivot(const Expr& r, int pivot, int pslot);
  void substitute_pivot(int pivot, const Expr& e);

  EliminationTape& t_;
  const DofMap& dofs_;
  const SystemOptions& o_;
  std::vector<Expr> expr_;  // x_s = sum_j value(slot) x_j over masters j
  std::vector<char> is_slave_;
  std::vector<std::vector<int>> users_;  // master -> slaves whose expr contain it
  int coef_ = 0;                         // next row coefficient slot
};

/// The row over masters only, in contiguous slots: each slave replaced by its expression.
Expr Recorder::substitute_slaves(const ConstraintRow& row) {
  Expr r;
  auto& slots = t_.slots;
  for (const auto& t : row.terms) {
    const int cslot = coef_++;
    if (is_slave_[t.first]) {
      for (const auto& e : expr_[t.first]) {
        auto it = r.find(e.first);
        if (it == r.end()) it = r.emplace(e.first, Entry{new_slot(), 0.0}).first;
        t_.tape.push_back({TapeOp::Kind::add_product, it->second.slot, cslot, e.second.slot});
        it->second.magnitude +=
            std::abs(slots[cslot]) * (e.second.magnitude + std::abs(slots[e.second.slot]));
        slots[it->second.slot] += slots[cslot] * slots[e.second.slot];
      }
    } else {
      auto it = r.find(t.first);
      if (it == r.end()) it = r.emplace(t.first, Entry{new_slot(), 0.0}).first;
      t_.tape.push_back({TapeOp::Kind::add, it->second.slot, cslot, -1});
      it->second.magnitude += std::abs(slots[cslot]);
      slots[it->second.slot] += slots[cslot];
    }
  }
  return r;
}

/// Threshold pivoting with rank detection: -1 if the row is dependent; else, among the
/// coefficients within pivot_threshold of the largest, a node dof before a body dof before a
/// joint coordinate, the largest first.
int Recorder::choose_pivot(const Expr& r, double vmax, double mmax) const {
  int pivot = -1;
  if (!(mmax > 0.0 && vmax >= o_.rank_tolerance * mmax)) return pivot;
  int best_pref = 99;
  double best = 0.0;
  for (const auto& e : r) {
    const double a = std::abs(t_.slots[e.second.slot]);
    if (a < o_.pivot_threshold * vmax) continue;
    const int p = preference(dofs_.info[e.first]);
    if (p < best_pref || (p == best_pref && a > best * (1.0 + 1e-12))) {
      best_pref = p;
      best = a;
      pivot = e.first;
    }
  }
  return pivot;
}

/// x_p = -(1/c_p) sum_{j != p} c_j x_j
Expr Recorder::solve_for_pivot(const Expr& r, int pivot, int pslot) {
  const double cp = t_.slots[pslot];
  Expr e;
  for (const auto& t : r) {
    if (t.first == pivot) continue;
    const int s_new = new_slot();
    t_.tape.push_back({TapeOp::Kind::neg_div, s_new, t.second.slot, pslot});
    t_.slots[s_new] = -t_.slots[t.second.slot] / cp;
    e[t.first] = {s_new, t.second.magnitude / std::abs(cp)};
  }
  return e;
}

/// Substitutes x_p = e into the slaves that use it.
void Recorder::substitute_pivot(int pivot, const Expr& e) {
  auto& slots = t_.slots;
  for (int s : users_[pivot]) {
    auto it = expr_[s].find(pivot);
    if (it == expr_[s].end()) continue;
    const Entry c = it->second;
    expr_[s].erase(it);
    for (const auto& t : e) {
      auto jt = expr_[s].find(t.first);
      if (jt == expr_[s].end()) {
        jt = expr_[s].emplace(t.first, Entry{new_slot(), 0.0}).first;
        users_[t.first].push_back(s);
      }
      t_.tape.push_back({TapeOp::Kind::add_product, jt->second.slot, c.slot, t.second.slot});
      jt->second.magnitude +=
          std::abs(slots[c.slot]) * (t.second.magnitude + std::abs(slots[t.second.slot])) +
          c.magnitude * std::abs(slots[t.second.slot]);
      slots[jt->second.slot] += slots[c.slot] * slots[t.second.slot];
    }
  }
}

void Recorder::number_masters_and_list_T() {
  const int n_full = dofs_.n_full;
  t_.z_of_x.assign(n_full, -1);
  t_.n_reduced = 0;
  for (int i = 0; i < n_full; ++i)
    if (!is_slave_[i]) t_.z_of_x[i] = t_.n_reduced++;

  // T as CSR rows (x -> list of (z, value)), entries sorted by z; each remembers its slot.
  // Entries that are round-off at this pose are kept: they are structural.
  t_.t_row_start.assign(n_full + 1, 0);
  t_.t_col.clear();
  t_.t_val.clear();
  t_.t_slot.clear();
  for (int i = 0; i < n_full; ++i) {
    t_.t_row_start[i] = static_cast<int>(t_.t_col.size());
    if (!is_slave_[i]) {
      t_.t_col.push_back(t_.z_of_x[i]);
      t_.t_val.push_back(1.0);
      t_.t_slot.push_back(-1);
      continue;
    }
    std::vector<std::pair<int, int>> entries;
    for (const auto& t : expr_[i]) entries.push_back({t_.z_of_x[t.first], t.second.slot});
    std::sort(entries.begin(), entries.end());
    for (const auto& en : entries) {
      t_.t_col.push_back(en.first);
      t_.t_val.push_back(t_.slots[en.second]);
      t_.t_slot.push_back(en.second);
    }
  }
  t_.t_row_start[n_full] = static_cast<int>(t_.t_col.size());
}

/// Largest magnitude of the slots [begin, end).
double slot_max(const std::vector<double>& slots, int begin, int end) {
  double vmax = 0.0;
  for (int k = begin; k < end; ++k) vmax = std::max(vmax, std::abs(slots[k]));
  return vmax;
}

}  // namespace

void EliminationTape::record(std::vector<ConstraintRow>& rows, const DofMap& dofs,
                             const SystemOptions& options) {
  // Gaussian elimination of the constraint rows in order, recorded on the tape. Slots
  // [0, n_coef) hold the row coefficients.
  tape.clear();
  slots.clear();
  for (const auto& r : rows)
    for (const auto& t : r.terms) slots.push_back(t.second);
  n_coef = static_cast<int>(slots.size());
  summary = ConstraintSummary{};
  summary.rows = static_cast<int>(rows.size());
  pivots.assign(rows.size(), -1);
  Recorder rec(*this, dofs, options);
  for (std::size_t ri = 0; ri < rows.size(); ++ri) {
    ConstraintRow& row = rows[ri];
    row.independent = rec.eliminate_row(row, pivots[ri]);
    if (!row.independent) {
      ++summary.redundant;
      summary.redundant_rows.push_back(row.what);
    }
  }
  summary.eliminated = summary.rows - summary.redundant;
  rec.number_masters_and_list_T();
}

bool EliminationTape::replay(const std::vector<ConstraintRow>& rows, double rank_tolerance) {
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
        const double vmax = slot_max(slots, op.dst, op.a);
        const double p = std::abs(slots[op.b]);
        if (!(p > 0.0) || p < 0.01 * op.ref * vmax) return false;
        break;
      }
      case TapeOp::Kind::check_redundant:
        if (slot_max(slots, op.dst, op.a) > 1e3 * rank_tolerance * op.ref) return false;
        break;
    }
  }
  for (std::size_t k = 0; k < t_val.size(); ++k)
    if (t_slot[k] >= 0) t_val[k] = slots[t_slot[k]];
  return true;
}

void EliminationTape::build_T_matrix(int n_full) {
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

void EliminationTape::refresh_T_values() {
  double* tv = T.valuePtr();
  for (std::size_t k = 0; k < t_val.size(); ++k) tv[t_csc_pos[k]] = t_val[k];
}

int EliminationTape::x_of_z(int z) const {
  const int n_full = static_cast<int>(z_of_x.size());
  for (int i = 0; i < n_full; ++i)
    if (z_of_x[i] == z) return i;
  return -1;
}

}  // namespace pkmfe::detail
