/// \file seed_formulation.cpp
/// The seed formulation: Ch.5's reduction (Cammarata, in Küçük (ed.), Serial and Parallel Robot
/// Manipulators, InTech 2012, CC BY 3.0), eqs 8-31 and 41-46, built on the exact system.
///
/// Ch.5 expresses the passive joint displacements — and, where a joint couples two flexible
/// beams (case b), the joint-side node too — through the independent nodal arrays by minimising
/// the strain energy of the beams around the joint: with the dependent set C and the retained
/// set R of the exact unknowns z, dV/dz_C = 0 gives z_C = X z_R with X = -K_CC^{-1} K_CR (the
/// X^1, X^2 of eqs 13, 21, 26: K_CC and K_CR only involve the elements that touch the joint
/// nodes, i.e. the two beams of each case). The same maps carry the kinetic energy (eqs 41-42,
/// 46 for joint masses). Written as z = Psi z_R with Psi = [I; X]:
///   K_seed = Psi' K Psi = K_RR - K_RC K_CC^{-1} K_CR,   M_seed = Psi' M Psi.
/// This is a static (Guyan) condensation: statics are exact (with the condensed coordinates'
/// own loads added back, z_C += K_CC^{-1} f_C), and the frequencies are Rayleigh-Ritz upper
/// bounds of the exact ones. The Boolean expansion of eqs 47-49 is the sparse scatter of the
/// exact assembly. Independent groups of C (the connected components of K_CC's graph, one per
/// joint unless joints share an element) are condensed separately with dense factorisations,
/// as the chapter does joint by joint.
#include <Eigen/Cholesky>
#include <algorithm>
#include <map>
#include <numeric>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/detail/seed_formulation.hpp>
#include <string>
#include <utility>

namespace pkmfe::detail {

namespace {

/// Condensed set C (flags over the exact unknowns z): every joint coordinate still independent
/// (passive or elastic), and the independent node of every joint whose two sides are flexible
/// (no rigid body on either side, each side reached by a beam).
std::vector<char> condensed_set(const Model& m, const DofMap& dofs, const EliminationTape& elim) {
  std::vector<char> in_c(elim.n_reduced, 0);
  std::vector<char> has_beam(m.nodes().size(), 0);
  for (const auto& e : m.beams()) has_beam[e.node_a] = has_beam[e.node_b] = 1;
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    // A joint between two rigid bodies has no flexible neighbourhood to minimise over: its
    // coordinates stay independent, as in the exact formulation.
    const bool flexible_side = has_beam[jt.node_a] || has_beam[jt.node_b];
    for (int k = 0; k < dofs.joint_count[j] && flexible_side; ++k) {
      const int z = elim.z_of_x[dofs.joint_offset[j] + k];
      if (z >= 0) in_c[z] = 1;
    }
    const bool flexible_both = m.body_of_node(jt.node_a) < 0 && m.body_of_node(jt.node_b) < 0 &&
                               has_beam[jt.node_a] && has_beam[jt.node_b];
    if (!flexible_both) continue;
    for (int node : {jt.node_a, jt.node_b})
      for (int d = 0; d < 6; ++d) {
        const int z = elim.z_of_x[6 * node + d];
        if (z >= 0) in_c[z] = 1;
      }
  }
  return in_c;
}

/// The partition of z into C and R, with the position of each unknown in its set.
struct Partition {
  std::vector<char> in_c;
  std::vector<int> pos;
  std::vector<int> comp;                  ///< component of each condensed unknown
  std::vector<std::vector<int>> members;  ///< condensed unknowns of each component
};

/// Components of C in the graph of K_CC.
void find_components(const SparseMat& K, const std::vector<int>& condensed, Partition& p) {
  const int nc = static_cast<int>(condensed.size());
  p.comp.assign(nc, -1);
  int ncomp = 0;
  std::vector<int> stack;
  for (int s = 0; s < nc; ++s) {
    if (p.comp[s] >= 0) continue;
    p.comp[s] = ncomp;
    stack.push_back(s);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (SparseMat::InnerIterator it(K, condensed[c]); it; ++it) {
        const int r = static_cast<int>(it.row());
        if (!p.in_c[r] || it.value() == 0.0) continue;
        const int rc = p.pos[r];
        if (p.comp[rc] < 0) {
          p.comp[rc] = ncomp;
          stack.push_back(rc);
        }
      }
    }
    ++ncomp;
  }
  p.members.assign(ncomp, {});
  for (int c = 0; c < nc; ++c) p.members[p.comp[c]].push_back(c);
}

/// "joint a, joint b, node n": the joints (first) and nodes of a group of condensed unknowns.
std::string group_names(const Model& m, const DofMap& dofs, const EliminationTape& elim,
                        const std::vector<int>& condensed, const std::vector<int>& mem) {
  std::vector<std::string> names;
  for (int c : mem) {
    const DofInfo& f = dofs.info[elim.x_of_z(condensed[c])];
    const std::string nm = f.kind == DofInfo::Kind::joint ? "joint " + m.joints()[f.index].name
                                                          : "node " + m.nodes()[f.index].name;
    if (std::find(names.begin(), names.end(), nm) == names.end()) names.push_back(nm);
  }
  std::stable_partition(names.begin(), names.end(),
                        [](const std::string& n) { return n.rfind("joint", 0) == 0; });
  std::string what;
  for (std::size_t a = 0; a < names.size(); ++a) what += (a ? ", " : "") + names[a];
  return what;
}

