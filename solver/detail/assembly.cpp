#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <map>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/solver/detail/assembly.hpp>
#include <pkmfe/solver/huge_pages.hpp>
#include <string>
#include <utility>

namespace pkmfe::detail {

namespace {

// ---- blocks --------------------------------------------------------------------------------

Block make_block(Block::Kind kind, std::size_t item) {
  Block b;
  b.kind = kind;
  b.item = static_cast<int>(item);
  return b;
}

void add_node_dofs(Block& b, int node) {
  for (int d = 0; d < 6; ++d) b.dofs.push_back(6 * node + d);
}

void add_beam_blocks(const Model& m, std::vector<Block>& blocks) {
  for (std::size_t e = 0; e < m.beams().size(); ++e) {
    Block b = make_block(Block::Kind::beam, e);
    add_node_dofs(b, m.beams()[e].node_a);
    add_node_dofs(b, m.beams()[e].node_b);
    blocks.push_back(std::move(b));
  }
}

void add_body_blocks(const DofMap& dofs, std::vector<Block>& blocks) {
  for (int i = 0; i < dofs.n_bodies; ++i) {
    Block b = make_block(Block::Kind::body_mass, i);
    for (int d = 0; d < 6; ++d) b.dofs.push_back(dofs.dof(DofOwner::body(i), d));
    blocks.push_back(std::move(b));
  }
}

void add_point_mass_blocks(const Model& m, std::vector<Block>& blocks) {
  for (std::size_t i = 0; i < m.point_masses().size(); ++i) {
    Block b = make_block(Block::Kind::point_mass, i);
    add_node_dofs(b, m.point_masses()[i].node);
    blocks.push_back(std::move(b));
  }
}

/// Side masses of each joint and, for a joint with stiffness or elastic actuation, its
/// coordinate stiffness.
void add_joint_blocks(const Model& m, const DofMap& dofs, std::vector<Block>& blocks) {
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    const Joint& jt = m.joints()[j];
    if (jt.mass_a.m > 0.0 || jt.mass_a.J.norm() > 0.0) {
      Block b = make_block(Block::Kind::joint_mass_a, j);
      add_node_dofs(b, jt.node_a);
      blocks.push_back(std::move(b));
    }
    if (jt.mass_b.m > 0.0 || jt.mass_b.J.norm() > 0.0) {
      Block b = make_block(Block::Kind::joint_mass_b, j);
      add_node_dofs(b, jt.node_b);
      blocks.push_back(std::move(b));
    }
    bool stiff = jt.stiffness.size() != 0;
    for (auto a : jt.actuation) stiff = stiff || a == Actuation::elastic;
    if (stiff && dofs.joint_count[j] > 0) {
      Block b = make_block(Block::Kind::joint_stiffness, j);
      for (int k = 0; k < dofs.joint_count[j]; ++k) b.dofs.push_back(dofs.joint_offset[j] + k);
      blocks.push_back(std::move(b));
    }
  }
}

void add_spring_blocks(const Model& m, std::vector<Block>& blocks) {
  for (std::size_t s = 0; s < m.springs().size(); ++s) {
    Block b = make_block(Block::Kind::spring, s);
    add_node_dofs(b, m.springs()[s].node_a);
    if (m.springs()[s].node_b >= 0) add_node_dofs(b, m.springs()[s].node_b);
    blocks.push_back(std::move(b));
  }
}

// ---- reduced pattern -----------------------------------------------------------------------

/// The sorted reduced dofs z the block reaches through T, and per local dof its T entries.
void reach_through_T(Block& b, const EliminationTape& elim) {
  const auto& t_row_start = elim.t_row_start;
  const auto& t_col = elim.t_col;
  b.z.clear();
  b.row_start.assign(b.dofs.size() + 1, 0);
  b.entry_local_z.clear();
  b.entry_t_index.clear();
  for (std::size_t i = 0; i < b.dofs.size(); ++i) {
    const int x = b.dofs[i];
    for (int k = t_row_start[x]; k < t_row_start[x + 1]; ++k) b.z.push_back(t_col[k]);
  }
  std::sort(b.z.begin(), b.z.end());
  b.z.erase(std::unique(b.z.begin(), b.z.end()), b.z.end());
  for (std::size_t i = 0; i < b.dofs.size(); ++i) {
    b.row_start[i] = static_cast<int>(b.entry_local_z.size());
    const int x = b.dofs[i];
    for (int k = t_row_start[x]; k < t_row_start[x + 1]; ++k) {
      const auto it = std::lower_bound(b.z.begin(), b.z.end(), t_col[k]);
      b.entry_local_z.push_back(static_cast<int>(it - b.z.begin()));
      b.entry_t_index.push_back(k);
    }
  }
  b.row_start[b.dofs.size()] = static_cast<int>(b.entry_local_z.size());
}

/// Positions in the CSC value array of K for every (local zi, local zj) of the block.
void locate_in_pattern(Block& b, const SparseMat& K) {
  const int* outer = K.outerIndexPtr();
  const int* inner = K.innerIndexPtr();
  const int nz = static_cast<int>(b.z.size());
  b.pos.assign(static_cast<std::size_t>(nz) * nz, -1);
  for (int c = 0; c < nz; ++c) {
    const int col = b.z[c];
    const int* begin = inner + outer[col];
    const int* end = inner + outer[col + 1];
    for (int r = 0; r < nz; ++r) {
      const int* it = std::lower_bound(begin, end, b.z[r]);
      b.pos[static_cast<std::size_t>(c) * nz + r] = static_cast<int>(it - inner);
    }
  }
}

/// values[pos] += (T_b' A T_b) for the block, in two dense steps on `work` (at least
/// |dofs| |z| + |z|^2 doubles): W = A T_b (|dofs| x |z|), then R = T_b' W (|z| x |z|), then
/// the scatter of R. Cost ~ n^2 t + n t |z| + |z|^2 with t the entries per row of T_b, against
/// n^2 t^2 for the product entry by entry.
void scatter(const Block& b, const Mat12& Ae, const std::vector<double>& t_val, double* values,
             double* work) {
  const int n = static_cast<int>(b.dofs.size());
  const int nz = static_cast<int>(b.z.size());
  double* W = work;           // W(i, zl) at W[zl * n + i]
  double* R = work + n * nz;  // R(zi, zl) at R[zl * nz + zi]
  std::fill(work, work + n * nz + nz * nz, 0.0);
  for (int l = 0; l < n; ++l)
    for (int q = b.row_start[l]; q < b.row_start[l + 1]; ++q) {
      const double t = t_val[b.entry_t_index[q]];
      double* wcol = W + b.entry_local_z[q] * n;
      for (int i = 0; i < n; ++i) wcol[i] += Ae(i, l) * t;
    }
  for (int i = 0; i < n; ++i)
    for (int p = b.row_start[i]; p < b.row_start[i + 1]; ++p) {
      const double t = t_val[b.entry_t_index[p]];
      const int zi = b.entry_local_z[p];
      for (int zl = 0; zl < nz; ++zl) R[zl * nz + zi] += t * W[zl * n + i];
    }
  const int* pos = b.pos.data();
  for (int k = 0; k < nz * nz; ++k) values[pos[k]] += R[k];
}

// ---- element matrices ----------------------------------------------------------------------

/// Joint coordinate stiffness (m x m, column-major) including elastic actuation.
void joint_stiffness(const Joint& j, int m, double* out) {
  for (int i = 0; i < m * m; ++i) out[i] = 0.0;
  if (j.stiffness.size() != 0)
    for (int c = 0; c < m; ++c)
      for (int r = 0; r < m; ++r) out[r + m * c] = j.stiffness(r, c);
  for (int k = 0; k < static_cast<int>(j.actuation.size()); ++k)
    if (j.actuation[k] == Actuation::elastic && k < static_cast<int>(j.actuator_stiffness.size()))
      out[k + m * k] += j.actuator_stiffness[k];
}

/// Beam stiffness and mass in the global frame (12 x 12).
void beam_matrices(const Model& m, const SystemOptions& o, const BeamElement& e, Mat12& Ke,
                   Mat12& Me) {
  const Vec3& xa = m.nodes()[e.node_a].x;
  const Vec3& xb = m.nodes()[e.node_b].x;
  const Mat3 R = beam_frame(xa, xb, e.orientation);
  const double L = (xb - xa).norm();
  Ke = beam_to_global(R, beam_stiffness_local(L, e.section, e.material, o.beam));
  Me = beam_to_global(R, beam_mass_local(L, e.section, e.material, o.mass, o.beam));
}

/// Mass dyad (6 x 6) of a body, point mass or joint side mass block.
Mat6 block_mass(const Model& m, const Block& b) {
  switch (b.kind) {
    case Block::Kind::body_mass: {
      const RigidBody& body = m.bodies()[b.item];
      return mass_dyad(body.mass, body.inertia);
    }
    case Block::Kind::point_mass: {
      const PointMass& pm = m.point_masses()[b.item];
      return mass_dyad(pm.m, pm.J);
    }
    case Block::Kind::joint_mass_a: {
      const JointMass& jm = m.joints()[b.item].mass_a;
      return mass_dyad(jm.m, jm.J);
    }
    default: {
      const JointMass& jm = m.joints()[b.item].mass_b;
      return mass_dyad(jm.m, jm.J);
    }
  }
}

/// Spring stiffness over one node (6 x 6) or between two (12 x 12).
void spring_stiffness(const Spring& s, Mat12& Ke) {
  Ke.topLeftCorner<6, 6>() = s.k;
  if (s.node_b >= 0) {
    Ke.block<6, 6>(0, 6) = -s.k;
    Ke.block<6, 6>(6, 0) = -s.k;
    Ke.block<6, 6>(6, 6) = s.k;
  }
}

/// Unit-stiffness matrix with the element stiffness's null space (for mobility analysis).
/// member_length: length of the beam's whole member (0 for other blocks).
void deformation_gram(const Model& m, const SystemOptions& o, const Block& b, double member_length,
                      Mat12& Ge) {
  // Unit-stiffness Gram matrix B'B with the same null space as the element stiffness:
  // for a beam, B u = [(u_b - u_a - r_a x (x_b - x_a)) / Lm ; r_b - r_a] (relative
  // deformation). Lm is the length of the whole member, not of the element: then a smooth
  // bending of a member cut into n elements has a Gram eigenvalue ~ 1/(4 n^2) (with the element
  // length it would be ~ 1/n^3), far from the round-off of a true zero mode.
  Ge.setZero();
  switch (b.kind) {
    case Block::Kind::beam: {
      const BeamElement& e = m.beams()[b.item];
      const Vec3 d = m.nodes()[e.node_b].x - m.nodes()[e.node_a].x;
      const double L = member_length > 0.0 ? member_length : d.norm();
      Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
      B.block<3, 3>(0, 0) = -Mat3::Identity() / L;
      B.block<3, 3>(0, 3) = skew(d) / L;  // -(r_a x d) = d x r_a = [d]x r_a
      B.block<3, 3>(0, 6) = Mat3::Identity() / L;
      B.block<3, 3>(3, 3) = -Mat3::Identity();
      B.block<3, 3>(3, 9) = Mat3::Identity();
      Ge.noalias() = B.transpose() * B;
      break;
    }
    case Block::Kind::spring:
    case Block::Kind::joint_stiffness: {
      Mat12 Me;
      int n = 0;
      element_matrices(m, o, b, Ge, Me, n);
      // |K| = V |L| V' (positive semi-definite, the same null space): a negative stiffness
      // (possible from code) must not cancel the other blocks' Gram and fake a free motion.
      Eigen::SelfAdjointEigenSolver<Mat12> es(Ge);
      Ge = es.eigenvectors() * es.eigenvalues().cwiseAbs().asDiagonal() *
           es.eigenvectors().transpose();
      const double s = Ge.cwiseAbs().maxCoeff();
      if (s > 0.0) Ge /= s;
      break;
    }
    default:
      break;
  }
}

}  // namespace

