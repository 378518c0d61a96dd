// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace rfa::commander
{

/// Most waypoints of one mission (the planner_mission message's capacity).
inline constexpr size_t kMaxMissionWaypoints = 32;

/// Parses a mission file: one waypoint `X Y Z` (metres, world ENU) per line, `#` comments and
/// blank lines ignored. False with `error` ("line 3: expected X Y Z, got '1 2'") at the first bad
/// line, for no waypoint at all, or for more than kMaxMissionWaypoints; `waypoints` is then empty.
bool parse_mission(std::string_view text, std::vector<Eigen::Vector3d> &waypoints, std::string &error);

}  // namespace rfa::commander
