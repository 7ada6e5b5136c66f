#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/detail/system_impl.hpp>

namespace pkmfe {

namespace {

constexpr double kPi = 3.14159265358979323846;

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

}  // namespace

// ---- mobility ------------------------------------------------------------------------------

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

MobilityResult analyse_mobility(System& system, const MobilityOptions& options) {
  const detail::SystemImpl& impl = system.internals();
  MobilityResult result;
  const int n = impl.n_reduced;  // exact unknowns, whatever the formulation
  if (n == 0) return result;
  const SparseMat G = impl.assemble_gram();
  const VecX d = G.diagonal();
  const double dmax = d.cwiseAbs().maxCoeff();
  // Unknowns with no stiffness at all are free on their own; the rest is scaled to unit
  // diagonal so that translations, rotations and joint coordinates compare.
  std::vector<int> zero_diag, keep;
  for (int i = 0; i < n; ++i) (d(i) <= 1e-14 * dmax ? zero_diag : keep).push_back(i);
  std::vector<int> map(n, -1);
  for (std::size_t k = 0; k < keep.size(); ++k) map[keep[k]] = static_cast<int>(k);
  const int nk = static_cast<int>(keep.size());
  std::vector<Eigen::Triplet<double>> trip;
  for (int c = 0; c < G.outerSize(); ++c)
    for (SparseMat::InnerIterator it(G, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (map[r] < 0 || map[c] < 0) continue;
      trip.emplace_back(map[r], map[c], it.value() / std::sqrt(d(r) * d(c)));
    }
  SparseMat Gs(nk, nk);
  Gs.setFromTriplets(trip.begin(), trip.end());

  // Null space basis in z.
  std::vector<VecX> null_z;
  for (int i : zero_diag) {
    VecX v = VecX::Zero(n);
    v(i) = 1.0;
    null_z.push_back(v);
  }
  auto push_scaled = [&](const VecX& v) {
    VecX z = VecX::Zero(n);
    for (int k = 0; k < nk; ++k) z(keep[k]) = v(k) / std::sqrt(d(keep[k]));
    null_z.push_back(z);
  };
  if (nk > 0) {
    if (nk <= 400) {
      const MatX dense_gram = MatX(Gs);
      Eigen::SelfAdjointEigenSolver<MatX> es(dense_gram);
      for (int k = 0; k < nk; ++k)
        if (es.eigenvalues()(k) < options.zero_tolerance) push_scaled(es.eigenvectors().col(k));
    } else {
      SparseMat I(nk, nk);
      I.setIdentity();
      EigenOptions eo;
      eo.shift = -1e-8;  // close to 0: the smallest physical eigenvalues are ~1e-9
      eo.modes = std::min(options.max_modes + 1, nk - 1);
      eo.force_sparse = true;
      const EigenResult er = solve_generalized_eigs(Gs, I, eo);
      if (!er.ok) throw NumericalError("mobility analysis failed: " + er.message);
      for (int k = 0; k < er.eigenvalues.size(); ++k)
        if (er.eigenvalues(k) < options.zero_tolerance) push_scaled(er.eigenvectors.col(k));
    }
  }
  result.mobility = static_cast<int>(null_z.size());
  if (result.mobility == 0) return result;

  // Express the basis over x, in comparable units, and bring it to a form where each mode is 1
  // on one "pivot" unknown and 0 on the others' pivots (joint coordinates preferred).
  const int nf = system.full_dofs();
  const double Lc = characteristic_length(system.model());
  const int k = std::min<int>(result.mobility, options.max_modes);
  MatX N(nf, k);
  VecX w(nf);
  for (int i = 0; i < nf; ++i) w(i) = unit_scale(system, i, Lc);
  for (int j = 0; j < k; ++j) N.col(j) = (impl.T * null_z[j]).cwiseProduct(w);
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
  for (int j = 0; j < k; ++j) {
    FreeDirection fd;
    VecX m = modes.col(j);
    const double mx = m.cwiseAbs().maxCoeff();
    if (mx > 0.0) m /= mx;
    std::vector<int> order(nf);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return std::abs(m(a)) > std::abs(m(b)); });
    // Name the pivot first, then the largest other components.
    fd.components.push_back(system.describe(piv[j]) + " (1.00)");
    for (int t = 0; t < nf && fd.components.size() < 4; ++t) {
      const int i = order[t];
      if (i == piv[j] || std::abs(m(i)) < 0.3) continue;
      fd.components.push_back(system.describe(i) + " (" + fmt(m(i), "%.2f") + ")");
    }
    fd.x = m.cwiseQuotient(w);
    result.free.push_back(std::move(fd));
  }
  return result;
}

