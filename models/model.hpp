#pragma once
/// \file model.hpp
/// The description of a structure: nodes, beams, rigid bodies, joints, supports, springs, point
/// masses and load cases (docs/architecture.md, "Concepts"). A Model holds no computed state;
/// everything a computation allocates lives in a System (solver/system.hpp).
///
/// Indices are stable: add_* returns the index of the new item. Names are unique per kind
/// (nodes, beams, bodies, joints, springs, load cases); internal nodes of a subdivided beam are
/// named "<beam>.<k>", k = 1 .. elements-1.
#include <array>
#include <optional>
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/elements/types.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace pkmfe {

struct Node {
  std::string name;
  Vec3 x = Vec3::Zero();  ///< position, m
};

/// One beam element between two nodes. A user "beam" (a member) split into n elements becomes n
/// of these with the same `member` name.
struct BeamElement {
  std::string member;  ///< the user's beam name
  int index_in_member = 0;
  int node_a = -1, node_b = -1;
  Section section;
  Material material;
  BeamOrientation orientation;
};

/// A rigid body: mass, centre of mass, inertia about the centre of mass; its reference (6 dofs)
/// is at the centre of mass; attached nodes follow it (u_P = G_P u_G, Ch.5 eq 7). A fixed body is
/// the ground: its reference is restrained.
struct RigidBody {
  std::string name;
  double mass = 0.0;            ///< kg (0 allowed: a massless rigid connector)
  Vec3 com = Vec3::Zero();      ///< m
  Mat3 inertia = Mat3::Zero();  ///< kg m^2 about the centre of mass, global axes
  std::vector<int> nodes;       ///< attached nodes
  bool fixed = false;
};

enum class Actuation {
  passive,  ///< free joint coordinate
  locked,   ///< theta = 0
  elastic   ///< stiffness k along the coordinate (actuator / transmission)
};

/// "passive", "locked", "elastic" (the model file writes an elastic coordinate as
/// {stiffness: k}; reports use "elastic").
const char* to_string(Actuation actuation);
/// The Actuation named `name` (to_string's inverse); empty for an unknown name.
std::optional<Actuation> parse_actuation(const std::string& name);

/// Mass and inertia of one half of a joint, lumped at that side's node (Ch.5 eqs 43-44).
struct JointMass {
  double m = 0.0;
  Mat3 J = Mat3::Zero();
};

/// A joint between two coincident nodes: u_a = u_b + H theta (Ch.5 eqs 1-3).
struct Joint {
  std::string name;
  JointType type = JointType::spherical;
  int node_a = -1, node_b = -1;
  std::vector<Vec3> axes;     ///< as required by the type (joint_axis_count)
  bool flexure_real = false;  ///< flexure with H = I6 and a 6x6 stiffness
  /// Actuation of each free coordinate (size m, or empty = all passive).
  std::vector<Actuation> actuation;
  /// Stiffness of each elastic coordinate (size m, or empty); used where actuation is elastic.
  /// N/m for translations, N m/rad for rotations.
  std::vector<double> actuator_stiffness;
  /// m x m stiffness on the joint coordinates (a flexure's stiffness), or empty. It adds to the
  /// actuator stiffness. Units N/m, N m/rad (and N/rad for coupling terms).
  MatX stiffness;
  JointMass mass_a, mass_b;
};

/// Linear spring between two nodes on their relative displacement d = u_b - u_a:
/// energy 1/2 d' k d; k 6x6 in global axes (along an axis n: k n n' in the translations).
struct Spring {
  std::string name;
  int node_a = -1, node_b = -1;  ///< node_b = -1: spring to ground
  Mat6 k = Mat6::Zero();
};

struct Support {
  int node = -1;
  std::array<bool, 6> fixed{};  ///< ux uy uz rx ry rz restrained
};

struct PointMass {
  int node = -1;
  double m = 0.0;
  Mat3 J = Mat3::Zero();
};

/// Something that owns 6 dofs: a node or a rigid body's reference (at its centre of mass).
struct DofOwner {
  enum class Kind { node, body } kind = Kind::node;
  int index = -1;
  static DofOwner node(int i) { return {Kind::node, i}; }
  static DofOwner body(int i) { return {Kind::body, i}; }
  bool operator==(const DofOwner& o) const { return kind == o.kind && index == o.index; }
};

struct PointLoad {
  DofOwner target;
  Vec3 F = Vec3::Zero();  ///< N
  Vec3 M = Vec3::Zero();  ///< N m
};

struct LoadCase {
  std::string name;
  std::vector<PointLoad> loads;
  Vec3 gravity = Vec3::Zero();  ///< m/s^2; loads every mass with m g (consistent with M)
};

class Model {
 public:
  std::string name;

  // ---- building ---------------------------------------------------------------------------
  /// Adds a node; throws InputError on a duplicate name or non-finite position.
  int add_node(const std::string& name, const Vec3& x);
  /// Adds a member from node a to node b split into `elements` equal beam elements (internal
  /// nodes "<name>.<k>"). Validates section, material and length. Returns the index of the first
  /// element.
  int add_beam(const std::string& name, int node_a, int node_b, const Section& section,
               const Material& material, int elements = 1, const BeamOrientation& orientation = {});
  int add_rigid_body(const RigidBody& body);
  /// Adds a joint. Validates coincident nodes (|xa - xb| <= 1e-9 (1 + |xa|)), axes, actuation
  /// size and stiffness size (m x m, symmetric positive semi-definite).
  int add_joint(const Joint& joint);
  int add_spring(const Spring& spring);
  void add_support(int node, const std::array<bool, 6>& fixed);
  void add_point_mass(int node, double m, const Mat3& J = Mat3::Zero());
  int add_load_case(const LoadCase& load_case);

  // ---- lookup -----------------------------------------------------------------------------
  std::optional<int> find_node(const std::string& name) const;
  std::optional<int> find_body(const std::string& name) const;
  std::optional<int> find_joint(const std::string& name) const;
  std::optional<int> find_load_case(const std::string& name) const;
  /// Node or body by name (nodes first).
  std::optional<DofOwner> find_owner(const std::string& name) const;
  std::string owner_name(const DofOwner& owner) const;
  /// Body a node is attached to, or -1.
  int body_of_node(int node) const;

  // ---- contents (read-only; change through the add_* functions or, for a new pose of the
  // same structure, the set_* functions) ---------------------------------------------------
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<BeamElement>& beams() const { return beams_; }
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Spring>& springs() const { return springs_; }
  const std::vector<Support>& supports() const { return supports_; }
  const std::vector<PointMass>& point_masses() const { return point_masses_; }
  const std::vector<LoadCase>& load_cases() const { return load_cases_; }

  /// Joint matrix H of joint j (6 x m), from its type and axes.
  Mat6X joint_matrix(int j) const;

  // ---- same structure, new numbers (a new pose) --------------------------------------------
  void set_node_position(int node, const Vec3& x);
  void set_joint_axes(int joint, const std::vector<Vec3>& axes);
  void set_body_inertial(int body, double mass, const Vec3& com, const Mat3& inertia);
  /// Orientation of beam element `element` (its `up` in global axes and roll, rad): a link
  /// that turns carries its beams' local axes with it. Throws InputError for a non-finite
  /// `up` or roll; an `up` parallel to the beam is found by validate().
  void set_beam_orientation(int element, const BeamOrientation& orientation);

  /// Whole-model checks that individual add_* calls cannot make: every joint's nodes still
  /// coincide, beams have non-zero length. Throws InputError naming the item.
  void validate() const;

 private:
  std::vector<Node> nodes_;
  std::vector<BeamElement> beams_;
  std::vector<RigidBody> bodies_;
  std::vector<Joint> joints_;
  std::vector<Spring> springs_;
  std::vector<Support> supports_;
  std::vector<PointMass> point_masses_;
  std::vector<LoadCase> load_cases_;
  std::unordered_map<std::string, int> node_index_, body_index_, joint_index_, beam_member_,
      spring_index_, load_index_;
  std::vector<int> node_body_;  ///< body of each node or -1
};

}  // namespace pkmfe
