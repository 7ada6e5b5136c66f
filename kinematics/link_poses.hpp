#pragma once
/// \file link_poses.hpp
/// Finite poses of the rigid links of a mechanism (kinematics/mechanism.hpp).
#include <pkmfe/elements/types.hpp>
#include <vector>

namespace pkmfe {

/// Finite pose of every link relative to its written configuration: a point written at X on
/// link k is at origin[k] + rotation[k] (X - c_k) (m, global axes), c_k the link's written
/// reference point. Ground links stay at origin = c_k, rotation = I.
struct LinkPoses {
  std::vector<Vec3> origin;
  std::vector<Mat3> rotation;
};

}  // namespace pkmfe
