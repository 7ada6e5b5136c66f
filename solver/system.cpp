#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/solver/detail/solve_accuracy.hpp>
#include <pkmfe/solver/detail/system_impl.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {

namespace detail {

namespace {

/// Throws InputError unless `model` has the structure of `old` (same counts of every kind of
/// item, same joint types, ends and actuation).
void require_same_structure(const Model& model, const Model& old) {
  if (model.nodes().size() != old.nodes().size() || model.beams().size() != old.beams().size() ||
      model.bodies().size() != old.bodies().size() ||
      model.joints().size() != old.joints().size() ||
      model.supports().size() != old.supports().size() ||
      model.springs().size() != old.springs().size() ||
      model.point_masses().size() != old.point_masses().size())
    throw InputError("System::refill: the model's structure differs from the one analysed");
  for (std::size_t j = 0; j < model.joints().size(); ++j)
    if (model.joints()[j].type != old.joints()[j].type ||
        model.joints()[j].node_a != old.joints()[j].node_a ||
        model.joints()[j].node_b != old.joints()[j].node_b ||
        model.joints()[j].actuation != old.joints()[j].actuation)
      throw InputError("System::refill: joint " + model.joints()[j].name + " differs");
}

}  // namespace

namespace {

/// Elements, length and shortest element of one user beam (member).
struct MemberStats {
  int elements = 0;
  double length = 0.0;     ///< m, sum of its element lengths
  double shortest = 0.0;   ///< m
  int shortest_index = 0;  ///< index_in_member of the shortest element
};

/// The diagonal of the nodes' bounding box (m): the model's characteristic length.
double characteristic_length(const Model& model) {
  if (model.nodes().empty()) return 0.0;
  Vec3 lo = model.nodes()[0].x, hi = lo;
  for (const auto& n : model.nodes()) {
    lo = lo.cwiseMin(n.x);
    hi = hi.cwiseMax(n.x);
  }
  return (hi - lo).norm();
}

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

using MemberMap = std::map<std::string, MemberStats>;

/// Per user beam: its element count, length and shortest element.
MemberMap member_stats(const Model& model) {
  MemberMap per_member;
  for (const auto& e : model.beams()) {
    const double len = (model.nodes()[e.node_b].x - model.nodes()[e.node_a].x).norm();
    MemberStats& m = per_member[e.member];
    if (m.elements == 0 || len < m.shortest) {
      m.shortest = len;
      m.shortest_index = e.index_in_member;
    }
    ++m.elements;
    m.length += len;
  }
  return per_member;
}

/// Throws InputError for an element far shorter than the model: its stiffness (~ 1/l^3) is
/// beyond what double precision resolves next to the rest, and it would show as a spurious
/// mechanism.
void check_element_lengths(const Model& model, const MemberMap& per_member) {
  const double lc = characteristic_length(model);
  for (const auto& [name, m] : per_member)
    if (m.shortest < kMinElementLengthRatio * lc)
      throw InputError("beam '" + name + "': element " + std::to_string(m.shortest_index) + " is " +
                       fmt_g(m.shortest) + " m long, shorter than " +
                       fmt_g(kMinElementLengthRatio) + " of the model's size (" + fmt_g(lc) +
                       " m): its stiffness cannot be resolved in double precision next to "
                       "the others (merge its nodes or join it rigidly)");
}

/// The likely cause of an ill-conditioned K: the beam with the largest member length /
/// shortest element length ("" without beams).
std::string worst_member_hint(const MemberMap& per_member) {
  std::string worst;
  double worst_ratio = 0.0;
  for (const auto& [name, m] : per_member) {
    const double ratio = m.shortest > 0.0 ? m.length / m.shortest : 0.0;
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = name;
    }
  }
  if (worst.empty()) return "";
  return "beam '" + worst + "' (member length / shortest element length " + fmt_g(worst_ratio) +
         ", K's condition number grows like its 4th power)";
}

/// The n^4 rule's forecast of the relative loss on the lowest frequencies of a beam in n
/// elements (measured: 2,000 elements on a 1 m cantilever lose 2e-4 on f1).
double forecast_loss(int elements) { return std::pow(static_cast<double>(elements), 4) * 1.4e-17; }

/// The warnings for beams cut into more elements than advised (forecast loss above 1e-5): one
/// sentence for one beam, one summary line for several.
std::vector<std::string> over_refinement_warnings(const MemberMap& per_member) {
  std::string most;  // the member with the most elements
  int over = 0;
  for (const auto& [name, m] : per_member) {
    if (most.empty() || m.elements > per_member.at(most).elements) most = name;
    if (forecast_loss(m.elements) > 1e-5) ++over;
  }
  if (over == 0) return {};
  const MemberStats& w = per_member.at(most);
  if (over == 1)
    for (const auto& [name, m] : per_member)
      if (forecast_loss(m.elements) > 1e-5)
        return {"beam '" + name + "' is cut into " + std::to_string(m.elements) +
                " elements: K's conditioning grows like n^4, expect a relative error of about " +
                std::to_string(forecast_loss(m.elements)) + " on the lowest frequencies"};
  return {std::to_string(over) + " beams are cut into more elements than advised (worst: beam '" +
          most + "', " + std::to_string(w.elements) +
          " elements): K's conditioning grows like n^4, expect a relative error of about " +
          std::to_string(forecast_loss(w.elements)) +
          " on the lowest frequencies (use fewer elements per beam)"};
}

}  // namespace