// ---- statics -------------------------------------------------------------------------------

namespace {

/// Factorises K (cached) and checks that the model is not a mechanism. Returns an empty
/// string when K is usable, otherwise the reason.
std::string usable_stiffness(System& system) {
  if (system.reduced_dofs() == 0) return "the model has no free unknowns (everything is fixed)";
  CholmodFactor& F = system.stiffness_factor();
  const bool suspicious = !F.ok() || F.rcond() < 1e-13;
  if (!suspicious) return {};
  const MobilityResult mob = analyse_mobility(system);
  if (mob.mobility > 0) return "the model is a mechanism: " + mob.summary();
  if (!F.ok())
    return "the stiffness matrix is not positive definite (failed at reduced column " +
           std::to_string(F.failed_column()) + ")";
  return {};
}

}  // namespace

Vec6 StaticResult::displacement(const System& s, const DofOwner& owner) const {
  return x.segment<6>(s.dof(owner, 0));
}

VecX StaticResult::joint_coordinates(const System& s, int joint) const {
  return x.segment(s.joint_dof(joint, 0), s.joint_dof_count(joint));
}

StaticResult solve_static(System& system, const LoadCase& load_case) {
  StaticResult res;
  const detail::SystemImpl& impl = system.internals();
  const Model& model = system.model();
  res.message = usable_stiffness(system);
  if (!res.message.empty()) return res;
  const VecX f = system.load_vector(load_case);
  res.x = system.static_response(f);
  res.strain_energy = 0.5 * f.dot(res.x);

  // Constraint forces: K x - f = C' lambda over the independent rows.
  const VecX r = system.K_full() * res.x - f;
  std::vector<int> rows;
  for (std::size_t i = 0; i < impl.rows.size(); ++i)
    if (impl.rows[i].independent) rows.push_back(static_cast<int>(i));
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (const auto& t : impl.rows[rows[k]].terms)
      trip.emplace_back(static_cast<int>(k), t.first, t.second);
  SparseMat C(static_cast<int>(rows.size()), system.full_dofs());
  C.setFromTriplets(trip.begin(), trip.end());
  VecX lambda = VecX::Zero(static_cast<int>(rows.size()));
  if (!rows.empty()) {
    const SparseMat A = C * SparseMat(C.transpose());
    Eigen::SimplicialLDLT<SparseMat> ldlt(A);
    if (ldlt.info() != Eigen::Success) {
      res.message = "constraint forces: the independent constraint rows are not independent";
      return res;
    }
    lambda = ldlt.solve(C * r);
  }
  res.support_reactions.assign(model.supports().size(), Vec6::Zero());
  res.body_reactions.assign(model.bodies().size(), Vec6::Zero());
  res.joint_wrenches.assign(model.joints().size(), Vec6::Zero());
  std::vector<Vec6> joint_local(model.joints().size(), Vec6::Zero());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const detail::ConstraintRow& row = impl.rows[rows[k]];
    switch (row.kind) {
      case detail::ConstraintRow::Kind::support:
        res.support_reactions[row.owner](row.local) = lambda(k);
        break;
      case detail::ConstraintRow::Kind::fixed_body:
        res.body_reactions[row.owner](row.local) = lambda(k);
        break;
      case detail::ConstraintRow::Kind::joint:
        joint_local[row.owner](row.local) = lambda(k);
        break;
      default:
        break;
    }
  }
  // Joint rows are written in the joint frame Q: back to global axes.
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const Mat3 Q = detail::joint_frame(model.joint_matrix(static_cast<int>(j)));
    res.joint_wrenches[j].head<3>() = Q.transpose() * joint_local[j].head<3>();
    res.joint_wrenches[j].tail<3>() = Q.transpose() * joint_local[j].tail<3>();
  }
  // Beam end forces in local axes.
  res.beam_end_forces.resize(model.beams().size());
  for (std::size_t e = 0; e < model.beams().size(); ++e) {
    const BeamElement& be = model.beams()[e];
    const Vec3& xa = model.nodes()[be.node_a].x;
    const Vec3& xb = model.nodes()[be.node_b].x;
    const Mat3 R = beam_frame(xa, xb, be.orientation);
    Vec12 u;
    u.head<6>() = res.x.segment<6>(6 * be.node_a);
    u.tail<6>() = res.x.segment<6>(6 * be.node_b);
    const Mat12 Kl =
        beam_stiffness_local((xb - xa).norm(), be.section, be.material, system.options().beam);
    res.beam_end_forces[e] = beam_end_forces_local(Kl, R, u);
  }
  res.ok = true;
  return res;
}

