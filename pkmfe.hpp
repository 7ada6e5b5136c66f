#pragma once
/// \file pkmfe.hpp
/// Umbrella header of pkmfe: elements, the Model, the System and its analyses, model files.
#include <pkmfe/elements/beam.hpp>
#include <pkmfe/elements/error.hpp>
#include <pkmfe/elements/joint.hpp>
#include <pkmfe/elements/material.hpp>
#include <pkmfe/elements/rigid_body.hpp>
#include <pkmfe/elements/section.hpp>
#include <pkmfe/elements/types.hpp>
#include <pkmfe/io/input/model_reader.hpp>
#include <pkmfe/models/model.hpp>
#include <pkmfe/solver/analysis.hpp>
#include <pkmfe/solver/cholmod_factor.hpp>
#include <pkmfe/solver/eigen_solver.hpp>
#include <pkmfe/solver/system.hpp>
#include <pkmfe/version.hpp>