void element_matrices(const Model& m, const SystemOptions& o, const Block& b, Mat12& Ke, Mat12& Me,
                      int& n) {
  Ke.setZero();
  Me.setZero();
  n = static_cast<int>(b.dofs.size());
  switch (b.kind) {
    case Block::Kind::beam:
      beam_matrices(m, o, m.beams()[b.item], Ke, Me);
      break;
    case Block::Kind::body_mass:
    case Block::Kind::point_mass:
    case Block::Kind::joint_mass_a:
    case Block::Kind::joint_mass_b:
      Me.topLeftCorner<6, 6>() = block_mass(m, b);
      break;
    case Block::Kind::joint_stiffness: {
      double buf[36];
      joint_stiffness(m.joints()[b.item], n, buf);
      for (int c = 0; c < n; ++c)
        for (int r = 0; r < n; ++r) Ke(r, c) = buf[r + n * c];
      break;
    }
    case Block::Kind::spring:
      spring_stiffness(m.springs()[b.item], Ke);
      break;
  }
}

void Assembly::build_blocks(const Model& m, const DofMap& dofs) {
  blocks.clear();
  add_beam_blocks(m, blocks);
  add_body_blocks(dofs, blocks);
  add_point_mass_blocks(m, blocks);
  add_joint_blocks(m, dofs, blocks);
  add_spring_blocks(m, blocks);
  max_block_dofs = 0;
  for (const auto& b : blocks)
    max_block_dofs = std::max(max_block_dofs, static_cast<int>(b.dofs.size()));
}

