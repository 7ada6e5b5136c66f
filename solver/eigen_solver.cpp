/// \file eigen_solver.cpp
/// Lowest eigenpairs of K phi = lambda M phi by shift-and-invert (see eigen_solver.hpp).
///
/// With A = K - sigma M and P A P' = L L' (CHOLMOD, supernodal), the pencil (K, M) is mapped to
/// the standard symmetric problem S y = nu y, S = L^{-1} P M P' L^{-T}, nu = 1/(lambda - sigma),
/// phi = P' L^{-T} y. S is symmetric positive semi-definite even for a semi-definite M; its
/// zero eigenvalues are the infinite eigenvalues of massless directions, which are the smallest
/// nu and so never among the wanted (largest nu, lowest lambda) ones.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/detail/solve_accuracy.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include <Spectra/SymEigsSolver.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <pkmfe/solver/cholmod_factor.hpp>

namespace pkmfe {

namespace detail {

/// See sturm_count_pays(): about 21 solves x 4 flops per entry of L, with a margin for the
/// simplicial factorisation's lower speed against the solves'.
constexpr double kSturmFlopsPerLnz = 100.0;

/// Spectra operator y = S x with S = L^{-1} P M P' L^{-T} (n x n, symmetric PSD), using the
/// LL' factorisation of K - sigma M held by `factor`. Only the upper triangle of M is read.
class ShiftInvertOp {
 public:
  using Scalar = double;

  ShiftInvertOp(const CholmodFactor& factor, const SparseMat& M)
      : factor_(factor), M_(M), t_(M.rows()), u_(M.rows()) {}

  Eigen::Index rows() const { return M_.rows(); }
  Eigen::Index cols() const { return M_.cols(); }

  /// y = L^{-1} P M P' L^{-T} x; x, y arrays of rows() doubles.
  void perform_op(const double* x, double* y) const {
    factor_.apply_Pt_Ltinv(x, t_.data());
    u_.noalias() = M_.selfadjointView<Eigen::Upper>() * t_;
    factor_.apply_Linv_P(u_.data(), y);
    ++applications_;
  }

  int applications() const { return applications_; }

