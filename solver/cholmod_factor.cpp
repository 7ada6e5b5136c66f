/// \file cholmod_factor.cpp
/// CHOLMOD (SuiteSparse 5, int indices, real double) behind the CholmodFactor interface.
///
/// Implementation notes:
/// - One cholmod_common per object (CHOLMOD is thread-safe with separate commons), kept at a
///   fixed heap address inside Impl, so moving a CholmodFactor only moves a pointer.
/// - The upper triangle of the Eigen matrix is copied once into a persistent cholmod_sparse
///   (stype = 1, packed, sorted). factorize() refreshes only its x array, checking the pattern
///   on the fly (one O(nnz) pass), so a per-pose refactorisation allocates nothing in our code.
/// - Solves go through cholmod_solve2 with persistent X/Y/E workspace; the half-solves of a
///   simplicial LL' factor (the shift-invert operator) use Eigen's sparse triangular solves on a
///   view of CHOLMOD's L instead (no CHOLMOD call, no copy), a supernodal one does the
///   permutation here and calls cholmod_solve2 once per half.
/// - A simplicial factor in a fill-reducing order is analysed a second time on the pre-permuted
///   matrix triu(P A P') in its natural order (see Impl::prepermute): CHOLMOD's numeric
///   simplicial factorisation would otherwise transpose A twice per call to form it. The
///   permutation is then applied here, in the solves; the arithmetic is unchanged.
/// - Method::automatic is CHOLMOD_AUTO with supernodal_switch = kSupernodalSwitch.
/// - CHOLMOD never prints (Common->print = 0); its messages are recorded by an error handler
///   into thread-local storage and attached to the exceptions we throw.
#include <cholmod.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/huge_pages.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pkmfe {

namespace {

/// Last message CHOLMOD reported on this thread (the handler has no user-data pointer; every
/// CHOLMOD call runs on the calling thread, so thread-local storage is per-object enough).
thread_local std::string t_cholmod_message;

void record_cholmod_error(int status, const char* file, int line, const char* message) {
  t_cholmod_message = "CHOLMOD status " + std::to_string(status) + " (" +
                      (file != nullptr ? file : "?") + ":" + std::to_string(line) +
                      "): " + (message != nullptr ? message : "");
}

/// Takes (and clears) the message CHOLMOD recorded on this thread.
std::string take_cholmod_message() {
  std::string m;
  m.swap(t_cholmod_message);
  return m.empty() ? std::string("no message") : m;
}

}  // namespace

