#pragma once
/// \file family_parts.hpp
/// Small pieces every family's build shares: the actuator_mode parameter's meaning and the
/// load case "fx_1000N".
#include <pkmfe/models/model.hpp>

namespace pkmfe::detail {

/// The actuation of a family's actuated joints from its parameter actuator_mode: 0 passive
/// (mechanism), 1 locked, anything else elastic.
Actuation actuation_from_mode(int mode);

/// The families' load case "fx_1000N": 1000 N along global x on the body "platform".
void add_fx_1000N_load_case(Model& m);

}  // namespace pkmfe::detail
