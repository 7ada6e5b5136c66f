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

/// Orthonormal frame (rows e1, e2, e3, global axes) in which joint `j`'s constraint rows are
/// written, at the model's pose. e1 is along the first column of H that has a direction (its
/// rotation or translation part); e2 along the second one's component normal to e1 if there is
/// one (universal, planar), else along the component normal to e1 of a direction fixed in one of
/// the joint's links (see below); e3 = e1 x e2; identity for joints without a direction (fixed,
/// spherical, real flexure).
///
/// The link-fixed reference of a one-direction joint (revolute, prismatic, cylindrical, axial
/// flexure) is the first of, at node_a then at node_b: the axis of each beam element at the node,
/// the direction to each other node and to the centre of mass of the node's rigid body, the `up`
/// vector of each beam element at the node; the first whose angle to e1 has a sine >= 0.25.
/// The joint's axis is fixed in both of its links, so when the links move rigidly between poses
/// (a family's or a mechanism's poses) that angle is constant: the same candidate is taken at
/// every pose, it never becomes parallel to e1 and the frame turns with the joint, so the rows
/// keep their meaning and the recorded elimination replays (System::refill). Without such a
/// direction (a joint between free nodes) the reference is the global x axis, or y when
/// |e1.x| >= 0.9.
Mat3 joint_frame(const Model& model, int j);

/// All constraint rows of the model, in the order supports, fixed bodies, locked coordinates,
/// attachments, joints, with their coefficients at the model's current pose.
std::vector<ConstraintRow> build_constraint_rows(const Model& model, const DofMap& dofs);

/// Coefficients of the rows at the model's current pose (same terms; allocates nothing beyond
/// what the joint matrices need).
void refresh_row_values(const Model& model, std::vector<ConstraintRow>& rows);

}  // namespace pkmfe::detail