struct CholmodFactor::Impl {
  Impl(Kind k, Method m) : kind(k) {
    use_huge_pages_in_suitesparse();  // before CHOLMOD allocates anything
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = &record_cholmod_error;
    common.quick_return_if_not_posdef = 1;
    if (kind == Kind::llt) {
      common.supernodal = m == Method::simplicial   ? CHOLMOD_SIMPLICIAL
                          : m == Method::supernodal ? CHOLMOD_SUPERNODAL
                                                    : CHOLMOD_AUTO;
      common.supernodal_switch = kSupernodalSwitch;
      for (int i = 0; i < 3; ++i) common.zrelax[i] = kSupernodalZrelax[i];
      common.final_ll = 1;
    } else {
      common.supernodal = CHOLMOD_SIMPLICIAL;
      common.final_ll = 0;
    }
  }
  ~Impl() {
    if (X != nullptr) cholmod_free_dense(&X, &common);
    if (Y != nullptr) cholmod_free_dense(&Y, &common);
    if (E != nullptr) cholmod_free_dense(&E, &common);
    if (L != nullptr) cholmod_free_factor(&L, &common);
    if (A != nullptr) cholmod_free_sparse(&A, &common);
    if (B != nullptr) cholmod_free_sparse(&B, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /// Stores the upper triangle of a column-major pattern (Mp, Mi, and Mnz for an uncompressed
  /// one, else nullptr), the value of stored entry q being value(q), into the matrix CHOLMOD
  /// factorises (A->x, or B->x through to_b when the factor is of the pre-permuted B); false if
  /// that upper pattern differs from the analysed one.
  template <class Value>
  bool store_upper(const int* Mp, const int* Mi, const int* Mnz, Value value) {
    if (B != nullptr) return store_upper_prepermuted(Mp, Mi, Mnz, value);
    const int* Ap = static_cast<const int*>(A->p);
    const int* Ai = static_cast<const int*>(A->i);
    double* Ax = static_cast<double*>(A->x);
    for (int j = 0; j < n; ++j) {
      int k = Ap[j];
      const int end = Ap[j + 1];
      const int q_end = Mnz != nullptr ? Mp[j] + Mnz[j] : Mp[j + 1];
      for (int q = Mp[j]; q < q_end; ++q) {
        const int r = Mi[q];
        if (r > j) continue;
        if (k >= end || Ai[k] != r) return false;
        Ax[k] = value(q);
        ++k;
      }
      if (k != end) return false;
    }
    return true;
  }

  /// store_upper() into B = P A P' (its upper or lower triangle) without A: the k-th upper
  /// entry (r, j) of the input goes to B's entry to_b[k], which must be B's entry (ip[r],
  /// ip[j]) or its transpose. With as many entries as analysed, each at its own place, the
  /// input's upper pattern is the analysed one.
  template <class Value>
  bool store_upper_prepermuted(const int* Mp, const int* Mi, const int* Mnz, Value value) {
    const int* Bp = static_cast<const int*>(B->p);
    const int* Bi = static_cast<const int*>(B->i);
    double* Bx = static_cast<double*>(B->x);
    const bool lower = B->stype < 0;
    const std::size_t nnz = to_b.size();
    std::size_t k = 0;
    for (int j = 0; j < n; ++j) {
      const int q_end = Mnz != nullptr ? Mp[j] + Mnz[j] : Mp[j + 1];
      const int b = ip[static_cast<std::size_t>(j)];
      for (int q = Mp[j]; q < q_end; ++q) {
        const int r = Mi[q];
        if (r > j) continue;
        if (k >= nnz) return false;
        const int a = ip[static_cast<std::size_t>(r)];
        const int col = lower ? std::min(a, b) : std::max(a, b);
        const int row = lower ? std::max(a, b) : std::min(a, b);
        const int t = to_b[k++];
        if (t < Bp[col] || t >= Bp[col + 1] || Bi[t] != row) return false;
        Bx[t] = value(q);
      }
    }
    return k == nnz;
  }

  /// Copies the upper triangle of `M` into the stored matrix; false if its pattern is not A's.
  bool refresh_values(const SparseMat& M) {
    if (L == nullptr || M.rows() != n || M.cols() != n) return false;
    const double* Mv = M.valuePtr();
    return store_upper(M.outerIndexPtr(), M.innerIndexPtr(), M.innerNonZeroPtr(),
                       [Mv](int q) { return Mv[q]; });
  }

  /// As refresh_values(triu(K - s M)) without forming it, when K and M are compressed with the
  /// same stored pattern (the System's K and M); false otherwise or if that pattern's upper
  /// triangle is not A's. Each entry is K_ij - s M_ij, as Eigen's K - s * M computes it.
  bool refresh_shifted(const SparseMat& K, double s, const SparseMat& M) {
    if (L == nullptr || K.rows() != n || K.cols() != n || M.rows() != n || M.cols() != n ||
        !K.isCompressed() || !M.isCompressed() || K.nonZeros() != M.nonZeros())
      return false;
    const int* Kp = K.outerIndexPtr();
    const int* Ki = K.innerIndexPtr();
    if (!std::equal(Kp, Kp + n + 1, M.outerIndexPtr()) ||
        !std::equal(Ki, Ki + K.nonZeros(), M.innerIndexPtr()))
      return false;
    const double* Kv = K.valuePtr();
    const double* Mv = M.valuePtr();
    return store_upper(Kp, Ki, nullptr, [Kv, Mv, s](int q) { return Kv[q] - s * Mv[q]; });
  }

  /// The fill-reducing permutation P (P x = x(perm)): ours when the factor is of the
  /// pre-permuted B, else CHOLMOD's (nullptr: identity).
  const int* permutation() const {
    return B != nullptr ? perm.data() : static_cast<const int*>(L->Perm);
  }

  /// The matrix cholmod_factorize is given: B when pre-permuted, else A.
  cholmod_sparse* factor_input() const { return B != nullptr ? B : A; }

  void drop_prepermuted() {
    if (B != nullptr) cholmod_free_sparse(&B, &common);
    perm.clear();
    ip.clear();
    to_b.clear();
  }

  /// For an analysis in a fill-reducing order: CHOLMOD's numeric factorisation would form
  /// A(p,p) on every call, by two transposes for a simplicial factor (its kernel needs the
  /// permuted upper triangle in column form) and by one for a supernodal factor (the permuted
  /// lower triangle), each a new matrix of A's size. Build that matrix's pattern once here
  /// instead, B = triu(P A P') (simplicial) or tril(P A P') (supernodal), with the map from A's
  /// stored entries to B's, and analyse B in its natural order (no postordering: P already is
  /// CHOLMOD's postordered permutation, so B's elimination tree, the pattern of L, its
  /// supernodes and every operation of the factorisation and the solves are the same as
  /// before, and so are the results, bit for bit). A is then freed: its values go to B, and its
  /// pattern is checked through B (store_upper_prepermuted). Returns false (nothing changed)
  /// when the analysis of B is not the same as A's.
  bool prepermute() {
    const int* Pp = static_cast<const int*>(L->Perm);
    if (Pp == nullptr || L->ordering == CHOLMOD_NATURAL) return false;
    const bool lower = L->is_super != 0;
    std::vector<int> p(Pp, Pp + n), inv(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) inv[static_cast<std::size_t>(p[k])] = k;
    const int* Ap = static_cast<const int*>(A->p);
    const int* Ai = static_cast<const int*>(A->i);
    const int nnz = Ap[n];
    // Column of B and row within it of each stored entry of A; then B's columns, sorted.
    std::vector<int> col(static_cast<std::size_t>(nnz)), row(static_cast<std::size_t>(nnz));
    std::vector<int> Bp(static_cast<std::size_t>(n) + 1, 0);
    for (int j = 0; j < n; ++j)
      for (int k = Ap[j]; k < Ap[j + 1]; ++k) {
        const int a = inv[static_cast<std::size_t>(Ai[k])], b = inv[static_cast<std::size_t>(j)];
        row[static_cast<std::size_t>(k)] = lower ? std::max(a, b) : std::min(a, b);
        col[static_cast<std::size_t>(k)] = lower ? std::min(a, b) : std::max(a, b);
        ++Bp[static_cast<std::size_t>(col[static_cast<std::size_t>(k)]) + 1];
      }
    for (int j = 0; j < n; ++j) Bp[j + 1] += Bp[j];
    std::vector<int> order(static_cast<std::size_t>(nnz)), next(Bp.begin(), Bp.end() - 1);
    for (int k = 0; k < nnz; ++k) order[static_cast<std::size_t>(next[col[k]]++)] = k;
    col = {};
    next = {};
    cholmod_sparse* Bm =
        cholmod_allocate_sparse(static_cast<std::size_t>(n), static_cast<std::size_t>(n),
                                static_cast<std::size_t>(nnz), /*sorted=*/1, /*packed=*/1,
                                /*stype=*/lower ? -1 : 1, CHOLMOD_REAL, &common);
    if (Bm == nullptr) throw NumericalError("CholmodFactor: " + take_cholmod_message());
    int* Bpp = static_cast<int*>(Bm->p);
    int* Bi = static_cast<int*>(Bm->i);
    std::vector<int> map(static_cast<std::size_t>(nnz));
    for (int j = 0; j < n; ++j) {
      const auto first = order.begin() + Bp[j], last = order.begin() + Bp[j + 1];
      std::sort(first, last, [&row](int x, int y) { return row[x] < row[y]; });
      Bpp[j] = Bp[j];
      for (int q = Bp[j]; q < Bp[j + 1]; ++q) {
        const int k = order[static_cast<std::size_t>(q)];
        Bi[q] = row[static_cast<std::size_t>(k)];
        map[static_cast<std::size_t>(k)] = q;
      }
    }
    Bpp[n] = nnz;
    order = {};
    row = {};
    const double* Ax = static_cast<const double*>(A->x);
    double* Bx = static_cast<double*>(Bm->x);
    for (int k = 0; k < nnz; ++k) Bx[map[static_cast<std::size_t>(k)]] = Ax[k];
    // Analyse B in its natural order with A's method, then restore the options.
    const int nmethods = common.nmethods, ordering0 = common.method[0].ordering,
              postorder = common.postorder, supernodal = common.supernodal;
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_NATURAL;
    common.postorder = 0;
    common.supernodal = lower ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
    cholmod_factor* LB = cholmod_analyze(Bm, &common);
    common.nmethods = nmethods;
    common.method[0].ordering = ordering0;
    common.postorder = postorder;
    common.supernodal = supernodal;
    if (LB == nullptr || !same_analysis(*LB, *L)) {
      if (LB != nullptr) cholmod_free_factor(&LB, &common);
      cholmod_free_sparse(&Bm, &common);
      return false;
    }
    cholmod_free_factor(&L, &common);
    cholmod_free_sparse(&A, &common);
    L = LB;
    B = Bm;
    perm = std::move(p);
    ip = std::move(inv);
    to_b = std::move(map);
    return true;
  }

  /// Whether `LB`, the analysis of B = P A P' in its natural order, is that of A (`LA`): the
  /// same kind, the same column counts and, for supernodal factors, the same supernodes.
  static bool same_analysis(const cholmod_factor& LB, const cholmod_factor& LA) {
    if (LB.ordering != CHOLMOD_NATURAL || LB.is_super != LA.is_super || LB.n != LA.n) return false;
    const auto equal = [](const void* x, const void* y, std::size_t count) {
      const int* a = static_cast<const int*>(x);
      const int* b = static_cast<const int*>(y);
      return (a == nullptr) == (b == nullptr) && (a == nullptr || std::equal(a, a + count, b));
    };
    if (!equal(LB.ColCount, LA.ColCount, LA.n)) return false;
    if (LA.is_super == 0) return true;
    return LB.nsuper == LA.nsuper && LB.ssize == LA.ssize && LB.xsize == LA.xsize &&
           LB.maxcsize == LA.maxcsize && LB.maxesize == LA.maxesize &&
           equal(LB.super, LA.super, LA.nsuper + 1) && equal(LB.pi, LA.pi, LA.nsuper + 1) &&
           equal(LB.px, LA.px, LA.nsuper + 1) && equal(LB.s, LA.s, LA.ssize);
  }

  /// Builds the persistent upper-triangular cholmod_sparse from `M` (pattern and values).
  void build_upper(const SparseMat& M) {
    if (A != nullptr) cholmod_free_sparse(&A, &common);
    n = static_cast<int>(M.rows());
    std::size_t nnz = 0;
    for (int j = 0; j < n; ++j)
      for (SparseMat::InnerIterator it(M, j); it; ++it)
        if (it.row() <= j) ++nnz;
    A = cholmod_allocate_sparse(static_cast<std::size_t>(n), static_cast<std::size_t>(n), nnz,
                                /*sorted=*/1, /*packed=*/1, /*stype=*/1, CHOLMOD_REAL, &common);
    if (A == nullptr) throw NumericalError("CholmodFactor: " + take_cholmod_message());
    int* Ap = static_cast<int*>(A->p);
    int* Ai = static_cast<int*>(A->i);
    double* Ax = static_cast<double*>(A->x);
    int k = 0;
    bool sorted = true;
    for (int j = 0; j < n; ++j) {
      Ap[j] = k;
      for (SparseMat::InnerIterator it(M, j); it; ++it) {
        const int r = it.row();
        if (r > j) continue;
        if (k > Ap[j] && Ai[k - 1] >= r) sorted = false;
        Ai[k] = r;
        Ax[k] = it.value();
        ++k;
      }
    }
    Ap[n] = k;
    A->sorted = sorted ? 1 : 0;
  }

  /// y = op(b) for one CHOLMOD system, b and y of length n (may alias). For a pre-permuted
  /// factor (of B = P A P' in its natural order) CHOLMOD_A (y = A^{-1} b: the permutation is
  /// applied here), CHOLMOD_L and CHOLMOD_Lt (which never permute).
  void solve_system(int sys, const double* b, double* y) {
    cholmod_dense Bv;
    const bool permute = B != nullptr && sys == CHOLMOD_A;
    if (B != nullptr && sys != CHOLMOD_A && sys != CHOLMOD_L && sys != CHOLMOD_Lt)
      throw std::logic_error("CholmodFactor: this partial solve of B is not supported");
    if (permute) {
      for (int k = 0; k < n; ++k) work[k] = b[perm[static_cast<std::size_t>(k)]];
      b = work.data();
    }
    make_dense_view(b, 1, &Bv);
    if (!cholmod_solve2(sys, L, &Bv, nullptr, &X, nullptr, &Y, &E, &common))
      throw NumericalError("CholmodFactor: solve failed: " + take_cholmod_message());
    const double* xs = static_cast<const double*>(X->x);
    if (permute) {
      for (int k = 0; k < n; ++k) y[perm[static_cast<std::size_t>(k)]] = xs[k];
      return;
    }
    std::copy(xs, xs + n, y);
  }

  /// Eigen view of a simplicial factor's L (n x n, lower, diagonal first in each column).
  Eigen::Map<const Eigen::SparseMatrix<double, Eigen::ColMajor, int>> simplicial_L() const {
    return {n,
            n,
            static_cast<Eigen::Index>(L->nzmax),
            static_cast<const int*>(L->p),
            static_cast<const int*>(L->i),
            static_cast<const double*>(L->x),
            static_cast<const int*>(L->nz)};
  }

  /// y = L^{-1} P x (x, y may alias).
  void linv_p(const double* x, double* y) {
    const int* P = permutation();
    for (int k = 0; k < n; ++k) work[k] = x[P != nullptr ? P[k] : k];
    if (L->is_super) {
      solve_system(CHOLMOD_L, work.data(), y);
      return;
    }
    simplicial_L().triangularView<Eigen::Lower>().solveInPlace(work);
    std::copy(work.data(), work.data() + n, y);
  }

  /// x = P' L^{-T} y (x, y may alias).
  void pt_ltinv(const double* y, double* x) {
    if (L->is_super) {
      solve_system(CHOLMOD_Lt, y, work.data());
    } else {
      std::copy(y, y + n, work.data());
      simplicial_L().transpose().triangularView<Eigen::Upper>().solveInPlace(work);
    }
    const int* P = permutation();
    for (int k = 0; k < n; ++k) x[P != nullptr ? P[k] : k] = work[k];
  }

  /// A cholmod_dense header over caller memory (column-major n x ncol); CHOLMOD only reads B.
  void make_dense_view(const double* data, int ncol, cholmod_dense* B) const {
    B->nrow = static_cast<std::size_t>(n);
    B->ncol = static_cast<std::size_t>(ncol);
    B->nzmax = static_cast<std::size_t>(n) * static_cast<std::size_t>(ncol);
    B->d = static_cast<std::size_t>(n);
    B->x = const_cast<double*>(data);
    B->z = nullptr;
    B->xtype = CHOLMOD_REAL;
    B->dtype = CHOLMOD_DOUBLE;
  }

  Kind kind;
  cholmod_common common;
  /// Persistent upper triangle, stype = 1 (freed once B is built: nullptr then).
  cholmod_sparse* A = nullptr;
  /// Simplicial factors in a fill-reducing order: triu(P A P') (stype = 1), which L factorises
  /// in its natural order, with perm (P x = x(perm)) and to_b (A's k-th stored entry is B's
  /// to_b[k]-th); see prepermute(). nullptr and empty otherwise.
  cholmod_sparse* B = nullptr;
  std::vector<int> perm;
  std::vector<int> ip;  ///< inverse of perm: ip[perm[k]] = k
  std::vector<int> to_b;
  cholmod_factor* L = nullptr;
  cholmod_dense* X = nullptr;  ///< solve2 workspace (solution)
  cholmod_dense* Y = nullptr;  ///< solve2 workspace
  cholmod_dense* E = nullptr;  ///< solve2 workspace
  int n = 0;
  Eigen::VectorXd work;                      ///< n, for the half-solves
  Eigen::MatrixXd work_block;                ///< the permuted right-hand sides of solve(MatX)
  std::unique_ptr<CholmodFactor> companion;  ///< companion_ldlt()
  bool ok = false;
  int failed_column = -1;
  int failed_dof = -1;
  int analyses = 0;
  double flops = 0.0;  ///< common.fl of the current analysis
  double lnz = 0.0;    ///< common.lnz of the current analysis
  int ordering = -1;   ///< L->ordering of the current analysis (before pre-permuting)
};

CholmodFactor::CholmodFactor(Kind kind)
    : kind_(kind), impl_(std::make_unique<Impl>(kind, Method::automatic)) {}
CholmodFactor::~CholmodFactor() = default;
CholmodFactor::CholmodFactor(CholmodFactor&& other) noexcept
    : kind_(other.kind_), method_(other.method_), impl_(std::move(other.impl_)) {}
CholmodFactor& CholmodFactor::operator=(CholmodFactor&& other) noexcept {
  if (this != &other) {
    kind_ = other.kind_;
    method_ = other.method_;
    impl_ = std::move(other.impl_);
  }
  return *this;
}

CholmodFactor::Impl& CholmodFactor::impl() {
  // moved-from: behave like a new object
  if (!impl_) impl_ = std::make_unique<Impl>(kind_, method_);
  return *impl_;
}

void CholmodFactor::set_method(Method method) {
  if (method == method_ && impl_) return;
  method_ = method;
  impl_ = std::make_unique<Impl>(kind_, method_);
}

CholmodFactor::Method CholmodFactor::method() const { return method_; }

bool CholmodFactor::supernodal() const {
  return impl_ && impl_->L != nullptr && impl_->L->is_super != 0;
}

bool CholmodFactor::prepermuted() const { return impl_ && impl_->B != nullptr; }

int CholmodFactor::negative_pivots() const {
  if (kind_ != Kind::ldlt || !ok()) return -1;
  const cholmod_factor* L = impl_->L;
  const int* Lp = static_cast<const int*>(L->p);
  const int* Li = static_cast<const int*>(L->i);
  const double* Lx = static_cast<const double*>(L->x);
  int negative = 0;
  for (int j = 0; j < impl_->n; ++j) {
    if (Li[Lp[j]] != j) return -1;  // not CHOLMOD's simplicial layout (diagonal first)
    if (Lx[Lp[j]] < 0.0) ++negative;
  }
  return negative;
}

CholmodFactor& CholmodFactor::companion_ldlt() {
  Impl& d = impl();
  if (!d.companion) d.companion = std::make_unique<CholmodFactor>(Kind::ldlt);
  return *d.companion;
}

void CholmodFactor::analyze(const SparseMat& A) {
  if (A.rows() != A.cols())
    throw InputError("CholmodFactor::analyze: matrix is " + std::to_string(A.rows()) + " x " +
                     std::to_string(A.cols()) + ", not square");
  Impl& d = impl();
  d.ok = false;
  d.failed_column = -1;
  d.failed_dof = -1;
  if (d.L != nullptr) cholmod_free_factor(&d.L, &d.common);
  d.drop_prepermuted();
  d.build_upper(A);
  d.work.resize(d.n);
  if (kind_ == Kind::llt && method_ == Method::automatic)
    d.common.supernodal = d.n <= kSimplicialMaxRows ? CHOLMOD_AUTO : CHOLMOD_SUPERNODAL;
  d.L = cholmod_analyze(d.A, &d.common);
  if (d.L == nullptr || d.common.status < CHOLMOD_OK)
    throw NumericalError("CholmodFactor::analyze: " + take_cholmod_message());
  const double flops = d.common.fl, lnz = d.common.lnz;
  const int ordering = d.L->ordering;
  d.prepermute();
  // A simplicial llt factor is computed as L L' directly (not L D L' converted afterwards).
  if (kind_ == Kind::llt && !d.L->is_super &&
      !cholmod_change_factor(CHOLMOD_PATTERN, /*to_ll=*/1, /*to_super=*/0, /*to_packed=*/1,
                             /*to_monotonic=*/1, d.L, &d.common))
    throw NumericalError("CholmodFactor::analyze: " + take_cholmod_message());
  d.flops = flops;
  d.lnz = lnz;
  d.ordering = ordering;
  ++d.analyses;
}

bool CholmodFactor::factorize(const SparseMat& A) {
  Impl& d = impl();
  if (d.L == nullptr || !d.refresh_values(A)) analyze(A);  // new pattern: redo the analysis
  return factorize_numeric();
}

bool CholmodFactor::factorize_shifted(const SparseMat& K, double s, const SparseMat& M) {
  Impl& d = impl();
  if (d.L != nullptr && d.refresh_shifted(K, s, M)) return factorize_numeric();
  const SparseMat A = (K - s * M).triangularView<Eigen::Upper>();
  return factorize(A);
}

bool CholmodFactor::factorize_numeric() {
  Impl& d = *impl_;
  d.ok = false;
  d.failed_column = -1;
  d.failed_dof = -1;
  const int status_ok = cholmod_factorize(d.factor_input(), d.L, &d.common);
  if (!status_ok || d.common.status < CHOLMOD_OK)
    throw NumericalError("CholmodFactor::factorize: " + take_cholmod_message());
  if (d.common.status == CHOLMOD_NOT_POSDEF || d.L->minor < d.L->n) {
    t_cholmod_message.clear();
    d.failed_column = static_cast<int>(d.L->minor);
    const int* perm = d.permutation();
    d.failed_dof =
        (perm != nullptr && d.failed_column < d.n) ? perm[d.failed_column] : d.failed_column;
    return false;
  }
  d.ok = true;
  return true;
}

bool CholmodFactor::compute(const SparseMat& A) { return factorize(A); }

bool CholmodFactor::analyzed() const { return impl_ && impl_->L != nullptr; }
bool CholmodFactor::ok() const { return impl_ && impl_->ok; }
int CholmodFactor::rows() const { return impl_ ? impl_->n : 0; }
int CholmodFactor::failed_column() const { return impl_ ? impl_->failed_column : -1; }
int CholmodFactor::failed_dof() const { return impl_ ? impl_->failed_dof : -1; }
int CholmodFactor::analysis_count() const { return impl_ ? impl_->analyses : 0; }
double CholmodFactor::analysis_flops() const { return analyzed() ? impl_->flops : 0.0; }
double CholmodFactor::analysis_lnz() const { return analyzed() ? impl_->lnz : 0.0; }
std::string CholmodFactor::analysis_ordering() const {
  if (!analyzed()) return "";
  switch (impl_->ordering) {
    case CHOLMOD_NATURAL:
      return "natural";
    case CHOLMOD_GIVEN:
      return "given";
    case CHOLMOD_AMD:
      return "amd";
    case CHOLMOD_METIS:
      return "metis";
    case CHOLMOD_NESDIS:
      return "nesdis";
    case CHOLMOD_COLAMD:
      return "colamd";
    default:
      return "other";
  }
}
CholmodFactor::Kind CholmodFactor::kind() const { return kind_; }

double CholmodFactor::rcond() const {
  if (!ok()) return 0.0;
  return cholmod_rcond(impl_->L, &impl_->common);
}

void CholmodFactor::require_ok(const char* where) const {
  if (!ok())
    throw NumericalError(std::string("CholmodFactor::") + where +
                         ": no successful factorisation (call factorize() and check it)");
}

VecX CholmodFactor::solve(const VecX& b) const {
  require_ok("solve");
  Impl& d = *impl_;
  if (b.size() != d.n)
    throw InputError("CholmodFactor::solve: right-hand side has " + std::to_string(b.size()) +
                     " rows, matrix has " + std::to_string(d.n));
  VecX x(d.n);
  d.solve_system(CHOLMOD_A, b.data(), x.data());
  return x;
}

MatX CholmodFactor::solve(const MatX& B) const {
  require_ok("solve");
  Impl& d = *impl_;
  if (B.rows() != d.n)
    throw InputError("CholmodFactor::solve: right-hand side has " + std::to_string(B.rows()) +
                     " rows, matrix has " + std::to_string(d.n));
  MatX X(d.n, B.cols());
  if (B.cols() == 0) return X;
  // A pre-permuted factor solves B = triu(P A P'): permute the rows here.
  const bool permuted = d.B != nullptr;
  MatX& PB = d.work_block;  // kept: a sweep solves the same number of columns at every pose
  if (permuted) {
    PB.resize(d.n, B.cols());
    for (int k = 0; k < d.n; ++k) PB.row(k) = B.row(d.perm[static_cast<std::size_t>(k)]);
  }
  cholmod_dense Bv;
  d.make_dense_view(permuted ? PB.data() : B.data(), static_cast<int>(B.cols()), &Bv);
  if (!cholmod_solve2(CHOLMOD_A, d.L, &Bv, nullptr, &d.X, nullptr, &d.Y, &d.E, &d.common))
    throw NumericalError("CholmodFactor::solve: " + take_cholmod_message());
  // X is n x ncol with leading dimension d.X->d (== n for CHOLMOD-allocated results).
  const double* xs = static_cast<const double*>(d.X->x);
  const Eigen::Index ld = static_cast<Eigen::Index>(d.X->d);
  for (Eigen::Index c = 0; c < B.cols(); ++c) {
    const double* xc = xs + c * ld;
    if (permuted)
      for (int k = 0; k < d.n; ++k) X(d.perm[static_cast<std::size_t>(k)], c) = xc[k];
    else
      std::copy(xc, xc + d.n, X.col(c).data());
  }
  return X;
}

void CholmodFactor::apply_Linv_P(const double* x, double* y) const {
  require_ok("apply_Linv_P");
  if (kind_ != Kind::llt) throw std::logic_error("CholmodFactor::apply_Linv_P needs Kind::llt");
  impl_->linv_p(x, y);
}

void CholmodFactor::apply_Pt_Ltinv(const double* y, double* x) const {
  require_ok("apply_Pt_Ltinv");
  if (kind_ != Kind::llt) throw std::logic_error("CholmodFactor::apply_Pt_Ltinv needs Kind::llt");
  impl_->pt_ltinv(y, x);
}

}  // namespace pkmfe
