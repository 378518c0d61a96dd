// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

namespace rfa::logger
{

/// The log's sys_uuid (PX4: the flight controller's unique id, as hex text), which tools such as
/// Flight Review group a vehicle's logs by: here 32 hex digits hashed from the host's machine id
/// (/etc/machine-id) and the board, so that one machine's SITL vehicle keeps one id and its logs
/// stay identical run to run. All zeros when the host has no machine id.
std::string system_uuid(std::string_view board, std::string_view machine_id_path = "/etc/machine-id");

}  // namespace rfa::logger
