// SPDX-License-Identifier: MIT
#include "MetricTable.hpp"

namespace rfa::scenario
{

namespace
{

double flag(bool value)
{
	return value ? 1.0 : 0.0;
}

constexpr Metric kMetrics[] = {
	{
		"crashed", "", "1 if the simulator reported a crash (ground impact over 1.5 m/s, tilt over 70° at contact, or obstacle contact), else 0",
		[](const ScenarioMetrics & m) { return flag(m.crashed()); }, SummaryFormat::kFlag, 0
	},
	{
		"collided", "", "1 if a crash was an obstacle contact, else 0",
		[](const ScenarioMetrics & m) { return flag(m.collided()); }, SummaryFormat::kFlag, 0
	},
	{
		"min_altitude_m", "m", "lowest altitude from the first failure on (the whole flight without one); the landing at the end does not count; 0 in the summary before the first sample",
		[](const ScenarioMetrics & m) { return m.min_altitude_m(); }, SummaryFormat::kFixedZeroIfNone, 4
	},
	{
		"max_spin_rad_s", "rad/s", "largest |yaw rate| from the first failure on",
		[](const ScenarioMetrics & m) { return m.max_spin_rad_s(); }, SummaryFormat::kFixed, 3
	},
	{
		"rmse_m", "m", "root of the mean squared distance to the reference over the measuring windows",
		[](const ScenarioMetrics & m) { return m.rmse_m(); }, SummaryFormat::kFixed, 4
	},
	{
		"max_error_m", "m", "largest distance to the reference over the measuring windows",
		[](const ScenarioMetrics & m) { return m.max_error_m(); }, SummaryFormat::kFixed, 4
	},
	{
		"max_error_after_failure_m", "m", "largest distance to the reference from 5 s after the first failure to the end; success needs at most 1 m",
		[](const ScenarioMetrics & m) { return m.max_error_after_settle_m(); }, SummaryFormat::kFixed, 4
	},
	{
		"fdd_time_s", "s", "first correct detection of the first failure minus its injection, whole microseconds; infinite for expect and null in the summary without one",
		[](const ScenarioMetrics & m) { return m.fdd_time_s(); }, SummaryFormat::kFixed, 3
	},
	{
		"false_alarms", "", "detections before any failure or of a rotor that did not fail",
		[](const ScenarioMetrics & m) { return static_cast<double>(m.false_alarms()); }, SummaryFormat::kInteger, 0
	},
	{
		"touchdown_speed_m_s", "m/s", "largest speed at a ground contact (a contact over 1.5 m/s is a crash)",
		[](const ScenarioMetrics & m) { return m.max_touchdown_speed_m_s(); }, SummaryFormat::kFixed, 3
	},
	{
		"altitude_drop_m", "m", "largest height below the reference from the first failure on (the altitude lost to it); the landing at the end does not count; 0 without a failure",
		[](const ScenarioMetrics & m) { return m.altitude_drop_m(); }, SummaryFormat::kFixed, 4
	},
	{
		"three_rotor_hover", "", "1 if the flown airframe has a relaxed hover with the first failed rotor lost (sim status: its cone), 0 if none exists (no controller can hold it); 1 without a failure",
		[](const ScenarioMetrics & m) { return flag(m.three_rotor_hover_exists()); }, SummaryFormat::kFlag, 0
	},
	{
		"three_rotor_cone_deg", "deg", "the cone of z_B round the spin axis in that relaxed hover (0: a level spin); null in the summary without a failure or without a relaxed hover",
		[](const ScenarioMetrics & m) { return m.three_rotor_cone_deg(); }, SummaryFormat::kFixed, 1
	},
	{
		"min_clearance_m", "m", "smallest gap between the vehicle's contact sphere (0.15 m) and an obstacle, the ground aside, at 100 Hz; null in the summary when none came within 2 m",
		[](const ScenarioMetrics & m) { return m.min_clearance_m(); }, SummaryFormat::kFixed, 3
	},
	{
		"waypoints_reached", "", "waypoints of the planner's mission reached",
		[](const ScenarioMetrics & m) { return static_cast<double>(m.waypoints_reached()); }, SummaryFormat::kInteger, 0
	},
	{
		"mission_time_s", "s", "from the mission's start to its last waypoint; infinite for expect and null in the summary until then",
		[](const ScenarioMetrics & m) { return m.mission_time_s(); }, SummaryFormat::kFixed, 2
	},
	{
		"estimate_rmse_m", "m", "RMSE of the valid state estimate (vehicle_odometry) against the truth at its instant, the whole flight",
		[](const ScenarioMetrics & m) { return m.estimate_rmse_m(); }, SummaryFormat::kFixed, 4
	},
	{
		"estimate_yaw_rmse_deg", "deg", "RMSE of the valid state estimate's heading against the truth, the whole flight",
		[](const ScenarioMetrics & m) { return m.estimate_yaw_rmse_deg(); }, SummaryFormat::kFixed, 3
	},
	{
		"estimate_invalid", "", "state estimates published invalid after the first valid one (the estimator lost track)",
		[](const ScenarioMetrics & m) { return static_cast<double>(m.estimate_invalid_samples()); }, SummaryFormat::kInteger, 0
	},
	{
		"drift_percent", "%", "the last valid estimate's position error over the distance flown; 0 below 1 m flown",
		[](const ScenarioMetrics & m) { return m.drift_percent(); }, SummaryFormat::kFixed, 3
	},
	{
		"failures", "", "number of injected failures",
		[](const ScenarioMetrics & m) { return static_cast<double>(m.failures().size()); }, SummaryFormat::kRecords, 0
	},
	{
		"detected_rotor", "", "rotor of the first detection, -1 without one",
		[](const ScenarioMetrics & m) { return m.detections().empty() ? -1.0 : m.detections().front().rotor; },
		SummaryFormat::kRecords, 0
	},
	{
		"detected_state", "", "rotor_failure_status state of the first detection: 0 none, 1 motor failed, 2 propeller failed",
		[](const ScenarioMetrics & m) { return m.detections().empty() ? 0.0 : m.detections().front().state; },
		SummaryFormat::kRecords, 0
	},
};

}  // namespace

std::span<const Metric> metric_table()
{
	return kMetrics;
}

const Metric *find_metric(std::string_view name)
{
	for (const Metric &metric : kMetrics) {
		if (metric.name == name) {
			return &metric;
		}
	}

	return nullptr;
}

std::string metric_names()
{
	std::string names;

	for (const Metric &metric : kMetrics) {
		names += names.empty() ? "" : " ";
		names += metric.name;
	}

	return names;
}

}  // namespace rfa::scenario
