// SPDX-License-Identifier: MIT
#pragma once

// Module side of the vehicle model: the airframe's `VEH_*` parameters read into a VehicleModel.
// Linked by modules only; the vehicle_model library itself knows no parameter system.

#include <vehicle_model/VehicleModel.hpp>

namespace rfa
{

/// The model from the current `VEH_*` parameters.
VehicleModel vehicle_model_from_params();

}  // namespace rfa
