// SPDX-License-Identifier: MIT
#pragma once

#include <uORB/topics/vehicle_command.hpp>
#include <uORB/topics/vehicle_command_ack.hpp>

namespace rfa
{

/// Publishes `command` (sequence and timestamp filled in) and waits for the vehicle_command_ack
/// that answers it: stepping time in a driven run, otherwise up to `patience_ms` of host time.
/// False if nobody answered.
bool send_vehicle_command(vehicle_command_s command, vehicle_command_ack_s &ack, int patience_ms = 2000);

}  // namespace rfa
