// SPDX-License-Identifier: MIT
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <flight/CommanderSettings.hpp>

namespace rfa::commander
{
namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(CommanderSettings, DefaultsAreTheParameterDefaultsAndValid)
{
	const CommanderSettings s;
	std::string reason = "untouched";
	EXPECT_TRUE(s.valid(&reason));
	EXPECT_EQ(reason, "untouched");
	EXPECT_TRUE(s.valid());

	// commander_params.yaml
	EXPECT_EQ(s.takeoff_altitude_m, 1.0);
	EXPECT_EQ(s.takeoff_altitude_min_m, 0.2);
	EXPECT_EQ(s.takeoff_altitude_max_m, 20.0);
	EXPECT_EQ(s.takeoff_speed_m_s, 0.5);
	EXPECT_EQ(s.takeoff_tolerance_m, 0.1);
	EXPECT_EQ(s.land_speed_m_s, 0.4);
	EXPECT_EQ(s.land_depth_m, 0.1);
	EXPECT_EQ(s.touchdown_altitude_m, 0.05);
	EXPECT_EQ(s.touchdown_speed_m_s, 0.15);
	EXPECT_EQ(s.disarm_delay_us, 1000000u);
	EXPECT_EQ(s.goto_speed_m_s, 1.0);
	EXPECT_EQ(s.goto_altitude_min_m, 0.1);
	EXPECT_EQ(s.lemniscate_speed_max_m_s, 5.0);
	EXPECT_EQ(s.lemniscate_axy_max_m, 50.0);
	EXPECT_EQ(s.lemniscate_az_max_m, 10.0);
	EXPECT_EQ(s.prearm_max_age_us, 100000u);
	EXPECT_EQ(s.odometry_timeout_us, 500000u);
	EXPECT_EQ(s.planner_timeout_us, 500000u);
	EXPECT_EQ(s.touchdown_lag_m, 0.3);
	EXPECT_EQ(s.dead_reckoning_land_depth_m, 1.0);
	EXPECT_NEAR(s.crash_tilt_rad, 70.0 * M_PI / 180.0, 1e-12);
	EXPECT_EQ(s.crash_time_us, 500000u);
}

struct Case {
	const char *reason;
	std::function<void(CommanderSettings &)> change;
};

void expect_rejected(const Case &c)
{
	SCOPED_TRACE(c.reason);
	CommanderSettings s;
	c.change(s);
	std::string reason;
	EXPECT_FALSE(s.valid(&reason));
	EXPECT_EQ(reason, c.reason);
	EXPECT_FALSE(s.valid(nullptr));
}

TEST(CommanderSettings, EachPositiveFieldRejectsZeroNegativeAndNaN)
{
	using Field = double CommanderSettings::*;
	const std::vector<std::pair<Field, const char *>> fields = {
		{&CommanderSettings::takeoff_altitude_m, "COM_TKO_ALT must be > 0"},
		{&CommanderSettings::takeoff_altitude_min_m, "COM_TKO_ALT_MIN must be > 0"},
		{&CommanderSettings::takeoff_altitude_max_m, "COM_TKO_ALT_MAX must be > 0"},
		{&CommanderSettings::takeoff_speed_m_s, "COM_TKO_SPEED must be > 0"},
		{&CommanderSettings::takeoff_tolerance_m, "COM_TKO_ALT_TOL must be > 0"},
		{&CommanderSettings::land_speed_m_s, "COM_LAND_SPEED must be > 0"},
		{&CommanderSettings::touchdown_altitude_m, "COM_TD_ALT_MAX must be > 0"},
		{&CommanderSettings::touchdown_speed_m_s, "COM_TD_VEL_MAX must be > 0"},
		{&CommanderSettings::touchdown_horizontal_speed_m_s, "COM_TD_XY_MAX must be > 0"},
		{&CommanderSettings::touchdown_lag_m, "COM_TD_LAG must be > 0"},
		{&CommanderSettings::dead_reckoning_land_depth_m, "COM_DR_LAND_DEP must be > 0"},
		{&CommanderSettings::crash_tilt_rad, "COM_CRASH_TILT must be > 0"},
		{&CommanderSettings::goto_speed_m_s, "COM_MAX_VEL must be > 0"},
		{&CommanderSettings::goto_altitude_min_m, "COM_GOTO_ALT_MIN must be > 0"},
		{&CommanderSettings::lemniscate_speed_max_m_s, "COM_LEM_VEL_MAX must be > 0"},
		{&CommanderSettings::lemniscate_axy_max_m, "COM_LEM_AXY_MAX must be > 0"},
		{&CommanderSettings::lemniscate_az_max_m, "COM_LEM_AZ_MAX must be > 0"},
	};

	for (const auto &[field, reason] : fields) {
		for (double bad : {0.0, -1.0, kNaN, std::numeric_limits<double>::infinity()}) {
			SCOPED_TRACE(bad);
			expect_rejected({reason, [field, bad](CommanderSettings &s) { s.*field = bad; }});
		}
	}
}

TEST(CommanderSettings, LandDepthMayBeZeroButNotNegativeOrNaN)
{
	CommanderSettings s;
	s.land_depth_m = 0.0;
	EXPECT_TRUE(s.valid());
	expect_rejected({"COM_LAND_DEPTH must be >= 0", [](CommanderSettings &c) { c.land_depth_m = -0.01; }});
	expect_rejected({"COM_LAND_DEPTH must be >= 0", [](CommanderSettings &c) { c.land_depth_m = kNaN; }});
}

TEST(CommanderSettings, DurationsMustBePositive)
{
	expect_rejected({"COM_DISARM_LAND must be > 0", [](CommanderSettings &s) { s.disarm_delay_us = 0; }});
	expect_rejected({"COM_ARM_MAXAGE must be > 0", [](CommanderSettings &s) { s.prearm_max_age_us = 0; }});
	expect_rejected({"COM_ODOM_TOUT must be > 0", [](CommanderSettings &s) { s.odometry_timeout_us = 0; }});
	expect_rejected({"COM_PLAN_TOUT must be > 0", [](CommanderSettings &s) { s.planner_timeout_us = 0; }});
	expect_rejected({"COM_CRASH_TIME must be > 0", [](CommanderSettings &s) { s.crash_time_us = 0; }});
}

TEST(CommanderSettings, TakeoffRangeMustBeOrdered)
{
	const char *reason = "COM_TKO_ALT_MIN must be < COM_TKO_ALT_MAX";
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_altitude_min_m = 5.0; s.takeoff_altitude_max_m = 4.0; }});
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_altitude_min_m = 1.0; s.takeoff_altitude_max_m = 1.0; }});
}

TEST(CommanderSettings, DefaultTakeoffAltitudeMustBeInsideTheRange)
{
	const char *reason = "COM_TKO_ALT must be in [COM_TKO_ALT_MIN, COM_TKO_ALT_MAX]";
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_altitude_min_m = 1.5; }});
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_altitude_max_m = 0.9; }});

	CommanderSettings at_bounds;
	at_bounds.takeoff_altitude_min_m = 1.0;
	EXPECT_TRUE(at_bounds.valid());
	at_bounds.takeoff_altitude_max_m = 1.0;
	at_bounds.takeoff_altitude_min_m = 0.5;
	EXPECT_TRUE(at_bounds.valid());
}

TEST(CommanderSettings, TakeoffToleranceMustStayBelowTheLowestTakeoff)
{
	const char *reason = "COM_TKO_ALT_TOL must be < COM_TKO_ALT_MIN";
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_tolerance_m = 0.2; }});
	expect_rejected({reason, [](CommanderSettings &s) { s.takeoff_altitude_min_m = 0.1; s.takeoff_tolerance_m = 0.15; }});

	CommanderSettings s;
	s.takeoff_tolerance_m = 0.19;
	EXPECT_TRUE(s.valid());
}

}  // namespace
}  // namespace rfa::commander
