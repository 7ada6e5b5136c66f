#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/kinematics/detail/mechanism_mobility.hpp>

namespace pkmfe::detail {

namespace {

/// The rate rows at the written configuration.
MatX rates(const MechanismData& d, const std::vector<LoopRow>& rows) {
  VecX r;
  MatX J;
  assemble(rows, d.graph, written_state(d.graph), Mat3::Identity(), true, r, J);
  return J;
}

MatX stacked(const MatX& a, const MatX& b) {
  MatX out(a.rows() + b.rows(), a.cols());
  out << a, b;
  return out;
}

/// The six platform rows (x, y, z, rx, ry, rz at the pose's point).
std::vector<LoopRow> platform_rows(const MechanismData& d) {
  std::vector<LoopRow> rows;
  for (int k = 0; k < 6; ++k) {
    LoopRow r;
    r.link_a = d.platform_link;
    r.xa = d.point;
    r.kind = k < 3 ? RowKind::task_position : RowKind::task_rotation;
    r.u = k < 3 ? Vec3(Vec3::Unit(k)) : Vec3::Zero();
    r.axis = k % 3;
    rows.push_back(r);
  }
  return rows;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// The task coordinates must be independent freedoms of the platform, and all of them.
void check_task(const MechanismData& d, const MatX& C, const MatX& T, const MatX& P) {
  const int rC = numerical_rank(C);
  MatX acc = C;
  int rank = rC;
  for (Eigen::Index k = 0; k < T.rows(); ++k) {
    acc = stacked(acc, T.row(k));
    const int r = numerical_rank(acc);
    if (r == rank)
      throw InputError("mechanism.task: '" + d.spec.task[k] +
                       "' is not a freedom of the platform (the joints fix it, or it follows "
                       "from the coordinates before it)");
    rank = r;
  }
  static const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  std::vector<std::string> missing;
  for (int k = 0; k < 6; ++k)
    if (numerical_rank(stacked(acc, P.row(k))) > rank) missing.push_back(names[k]);
  if (!missing.empty())
    throw InputError("mechanism.task: the platform has " +
                     std::to_string(numerical_rank(stacked(C, P)) - rC) +
                     " freedoms but the task lists " + std::to_string(T.rows()) +
                     ": it can also move in " + joined(missing));
}

/// The actuators must be independent, each determined by the platform's pose, and together
/// fix it.
void check_actuators(const MechanismData& d, const MatX& C, const MatX& T, const MatX& A) {
  MatX acc = C;
  int rank = numerical_rank(C);
  const MatX CT = stacked(C, T);
  const int rCT = numerical_rank(CT);
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    const std::string& n = d.spec.actuated[k];
    if (numerical_rank(stacked(CT, A.row(k))) > rCT)
      throw InputError("mechanism.actuated: joint '" + n +
                       "' does not control the platform (it moves while the platform stands "
                       "still)");
    acc = stacked(acc, A.row(k));
    const int r = numerical_rank(acc);
    if (r == rank)
      throw InputError("mechanism.actuated: joint '" + n +
                       "' is not independent of the joints before it (or the joints fix it)");
    rank = r;
  }
  if (numerical_rank(stacked(acc, T)) > rank)
    throw InputError("mechanism.actuated: with the " + std::to_string(A.rows()) +
                     " actuators locked the platform can still move: the task has " +
                     std::to_string(T.rows()) + " coordinates");
}

/// The links that move in each idle freedom (null space of [C; T; A]).
std::vector<std::string> idle_motions(const MechanismData& d, const MatX& CTA, int idle) {
  std::vector<std::string> out;
  if (idle <= 0 || CTA.cols() == 0) return out;
  Eigen::JacobiSVD<MatX> svd(CTA, Eigen::ComputeFullV);
  const MatX& V = svd.matrixV();
  for (int i = 0; i < idle; ++i) {
    const VecX v = V.col(V.cols() - 1 - i);
    const double top = v.cwiseAbs().maxCoeff();
    std::string line;
    for (std::size_t k = 0; k < d.graph.column.size(); ++k) {
      const int c = d.graph.column[k];
      if (c < 0) continue;
      const double turn = v.segment<3>(c + 3).norm(), move = v.segment<3>(c).norm();
      if (std::max(turn, move) < 0.3 * top) continue;
      char buf[48];
      std::snprintf(buf, sizeof buf, " (%s %.2f)", turn >= move ? "turns" : "moves",
                    std::max(turn, move) / top);
      line += (line.empty() ? "" : ", ") + d.graph.name[k] + buf;
    }
    out.push_back(line);
  }
  return out;
}

}  // namespace

void check_mobility(MechanismData& d) {
  const MatX C = rates(d, d.constraints);
  const MatX T = rates(d, d.task);
  const MatX A = rates(d, d.actuators);
  const MatX P = rates(d, platform_rows(d));
  const int N = 6 * d.graph.moving;
  const int rC = numerical_rank(C);
  if (numerical_rank(stacked(C, P)) == rC)
    throw InputError("mechanism.platform: body '" + d.spec.platform +
                     "' cannot move (the joints hold it)");
  check_task(d, C, T, P);
  check_actuators(d, C, T, A);
  const MatX CT = stacked(C, T);
  d.rank_inverse = numerical_rank(CT);
  d.rank_forward = numerical_rank(stacked(C, A));
  MechanismMobility& m = d.mobility;
  m.free = N - rC;
  m.locked = N - d.rank_forward;
  m.idle = N - d.rank_inverse;
  m.platform = numerical_rank(stacked(C, P)) - rC;
  m.idle_motions = idle_motions(d, stacked(CT, A), m.idle);
}

}  // namespace pkmfe::detail
