#pragma once
/// \file constraint_rows.hpp
/// The constraint equations C x = 0 of a System over its full unknowns x: supports, fixed
/// bodies, locked joint coordinates, rigid attachments u_P = G_P u_G (Ch.5 eq 7) and joints
/// u_a - u_b - H theta = 0 (eqs 1-3). Their terms are structural (fixed by the topology); their
/// coefficients depend on the pose and are refreshed in place.
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/detail/dof_map.hpp>
#include <pkmfe/solver/system.hpp>
#include <vector>

namespace pkmfe::detail {

using ConstraintRow = pkmfe::ConstraintRow;

/// Orthonormal frame of a joint (rows e1, e2, e3) in which its constraint rows are written.
Mat3 joint_frame(const Mat6X& H);

/// All constraint rows of the model, in the order supports, fixed bodies, locked coordinates,
/// attachments, joints, with their coefficients at the model's current pose.
std::vector<ConstraintRow> build_constraint_rows(const Model& model, const DofMap& dofs);

/// Coefficients of the rows at the model's current pose (same terms; allocates nothing beyond
/// what the joint matrices need).
void refresh_row_values(const Model& model, std::vector<ConstraintRow>& rows);

}  // namespace pkmfe::detail