void Assembly::build_reduced_pattern(const EliminationTape& elim) {
  const int n = elim.n_reduced;
  for (auto& b : blocks) reach_through_T(b, elim);
  // The union of every block's z x z and the diagonal (a dof with no stiffness still gets a
  // stored zero), column by column: the rows each column receives are gathered (in a list of
  // sum |z|^2 entries), then sorted and made unique. One pattern for K and M keeps K - sigma
  // M's pattern equal to both (one symbolic analysis serves statics and the shifted
  // eigenproblem).
  std::vector<long long> start(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) start[static_cast<std::size_t>(j) + 1] = 1;  // the diagonal
  for (const auto& b : blocks)
    for (int zj : b.z)
      start[static_cast<std::size_t>(zj) + 1] += static_cast<long long>(b.z.size());
  for (int j = 0; j < n; ++j)
    start[static_cast<std::size_t>(j) + 1] += start[static_cast<std::size_t>(j)];
  std::vector<int> rows(static_cast<std::size_t>(start[static_cast<std::size_t>(n)]));
  std::vector<long long> next(start.begin(), start.end() - 1);
  for (int j = 0; j < n; ++j)
    rows[static_cast<std::size_t>(next[static_cast<std::size_t>(j)]++)] = j;
  for (const auto& b : blocks)
    for (int zj : b.z) {
      long long& q = next[static_cast<std::size_t>(zj)];
      std::copy(b.z.begin(), b.z.end(), rows.begin() + q);
      q += static_cast<long long>(b.z.size());
    }
  // Sorted, unique rows of each column, compacted in place to the front of `rows`.
  long long nnz = 0;
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    const auto first = rows.begin() + start[static_cast<std::size_t>(j)];
    const auto last = rows.begin() + start[static_cast<std::size_t>(j) + 1];
    std::sort(first, last);
    const auto unique_end = std::unique(first, last);
    nnz = std::copy(first, unique_end, rows.begin() + nnz) - rows.begin();
    if (nnz > std::numeric_limits<int>::max())
      throw NumericalError("the stiffness matrix has more than 2^31 stored entries");
    outer[static_cast<std::size_t>(j) + 1] = static_cast<int>(nnz);
  }
  K = SparseMat(n, n);
  K.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  advise_huge_pages(K.valuePtr(), sizeof(double) * static_cast<std::size_t>(nnz));
  advise_huge_pages(K.innerIndexPtr(), sizeof(int) * static_cast<std::size_t>(nnz));
  std::copy(outer.begin(), outer.end(), K.outerIndexPtr());
  std::copy(rows.begin(), rows.begin() + nnz, K.innerIndexPtr());
  std::fill(K.valuePtr(), K.valuePtr() + nnz, 0.0);
  rows = {};
  M.resize(n, n);
  M.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  advise_huge_pages(M.valuePtr(), sizeof(double) * static_cast<std::size_t>(nnz));
  advise_huge_pages(M.innerIndexPtr(), sizeof(int) * static_cast<std::size_t>(nnz));
  std::copy(K.outerIndexPtr(), K.outerIndexPtr() + n + 1, M.outerIndexPtr());
  std::copy(K.innerIndexPtr(), K.innerIndexPtr() + nnz, M.innerIndexPtr());
  std::fill(M.valuePtr(), M.valuePtr() + nnz, 0.0);
  for (auto& b : blocks) locate_in_pattern(b, K);
  max_block_z = 0;
  for (const auto& b : blocks) max_block_z = std::max(max_block_z, static_cast<int>(b.z.size()));
  scatter_work.assign(static_cast<std::size_t>(max_block_z) * (max_block_dofs + max_block_z), 0.0);
}

