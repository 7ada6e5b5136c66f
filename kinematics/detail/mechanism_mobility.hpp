#pragma once
/// \file mechanism_mobility.hpp
/// The rigid mobility of a mechanism's written configuration and the checks that make it a
/// well-posed mechanism file (private to kinematics/).
#include <pkmfe/kinematics/detail/mechanism_data.hpp>

namespace pkmfe::detail {

/// Fills d.mobility, d.rank_inverse and d.rank_forward from the linearised joint, task and
/// actuator equations at the written configuration. Throws InputError when the platform cannot
/// move, a task coordinate is not a freedom of the platform, the platform has freedoms the
/// task does not list, or the actuators are dependent or do not control the platform.
void check_mobility(MechanismData& d);

}  // namespace pkmfe::detail
