#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/free_motion.hpp>
#include <pkmfe/solver/mobility.hpp>
#include <random>
#include <sstream>

namespace pkmfe {

namespace {

/// delta of the regularised factor of Gs + delta I (sparse path); see docs/reliability.md.
constexpr double kRegularisation = 1e-12;
/// A Ritz value of Gs below this is a zero mode (sparse path); see docs/reliability.md.
constexpr double kSparseZero = 2e-16;
/// A Ritz value between kSparseZero and this is a zero mode only if the motion is piecewise
/// rigid (analyse_free_motion: rigid groups, fit residuals below 1e-6).
constexpr double kSparseCandidate = 1e-13;
/// Largest residual ||Gs v - theta v|| (v unit) of a converged zero mode.
constexpr double kZeroResidual = 1e-13;
/// Relative round-off of a product with the scaled Gram matrix (unit diagonal, norm a few).
constexpr double kRoundOff = 1e-15;
constexpr int kStartBlock = 8;      ///< first block size of the inverse iteration
constexpr int kMaxIterations = 60;  ///< steps of the inverse iteration at most

bool debug_mobility() { return std::getenv("PKMFE_DEBUG_MOBILITY") != nullptr; }

std::string fmt(double v, const char* f = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Characteristic length of the model (bounding-box diagonal), to compare translations with
/// rotations when naming free directions.
double characteristic_length(const Model& m) {
  if (m.nodes().empty()) return 1.0;
  Vec3 lo = m.nodes()[0].x, hi = lo;
  for (const auto& n : m.nodes()) {
    lo = lo.cwiseMin(n.x);
    hi = hi.cwiseMax(n.x);
  }
  const double L = (hi - lo).norm();
  return L > 0.0 ? L : 1.0;
}

/// Weight of a full unknown when comparing components: translations are divided by the
/// characteristic length so that all components are rotations or strains.
double unit_scale(const System& s, int i, double Lc) {
  const DofInfo& f = s.dof_info(i);
  if (f.kind == DofInfo::Kind::joint) {
    const Mat6X H = s.model().joint_matrix(f.index);
    const bool trans =
        H.col(f.local).head<3>().squaredNorm() > H.col(f.local).tail<3>().squaredNorm();
    return trans ? 1.0 / Lc : 1.0;
  }
  return f.local < 3 ? 1.0 / Lc : 1.0;
}

/// The unit-stiffness Gram matrix G of the n reduced unknowns, split into the unknowns with no
/// stiffness at all (free on their own) and the rest, scaled to unit diagonal
/// (Gs = D^{-1/2} G D^{-1/2} over `keep`) so that translations, rotations and joint coordinates
/// compare.
struct ScaledGram {
  VecX d;                      ///< diag(G), n
  std::vector<int> zero_diag;  ///< reduced unknowns with a zero diagonal
  std::vector<int> keep;       ///< the others; Gs is indexed by position in keep
  SparseMat Gs;                ///< keep.size() x keep.size(), unit diagonal
};

ScaledGram scaled_gram(const System& system) {
  ScaledGram g;
  const int n = system.exact_dofs();
  SparseMat G = system.gram_matrix();
  g.d = G.diagonal();
  const double dmax = g.d.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) (g.d(i) <= 1e-14 * dmax ? g.zero_diag : g.keep).push_back(i);
  // Scaled in place (no copy of a matrix with the size of K); a zero diagonal (an unknown with
  // no stiffness at all) has a zero row and column, which the selection below drops.
  VecX s = VecX::Zero(n);
  for (int k : g.keep) s(k) = 1.0 / std::sqrt(g.d(k));
  for (int c = 0; c < G.outerSize(); ++c)
    for (SparseMat::InnerIterator it(G, c); it; ++it) it.valueRef() *= s(it.row()) * s(c);
  if (g.zero_diag.empty()) {
    g.Gs = std::move(G);
    return g;
  }
  const int nk = static_cast<int>(g.keep.size());
  SparseMat P(nk, n);  // selection of the kept unknowns
  std::vector<Eigen::Triplet<double>> trip;
  for (int k = 0; k < nk; ++k) trip.emplace_back(k, g.keep[k], 1.0);
  P.setFromTriplets(trip.begin(), trip.end());
  g.Gs = (P * G * SparseMat(P.transpose())).pruned();
  return g;
}

/// The eigenvectors of the (small) scaled Gram matrix below the zero tolerance, exactly;
/// `accuracy`: their estimated error, 1e-15 / (the smallest eigenvalue above the tolerance).
std::vector<VecX> dense_null_vectors(const SparseMat& Gs, double zero_tolerance, double& accuracy) {
  const MatX dense_gram = MatX(Gs);
  Eigen::SelfAdjointEigenSolver<MatX> es(dense_gram);
  std::vector<VecX> out;
  int k = 0;
  for (; k < Gs.rows() && es.eigenvalues()(k) < zero_tolerance; ++k)
    out.push_back(es.eigenvectors().col(k));
  accuracy = k < Gs.rows() ? std::min(1.0, kRoundOff / es.eigenvalues()(k)) : kRoundOff;
  return out;
}

/// Rayleigh-Ritz of Gs on the span of the columns of W (nk x b): the Ritz values theta
/// (ascending), the orthonormal Ritz vectors V and the residual norms ||Gs v - theta v||.
struct RitzBlock {
  VecX theta;
  MatX V;
  VecX residual;
};

RitzBlock rayleigh_ritz(const SparseMat& Gs, const MatX& W) {
  const Eigen::HouseholderQR<MatX> qr(W);
  const MatX Q = qr.householderQ() * MatX::Identity(W.rows(), W.cols());
  const MatX GQ = Gs * Q;
  MatX H = Q.transpose() * GQ;
  H = 0.5 * (H + H.transpose()).eval();
  const Eigen::SelfAdjointEigenSolver<MatX> es(H);
  RitzBlock r;
  r.theta = es.eigenvalues();
  r.V = Q * es.eigenvectors();
  const MatX GV = GQ * es.eigenvectors();
  r.residual.resize(W.cols());
  for (int k = 0; k < W.cols(); ++k) r.residual(k) = (GV.col(k) - r.theta(k) * r.V.col(k)).norm();
  return r;
}

/// A deterministic start block (nk x b), entries uniform in [-1, 1].
MatX start_block(int nk, int b) {
  std::mt19937 gen(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatX W(nk, b);
  for (int c = 0; c < b; ++c)
    for (int r = 0; r < nk; ++r) W(r, c) = u(gen);
  return W;
}

/// CHOLMOD's L L' of Gs + delta I (positive definite whatever the mobility: Gs is positive
/// semidefinite with unit diagonal); delta from kRegularisation up by factors of 100 should
/// round-off break the factorisation.
CholmodFactor regularised_factor(const SparseMat& Gs) {
  SparseMat I(Gs.rows(), Gs.cols());
  I.setIdentity();
  CholmodFactor F;
  for (double delta = kRegularisation; delta < 1e-6; delta *= 100.0)
    if (F.compute(Gs + delta * I)) return F;
  throw NumericalError(
      "mobility analysis failed: the regularised Gram matrix could not be "
      "factorised");
}

/// Whether a block is converged: every Ritz pair below the zero tolerance has a residual below
/// kZeroResidual, and the next one (the softest physical mode in the block) is located to 50%.
bool converged(const RitzBlock& r, int zeros) {
  for (int k = 0; k < zeros; ++k)
    if (r.residual(k) > kZeroResidual) return false;
  return zeros == r.theta.size() || r.residual(zeros) <= 0.5 * r.theta(zeros);
}

/// The Ritz pairs of a large scaled Gram matrix below kSparseCandidate, then the next one (if
/// the block has room), by block inverse iteration with the regularised factor and
/// Rayleigh-Ritz in the block; the block grows while it is full of candidates, up to
/// max_modes + 2 columns.
RitzBlock sparse_null_candidates(const SparseMat& Gs, const MobilityOptions& options) {
  const int nk = static_cast<int>(Gs.rows());
  const auto t0 = std::chrono::steady_clock::now();
  const CholmodFactor F = regularised_factor(Gs);
  if (debug_mobility())
    std::fprintf(stderr, "mobility factor %.2f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const int b_max = std::min(nk, options.max_modes + 2);
  int b = std::min(b_max, kStartBlock);
  MatX W = start_block(nk, b);
  RitzBlock r;
  int zeros = 0;
  bool done = false;
  for (int it = 0; it < kMaxIterations; ++it) {
    r = rayleigh_ritz(Gs, F.solve(W));
    zeros = 0;
    while (zeros < b && r.theta(zeros) < kSparseCandidate) ++zeros;
    if (debug_mobility())
      std::fprintf(stderr,
                   "mobility it %d b %d zeros %d theta0 %.3g res0 %.3g thetan %.3g resn %.3g\n", it,
                   b, zeros, r.theta(0), r.residual(0), zeros < b ? r.theta(zeros) : -1.0,
                   zeros < b ? r.residual(zeros) : -1.0);
    if (zeros >= b - 1 && b < b_max) {  // possibly more zero modes than columns: grow
      const int b_new = std::min(b_max, 2 * b);
      W.resize(nk, b_new);
      W.leftCols(b) = r.V;
      W.rightCols(b_new - b) = start_block(nk, b_new).rightCols(b_new - b);
      b = b_new;
      continue;
    }
    done = converged(r, zeros);
    if (done) break;
    W = r.V;
  }
  if (!done)
    throw NumericalError("mobility analysis failed: the null-space iteration did not converge in " +
                         std::to_string(kMaxIterations) + " steps");
  r.theta.conservativeResize(std::min<Eigen::Index>(zeros + 1, b));  // candidates, then the next
  r.residual.conservativeResize(r.theta.size());
  r.V.conservativeResize(Eigen::NoChange, r.theta.size());
  return r;
}

/// Whether the sparse candidate v (over the kept unknowns) is a zero mode: its Ritz value is
/// below kSparseZero, or below kSparseCandidate with a piecewise rigid motion.
bool is_zero_mode(const System& system, const ScaledGram& g, double theta, const VecX& v, VecX& z) {
  z = VecX::Zero(g.d.size());
  for (std::size_t k = 0; k < g.keep.size(); ++k)
    z(g.keep[k]) = v(static_cast<int>(k)) / std::sqrt(g.d(g.keep[k]));
  if (theta < kSparseZero) return true;
  if (!(theta < kSparseCandidate)) return false;
  const FreeMotion fm = analyse_free_motion(system, system.exact_T() * z);
  if (!fm.piecewise_rigid) return false;
  for (const auto& grp : fm.groups)
    if (grp.fit_residual > 1e-6) return false;
  return true;
}

/// A basis of the null space of K_z over the n reduced unknowns z: the zero-diagonal unit
/// vectors, then the null vectors of Gs (dense up to dense_max_unknowns unknowns, block inverse
/// iteration above), scaled back by D^{-1/2}.
std::vector<VecX> null_space(const System& system, const ScaledGram& g, int n,
                             const MobilityOptions& options, double& accuracy) {
  accuracy = kRoundOff;
  std::vector<VecX> null_z;
  for (int i : g.zero_diag) {
    VecX v = VecX::Zero(n);
    v(i) = 1.0;
    null_z.push_back(v);
  }
  const int nk = static_cast<int>(g.keep.size());
  if (nk == 0) return null_z;
  if (nk <= options.dense_max_unknowns) {
    for (const VecX& v : dense_null_vectors(g.Gs, options.zero_tolerance, accuracy)) {
      VecX z = VecX::Zero(n);
      for (int k = 0; k < nk; ++k) z(g.keep[k]) = v(k) / std::sqrt(g.d(g.keep[k]));
      null_z.push_back(z);
    }
    return null_z;
  }
  const RitzBlock r = sparse_null_candidates(g.Gs, options);
  double residual = kRoundOff, gap = -1.0;
  for (int k = 0; k < r.theta.size(); ++k) {
    VecX z;
    if (is_zero_mode(system, g, r.theta(k), r.V.col(k), z)) {
      null_z.push_back(z);
      residual = std::max(residual, r.residual(k));
    } else if (gap < 0.0) {
      gap = r.theta(k);
    }
  }
  // Rayleigh-Ritz: the angle between a computed and a true null vector is at most about the
  // residual over the gap to the rest of the spectrum (the softest physical mode).
  accuracy = gap > 0.0 ? std::min(1.0, residual / gap) : 1.0;
  return null_z;
}

/// One named free direction: the mode m over the full unknowns (comparable units, w the unit
/// scales), its pivot unknown first, then up to three other components above 0.3 of the max.
FreeDirection name_direction(const System& system, VecX m, int pivot, const VecX& w) {
  FreeDirection fd;
  const int nf = static_cast<int>(m.size());
  const double mx = m.cwiseAbs().maxCoeff();
  if (mx > 0.0) m /= mx;
  std::vector<int> order(nf);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(m(a)) > std::abs(m(b)); });
  fd.components.push_back(system.describe(pivot) + " (1.00)");
  for (int t = 0; t < nf && fd.components.size() < 4; ++t) {
    const int i = order[t];
    if (i == pivot || std::abs(m(i)) < 0.3) continue;
    fd.components.push_back(system.describe(i) + " (" + fmt(m(i), "%.2f") + ")");
  }
  fd.x = m.cwiseQuotient(w);
  return fd;
}

/// Expresses the first max_modes null vectors over x, in comparable units, and brings them to
/// a form where each mode is 1 on one "pivot" unknown and 0 on the others' pivots (joint
/// coordinates preferred), then names each.
std::vector<FreeDirection> free_directions(const System& system, const std::vector<VecX>& null_z,
                                           double accuracy, int max_modes) {
  const int nf = system.full_dofs();
  const double Lc = characteristic_length(system.model());
  const int k = std::min<int>(static_cast<int>(null_z.size()), max_modes);
  MatX N(nf, k);
  VecX w(nf);
  for (int i = 0; i < nf; ++i) w(i) = unit_scale(system, i, Lc);
  for (int j = 0; j < k; ++j) N.col(j) = (system.exact_T() * null_z[j]).cwiseProduct(w);
  VecX pref(nf);
  for (int i = 0; i < nf; ++i)
    pref(i) = system.dof_info(i).kind == DofInfo::Kind::joint ? 4.0 : 1.0;
  MatX weighted = (N.array().colwise() * pref.array()).matrix().transpose();  // k x nf
  Eigen::ColPivHouseholderQR<MatX> qr(weighted);
  std::vector<int> piv(k);
  for (int j = 0; j < k; ++j) piv[j] = qr.colsPermutation().indices()(j);
  MatX P(k, k);
  for (int a = 0; a < k; ++a) P.row(a) = N.row(piv[a]);
  const MatX modes = N * P.fullPivLu().inverse();
  std::vector<FreeDirection> free;
  for (int j = 0; j < k; ++j) {
    free.push_back(name_direction(system, modes.col(j), piv[j], w));
    free.back().accuracy = accuracy;
    free.back().motion = describe_free_motion(system, free.back().x, accuracy);
  }
  return free;
}

}  // namespace

std::string MobilityResult::summary() const {
  if (mobility == 0) return "mobility 0 (no zero-stiffness mode)";
  std::string s = "mobility " + std::to_string(mobility) + ":";
  for (std::size_t k = 0; k < free.size(); ++k)
    s += (k ? "; [" : " [") + std::to_string(k + 1) + "] " + free[k].motion;
  if (static_cast<int>(free.size()) < mobility) s += " ...";
  for (std::size_t k = 0; k < free.size(); ++k) {
    s += "\n    [" + std::to_string(k + 1) + "]";
    for (std::size_t c = 0; c < free[k].components.size(); ++c)
      s += (c ? ", " : " ") + free[k].components[c];
  }
  return s;
}

void MobilityOptions::validate() const {
  if (!(zero_tolerance > 0.0 && zero_tolerance < 1.0)) {
    std::ostringstream s;
    s << "zero_tolerance: must be in (0, 1) (got " << zero_tolerance << ")";
    throw InputError(s.str());
  }
  if (max_modes < 0)
    throw InputError("max_modes: must be >= 0 (got " + std::to_string(max_modes) + ")");
  if (dense_max_unknowns < 0)
    throw InputError("dense_max_unknowns: must be >= 0 (got " + std::to_string(dense_max_unknowns) +
                     ")");
}

MobilityResult analyse_mobility(System& system, const MobilityOptions& options) {
  options.validate();
  MobilityResult result;
  const int n = system.exact_dofs();  // exact unknowns, whatever the formulation
  if (n == 0) return result;
  const auto t0 = std::chrono::steady_clock::now();
  const ScaledGram g = scaled_gram(system);
  if (debug_mobility())
    std::fprintf(stderr, "mobility gram %.2f s\n",
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  double accuracy = 0.0;
  const std::vector<VecX> null_z = null_space(system, g, n, options, accuracy);
  result.mobility = static_cast<int>(null_z.size());
  if (result.mobility == 0) return result;
  result.free = free_directions(system, null_z, accuracy, options.max_modes);
  return result;
}

MobilityResult mobility_of(System& system, const MobilityOptions& options) {
  if (system.options().formulation == Formulation::exact && system.reduced_dofs() > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    const CholmodFactor& F = system.stiffness_factor();
    if (debug_mobility())
      std::fprintf(stderr, "mobility K factor %.2f s, rcond %.3g\n",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                   F.rcond());
    if (F.ok() && F.rcond() >= 1e-13) return {};
  }
  return analyse_mobility(system, options);
}

}  // namespace pkmfe
