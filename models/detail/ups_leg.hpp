#pragma once
/// \file ups_leg.hpp
/// The UPS leg shared by the hexapod families (stewart_6ups, ups_legged): a U joint on the base,
/// a lower tube, the prismatic joint between the tubes, an upper tube and an S joint on the
/// platform; with the fixed ground body and the platform body over all legs.
#include <pkmfe/models/family.hpp>
#include <pkmfe/models/model.hpp>
#include <string>
#include <vector>

namespace pkmfe::detail {

/// Node indices of one UPS leg, base to platform.
struct UpsLegNodes {
  int base, bottom, slide_lo, slide_hi, top, plat;
};

/// Where one UPS leg is (global, m) and how its ground / platform nodes are named.
struct UpsLegPoints {
  Vec3 base;                  ///< U joint's centre
  Vec3 tip;                   ///< S joint's centre
  Vec3 u;                     ///< unit leg axis, base to tip
  double lower_length = 0.0;  ///< lower tube's length (m): where the P joint is
  std::string base_node;      ///< ground node name, e.g. "base.B1"
  std::string platform_node;  ///< platform node name, e.g. "platform.T1"
};

/// The actuators of one UPS leg: the U joint's (empty: passive, as Joint's default) and the P
/// joint's (stiffness N/m).
struct UpsLegActuators {
  std::vector<Actuation> u_actuation;
  std::vector<double> u_stiffness;  ///< N m/rad, one per U axis (or empty)
  Actuation p_actuation = Actuation::elastic;
  double p_stiffness = 0.0;  ///< N/m
};

/// Adds leg `name`'s six nodes: ground, bottom, slide_lower, slide_upper (both at
/// base + lower_length u), top, platform.
UpsLegNodes add_ups_leg_nodes(Model& m, const std::string& name, const UpsLegPoints& pts);

/// The fixed body "ground" over the legs' base nodes and the body "platform" at the pose (mass
/// kg, principal inertia kg m^2 in platform axes) over their platform nodes.
void add_ground_and_platform(Model& m, const Pose& pose, double mass, const Vec3& inertia,
                             const std::vector<UpsLegNodes>& legs);

/// Leg `name`'s U joint (base to lower tube, axes a1 and u x a1), P joint (lower to upper tube,
/// along u) and S joint (upper tube to platform).
void add_ups_leg_joints(Model& m, const std::string& name, const UpsLegNodes& k, const Vec3& a1,
                        const Vec3& u, const UpsLegActuators& act);

/// The tubes' discretisation and the masses lumped on the leg (kg, at bottom / top; 0: none).
struct UpsLegTubes {
  Section lower, upper;
  Material material;
  int lower_elements = 1, upper_elements = 1;
  double lower_extra_mass = 0.0, upper_extra_mass = 0.0;
};

/// The tubes from a UPS family's parameters youngs_modulus, poisson_ratio, density,
/// {lower,upper}_tube_diameter, {lower,upper}_tube_wall, {lower,upper}_elements and
/// {lower,upper}_extra_mass.
UpsLegTubes ups_leg_tubes(const Family& f);

/// Leg `name`'s beams "<name>.lower" and "<name>.upper" (local up along `up`).
void add_ups_leg_tubes(Model& m, const std::string& name, const UpsLegNodes& k,
                       const UpsLegTubes& t, const Vec3& up);

/// The extra point masses of every leg (lower at bottom, upper at top, where > 0).
void add_ups_leg_masses(Model& m, const std::vector<UpsLegNodes>& legs, const UpsLegTubes& t);

/// Moves a model of UPS legs built by the functions above (for each leg, in order:
/// add_ups_leg_nodes; add_ground_and_platform; for each leg add_ups_leg_tubes; for each leg
/// add_ups_leg_joints; add_ups_leg_masses) to new leg points, U first axes a1 and tube
/// reference directions `up`, and the platform to `pose` (mass kg, principal inertia kg m^2):
/// the same numbers those functions give, set in place. Throws InputError naming `family` when
/// the model's structure (counts, the first and last leg node's names, the platform) is not
/// that one.
void update_ups_legs(Model& m, const std::string& family, const std::vector<UpsLegPoints>& legs,
                     const std::vector<Vec3>& a1, const std::vector<Vec3>& up, const UpsLegTubes& t,
                     const Pose& pose, double platform_mass, const Vec3& platform_inertia);

}  // namespace pkmfe::detail
