#pragma once
/// @file usv.hpp
/// Umbrella header of the engine's public API.

#include "usv/chart.hpp"
#include "usv/chart_generator.hpp"
#include "usv/dynamics.hpp"
#include "usv/env.hpp"
#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/memory.hpp"
#include "usv/model.hpp"
#include "usv/real.hpp"
#include "usv/rng.hpp"
#include "usv/scenario.hpp"
#include "usv/state.hpp"
#include "usv/trials.hpp"
#include "usv/vessel.hpp"
#include "usv/water.hpp"
