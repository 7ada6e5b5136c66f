#pragma once
/// \file analysis.hpp
/// Convenience header: every analysis on a System (mobility, statics, Cartesian stiffness,
/// natural frequencies). Each result carries a Status and a message; nothing here prints or
/// exits.
#include <pkmfe/solver/cartesian_stiffness.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/mobility.hpp>
#include <pkmfe/solver/modal.hpp>
#include <pkmfe/solver/static.hpp>
#include <pkmfe/solver/status.hpp>
#include <pkmfe/solver/system.hpp>
