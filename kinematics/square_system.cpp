#include <Eigen/QR>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <pkmfe/kinematics/detail/square_system.hpp>

namespace pkmfe::detail {

namespace {

constexpr double kGoalWeight = 1e6;  ///< goal rows first in the pivoted QR that picks the rows

std::uint64_t next_id() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

bool is_task(const LoopRow& row) {
  return row.kind == RowKind::task_position || row.kind == RowKind::task_rotation;
}

/// The rows kept: every goal row, then the joint rows a column-pivoted QR of J' picks, sorted;
/// empty when J has idle columns or the kept rows are not independent.
std::vector<int> kept_rows(const MatX& J, int goal) {
  const Eigen::Index n = J.cols(), m = J.rows();
  if (n == 0 || m < n) return {};
  MatX T = J.transpose();
  T.rightCols(goal) *= kGoalWeight;
  const Eigen::ColPivHouseholderQR<MatX> qr(T);
  std::vector<int> kept;
  for (Eigen::Index k = 0; k < n; ++k) kept.push_back(qr.colsPermutation().indices()(k));
  std::sort(kept.begin(), kept.end());
  const int first_goal = static_cast<int>(m) - goal;
  if (std::count_if(kept.begin(), kept.end(), [&](int i) { return i >= first_goal; }) != goal)
    return {};
  MatX S(n, n);
  for (Eigen::Index k = 0; k < n; ++k) S.row(k) = J.row(kept[k]);
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(S);
  cod.setThreshold(1e-9);
  if (cod.rank() < n) return {};
  return kept;
}

/// Value index of entry (row, col) of a compressed column-major matrix.
int value_index(const Eigen::SparseMatrix<double>& A, int row, int col) {
  for (int p = A.outerIndexPtr()[col]; p < A.outerIndexPtr()[col + 1]; ++p)
    if (A.innerIndexPtr()[p] == row) return p;
  return -1;
}

/// The columns of a row's gradient on one of its links (position part only for positional
/// rows), or none for a ground link.
std::vector<int> gradient_columns(const LinkGraph& g, const LoopRow& row, int link) {
  std::vector<int> cols;
  if (link < 0 || g.column[link] < 0) return cols;
  const int c = g.column[link];
  for (int j = row.positional() ? 0 : 3; j < 6; ++j) cols.push_back(c + j);
  return cols;
}

}  // namespace

SquareRows square_rows(const LinkGraph& g, const std::vector<LoopRow>& rows, int goal) {
  SquareRows sq;
  VecX r;
  MatX J;
  assemble(rows, g, written_state(g), Mat3::Identity(), false, r, J);
  const std::vector<int> kept = kept_rows(J, goal);
  if (kept.empty()) return sq;
  sq.size = static_cast<int>(kept.size());
  sq.position.assign(rows.size(), -1);
  std::vector<Eigen::Triplet<double>> entries;
  for (int k = 0; k < sq.size; ++k) {
    const LoopRow& row = rows[kept[k]];
    sq.position[kept[k]] = k;
    for (int c : gradient_columns(g, row, row.link_a)) entries.emplace_back(k, c, 1.0);
    if (!is_task(row))
      for (int c : gradient_columns(g, row, row.link_b)) entries.emplace_back(k, c, 1.0);
  }
  sq.pattern.resize(sq.size, sq.size);
  sq.pattern.setFromTriplets(entries.begin(), entries.end());
  sq.pattern.makeCompressed();
  sq.slot.assign(sq.size, {});
  for (int k = 0; k < sq.size; ++k) {
    const LoopRow& row = rows[kept[k]];
    sq.slot[k].fill(-1);
    const int links[2] = {row.link_a, is_task(row) ? -1 : row.link_b};
    for (int side = 0; side < 2; ++side) {
      if (links[side] < 0 || g.column[links[side]] < 0) continue;
      const int c = g.column[links[side]];
      for (int j = row.positional() ? 0 : 3; j < 6; ++j)
        sq.slot[k][6 * side + j] = value_index(sq.pattern, k, c + j);
    }
  }
  sq.id = next_id();
  return sq;
}

SquareLu::SquareLu(const SquareRows& sq) : id_(sq.id), J_(sq.pattern) { lu_.analyzePattern(J_); }

void SquareLu::assemble(const SquareRows& sq, const std::vector<LoopRow>& rows, const LinkGraph& g,
                        const LinkState& s, const Mat3& target, bool rates, VecX& r) {
  const double L = g.length;
  r.resize(static_cast<Eigen::Index>(rows.size()));
  double* values = J_.valuePtr();
  double sum = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const LoopRow& row = rows[i];
    const RowValue v = evaluate(row, g, s, target, rates);
    const double sr = row.positional() ? 1.0 / L : 1.0;
    r(static_cast<Eigen::Index>(i)) = sr * v.r;
    Vec6 grad[2] = {v.ga, v.gb};
    const bool on[2] = {row.link_a >= 0 && g.column[row.link_a] >= 0,
                        !is_task(row) && row.link_b >= 0 && g.column[row.link_b] >= 0};
    for (int side = 0; side < 2; ++side) {
      grad[side].head<3>() *= sr * L;
      grad[side].tail<3>() *= sr;
      if (on[side]) sum += grad[side].squaredNorm();
    }
    const int k = sq.position[i];
    if (k < 0) continue;
    for (int j = 0; j < 12; ++j)
      if (sq.slot[k][j] >= 0) values[sq.slot[k][j]] = grad[j / 6](j % 6);
  }
  frobenius_ = std::sqrt(sum);
}

bool SquareLu::factorize() {
  lu_.factorize(J_);
  return lu_.info() == Eigen::Success;
}

VecX SquareLu::solve(const VecX& b) const { return lu_.solve(b); }

VecX SquareLu::kept(const SquareRows& sq, const VecX& all) const {
  VecX out(sq.size);
  for (std::size_t i = 0; i < sq.position.size(); ++i)
    if (sq.position[i] >= 0) out(sq.position[i]) = all(static_cast<Eigen::Index>(i));
  return out;
}

bool SquareLu::clearly_full_rank(double ratio) const {
  const Eigen::Index n = J_.cols();
  if (n == 0) return true;
  VecX x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = 1.0 + 0.5 * std::sin(1.0 + static_cast<double>(i));
  x.normalize();
  double lambda = 0.0;  // estimate of the largest eigenvalue of (J' J)^-1, from below
  for (int it = 0; it < 4; ++it) {
    const VecX y = lu_.transpose().solve(x);
    const VecX z = lu_.solve(y);
    lambda = z.norm();
    if (!std::isfinite(lambda) || lambda == 0.0) return false;
    x = z / lambda;
  }
  return 1.0 / std::sqrt(lambda) > ratio * frobenius_;
}

SquareLu& square_lu(const SquareRows& sq) {
  thread_local std::vector<std::unique_ptr<SquareLu>> cache;
  for (const auto& p : cache)
    if (p->id() == sq.id) return *p;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<SquareLu>(sq));
  return *cache.back();
}

}  // namespace pkmfe::detail