void SystemImpl::check_conditioning() {
  const MemberMap per_member = member_stats(*model);
  check_element_lengths(*model, per_member);
  conditioning_hint = worst_member_hint(per_member);
  warnings = over_refinement_warnings(per_member);
}

void SystemImpl::fill_numeric() {
  assembly.fill_numeric(*model, options, elim);
  factor_current = false;
  factor_error = -1.0;
}

void SystemImpl::build_all() {
  options.validate();
  model->validate();
  check_conditioning();
  dofs.build(*model);
  rows = build_constraint_rows(*model, dofs);
  elim.record(rows, dofs, options);
  elim.build_T_matrix(dofs.n_full);
  assembly.build_blocks(*model, dofs);
  assembly.build_reduced_pattern(elim);
  fill_numeric();
  if (seed()) condensation.build(*model, dofs, elim, assembly);
  factor = CholmodFactor(CholmodFactor::Kind::llt);
  shifted = CholmodFactor(CholmodFactor::Kind::llt);
}

bool SystemImpl::refill_numbers() {
  // Constraint coefficients depend on positions and axes: recompute T with the recorded pivots.
  refresh_row_values(*model, rows);
  if (!elim.replay(rows, options.rank_tolerance)) return false;
  elim.refresh_T_values();
  fill_numeric();
  if (seed()) condensation.build(*model, dofs, elim, assembly);  // recomputed (and allocates)
  return true;
}

}  // namespace detail

// ---- System --------------------------------------------------------------------------------

System::System(const Model& model, const SystemOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->model = &model;
  impl_->options = options;
  impl_->build_all();
}

System::~System() = default;
System::System(System&&) noexcept = default;
System& System::operator=(System&&) noexcept = default;

void System::refill(const Model& model) {
  Impl& s = *impl_;
  detail::require_same_structure(model, *s.model);
  s.model = &model;
  model.validate();
  if (!s.refill_numbers()) {
    // Pivots or pattern changed (e.g. near a singular pose): full symbolic rebuild.
    ++s.rebuilds;
    s.build_all();
  }
}

