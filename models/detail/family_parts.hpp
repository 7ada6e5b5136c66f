#pragma once
/// \file family_parts.hpp
/// Small pieces the families' builds share: the actuator_mode parameter's meaning, the load
/// case "fx_1000N", the ground and platform bodies and the U / P / S joints.
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// The actuation of a family's actuated joints from its parameter actuator_mode: 0 passive
/// (mechanism), 1 locked, anything else elastic.
Actuation actuation_from_mode(int mode);

/// The families' load case "fx_1000N": 1000 N along global x on the body "platform".
void add_fx_1000N_load_case(Model& m);

/// The fixed body "ground" over ground_nodes and the body "platform" at the pose (mass kg,
/// principal inertia kg m^2 in platform axes) over platform_nodes, in that order.
void add_ground_and_platform(Model& m, const Pose& pose, double mass, const Vec3& inertia,
                             const std::vector<int>& ground_nodes,
                             const std::vector<int>& platform_nodes);

/// A universal joint `name` from node_b to node_a with axes a1 and along x a1 (normalised);
/// actuation / stiffness (N m/rad) per axis, or empty (passive).
void add_universal_joint(Model& m, const std::string& name, int node_a, int node_b, const Vec3& a1,
                         const Vec3& along, const std::vector<Actuation>& actuation = {},
                         const std::vector<double>& stiffness = {});

/// A prismatic joint `name` from node_b to node_a along axis, actuated (act, stiffness N/m).
void add_prismatic_joint(Model& m, const std::string& name, int node_a, int node_b,
                         const Vec3& axis, Actuation act, double stiffness);

/// A spherical joint `name` from node_b to node_a.
void add_spherical_joint(Model& m, const std::string& name, int node_a, int node_b);

/// A family's in-place update of one beam member that Model::add_beam cut into `elements`
/// elements from node_a to node_b, its first element `element`: the internal nodes on the
/// chord between the end nodes' current positions (where add_beam places them) and every
/// element's reference direction `o`. Returns the index of the element after the member.
int update_beam_member(Model& m, int element, int node_a, int node_b, int elements,
                       const BeamOrientation& o);

}  // namespace pkmfe::detail
