#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <pkmfe/kinematics/detail/mechanism_data.hpp>
#include <set>

namespace pkmfe::detail {

namespace {

constexpr double kTolerance = 1e-12;   ///< residual, scaled (position rows / L)
constexpr int kMaxIterations = 25;     ///< Newton iterations per path step
constexpr double kMaxLinkTurn = 0.35;  ///< rad per path step (keeps the assembly mode)
constexpr double kMinStep = 1.0 / 4096.0;

/// Sets the goal rows' targets and the platform's target rotation at path parameter s.
Mat3 goal_at(PathGoal& goal, double s) {
  const std::size_t first = goal.rows.size() - goal.c0.size();
  for (std::size_t i = 0; i < goal.c0.size(); ++i)
    goal.rows[first + i].c = goal.c0[i] + s * (goal.c1[i] - goal.c0[i]);
  return rotation_exp(s * goal.phi);
}

constexpr double kClearRank = 1e-6;  ///< sparse path: sigma_min / |J|_F above this is regular

/// The linear algebra of one Newton iteration: residuals, and the step -J^+ r (dense complete
/// orthogonal decomposition, or the sparse LU of the square subset).
class NewtonStep {
 public:
  NewtonStep(const MechanismData& d, const PathGoal& goal, bool sparse)
      : d_(d), goal_(goal), lu_(sparse ? &square_lu(*goal.square) : nullptr) {}

  /// Residuals at s (and the Jacobian, kept for step()).
  const VecX& residuals(const LinkState& s, const Mat3& target, bool rates = false) {
    if (lu_)
      lu_->assemble(*goal_.square, goal_.rows, d_.graph, s, target, rates, r_);
    else
      assemble(goal_.rows, d_.graph, s, target, rates, r_, J_);
    return r_;
  }
  /// The step from the last residuals; false when the sparse LU breaks down.
  bool step(VecX& dz) {
    if (lu_) {
      if (!lu_->factorize()) return false;
      dz = -lu_->solve(lu_->kept(*goal_.square, r_));
      return true;
    }
    Eigen::CompleteOrthogonalDecomposition<MatX> cod(J_);
    cod.setThreshold(1e-10);
    dz = -cod.solve(r_);
    return true;
  }
  /// Sparse path: the last (rate) Jacobian clearly has full rank (false: undecided). Dense
  /// path: its numerical rank is at least `rank`.
  bool regular(int rank) {
    if (lu_) return lu_->factorize() && lu_->clearly_full_rank(kClearRank);
    return numerical_rank(J_) >= rank;
  }
  const MatX& dense_jacobian() const { return J_; }

 private:
  const MechanismData& d_;
  const PathGoal& goal_;
  SquareLu* lu_;
  VecX r_;
  MatX J_;
};

/// Gauss-Newton with minimum-norm steps from `s` on; true when converged.
bool newton(NewtonStep& step, const Mat3& target, LinkState& s, const LinkGraph& g,
            int& iterations) {
  VecX dz;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it <= kMaxIterations; ++it) {
    const VecX& r = step.residuals(s, target);
    const double norm = r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0;
    if (!std::isfinite(norm)) return false;
    if (norm <= kTolerance) return true;
    if (it >= 6 && norm > 0.5 * previous) return false;  // not converging quadratically
    previous = norm;
    if (it == kMaxIterations) break;
    if (!step.step(dz)) return false;
    apply_increment(g, dz, s);
    ++iterations;
  }
  return false;
}

/// Largest rotation of a link between two configurations (rad).
double largest_turn(const LinkState& a, const LinkState& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.rotation.size(); ++k)
    worst = std::max(worst, rotation_log(a.rotation[k] * b.rotation[k].transpose()).norm());
  return worst;
}

std::string row_name(const MechanismData& d, const LoopRow& row, std::size_t index,
                     std::size_t n_constraints) {
  if (index < n_constraints) return "joint '" + d.reference.joints()[row.joint].name + "'";
  const std::size_t k = index - n_constraints;
  if (row.kind == RowKind::task_position || row.kind == RowKind::task_rotation)
    return "task " + d.spec.task.at(k);
  return "actuator '" + d.spec.actuated.at(k) + "'";
}

}  // namespace

namespace {
thread_local int dense_references = 0;
thread_local int fallbacks = 0;
}  // namespace

int dense_fallbacks() { return fallbacks; }

DenseReference::DenseReference() { ++dense_references; }
DenseReference::~DenseReference() { --dense_references; }
bool DenseReference::active() { return dense_references > 0; }

int numerical_rank(const MatX& J) {
  if (J.size() == 0) return 0;
  Eigen::CompleteOrthogonalDecomposition<MatX> cod(J);
  cod.setThreshold(1e-9);
  return static_cast<int>(cod.rank());
}

std::string lost_rank_rows(const MechanismData& d, const std::vector<LoopRow>& rows, const MatX& J,
                           int rank) {
  Eigen::JacobiSVD<MatX> svd(J, Eigen::ComputeFullU);
  const VecX sv = svd.singularValues();
  std::set<std::string> seen;
  std::string out;
  for (int i = 0; i < rank && i < sv.size(); ++i) {
    if (sv(i) > 1e-9 * sv(0)) continue;  // only the directions that lost their rank
    const VecX u = svd.matrixU().col(i);
    const double top = u.cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k < u.size(); ++k) {
      if (std::abs(u(k)) < 0.3 * top) continue;
      const std::string n = row_name(d, rows[k], k, d.constraints.size());
      if (seen.insert(n).second) out += (out.empty() ? "" : ", ") + n;
    }
  }
  return out.empty() ? "(not identified)" : out;
}

namespace {

/// follow_path() with one kind of linear algebra.
PositionResult run_path(const MechanismData& d, PathGoal goal, bool sparse) {
  PositionResult res;
  NewtonStep step(d, goal, sparse);
  LinkState state = written_state(d.graph);
  double s = 0.0, ds = 1.0;
  while (s < 1.0) {
    const double s1 = std::min(1.0, s + ds);
    const Mat3 target = goal_at(goal, s1);
    LinkState trial = state;
    if (newton(step, target, trial, d.graph, res.iterations) &&
        largest_turn(trial, state) <= kMaxLinkTurn) {
      state = std::move(trial);
      s = s1;
      ++res.steps;
      ds = std::min(1.0, 2.0 * ds);
      continue;
    }
    ds *= 0.5;
    if (ds < kMinStep) {
      res.links = state;
      res.status = Status::not_converged;
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "no convergence beyond %.4g of the straight path from the written "
                    "configuration (outside the workspace, or through a singularity)",
                    s);
      res.message = buf;
      return res;
    }
  }
  res.links = state;
  step.residuals(state, goal_at(goal, 1.0), true);
  if (!step.regular(goal.rank)) {
    res.status = Status::ill_conditioned;
    if (!sparse)
      res.message = "singular configuration: the joint equations lose rank (" +
                    lost_rank_rows(d, goal.rows, step.dense_jacobian(), goal.rank) + ")";
    return res;
  }
  res.status = Status::ok;
  return res;
}

}  // namespace

PositionResult follow_path(const MechanismData& d, PathGoal goal, bool dense_only) {
  if (!dense_only && goal.square && goal.square->usable()) {
    PositionResult fast = run_path(d, goal, true);
    if (fast.ok()) return fast;
    ++fallbacks;
  }
  return run_path(d, std::move(goal), false);
}

}  // namespace pkmfe::detail
