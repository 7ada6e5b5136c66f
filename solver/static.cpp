#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <pkmfe/solver/detail/constraint_rows.hpp>
#include <pkmfe/solver/detail/solve_accuracy.hpp>
#include <pkmfe/solver/detail/stiffness_check.hpp>
#include <pkmfe/solver/static.hpp>

namespace pkmfe {

namespace {

/// The independent constraint rows and their multipliers lambda, from the residual
/// r = K x - f = C' lambda (least squares over the independent rows C). False if C C' cannot
/// be factorised.
bool constraint_multipliers(const System& system, const std::vector<ConstraintRow>& constraint_rows,
                            const VecX& r, std::vector<int>& rows, VecX& lambda) {
  rows.clear();
  for (std::size_t i = 0; i < constraint_rows.size(); ++i)
    if (constraint_rows[i].independent) rows.push_back(static_cast<int>(i));
  std::vector<Eigen::Triplet<double>> trip;
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (const auto& t : constraint_rows[rows[k]].terms)
      trip.emplace_back(static_cast<int>(k), t.first, t.second);
  SparseMat C(static_cast<int>(rows.size()), system.full_dofs());
  C.setFromTriplets(trip.begin(), trip.end());
  lambda = VecX::Zero(static_cast<int>(rows.size()));
  if (rows.empty()) return true;
  const SparseMat A = C * SparseMat(C.transpose());
  Eigen::SimplicialLDLT<SparseMat> ldlt(A);
  if (ldlt.info() != Eigen::Success) return false;
  lambda = ldlt.solve(C * r);
  return true;
}

/// Support and fixed-body reactions and joint wrenches (global axes) from the multipliers.
void scatter_reactions(const Model& model, const std::vector<ConstraintRow>& constraint_rows,
                       const std::vector<int>& rows, const VecX& lambda, StaticResult& res) {
  res.support_reactions.assign(model.supports().size(), Vec6::Zero());
  res.body_reactions.assign(model.bodies().size(), Vec6::Zero());
  res.joint_wrenches.assign(model.joints().size(), Vec6::Zero());
  std::vector<Vec6> joint_local(model.joints().size(), Vec6::Zero());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ConstraintRow& row = constraint_rows[rows[k]];
    switch (row.kind) {
      case ConstraintRow::Kind::support:
        res.support_reactions[row.owner](row.local) = lambda(k);
        break;
      case ConstraintRow::Kind::fixed_body:
        res.body_reactions[row.owner](row.local) = lambda(k);
        break;
      case ConstraintRow::Kind::joint:
        joint_local[row.owner](row.local) = lambda(k);
        break;
      default:
        break;
    }
  }
  // Joint rows are written in the joint frame Q: back to global axes.
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    const Mat3 Q = detail::joint_frame(model, static_cast<int>(j));
    res.joint_wrenches[j].head<3>() = Q.transpose() * joint_local[j].head<3>();
    res.joint_wrenches[j].tail<3>() = Q.transpose() * joint_local[j].tail<3>();
  }
}

/// Local end forces of every beam element for the full unknowns x.
std::vector<Vec12> beam_end_forces(const System& system, const VecX& x) {
  const Model& model = system.model();
  std::vector<Vec12> forces(model.beams().size());
  for (std::size_t e = 0; e < model.beams().size(); ++e) {
    const BeamElement& be = model.beams()[e];
    const Vec3& xa = model.nodes()[be.node_a].x;
    const Vec3& xb = model.nodes()[be.node_b].x;
    const Mat3 R = beam_frame(xa, xb, be.orientation);
    Vec12 u;
    u.head<6>() = x.segment<6>(6 * be.node_a);
    u.tail<6>() = x.segment<6>(6 * be.node_b);
    const Mat12 Kl =
        beam_stiffness_local((xb - xa).norm(), be.section, be.material, system.options().beam);
    forces[e] = beam_end_forces_local(Kl, R, u);
  }
  return forces;
}

