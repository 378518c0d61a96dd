// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <trajectory/PolynomialTrajectory.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/planner_status.hpp>
#include <uORB/topics/logger_status.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/sim_vehicle.hpp>
#include <uORB/topics/simulator_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>

#include <metrics/ScenarioMetrics.hpp>

namespace rfa::scenario
{

/// Everything the scenario observes while time steps: feeds the metrics from the bus after each
/// lockstep step, and answers the conditions of `wait_until`.
class Observer
{
public:
	/// Reads what the last step published.
	void step();

	/// Value of a named quantity of `wait_until` (time altitude x y z speed spin error); false if unknown.
	bool quantity(const std::string &name, double &value) const;

	/// A state of `wait_until` (armed disarmed landed flying crashed); false if unknown.
	bool keyword(const std::string &name, bool &value) const;

	ScenarioMetrics metrics;
	std::string log_file;   ///< the logger's current file, empty before it writes one
	std::string log_error;  ///< the logger's first failure to create or write a file, empty if none

private:
	uORB::Subscription<trajectory_s> _trajectory_sub{topic::trajectory};
	uORB::Subscription<vehicle_status_s> _vehicle_status_sub{topic::vehicle_status};
	uORB::Subscription<simulator_status_s> _simulator_sub{topic::simulator_status};
	uORB::Subscription<sim_vehicle_s> _sim_vehicle_sub{topic::sim_vehicle};
	uORB::Subscription<vehicle_odometry_s> _truth_sub{topic::vehicle_odometry_groundtruth};
	uORB::Subscription<vehicle_odometry_s> _estimate_sub{topic::vehicle_odometry};
	uORB::Subscription<rotor_failure_status_s> _failure_sub{topic::rotor_failure_status};
	uORB::Subscription<logger_status_s> _logger_sub{topic::logger_status};
	uORB::Subscription<planner_status_s> _planner_sub{topic::planner_status};
	planner_status_s _planner{};
	std::array<uint8_t, 4> _detected_state{};
	trajectory::PolynomialTrajectory _trajectory{};
	bool _have_trajectory{false};
	vehicle_status_s _vehicle_status{};
	simulator_status_s _simulator{};
	vehicle_odometry_s _truth{};
	/// The recent truth, to compare an estimate with the truth at its own instant.
	std::array<vehicle_odometry_s, 128> _truth_history{};
	size_t _truth_next{0};
	uint32_t _failures_seen{0};
};

}  // namespace rfa::scenario
