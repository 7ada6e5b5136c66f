#pragma once
/// \file loop_equations.hpp
/// The position equations of a mechanism (private to kinematics/): one scalar row per
/// restricted freedom of each joint, written between the finite poses of the two links the
/// joint connects, plus the task rows (the pose's point and the platform's rotation) and the
/// coordinate rows (a joint's finite coordinate). Each row gives its residual and its exact
/// gradient with respect to the twists (dp, dtheta) of its links (global axes; the link moves
/// by p += dp, R = exp([dtheta]x) R).
#include <pkmfe/kinematics/detail/link_graph.hpp>
#include <pkmfe/kinematics/link_poses.hpp>
#include <pkmfe/models/model.hpp>
#include <vector>

namespace pkmfe::detail {

/// Finite pose of every link (c_k = LinkGraph::centre).
using LinkState = LinkPoses;

/// The written configuration (every link at rest).
LinkState written_state(const LinkGraph& graph);
/// Position now of a point written at X on link k.
Vec3 point_at(const LinkGraph& graph, const LinkState& s, int link, const Vec3& X);

enum class RowKind {
  coincide,       ///< u . (x_a - x_b) - c, u fixed in global axes (m)
  carried,        ///< (R_b u) . (x_a - x_b) - c, u carried by link b (m)
  pair,           ///< (R_a u) . (R_b v) - c (dimensionless)
  angle,          ///< atan2((R_a u).(R_b v), (R_a u).(R_b u)) - c (rad), u = t1, v = t2
  task_position,  ///< u . x(point on link a) - c (m)
  task_rotation   ///< component `axis` of log(R_target R_a^T) (rad)
};

struct LoopRow {
  RowKind kind = RowKind::coincide;
  int joint = -1;  ///< model joint, -1 for a task row
  int link_a = -1, link_b = -1;
  Vec3 xa = Vec3::Zero(), xb = Vec3::Zero();  ///< written points on links a and b (m)
  Vec3 u = Vec3::Zero(), v = Vec3::Zero();    ///< written directions
  double c = 0.0;                             ///< constant or target subtracted from the value
  int axis = 0;                               ///< task_rotation component 0..2
  bool positional() const {
    return kind == RowKind::coincide || kind == RowKind::carried || kind == RowKind::task_position;
  }
};

/// A row's value: residual r, gradient w.r.t. the twist [dp; dtheta] of link a and of link b.
struct RowValue {
  double r = 0.0;
  Vec6 ga = Vec6::Zero(), gb = Vec6::Zero();
};

/// Evaluates a row. `target` is the platform's target rotation (task_rotation rows). With
/// `rates`, a task_rotation row gives the platform's angular velocity component instead of the
/// gradient of the logarithm (the rows of the inverse Jacobian).
RowValue evaluate(const LoopRow& row, const LinkGraph& graph, const LinkState& s,
                  const Mat3& target, bool rates = false);

/// The rows of joint j (none when both nodes are on the same link or both on ground).
/// Flexures count as their rigid counterpart: an ideal flexure as a revolute, a real (6-dof)
/// flexure as fixed.
std::vector<LoopRow> joint_rows(const Model& model, const LinkGraph& graph, int j);
/// The row of joint j's single finite coordinate (prismatic: translation along its axis, m;
/// revolute and ideal flexure: angle about its axis, rad). Throws InputError for other types.
LoopRow coordinate_row(const Model& model, const LinkGraph& graph, int j);

/// Residuals (position rows / L) and the Jacobian w.r.t. the scaled unknowns (dp / L, dtheta)
/// of the moving links (6 per link, LinkGraph::column), L = LinkGraph::length.
void assemble(const std::vector<LoopRow>& rows, const LinkGraph& graph, const LinkState& s,
              const Mat3& target, bool rates, VecX& r, MatX& J);

/// Moves the links by the scaled increments dz (dp = L dz_p, R = exp([dz_theta]x) R).
void apply_increment(const LinkGraph& graph, const VecX& dz, LinkState& s);

/// Rotation vector of R (angle times axis, |angle| <= pi).
Vec3 rotation_log(const Mat3& R);
/// exp([w]x).
Mat3 rotation_exp(const Vec3& w);

}  // namespace pkmfe::detail