// ---- Cartesian stiffness -------------------------------------------------------------------

CartesianStiffnessResult cartesian_stiffness(System& system, const DofOwner& target) {
  CartesianStiffnessResult res;
  res.target = target;
  res.message = usable_stiffness(system);
  if (!res.message.empty()) return res;
  const int base = system.dof(target, 0);
  MatX F = MatX::Zero(system.full_dofs(), 6);
  for (int d = 0; d < 6; ++d) F(base + d, d) = 1.0;
  const MatX X = system.static_response(F);
  Mat6 C = X.middleRows<6>(base);
  C = 0.5 * (C + C.transpose()).eval();
  res.C = C;
  Eigen::SelfAdjointEigenSolver<Mat6> es(C);
  const double emax = es.eigenvalues().maxCoeff();
  if (!(emax > 0.0) || es.eigenvalues().minCoeff() <= 1e-12 * emax) {
    res.message = "the compliance at " + system.model().owner_name(target) +
                  " is singular: some of its directions are restrained or rigidly constrained";
    return res;
  }
  res.K = C.inverse();
  res.K = 0.5 * (res.K + res.K.transpose()).eval();
  res.ok = true;
  return res;
}

// ---- modal ---------------------------------------------------------------------------------

ModalResult solve_modal(System& system, const EigenOptions& options) {
  ModalResult res;
  const int n = system.reduced_dofs();
  if (options.modes < 1 || options.modes >= n) {
    res.message = "modal: modes must be between 1 and " + std::to_string(n - 1) +
                  " (the number of independent unknowns minus one), got " +
                  std::to_string(options.modes);
    return res;
  }
  const EigenResult er =
      solve_generalized_eigs(system.K(), system.M(), options, system.shifted_factor());
  res.dense = er.dense;
  res.operator_solves = er.operator_solves;
  if (!er.ok) {
    res.message = er.message;
    return res;
  }
  res.eigenvalues = er.eigenvalues;
  res.residuals = er.residuals;
  res.frequencies_hz.resize(er.eigenvalues.size());
  for (int k = 0; k < er.eigenvalues.size(); ++k)
    res.frequencies_hz(k) = std::sqrt(std::max(0.0, er.eigenvalues(k))) / (2.0 * kPi);
  res.modes = system.T() * er.eigenvectors;
  res.ok = true;
  return res;
}

}  // namespace pkmfe
