#pragma once
/// \file family_parts.hpp
/// Small pieces the families' builds share: the actuator_mode parameter's meaning, the load
/// case "fx_1000N", the ground and platform bodies and the U / P / S joints.
#include <array>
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

/// The in-place counterpart of posed_platform: body `body` of `m` gets the mass, mass centre
/// and inertia posed_platform gives a platform of `mass` (kg) and principal `inertia` (kg m^2,
/// platform axes) at the pose.
void update_posed_platform(Model& m, int body, const Pose& pose, double mass, const Vec3& inertia);

/// The eight node positions of a parallelogram of two rods from `near` to `far`, `h` the vector
/// from its axis to a rod (half its width): the near bar's two ends (near + h, near - h), rod 1
/// (near + h, far + h), rod 2 (near - h, far - h), the far bar's two ends (far + h, far - h), in
/// the order the delta, h4 and schonflies_4leg families add them.
std::array<Vec3, 8> parallelogram_node_positions(const Vec3& near, const Vec3& far, const Vec3& h);

/// What a family's in-place update checks before it moves a model: the counts of nodes,
/// bodies, beam elements and joints build() makes with the family's parameters, and the names
/// of a few of them at the places build() puts them (a node, a joint, a body; a negative index:
/// not checked). Names are compared, never built: nothing is allocated unless it throws.
struct ModelShape {
  std::size_t nodes = 0, bodies = 0, beams = 0, joints = 0;
  int node = -1;
  const char* node_name = "";
  int last_node = -1;
  const char* last_node_name = "";
  int joint = -1;
  const char* joint_name = "";
  int body = -1;
  const char* body_name = "";
};

/// Throws InputError("family '<family>': update(): model structure differs") unless `m` has
/// `shape`.
void require_model_shape(const Model& m, const std::string& family, const ModelShape& shape);

/// A family's in-place update of one beam member that Model::add_beam cut into `elements`
/// elements from node_a to node_b, its first element `element`: the internal nodes on the
/// chord between the end nodes' current positions (where add_beam places them) and every
/// element's reference direction `o`. Returns the index of the element after the member.
int update_beam_member(Model& m, int element, int node_a, int node_b, int elements,
                       const BeamOrientation& o);

}  // namespace pkmfe::detail
