#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/detail/stiffness_check.hpp>
#include <pkmfe/solver/mobility.hpp>

namespace pkmfe {
namespace detail {

StiffnessCheck check_stiffness(System& system) {
  if (system.reduced_dofs() == 0)
    return {Status::invalid_input, "the model has no free unknowns (everything is fixed)"};
  CholmodFactor& F = system.stiffness_factor();
  const bool suspicious = !F.ok() || F.rcond() < 1e-13;
  if (!suspicious) return {};
  const MobilityResult mob = analyse_mobility(system);
  if (mob.mobility > 0) return {Status::mechanism, "the model is a mechanism: " + mob.summary()};
  if (!F.ok())
    return {Status::not_positive_definite,
            "the stiffness matrix is not positive definite (failed at reduced column " +
                std::to_string(F.failed_column()) + ")"};
  return {};
}

}  // namespace detail
}  // namespace pkmfe