void Assembly::fill_numeric(const Model& m, const SystemOptions& o, const EliminationTape& elim) {
  double* kv = K.valuePtr();
  double* mv = M.valuePtr();
  std::fill(kv, kv + K.nonZeros(), 0.0);
  std::fill(mv, mv + M.nonZeros(), 0.0);
  Mat12 Ke, Me;
  double* work = scatter_work.data();
  for (const auto& b : blocks) {
    int n = 0;
    element_matrices(m, o, b, Ke, Me, n);
    if (b.has_stiffness()) scatter(b, Ke, elim.t_val, kv, work);
    if (b.has_mass()) scatter(b, Me, elim.t_val, mv, work);
  }
}

SparseMat Assembly::assemble_full(const Model& m, const SystemOptions& o, int n_full,
                                  int which) const {
  std::vector<Eigen::Triplet<double>> trip;
  Mat12 Ke, Me;
  for (const auto& b : blocks) {
    int n = 0;
    element_matrices(m, o, b, Ke, Me, n);
    const Mat12& A = which == 0 ? Ke : Me;
    for (int i = 0; i < n; ++i)
      for (int l = 0; l < n; ++l)
        if (A(i, l) != 0.0) trip.emplace_back(b.dofs[i], b.dofs[l], A(i, l));
  }
  SparseMat S(n_full, n_full);
  S.setFromTriplets(trip.begin(), trip.end());
  return S;
}

SparseMat Assembly::assemble_gram(const Model& m, const SystemOptions& o,
                                  const EliminationTape& elim) const {
  SparseMat G = K;
  double* gv = G.valuePtr();
  std::fill(gv, gv + G.nonZeros(), 0.0);
  std::map<std::string, double> member_length;
  for (const auto& e : m.beams())
    member_length[e.member] += (m.nodes()[e.node_b].x - m.nodes()[e.node_a].x).norm();
  Mat12 Ge;
  std::vector<double> work(static_cast<std::size_t>(max_block_z) * (max_block_dofs + max_block_z));
  for (const auto& b : blocks) {
    if (!b.has_stiffness()) continue;
    const double lm = b.kind == Block::Kind::beam ? member_length[m.beams()[b.item].member] : 0.0;
    deformation_gram(m, o, b, lm, Ge);
    scatter(b, Ge, elim.t_val, gv, work.data());
  }
  return G;
}

}  // namespace pkmfe::detail