/// The first non-finite part of a static result ("the strain energy is", ...),
/// or nullptr when all are finite.
const char* first_non_finite(const StaticResult& r) {
  const auto finite = [](const auto& v) {
    for (const auto& x : v)
      if (!x.allFinite()) return false;
    return true;
  };
  if (!std::isfinite(r.strain_energy)) return "the strain energy is";
  if (!finite(r.support_reactions) || !finite(r.body_reactions)) return "the support reactions are";
  if (!finite(r.joint_wrenches)) return "the joint wrenches are";
  if (!finite(r.beam_end_forces)) return "the beam end forces are";
  return nullptr;
}

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// res.x for the loads f (full unknowns). Exact formulation: z = K_z \ T' f refined once with
/// the same factor, the residuals and the estimated error recorded; the seed formulation solves
/// once. False (status and message set) when the displacements or their residual are not
/// finite, or the estimated error of the refined solve is above kSolveErrorLimit.
bool solve_displacements(System& system, const VecX& f, StaticResult& res) {
  detail::Refinement ref;
  if (system.options().formulation == Formulation::exact) {
    VecX z;
    ref = detail::refined_solve(system.stiffness_factor(), system.K(), system.reduce(f), z);
    res.x = system.expand(z);
    res.residual_before = ref.residual_before;
    res.residual_after = ref.residual_after;
    res.error_after = ref.error_after;
  } else {
    res.x = system.static_response(f);
  }
  if (!res.x.allFinite()) {
    res.status = Status::non_finite;
    res.message = "the displacements are not finite (a non-finite load or stiffness)";
    return false;
  }
  if (!std::isfinite(ref.error_after)) {
    res.status = Status::non_finite;
    res.message =
        "the residual of the displacements is not finite (the loads overflow double "
        "precision)";
    return false;
  }
  if (ref.error_after > detail::kSolveErrorLimit) {
    const std::string& hint = system.conditioning_hint();
    res.status = Status::ill_conditioned;
    res.message =
        "the static displacements are not reliable: their estimated relative error "
        "after one step of iterative refinement is " +
        fmt_g(ref.error_after) + " (limit " + fmt_g(detail::kSolveErrorLimit) +
        "; relative residual " + fmt_g(ref.residual_before) + " before the step, " +
        fmt_g(ref.residual_after) + " after)" + (hint.empty() ? "" : "; likely cause: " + hint);
    return false;
  }
  return true;
}

}  // namespace

Vec6 StaticResult::displacement(const System& s, const DofOwner& owner) const {
  require_ok(status, message, "StaticResult::displacement");
  return x.segment<6>(s.dof(owner, 0));
}

VecX StaticResult::joint_coordinates(const System& s, int joint) const {
  require_ok(status, message, "StaticResult::joint_coordinates");
  return x.segment(s.joint_dof(joint, 0), s.joint_dof_count(joint));
}

StaticResult solve_static(System& system, const LoadCase& load_case) {
  StaticResult res;
  const std::vector<ConstraintRow>& constraint_rows = system.constraint_rows();
  const detail::StiffnessCheck check = detail::check_stiffness(system);
  if (check.status != Status::ok) {
    res.status = check.status;
    res.message = check.status == Status::ill_conditioned
                      ? "the static displacements are not reliable: " + check.message
                      : check.message;
    return res;
  }
  const VecX f = system.load_vector(load_case);
  if (!solve_displacements(system, f, res)) return res;
  res.strain_energy = 0.5 * f.dot(res.x);

  // Constraint forces: K x - f = C' lambda over the independent rows.
  std::vector<int> rows;
  VecX lambda;
  if (!constraint_multipliers(system, constraint_rows, system.K_full() * res.x - f, rows, lambda)) {
    res.status = Status::failed;
    res.message = "constraint forces: the independent constraint rows are not independent";
    return res;
  }
  scatter_reactions(system.model(), constraint_rows, rows, lambda, res);
  res.beam_end_forces = beam_end_forces(system, res.x);
  if (const char* what = first_non_finite(res)) {
    res.status = Status::non_finite;
    res.message = std::string(what) + " not finite (the loads overflow double precision)";
    return res;
  }
  res.status = Status::ok;
  return res;
}

}  // namespace pkmfe
