#include <pkmfe/solver/detail/dof_map.hpp>

namespace pkmfe::detail {

namespace {
const char* const kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
}  // namespace

const char* dof_name(int d) { return kDofNames[d]; }

void DofMap::build(const Model& m) {
  n_nodes = static_cast<int>(m.nodes().size());
  n_bodies = static_cast<int>(m.bodies().size());
  joint_offset.assign(m.joints().size() + 1, 0);
  joint_count.assign(m.joints().size(), 0);
  int off = 6 * (n_nodes + n_bodies);
  for (std::size_t j = 0; j < m.joints().size(); ++j) {
    joint_offset[j] = off;
    joint_count[j] = static_cast<int>(m.joint_matrix(static_cast<int>(j)).cols());
    off += joint_count[j];
  }
  joint_offset[m.joints().size()] = off;
  n_full = off;
  info.resize(n_full);
  for (int i = 0; i < n_nodes; ++i)
    for (int d = 0; d < 6; ++d) info[6 * i + d] = {DofInfo::Kind::node, i, d};
  for (int b = 0; b < n_bodies; ++b)
    for (int d = 0; d < 6; ++d) info[6 * (n_nodes + b) + d] = {DofInfo::Kind::body, b, d};
  for (std::size_t j = 0; j < m.joints().size(); ++j)
    for (int k = 0; k < joint_count[j]; ++k)
      info[joint_offset[j] + k] = {DofInfo::Kind::joint, static_cast<int>(j), k};
}

std::string DofMap::describe(const Model& m, int i) const {
  const DofInfo& f = info.at(i);
  switch (f.kind) {
    case DofInfo::Kind::node:
      return "node " + m.nodes()[f.index].name + " " + kDofNames[f.local];
    case DofInfo::Kind::body:
      return "body " + m.bodies()[f.index].name + " " + kDofNames[f.local];
    case DofInfo::Kind::joint: {
      const auto names = joint_coordinate_names(m.joint_matrix(f.index));
      return "joint " + m.joints()[f.index].name + " " + names.at(f.local);
    }
  }
  return "?";
}

}  // namespace pkmfe::detail
