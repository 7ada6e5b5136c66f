#pragma once
/// \file planar_rrr_leg.hpp
/// The planar RRR leg shared by the planar families (rrr3_planar, planar_2dof_redundant): a
/// revolute on the base, a proximal link, the elbow revolute, a distal link and (optionally) a
/// revolute on the platform, all axes along global z and the plane z = 0.
#include <pkmfe/models/detail/family_parts.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// "leg1", "leg2", ... for the 0-based leg index i.
std::string planar_leg_name(int i);

/// Node indices of one leg, base to platform (plat = -1: the distal link's end node is itself
/// carried by the platform body and the leg has no platform revolute).
struct PlanarRrrLegNodes {
  int base, prox_a, prox_b, dist_a, dist_b, plat;
};

/// Where leg i is (global, m) and how its base / platform nodes are named.
struct PlanarRrrLegPoints {
  Vec3 base;                  ///< base revolute's centre
  Vec3 elbow;                 ///< elbow revolute's centre
  Vec3 tip;                   ///< platform revolute's centre (the distal link's end)
  std::string base_node;      ///< base node name, e.g. "base.A1"
  std::string platform_node;  ///< platform node name, e.g. "platform.M1"; empty: no node
};

/// Adds leg i's six (or five) nodes: base, proximal_a/b, distal_a/b, platform.
PlanarRrrLegNodes add_planar_rrr_leg_nodes(Model& m, int i, const PlanarRrrLegPoints& pts);

/// The node indices add_planar_rrr_leg_nodes gives a leg whose first node is `first`, with or
/// without its platform node.
PlanarRrrLegNodes planar_rrr_leg_nodes_at(int first, bool platform_node);

/// Moves leg k's nodes to new points (the same ones add_planar_rrr_leg_nodes places).
void update_planar_rrr_leg_nodes(Model& m, const PlanarRrrLegNodes& k, const Vec3& base,
                                 const Vec3& elbow, const Vec3& tip);

/// Leg i's revolutes (all about z), "legN.R1" .. "legN.R3": R1 actuated (act, k_act N m/rad),
/// R2 the elbow, R3 on the platform (only when k.plat >= 0).
void add_planar_rrr_leg_joints(Model& m, int i, const PlanarRrrLegNodes& k, Actuation act,
                               double k_act);

/// The fixed rigid body "base" over all legs' base nodes.
void add_planar_fixed_base(Model& m, const std::vector<PlanarRrrLegNodes>& legs);

/// Each leg's two links "legN.proximal" and "legN.distal" (elements beams each, local up along
/// z = the plane's normal).
void add_planar_rrr_links(Model& m, const std::vector<PlanarRrrLegNodes>& legs,
                          const Section& section, const Material& material, int elements);

/// After update_planar_rrr_leg_nodes of every leg: the links' internal nodes and orientations as
/// add_planar_rrr_links makes them, for `count` legs from `legs`, the links' elements first.
/// Allocates nothing.
void update_planar_rrr_links(Model& m, const PlanarRrrLegNodes* legs, int count, int elements);

}  // namespace pkmfe::detail
