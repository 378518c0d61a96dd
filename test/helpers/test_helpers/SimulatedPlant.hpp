// SPDX-License-Identifier: MIT
#pragma once

// The simulated vehicle for algorithm tests and benches that fly without a bus: the plant library
// (modules/simulator/plant) reached through this helper, so that no controller or estimator
// library depends on the simulator. Link the `rfa_test_plant` target.

#include <plant/QuadrotorPlant.hpp>
#include <plant/Simulation.hpp>
