#pragma once
/// \file free_motion.hpp
/// A free direction of a mechanism (a zero-stiffness mode over the full unknowns) in the terms
/// of the model: the groups of nodes and bodies that move rigidly (a translation along an axis,
/// a rotation about an axis through a point, or a screw), and the joint coordinates that move.
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe {

/// The rigid motion of one group of nodes and rigid bodies that move together: the small
/// displacement of a point p of the group is u(p) = v + w x (p - c), its rotation w, with c the
/// group's centroid. All in global axes, per unit of the mode.
struct RigidGroupMotion {
  std::vector<int> nodes;        ///< node indices (every node of the group)
  std::vector<int> bodies;       ///< rigid-body indices
  Vec3 centroid = Vec3::Zero();  ///< c: mean position of the nodes and body centres, m
  Vec3 v = Vec3::Zero();         ///< displacement of the centroid, m
  Vec3 w = Vec3::Zero();         ///< rotation, rad
  bool rotation = false;         ///< false: a translation (w = 0 to 1e-6 of the motion)
  Vec3 axis = Vec3::Zero();      ///< unit: along w for a rotation, along v for a translation
  Vec3 point = Vec3::Zero();     ///< the point of the rotation axis closest to c (c if none), m
  double pitch = 0.0;  ///< translation along the axis per radian, m/rad (0: a pure rotation)
  /// Root-mean-square residual of the least-squares rigid fit over the group's translations
  /// (divided by the model's size) and rotations, relative to their root-mean-square value.
  double fit_residual = 0.0;
};

/// A free direction in model terms.
struct FreeMotion {
  std::vector<RigidGroupMotion> groups;  ///< the moving groups, the largest first
  std::vector<int> joint_coordinates;    ///< full indices of the joint coordinates that move
  /// false: the moving nodes and bodies have more than 64 different twists (groups is empty).
  bool piecewise_rigid = true;
};

/// Splits the mode x (over the full unknowns, System::full_dofs()) into rigid groups: every
/// node and free body whose motion (translations divided by the model's size, rotations) is at
/// least 1e-6 of the largest is assigned to the group whose rigid twist it shares to 1e-7 of
/// that largest motion; each group's twist is then fitted by least squares. The joint
/// coordinates above 1e-6 of the largest motion are listed.
/// `noise`: the estimated relative error of x (FreeDirection::accuracy); the thresholds 1e-6
/// and 1e-7 above, and the 1e-6 of a rigid fit, are raised to 10 noise when that is larger.
FreeMotion analyse_free_motion(const System& system, const VecX& x, double noise = 0.0);

/// One sentence for the mode x, e.g. "joint hinge turns freely; beam arm rotates rigidly about
/// axis (0, 0, 1) through (0, 0, 0)". Members are named by beam (when every node of a beam is in
/// the group), body and node; a beam spinning about its own line is called an idle spin.
/// With a noise above 1e-3 the sentence ends with a warning that the direction is only known to
/// about that accuracy (a nearly singular model).
std::string describe_free_motion(const System& system, const VecX& x, double noise = 0.0);

}  // namespace pkmfe
