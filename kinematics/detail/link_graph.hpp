#pragma once
/// \file link_graph.hpp
/// The rigid links of a Model for the position analysis (private to kinematics/): connected
/// components of nodes joined by beam elements and rigid bodies. Joints connect links; springs
/// do not (they are elastic, not kinematic).
#include <pkmfe/elements/types.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

struct LinkGraph {
  std::vector<int> link_of_node;  ///< per node
  std::vector<int> link_of_body;  ///< per rigid body
  std::vector<Vec3> centre;       ///< per link: its written reference point c_k (m)
  std::vector<bool> ground;       ///< per link: holds a fixed body or a fully fixed support
  std::vector<int> column;        ///< per link: first of its 6 unknowns, -1 for ground
  std::vector<std::string> name;  ///< per link: "body 'platform'", "beam 'crank'", "node 'n1'"
  int moving = 0;                 ///< links that are not ground
  double length = 1.0;            ///< characteristic length (bounding-box diagonal, m, >= 1e-3)
};

/// The links of `model`. Throws InputError for a support that restrains some but not all six
/// dofs of a node (a mechanism's ground is a fixed body or a fully fixed support).
LinkGraph build_link_graph(const Model& model);

}  // namespace pkmfe::detail
