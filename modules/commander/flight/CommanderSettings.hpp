// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

namespace rfa::commander
{

/// The commander's limits and speeds. Each field mirrors one COM_* parameter (named beside it);
/// the defaults are the parameters' defaults. valid() checks what a single parameter's range
/// cannot: signs and finiteness for callers that do not go through the parameter table, and the
/// relations between parameters.
struct CommanderSettings {
	double takeoff_altitude_m{1.0};          ///< COM_TKO_ALT: when `takeoff` gives none
	double takeoff_altitude_min_m{0.2};      ///< COM_TKO_ALT_MIN
	double takeoff_altitude_max_m{20.0};     ///< COM_TKO_ALT_MAX
	double takeoff_speed_m_s{0.5};           ///< COM_TKO_SPEED: peak climb speed
	double takeoff_tolerance_m{0.1};         ///< COM_TKO_ALT_TOL: takeoff done within this of its altitude
	double land_speed_m_s{0.4};              ///< COM_LAND_SPEED: peak descent speed
	double land_depth_m{0.1};                ///< COM_LAND_DEPTH: landing aims this far below the ground
	double touchdown_altitude_m{0.05};       ///< COM_TD_ALT_MAX: on the ground below this altitude ...
	double touchdown_speed_m_s{0.15};        ///< COM_TD_VEL_MAX: ... and below this vertical speed
	double touchdown_horizontal_speed_m_s{0.5};  ///< COM_TD_XY_MAX: ... and below this horizontal speed
	double touchdown_lag_m{0.3};             ///< COM_TD_LAG: on the ground also when the landing reference
	                                         ///< is this far below the vehicle at touchdown speed
	uint64_t disarm_delay_us{1000000};       ///< COM_DISARM_LAND: on the ground this long, then disarm
	double dead_reckoning_land_depth_m{1.0}; ///< COM_DR_LAND_DEP: a landing on the IMU alone aims this far
	                                         ///< below the ground (drift up to it still ends in contact)
	double crash_tilt_rad{70.0 * 3.14159265358979323846 / 180.0};  ///< COM_CRASH_TILT: tilted beyond this ...
	uint64_t crash_time_us{500000};          ///< COM_CRASH_TIME: ... or held on the ground this long: crashed
	double goto_speed_m_s{1.0};              ///< COM_MAX_VEL: peak speed of a goto
	double goto_altitude_min_m{0.1};         ///< COM_GOTO_ALT_MIN: lowest goto target
	double lemniscate_speed_max_m_s{5.0};    ///< COM_LEM_VEL_MAX
	double lemniscate_axy_max_m{50.0};       ///< COM_LEM_AXY_MAX: largest x and y half-width
	double lemniscate_az_max_m{10.0};        ///< COM_LEM_AZ_MAX: largest z half-height
	double max_altitude_m{30.0};             ///< COM_MAX_ALT: geofence ceiling
	double max_distance_m{100.0};            ///< COM_MAX_DIST: geofence radius about the origin (horizontal)
	uint64_t prearm_max_age_us{100000};      ///< COM_ARM_MAXAGE: pre-arm data younger than this
	uint64_t odometry_timeout_us{500000};    ///< COM_ODOM_TOUT: in flight, older odometry lands
	uint64_t planner_timeout_us{500000};     ///< COM_PLAN_TOUT: in a mission, an older planner_status holds

	/// False at the first failed check, with its text ("COM_LAND_SPEED must be > 0") in `reason`.
	bool valid(std::string *reason = nullptr) const;
};

}  // namespace rfa::commander
