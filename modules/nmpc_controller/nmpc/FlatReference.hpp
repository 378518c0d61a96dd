// SPDX-License-Identifier: MIT
#pragma once

#include <trajectory/PolynomialTrajectory.hpp>

#include "NmpcSolver.hpp"

namespace rfa::nmpc
{

/// A node reference from a flat output by differential flatness: the thrust vector
/// m (a + g z) + D v sets the body z axis and the collective thrust, the heading completes the
/// attitude, and the jerk gives the roll and pitch rates. Thrusts are shared by four rotors, or
/// after a failure the reference is the relaxed hover of the disturbed model (vehicle_model/RelaxedHover.hpp):
/// its thrusts (mostly the two rotors beside the failed one), its body rates, and its spin axis in
/// place of the body z axis; `yaw_rad` is then the vehicle's current heading, since yaw is not
/// controlled.
StageReference flat_reference(const trajectory::FlatState &flat, const ModelParams &model, int failed_rotor, double yaw_rad);

}  // namespace rfa::nmpc
