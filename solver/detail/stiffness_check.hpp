#pragma once
/// \file stiffness_check.hpp
/// Whether the reduced stiffness K_z of a System can be solved with (private to solver/).
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
#include <string>

namespace pkmfe {
namespace detail {

struct StiffnessCheck {
  Status status = Status::ok;  ///< ok, invalid_input, mechanism or not_positive_definite
  std::string message;         ///< empty when ok, else the reason
};

/// Factorises K_z (cached in the System) and checks that the model is not a mechanism:
/// invalid_input when there are no free unknowns, mechanism (naming the free directions) when
/// the factorisation fails or is nearly singular and K_z has zero modes, not_positive_definite
/// when it fails without a zero mode (with the failed reduced column).
StiffnessCheck check_stiffness(System& system);

}  // namespace detail
}  // namespace pkmfe
