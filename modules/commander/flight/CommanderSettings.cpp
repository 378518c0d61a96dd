// SPDX-License-Identifier: MIT
#include "CommanderSettings.hpp"

#include <cmath>

namespace rfa::commander
{

bool CommanderSettings::valid(std::string *reason) const
{
	auto fail = [&](const char *what) {
		if (reason != nullptr) {
			*reason = what;
		}

		return false;
	};

	struct Positive {
		double value;
		const char *failure;
	};

	// Zero is excluded too: a zero speed never arrives, a zero tolerance or threshold is never met.
	const Positive positive[] = {
		{takeoff_altitude_m, "COM_TKO_ALT must be > 0"},
		{takeoff_altitude_min_m, "COM_TKO_ALT_MIN must be > 0"},
		{takeoff_altitude_max_m, "COM_TKO_ALT_MAX must be > 0"},
		{takeoff_speed_m_s, "COM_TKO_SPEED must be > 0"},
		{takeoff_tolerance_m, "COM_TKO_ALT_TOL must be > 0"},
		{land_speed_m_s, "COM_LAND_SPEED must be > 0"},
		{touchdown_altitude_m, "COM_TD_ALT_MAX must be > 0"},
		{touchdown_speed_m_s, "COM_TD_VEL_MAX must be > 0"},
		{touchdown_horizontal_speed_m_s, "COM_TD_XY_MAX must be > 0"},
		{touchdown_lag_m, "COM_TD_LAG must be > 0"},
		{dead_reckoning_land_depth_m, "COM_DR_LAND_DEP must be > 0"},
		{crash_tilt_rad, "COM_CRASH_TILT must be > 0"},
		{goto_speed_m_s, "COM_MAX_VEL must be > 0"},
		{goto_altitude_min_m, "COM_GOTO_ALT_MIN must be > 0"},
		{lemniscate_speed_max_m_s, "COM_LEM_VEL_MAX must be > 0"},
		{lemniscate_axy_max_m, "COM_LEM_AXY_MAX must be > 0"},
		{lemniscate_az_max_m, "COM_LEM_AZ_MAX must be > 0"},
	};

	for (const Positive &p : positive) {
		if (!(std::isfinite(p.value) && p.value > 0.0)) {
			return fail(p.failure);
		}
	}

	if (!(std::isfinite(land_depth_m) && land_depth_m >= 0.0)) {
		return fail("COM_LAND_DEPTH must be >= 0");
	}

	if (disarm_delay_us == 0) {
		return fail("COM_DISARM_LAND must be > 0");
	}

	if (crash_time_us == 0) {
		return fail("COM_CRASH_TIME must be > 0");
	}

	if (prearm_max_age_us == 0) {
		return fail("COM_ARM_MAXAGE must be > 0");
	}

	if (odometry_timeout_us == 0) {
		return fail("COM_ODOM_TOUT must be > 0");
	}

	if (planner_timeout_us == 0) {
		return fail("COM_PLAN_TOUT must be > 0");
	}

	if (takeoff_altitude_min_m >= takeoff_altitude_max_m) {
		return fail("COM_TKO_ALT_MIN must be < COM_TKO_ALT_MAX");
	}

	// A default the takeoff command itself would refuse makes a bare `takeoff` impossible.
	if (takeoff_altitude_m < takeoff_altitude_min_m || takeoff_altitude_m > takeoff_altitude_max_m) {
		return fail("COM_TKO_ALT must be in [COM_TKO_ALT_MIN, COM_TKO_ALT_MAX]");
	}

	// Otherwise a takeoff to the lowest altitude could count as done while still on the ground.
	if (takeoff_tolerance_m >= takeoff_altitude_min_m) {
		return fail("COM_TKO_ALT_TOL must be < COM_TKO_ALT_MIN");
	}

	return true;
}

}  // namespace rfa::commander
