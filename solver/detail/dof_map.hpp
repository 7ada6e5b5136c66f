#pragma once
/// \file dof_map.hpp
/// The full unknowns x of a System: 6 per node, 6 per rigid body (its reference at the centre
/// of mass), m per joint (its free coordinates theta), in that order; and their descriptions.
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// "ux", "uy", "uz", "rx", "ry", "rz" for d = 0..5.
const char* dof_name(int d);

/// Where each node, body and joint has its unknowns in x, and what each unknown is.
struct DofMap {
  int n_nodes = 0, n_bodies = 0;
  int n_full = 0;                 ///< size of x
  std::vector<int> joint_offset;  ///< first unknown of each joint (size joints + 1)
  std::vector<int> joint_count;   ///< coordinates of each joint
  std::vector<DofInfo> info;      ///< per unknown (size n_full)

  /// Numbers the unknowns of the model.
  void build(const Model& model);
  /// Index in x of dof d (0..5) of a node or body.
  int dof(const DofOwner& owner, int d) const {
    return owner.kind == DofOwner::Kind::node ? 6 * owner.index + d
                                              : 6 * (n_nodes + owner.index) + d;
  }
  /// "node p1 uz", "body platform rx", "joint hinge rot1".
  std::string describe(const Model& model, int full_index) const;
};

}  // namespace pkmfe::detail
