#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/mobility.hpp>
#include <sstream>

namespace pkmfe {

namespace {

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
  const SparseMat G = system.gram_matrix();
  g.d = G.diagonal();
  const double dmax = g.d.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i) (g.d(i) <= 1e-14 * dmax ? g.zero_diag : g.keep).push_back(i);
  std::vector<int> map(n, -1);
  for (std::size_t k = 0; k < g.keep.size(); ++k) map[g.keep[k]] = static_cast<int>(k);
  const int nk = static_cast<int>(g.keep.size());
  std::vector<Eigen::Triplet<double>> trip;
  for (int c = 0; c < G.outerSize(); ++c)
    for (SparseMat::InnerIterator it(G, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (map[r] < 0 || map[c] < 0) continue;
      trip.emplace_back(map[r], map[c], it.value() / std::sqrt(g.d(r) * g.d(c)));
    }
  g.Gs.resize(nk, nk);
  g.Gs.setFromTriplets(trip.begin(), trip.end());
  return g;
}

/// A basis of the null space of K_z over the n reduced unknowns z: the zero-diagonal unit
/// vectors, then the eigenvectors of Gs below the zero tolerance (dense up to 400 unknowns,
/// shift-invert Lanczos above), scaled back by D^{-1/2}.
std::vector<VecX> null_space(const ScaledGram& g, int n, const MobilityOptions& options) {
  std::vector<VecX> null_z;
  for (int i : g.zero_diag) {
    VecX v = VecX::Zero(n);
    v(i) = 1.0;
    null_z.push_back(v);
  }
  const int nk = static_cast<int>(g.keep.size());
  auto push_scaled = [&](const VecX& v) {
    VecX z = VecX::Zero(n);
    for (int k = 0; k < nk; ++k) z(g.keep[k]) = v(k) / std::sqrt(g.d(g.keep[k]));
    null_z.push_back(z);
  };
  if (nk == 0) return null_z;
  if (nk <= 400) {
    const MatX dense_gram = MatX(g.Gs);
    Eigen::SelfAdjointEigenSolver<MatX> es(dense_gram);
    for (int k = 0; k < nk; ++k)
      if (es.eigenvalues()(k) < options.zero_tolerance) push_scaled(es.eigenvectors().col(k));
    return null_z;
  }
  SparseMat I(nk, nk);
  I.setIdentity();
  EigenOptions eo;
  eo.shift = -1e-8;  // close to 0: the smallest physical eigenvalues are ~1e-9
  eo.modes = std::min(options.max_modes + 1, nk - 1);
  eo.force_sparse = true;
  const EigenResult er = solve_generalized_eigs(g.Gs, I, eo);
  if (!er.ok()) throw NumericalError("mobility analysis failed: " + er.message);
  for (int k = 0; k < er.eigenvalues.size(); ++k)
    if (er.eigenvalues(k) < options.zero_tolerance) push_scaled(er.eigenvectors.col(k));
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
                                           int max_modes) {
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
  for (int j = 0; j < k; ++j) free.push_back(name_direction(system, modes.col(j), piv[j], w));
  return free;
}

}  // namespace

std::string MobilityResult::summary() const {
  if (mobility == 0) return "mobility 0 (no zero-stiffness mode)";
  std::string s = "mobility " + std::to_string(mobility) + ":";
  for (std::size_t k = 0; k < free.size(); ++k) {
    s += " [" + std::to_string(k + 1) + "]";
    for (const auto& c : free[k].components) s += " " + c;
    if (k + 1 < free.size()) s += ";";
  }
  if (static_cast<int>(free.size()) < mobility) s += " ...";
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
}

MobilityResult analyse_mobility(System& system, const MobilityOptions& options) {
  options.validate();
  MobilityResult result;
  const int n = system.exact_dofs();  // exact unknowns, whatever the formulation
  if (n == 0) return result;
  const std::vector<VecX> null_z = null_space(scaled_gram(system), n, options);
  result.mobility = static_cast<int>(null_z.size());
  if (result.mobility == 0) return result;
  result.free = free_directions(system, null_z, options.max_modes);
  return result;
}

MobilityResult mobility_of(System& system, const MobilityOptions& options) {
  if (system.options().formulation == Formulation::exact && system.reduced_dofs() > 0) {
    const CholmodFactor& F = system.stiffness_factor();
    if (F.ok() && F.rcond() >= 1e-13) return {};
  }
  return analyse_mobility(system, options);
}

}  // namespace pkmfe