const SystemOptions& System::options() const { return impl_->options; }
int System::full_dofs() const { return impl_->dofs.n_full; }
int System::reduced_dofs() const {
  return impl_->seed() ? static_cast<int>(impl_->condensation.retained.size())
                       : impl_->elim.n_reduced;
}
const ConstraintSummary& System::constraints() const { return impl_->elim.summary; }
const SparseMat& System::K() const { return impl_->active_K(); }
const SparseMat& System::M() const { return impl_->active_M(); }
const SparseMat& System::T() const { return impl_->active_T(); }
SparseMat System::K_full() const {
  return impl_->assembly.assemble_full(*impl_->model, impl_->options, impl_->dofs.n_full, 0);
}
SparseMat System::M_full() const {
  return impl_->assembly.assemble_full(*impl_->model, impl_->options, impl_->dofs.n_full, 1);
}
int System::dof(const DofOwner& owner, int d) const { return impl_->dofs.dof(owner, d); }
int System::joint_dof(int joint, int k) const { return impl_->dofs.joint_offset.at(joint) + k; }
int System::joint_dof_count(int joint) const { return impl_->dofs.joint_count.at(joint); }
const DofInfo& System::dof_info(int i) const { return impl_->dofs.info.at(i); }
std::string System::describe(int i) const { return impl_->dofs.describe(*impl_->model, i); }
std::string System::describe_reduced(int j) const {
  const Impl& s = *impl_;
  if (j < 0 || j >= reduced_dofs()) return "";
  const int exact = s.seed() ? s.condensation.retained.at(j) : j;
  return describe(s.elim.x_of_z(exact));
}
const Model& System::model() const { return *impl_->model; }

VecX System::load_vector(const LoadCase& lc) const {
  const detail::DofMap& dofs = impl_->dofs;
  VecX f = VecX::Zero(dofs.n_full);
  for (const auto& l : lc.loads) {
    const int base = dofs.dof(l.target, 0);
    f.segment<3>(base) += l.F;
    f.segment<3>(base + 3) += l.M;
  }
  if (lc.gravity.squaredNorm() > 0.0) {
    VecX g = VecX::Zero(dofs.n_full);
    for (int i = 0; i < dofs.n_nodes + dofs.n_bodies; ++i) g.segment<3>(6 * i) = lc.gravity;
    f += M_full() * g;
  }
  return f;
}

VecX System::reduce(const VecX& f) const { return impl_->active_T().transpose() * f; }
VecX System::expand(const VecX& z) const { return impl_->active_T() * z; }

MatX System::static_response(const MatX& F) {
  const Impl& s = *impl_;
  CholmodFactor& fac = stiffness_factor();
  const SparseMat& T = s.elim.T;
  const MatX Fz = T.transpose() * F;  // exact reduced loads
  if (!s.seed()) return T * fac.solve(Fz);
  const SparseMat& Psi = s.condensation.Psi;
  const MatX zr = fac.solve(MatX(Psi.transpose() * Fz));
  MatX z = Psi * zr;
  for (int c = 0; c < F.cols(); ++c) z.col(c) += s.condensation.correction(Fz.col(c));
  return T * z;
}

CholmodFactor& System::stiffness_factor() {
  Impl& s = *impl_;
  if (!s.factor_current) {
    const SparseMat& K = s.active_K();
    if (!s.factor.analyzed() || s.factor.rows() != K.rows()) s.factor.analyze(K);
    s.factor.factorize(K);
    s.factor_current = true;
    s.factor_error = -1.0;
  }
  return s.factor;
}

double System::stiffness_solve_error() {
  Impl& s = *impl_;
  CholmodFactor& fac = stiffness_factor();
  if (!fac.ok()) return std::numeric_limits<double>::infinity();
  if (s.factor_error < 0.0) s.factor_error = detail::probe_solve_error(fac, s.active_K(), false);
  return s.factor_error;
}

const std::string& System::conditioning_hint() const { return impl_->conditioning_hint; }

int System::exact_dofs() const { return impl_->elim.n_reduced; }
const SparseMat& System::exact_T() const { return impl_->elim.T; }
int System::full_index_of_exact(int j) const { return impl_->elim.x_of_z(j); }
SparseMat System::gram_matrix() const {
  return impl_->assembly.assemble_gram(*impl_->model, impl_->options, impl_->elim);
}
const std::vector<ConstraintRow>& System::constraint_rows() const { return impl_->rows; }

int System::rebuilds() const { return impl_->rebuilds; }
const std::vector<std::string>& System::warnings() const { return impl_->warnings; }
CholmodFactor& System::shifted_factor() { return impl_->shifted; }

}  // namespace pkmfe