/// K_CC of group g (dense) and its K_CR couplings per condensed unknown (retained position,
/// value); rcol collects the retained positions reached.
MatX group_stiffness(const SparseMat& K, const std::vector<int>& condensed, const Partition& p,
                     int g, std::vector<std::vector<std::pair<int, double>>>& kcr,
                     std::map<int, int>& rcol) {
  const auto& mem = p.members[g];
  const int k = static_cast<int>(mem.size());
  MatX Kcc = MatX::Zero(k, k);
  kcr.assign(k, {});
  for (int a = 0; a < k; ++a) {
    for (SparseMat::InnerIterator it(K, condensed[mem[a]]); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (p.in_c[r]) {
        if (p.comp[p.pos[r]] == g) {
          const int b = static_cast<int>(std::find(mem.begin(), mem.end(), p.pos[r]) - mem.begin());
          Kcc(b, a) = it.value();
        }
      } else if (it.value() != 0.0) {
        kcr[a].push_back({p.pos[r], it.value()});
        rcol.emplace(p.pos[r], 0);
      }
    }
  }
  return Kcc;
}

}  // namespace

void SeedFormulation::build(const Model& m, const DofMap& dofs, const EliminationTape& elim,
                            const Assembly& exact) {
  const SparseMat& K = exact.K;
  const int n = elim.n_reduced;
  Partition p;
  p.in_c = condensed_set(m, dofs, elim);
  retained.clear();
  condensed.clear();
  p.pos.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    auto& set = p.in_c[i] ? condensed : retained;
    p.pos[i] = static_cast<int>(set.size());
    set.push_back(i);
  }
  const int nr = static_cast<int>(retained.size());
  find_components(K, condensed, p);

  // Psi (n x nr): identity on R, X = -K_CC^{-1} K_CR on C, component by component.
  std::vector<Eigen::Triplet<double>> psi;
  for (int r = 0; r < nr; ++r) psi.emplace_back(retained[r], r, 1.0);
  groups.clear();
  for (int g = 0; g < static_cast<int>(p.members.size()); ++g) {
    const auto& mem = p.members[g];
    const int k = static_cast<int>(mem.size());
    SeedBlock blk;
    blk.c = mem;
    std::map<int, int> rcol;  // retained index -> local column
    std::vector<std::vector<std::pair<int, double>>> kcr;
    const MatX Kcc = group_stiffness(K, condensed, p, g, kcr, rcol);
    blk.factor.compute(Kcc);
    const double scale = Kcc.diagonal().cwiseAbs().maxCoeff();
    if (blk.factor.info() != Eigen::Success || !(scale > 0.0) ||
        blk.factor.vectorD().minCoeff() <= 1e-12 * scale)
      throw NumericalError(
          "seed formulation: the condensed coordinates of " +
          group_names(m, dofs, elim, condensed, mem) +
          " have no stiffness of their own (a mechanism): the chapter's reduction needs every "
          "passive joint to be held by the flexible links around it; use the exact formulation");
    int idx = 0;
    for (auto& rc : rcol) rc.second = idx++;
    MatX Kcr = MatX::Zero(k, idx);
    for (int a = 0; a < k; ++a)
      for (const auto& e : kcr[a]) Kcr(a, rcol[e.first]) = e.second;
    const MatX X = -blk.factor.solve(Kcr);
    for (const auto& rc : rcol)
      for (int a = 0; a < k; ++a)
        if (X(a, rc.second) != 0.0) psi.emplace_back(condensed[mem[a]], rc.first, X(a, rc.second));
    groups.push_back(std::move(blk));
  }
  Psi.resize(n, nr);
  Psi.setFromTriplets(psi.begin(), psi.end());
  const SparseMat PsiT = Psi.transpose();
  Ks = SparseMat(PsiT * K * Psi);
  Ms = SparseMat(PsiT * exact.M * Psi);
  Ts = SparseMat(elim.T * Psi);
  // Keep Ms's pattern equal to Ks's (one symbolic analysis for K - sigma M).
  SparseMat zero_k = Ks * 0.0, zero_m = Ms * 0.0;
  Ks = SparseMat(Ks + zero_m);
  Ms = SparseMat(Ms + zero_k);
  Ks.makeCompressed();
  Ms.makeCompressed();
}

VecX SeedFormulation::correction(const VecX& fz) const {
  // z_C += K_CC^{-1} f_C (the condensed coordinates' response to their own loads).
  VecX corr = VecX::Zero(fz.size());
  for (const auto& blk : groups) {
    VecX fc(static_cast<int>(blk.c.size()));
    for (std::size_t a = 0; a < blk.c.size(); ++a) fc(a) = fz(condensed[blk.c[a]]);
    if (fc.isZero(0.0)) continue;
    const VecX zc = blk.factor.solve(fc);
    for (std::size_t a = 0; a < blk.c.size(); ++a) corr(condensed[blk.c[a]]) = zc(a);
  }
  return corr;
}

}  // namespace pkmfe::detail