 private:
  const CholmodFactor& factor_;
  const SparseMat& M_;
  mutable VecX t_;
  mutable VecX u_;
  mutable int applications_ = 0;
};

namespace {

bool all_finite(const SparseMat& A) {
  const SparseMat::Index nnz = A.isCompressed() ? A.nonZeros() : A.data().size();
  const double* v = A.valuePtr();
  for (SparseMat::Index k = 0; k < nnz; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

/// EigenOptions::validate()'s message, empty when the options are valid.
std::string option_error(const EigenOptions& o) {
  try {
    o.validate();
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

/// Checks sizes, options and entries; returns false with r.status (invalid_input or
/// non_finite) and r.message set when they cannot be solved.
bool validate(const SparseMat& K, const SparseMat& M, const EigenOptions& o, EigenResult& r) {
  std::ostringstream s;
  Status status = Status::invalid_input;
  if (K.rows() != K.cols()) {
    s << "K is " << K.rows() << " x " << K.cols() << ", not square";
  } else if (M.rows() != M.cols()) {
    s << "M is " << M.rows() << " x " << M.cols() << ", not square";
  } else if (K.rows() != M.rows()) {
    s << "size mismatch: K is " << K.rows() << " x " << K.cols() << ", M is " << M.rows() << " x "
      << M.cols();
  } else if (K.rows() < 1) {
    s << "the problem has n = " << K.rows() << " dofs; need n >= 1";
  } else if (const std::string bad = option_error(o); !bad.empty()) {
    s << bad;
  } else if (o.modes > K.rows()) {
    s << "modes = " << o.modes << " must satisfy 1 <= modes <= n = " << K.rows();
  } else if (o.ncv > K.rows()) {
    s << "ncv = " << o.ncv << " must be 0 or satisfy modes = " << o.modes
      << " < ncv <= n = " << K.rows();
  } else if (!all_finite(K)) {
    s << "K has a non-finite entry";
    status = Status::non_finite;
  } else if (!all_finite(M)) {
    s << "M has a non-finite entry";
    status = Status::non_finite;
  }
  r.message = s.str();
  if (r.message.empty()) return true;
  r.status = status;
  return false;
}

std::string not_pd_message(double sigma, int column, int dof) {
  std::ostringstream s;
  s.precision(6);
  s << "K - sigma M is not positive definite (sigma = " << sigma << "): Cholesky failed at column "
    << column;
  if (dof >= 0 && dof != column) s << " of the permuted matrix (original dof " << dof << ")";
  s << "; sigma must lie below the lowest eigenvalue, and K must have no mechanism without mass";
  return s.str();
}

/// Dense right-looking Cholesky just to find the first failing column (called only on failure).
int dense_failed_column(MatX A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double d = A(k, k);
    if (!(d > 0.0) || !std::isfinite(d)) return static_cast<int>(k);
    const double l = std::sqrt(d);
    const Eigen::Index m = n - k - 1;
    A.col(k).tail(m) /= l;
    A.bottomRightCorner(m, m).selfadjointView<Eigen::Lower>().rankUpdate(A.col(k).tail(m), -1.0);
  }
  return -1;
}

/// Fills eigenvalues lambda = sigma + 1/nu, mass-normalised eigenvectors and residuals from the
/// largest eigenvalues nu (descending) and the back-transformed vectors Phi (phi = P' L^{-T} y,
/// any scale). Sets status invalid_input (keeping the finite leading pairs) if some nu is not
/// positive, else ok.
void finish(const SparseMat& K, const SparseMat& M, double sigma, const VecX& nu, MatX Phi,
            EigenResult& r) {
  const Eigen::Index k = nu.size();
  const double nu_max = k > 0 ? std::abs(nu(0)) : 0.0;
  // nu at round-off level relative to nu_max are the infinite eigenvalues of massless
  // directions (or meaningless): they are not returned as eigenvalues.
  const double nu_floor = 100.0 * std::numeric_limits<double>::epsilon() * nu_max;
  Eigen::Index finite = 0;
  while (finite < k && nu(finite) > nu_floor) ++finite;

  r.eigenvalues.resize(finite);
  r.eigenvectors.resize(K.rows(), finite);
  r.residuals.resize(finite);
  VecX Kphi(K.rows()), Mphi(K.rows());
  for (Eigen::Index i = 0; i < finite; ++i) {
    VecX phi = Phi.col(i);
    Mphi.noalias() = M.selfadjointView<Eigen::Upper>() * phi;
    const double mass = phi.dot(Mphi);
    // mass = nu * |y|^2 in exact arithmetic; nu > nu_floor so mass > 0 unless y is broken.
    const double scale = mass > 0.0 ? 1.0 / std::sqrt(mass) : 1.0 / std::sqrt(nu(i));
    phi *= scale;
    Mphi *= scale;
    Kphi.noalias() = K.selfadjointView<Eigen::Upper>() * phi;
    const double lambda = sigma + 1.0 / nu(i);
    // Relative residual of the shifted pencil actually solved, (A, M) with A = K - sigma M and
    // eigenvalue lambda - sigma: same residual vector K phi - lambda M phi, normalised by
    // ||A phi|| + |lambda - sigma| ||M phi||. For |sigma| << lambda this is the unshifted
    // ||K phi|| + |lambda| ||M phi||; unlike that one it stays meaningful for zero modes
    // (mechanisms), where K phi and lambda are both round-off.
    const double mphi_norm = Mphi.norm();
    const double denom = (Kphi - sigma * Mphi).norm() + std::abs(lambda - sigma) * mphi_norm;
    r.eigenvalues(i) = lambda;
    r.eigenvectors.col(i) = phi;
    r.residuals(i) = denom > 0.0 ? (Kphi - lambda * Mphi).norm() / denom : 0.0;
  }
  if (finite < k) {
    std::ostringstream s;
    s << "only " << finite << " of the " << k
      << " requested eigenvalues are finite: M is singular (massless dofs) and has fewer "
         "massive directions than modes requested";
    r.status = Status::invalid_input;
    r.message = s.str();
  } else {
    r.status = Status::ok;
  }
}

EigenResult solve_dense(const SparseMat& K, const SparseMat& M, const EigenOptions& o) {
  EigenResult r;
  r.dense = true;
  const Eigen::Index n = K.rows();
  const double sigma = o.shift;
  // Full symmetric dense copies from the upper triangles.
  MatX Kd = MatX(K.triangularView<Eigen::Upper>());
  Kd.triangularView<Eigen::StrictlyLower>() = Kd.transpose();
  MatX Md = MatX(M.triangularView<Eigen::Upper>());
  Md.triangularView<Eigen::StrictlyLower>() = Md.transpose();
  MatX A = Kd - sigma * Md;

  Eigen::LLT<MatX> llt(A);
  if (llt.info() != Eigen::Success) {
    const int col = dense_failed_column(A);
    r.status = Status::not_positive_definite;
    r.message = not_pd_message(sigma, col, col);
    return r;
  }
  // S = L^{-1} M L^{-T}, symmetrised against round-off.
  const auto L = llt.matrixL();
  MatX W = L.solve(Md);             // L^{-1} M
  MatX S = L.solve(W.transpose());  // L^{-1} M L^{-T}
  S = 0.5 * (S + S.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<MatX> es(S);
  if (es.info() != Eigen::Success) {
    r.status = Status::not_converged;
    r.message = "dense symmetric eigensolver did not converge";
    return r;
  }
  const Eigen::Index k = o.modes;
  VecX nu(k);
  MatX Y(n, k);
  for (Eigen::Index i = 0; i < k; ++i) {  // ascending nu -> take the largest, descending
    nu(i) = es.eigenvalues()(n - 1 - i);
    Y.col(i) = es.eigenvectors().col(n - 1 - i);
  }
  MatX Phi = llt.matrixU().solve(Y);  // L^{-T} y
  finish(K, M, sigma, nu, std::move(Phi), r);
  return r;
}

/// One Lanczos pass (Spectra) for the `nev` largest eigenvalues of `op`, from start vector v0.
/// Appends the converged pairs to (nu, Y); returns whether all nev converged.
template <class Op>
bool lanczos_pass(Op& op, int nev, int ncv, const EigenOptions& o, const VecX& v0,
                  std::vector<double>& nu, std::vector<VecX>& Y, int& iterations) {
  Spectra::SymEigsSolver<Op> eigs(op, nev, ncv);
  eigs.init(v0.data());
  eigs.compute(Spectra::SortRule::LargestAlge, o.max_iterations, o.tolerance,
               Spectra::SortRule::LargestAlge);
  iterations += static_cast<int>(eigs.num_iterations());
  const VecX values = eigs.eigenvalues();  // converged ones, descending
  const MatX vectors = eigs.eigenvectors();
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    nu.push_back(values(i));
    Y.push_back(vectors.col(i));
  }
  return eigs.info() == Spectra::CompInfo::Successful;
}

/// S restricted to the orthogonal complement of the columns of Q (orthonormal, n x m):
/// y = (I - Q Q') S (I - Q Q') x. Its largest eigenvalues are those S has left outside span(Q).
class DeflatedOp {
 public:
  using Scalar = double;
  DeflatedOp(const ShiftInvertOp& op, const MatX& Q) : op_(op), Q_(Q), t_(Q.rows()), c_(Q.cols()) {}
  Eigen::Index rows() const { return op_.rows(); }
  Eigen::Index cols() const { return op_.cols(); }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<const VecX> xv(x, rows());
    Eigen::Map<VecX> yv(y, rows());
    c_.noalias() = Q_.transpose() * xv;
    t_ = xv;
    t_.noalias() -= Q_ * c_;
    op_.perform_op(t_.data(), y);
    c_.noalias() = Q_.transpose() * yv;
    yv.noalias() -= Q_ * c_;
  }

 private:
  const ShiftInvertOp& op_;
  const MatX& Q_;
  mutable VecX t_;
  mutable VecX c_;
};

VecX random_start(Eigen::Index n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  VecX v(n);
  for (Eigen::Index i = 0; i < n; ++i) v(i) = u(gen);
  return v;
}

/// A single-vector Lanczos process sees one direction per eigenspace of S (exactly so in exact
/// arithmetic): copies of a repeated eigenvalue (symmetric structures) appear only through
/// round-off and can be missed while everything "converges". Check: Lanczos on S deflated by
/// the pairs found; an eigenvalue of the deflated operator above the smallest wanted nu is a
/// missed mode. Merge (keeping the o.modes largest nu, descending) and repeat until none is
/// found; counts the passes and recovered modes in r.
void recover_missing_modes(const ShiftInvertOp& op, const EigenOptions& o, std::vector<double>& nu,
                           std::vector<VecX>& Y, EigenResult& r) {
  const int k = o.modes;
  const Eigen::Index n = op.rows();
  const double nu_floor =
      100.0 * std::numeric_limits<double>::epsilon() * (nu.empty() ? 0.0 : std::abs(nu.front()));
  const int max_passes = 2 * k + 2;
  while (static_cast<int>(nu.size()) == k && nu.back() > nu_floor &&
         static_cast<Eigen::Index>(Y.size()) + 2 <= n && r.deflation_passes < max_passes) {
    MatX Q(n, static_cast<Eigen::Index>(Y.size()));
    for (std::size_t i = 0; i < Y.size(); ++i) Q.col(static_cast<Eigen::Index>(i)) = Y[i];
    // One eigenvalue per pass (each pass finds the largest one left; a multiplicity m missed
    // m - 1 times takes m - 1 passes): measured cheaper than asking for several at once.
    const int nev = 1;
    const int ncv2 = static_cast<int>(std::min<Eigen::Index>(21, n));
    VecX v0 = random_start(n, 2 + static_cast<unsigned>(r.deflation_passes));
    v0 -= Q * (Q.transpose() * v0);
    DeflatedOp dop(op, Q);
    std::vector<double> nu2;
    std::vector<VecX> Y2;
    ++r.deflation_passes;
    lanczos_pass(dop, nev, ncv2, o, v0, nu2, Y2, r.iterations);
    const double threshold = nu.back() * (1.0 + 10.0 * o.tolerance);
    int added = 0;
    for (std::size_t i = 0; i < nu2.size(); ++i) {
      if (nu2[i] <= threshold) continue;
      // Insert, keeping nu descending; the vector is orthogonal to Q up to round-off.
      VecX y = Y2[i] - Q * (Q.transpose() * Y2[i]);
      y.normalize();
      const auto pos = std::upper_bound(nu.begin(), nu.end(), nu2[i], std::greater<double>());
      const auto idx = pos - nu.begin();
      nu.insert(pos, nu2[i]);
      Y.insert(Y.begin() + idx, y);
      ++added;
    }
    if (added == 0) break;
    r.recovered_modes += added;
    nu.resize(static_cast<std::size_t>(k));  // the k largest nu = the k lowest lambda
    Y.resize(static_cast<std::size_t>(k));
  }
}

/// The missing-mode check's first, cheap stage: a Sturm count. With the k lowest eigenvalues
/// found, lambda_k the largest, the shift s = lambda_k + kSturmGap (lambda_k - sigma) lies just
/// above them; by Sylvester's law of inertia the number of negative pivots of the L D L'
/// factorisation of K - s M is the number of eigenvalues below s. If it is exactly k, no
/// eigenvalue below lambda_k was missed and the deflation passes are not needed (true). Any
/// other outcome (more: a missed copy, or lambda_{k+1} within the gap; fewer, or a zero pivot:
/// the count without pivoting is not trustworthy at this shift) returns false, and the caller
/// runs the deflation passes as before. Records the count and the shift in r.
bool sturm_count_confirms(const SparseMat& K, const SparseMat& M, const EigenOptions& o,
                          const std::vector<double>& nu, CholmodFactor& factor, EigenResult& r) {
  const int k = o.modes;
  if (static_cast<int>(nu.size()) != k || !(nu.back() > 0.0)) return false;
  const double lambda_k = o.shift + 1.0 / nu.back();
  const double s = lambda_k + kSturmGap * (lambda_k - o.shift);
  if (!std::isfinite(s)) return false;
  // Same stored pattern as K - sigma M (the union of K's and M's), so the companion's
  // analysis is made once per structure; with K and M on one pattern (a System's) the values
  // go straight into the factor's stored matrix.
  CholmodFactor& ldlt = factor.companion_ldlt();
  r.sturm_shift = s;
  if (!ldlt.factorize_shifted(K, s, M)) return false;
  r.sturm_count = ldlt.negative_pivots();
  return r.sturm_count == k;
}

/// The shift-invert solve with `factor` holding K - sigma M, ok(), and solve_error its probe.
EigenResult solve_factored(const SparseMat& K, const SparseMat& M, const EigenOptions& o,
                           CholmodFactor& factor, double solve_error);

/// Whether the missing-mode check starts with the Sturm count. Its L D L' is simplicial (CHOLMOD
/// has no supernodal one), so it costs about the factorisation's flops at simplicial speed;
/// the deflated Lanczos pass it saves costs about 21 solves, 4 lnz flops each. Where the flops
/// exceed kSturmFlopsPerLnz lnz (large 3D models: fill-heavy factors) the count costs more than
/// the pass it saves, many times so. Measured (bench_frame --pipeline): flops / lnz is 30 on
/// the bar frames and 530 / 2,300 on the block frames of 41k / 405k unknowns; on the latter the
/// count took about 100 s of CPU where the factor of K took 11 s and the deflation pass 4 s.
/// There the deflation pass alone is the check.
bool sturm_count_pays(const CholmodFactor& factor) {
  return factor.analysis_flops() <= kSturmFlopsPerLnz * factor.analysis_lnz();
}

EigenResult solve_sparse(const SparseMat& K, const SparseMat& M, const EigenOptions& o,
                         CholmodFactor& factor) {
  EigenResult r;
  r.dense = false;
  const double sigma = o.shift;
  if (factor.kind() != CholmodFactor::Kind::llt) {
    r.status = Status::invalid_input;
    r.message = "the shift-invert eigensolver needs a CholmodFactor of Kind::llt";
    return r;
  }
  // Upper triangle of K - sigma M on the union of K's and M's stored patterns (kept even when
  // sigma = 0 or values cancel), so the symbolic analysis of `factor` stays valid across calls.
  const SparseMat A = (K - sigma * M).triangularView<Eigen::Upper>();
  if (!factor.compute(A)) {
    r.status = Status::not_positive_definite;
    r.message = not_pd_message(sigma, factor.failed_column(), factor.failed_dof());
    return r;
  }
  // A-posteriori accuracy of the shift-invert solves (one extra solve): the eigenpairs are no
  // better than them.
  return solve_factored(K, M, o, factor, probe_solve_error(factor, A, true));
}

EigenResult solve_factored(const SparseMat& K, const SparseMat& M, const EigenOptions& o,
                           CholmodFactor& factor, double solve_error) {
  EigenResult r;
  r.dense = false;
  const Eigen::Index n = K.rows();
  const double sigma = o.shift;
  if (factor.kind() != CholmodFactor::Kind::llt || !factor.ok() || factor.rows() != n) {
    r.status = Status::invalid_input;
    r.message =
        "the shift-invert eigensolver needs a factorised CholmodFactor of Kind::llt of "
        "the problem's size";
    return r;
  }
  if (!(solve_error <= kSolveErrorLimit)) {
    std::ostringstream s;
    s << "the modes are not reliable: K - sigma M (sigma " << sigma
      << ") is ill-conditioned: the estimated relative error of its solves is " << solve_error
      << " (limit " << kSolveErrorLimit << ")";
    r.status = Status::ill_conditioned;
    r.message = s.str();
    return r;
  }

  const int k = o.modes;
  int ncv = o.ncv > 0 ? o.ncv : std::max(2 * k + 1, k + 20);
  ncv = std::min<int>(ncv, static_cast<int>(n));

  ShiftInvertOp op(factor, M);
  std::vector<double> nu;
  std::vector<VecX> Y;
  bool converged = lanczos_pass(op, k, ncv, o, random_start(n, 1), nu, Y, r.iterations);

  if (converged && o.check_missing_modes &&
      (!sturm_count_pays(factor) || !sturm_count_confirms(K, M, o, nu, factor, r)))
    recover_missing_modes(op, o, nu, Y, r);
  r.operator_solves = op.applications();

  VecX nuv(static_cast<Eigen::Index>(nu.size()));
  MatX Phi(n, nuv.size());
  for (Eigen::Index i = 0; i < nuv.size(); ++i) {
    nuv(i) = nu[static_cast<std::size_t>(i)];
    factor.apply_Pt_Ltinv(Y[static_cast<std::size_t>(i)].data(), Phi.col(i).data());
  }
  finish(K, M, sigma, nuv, std::move(Phi), r);
  if (!converged) {
    std::ostringstream s;
    s << "Lanczos did not converge: " << nu.size() << " of " << k << " eigenpairs after "
      << r.iterations << " restarts (tolerance " << o.tolerance << ", ncv " << ncv << ")";
    if (!r.message.empty()) s << "; " << r.message;
    r.status = Status::not_converged;
    r.message = s.str();
  }
  return r;
}

}  // namespace
}  // namespace detail

EigenResult solve_generalized_eigs(const SparseMat& K, const SparseMat& M,
                                   const EigenOptions& options) {
  CholmodFactor factor(CholmodFactor::Kind::llt);
  return solve_generalized_eigs(K, M, options, factor);
}

namespace {

/// The dense path's choice: Spectra's Lanczos finds at most n - 1 eigenpairs, so all n are the
/// dense path's whatever force_sparse says.
bool use_dense(Eigen::Index n, const EigenOptions& o) {
  const bool all_modes = o.modes >= n;
  return all_modes || (!o.force_sparse && (o.force_dense || n <= o.dense_threshold ||
                                           2 * static_cast<Eigen::Index>(o.modes) > n));
}

/// Validation, the dense/sparse choice and the no-throw contract shared by the entry points;
/// `sparse()` is the sparse path.
template <class Sparse>
EigenResult solve_checked(const SparseMat& K, const SparseMat& M, const EigenOptions& options,
                          Sparse sparse) {
  EigenResult r;
  if (!detail::validate(K, M, options, r)) return r;
  const bool dense = use_dense(K.rows(), options);
  try {
    return dense ? detail::solve_dense(K, M, options) : sparse();
  } catch (const std::exception& e) {  // CHOLMOD or Spectra failures: a status, not a throw
    r = EigenResult();
    r.dense = dense;
    r.status = Status::failed;
    r.message = std::string("eigensolver failed: ") + e.what();
    return r;
  }
}

}  // namespace

EigenResult solve_generalized_eigs_prefactored(const SparseMat& K, const SparseMat& M,
                                               const EigenOptions& options, CholmodFactor& factor,
                                               double solve_error) {
  return solve_checked(K, M, options,
                       [&] { return detail::solve_factored(K, M, options, factor, solve_error); });
}

EigenResult solve_generalized_eigs(const SparseMat& K, const SparseMat& M,
                                   const EigenOptions& options, CholmodFactor& factor) {
  return solve_checked(K, M, options, [&] { return detail::solve_sparse(K, M, options, factor); });
}

void EigenOptions::validate() const {
  auto reject = [](const char* key, const std::string& what, auto value) {
    std::ostringstream s;
    s << key << ": " << what << " (got " << value << ")";
    throw InputError(s.str());
  };
  if (modes < 1) reject("modes", "must be at least 1", modes);
  if (ncv != 0 && ncv <= modes)
    reject("ncv", "must be 0 or > modes = " + std::to_string(modes), ncv);
  if (!std::isfinite(shift)) reject("shift", "must be finite", shift);
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    reject("tolerance", "must be positive and finite", tolerance);
  if (max_iterations < 1) reject("max_iterations", "must be >= 1", max_iterations);
  if (force_dense && force_sparse)
    reject("force_dense", "must not be set together with force_sparse", "both set");
}

}  // namespace pkmfe
