#pragma once
/// \file pkmfe.hpp
/// Umbrella header of pkmfe: elements, the Model, the System and its analyses, model files.
#include "elements/beam.hpp"
#include "elements/error.hpp"
#include "elements/joint.hpp"
#include "elements/material.hpp"
#include "elements/rigid_body.hpp"
#include "elements/section.hpp"
#include "elements/types.hpp"
#include "io/model_reader.hpp"
#include "models/model.hpp"
#include "pkmfe_version.hpp"
#include "solver/analysis.hpp"
#include "solver/cholmod_factor.hpp"
#include "solver/eigen_solver.hpp"
#include "solver/system.hpp"
