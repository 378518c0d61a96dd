// SPDX-License-Identifier: MIT
#pragma once

#include <plant/Simulation.hpp>

namespace rfa::sim
{

/// The configuration from the current SIM_* and VEH_* parameters.
SimulatorConfig simulator_config_from_params();

}  // namespace rfa::sim
