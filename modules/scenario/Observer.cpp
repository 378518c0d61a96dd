// SPDX-License-Identifier: MIT
#include "Observer.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include <time/hrt.hpp>
#include <trajectory/TrajectoryMessage.hpp>

namespace rfa::scenario
{

namespace
{

const char *unit_name(uint8_t unit)
{
	return unit == 2 ? "propeller" : "motor";
}

const char *type_name(uint8_t type)
{
	const char *names[] = {"ok", "off", "freewheel", "jam", "partial"};
	return type < 5 ? names[type] : "?";
}

}  // namespace

void Observer::step()
{
	trajectory_s message{};

	if (_trajectory_sub.update(message)) {
		_have_trajectory = trajectory::from_message(message, _trajectory) || _have_trajectory;
	}

	_vehicle_status_sub.copy(_vehicle_status);
	simulator_status_s status{};

	while (_simulator_sub.update(status)) {
		_simulator = status;

		if (status.failures_injected > _failures_seen) {
			_failures_seen = status.failures_injected;
			metrics.failure({status.last_failure_time_s, unit_name(status.last_failure_unit),
					 type_name(status.last_failure_type), status.last_failure_rotor});
			sim_vehicle_s vehicle{};

			if (_failures_seen == 1 && _sim_vehicle_sub.copy(vehicle) && status.last_failure_rotor < 4) {
				metrics.three_rotor_hover(vehicle.three_rotor_cone_rad[status.last_failure_rotor]);
			}
		}

		metrics.touchdown(status.impact_speed_m_s);
		metrics.clearance(status.obstacle_clearance_m);

		if (status.contact == simulator_status_s::CONTACT_CRASHED && !metrics.crashed()) {
			metrics.crash(status.crash_reason == simulator_status_s::CRASH_OBSTACLE);
		}
	}

	if (_planner_sub.update(_planner)) {
		metrics.mission(_planner.waypoints_reached, _planner.mission_time_s);
	}

	logger_status_s logger{};

	if (_logger_sub.update(logger)) {
		logger.file[sizeof(logger.file) - 1] = '\0';
		logger.error[sizeof(logger.error) - 1] = '\0';
		log_file = logger.file;

		if (log_error.empty()) {
			log_error = logger.error;  // the first one: a later file does not undo it
		}
	}

	rotor_failure_status_s detection{};

	while (_failure_sub.update(detection)) {
		for (int i = 0; i < 4; i++) {
			const bool failed = detection.state[i] == rotor_failure_status_s::STATE_MOTOR_FAILED
					    || detection.state[i] == rotor_failure_status_s::STATE_PROPELLER_FAILED;

			if (failed && (_detected_state[i] != detection.state[i])) {
				// The first report of a rotor counts for the time; a later re-typing counts for the type.
				const bool first = _detected_state[i] == rotor_failure_status_s::STATE_OK;
				_detected_state[i] = detection.state[i];
				metrics.detection({detection.detection_time_us[i] * 1e-6, i, detection.state[i], detection.detector[i]}, first);
			}
		}
	}

	vehicle_odometry_s truth{};

	while (_truth_sub.update(truth)) {
		_truth = truth;
		_truth_history[_truth_next++ % _truth_history.size()] = truth;
		const Eigen::Vector3d position(truth.position_m[0], truth.position_m[1], truth.position_m[2]);
		const Eigen::Vector3d reference = _have_trajectory ? _trajectory.evaluate(truth.timestamp).position : position;
		const bool landing = _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDING
				     || _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDED;
		metrics.sample(truth.timestamp * 1e-6, position, reference, truth.angular_velocity_rad_s[2], landing);
	}

	vehicle_odometry_s estimate{};
	auto yaw_of = [](const vehicle_odometry_s &o) {
		return std::atan2(2.0 * (o.q[0] * o.q[3] + o.q[1] * o.q[2]), 1.0 - 2.0 * (o.q[2] * o.q[2] + o.q[3] * o.q[3]));
	};
	auto position_of = [](const vehicle_odometry_s &o) { return Eigen::Vector3d(o.position_m[0], o.position_m[1], o.position_m[2]); };

	while (_estimate_sub.update(estimate)) {
		// The truth sample nearest the estimate's instant.
		const vehicle_odometry_s *nearest = nullptr;

		for (const vehicle_odometry_s &t : _truth_history) {
			const auto distance = [&](const vehicle_odometry_s &o) {
				return o.timestamp > estimate.timestamp_sample ? o.timestamp - estimate.timestamp_sample : estimate.timestamp_sample - o.timestamp;
			};

			if (t.timestamp != 0 && (nearest == nullptr || distance(t) < distance(*nearest))) {
				nearest = &t;
			}
		}

		if (nearest != nullptr) {
			// The truth carried to the estimate's instant by its own velocity and yaw rate (the truth
			// comes at 250 Hz: 2 ms apart at 11 rad/s would be 1.3 deg of yaw).
			const double dt_s = (static_cast<double>(estimate.timestamp_sample) - static_cast<double>(nearest->timestamp)) * 1e-6;
			const Eigen::Vector3d velocity(nearest->velocity_m_s[0], nearest->velocity_m_s[1], nearest->velocity_m_s[2]);
			const Eigen::Quaterniond q(nearest->q[0], nearest->q[1], nearest->q[2], nearest->q[3]);
			const Eigen::Vector3d rate_world =
				q * Eigen::Vector3d(nearest->angular_velocity_rad_s[0], nearest->angular_velocity_rad_s[1], nearest->angular_velocity_rad_s[2]);
			metrics.estimate(position_of(estimate), yaw_of(estimate), position_of(*nearest) + velocity * dt_s,
					 yaw_of(*nearest) + rate_world.z() * dt_s, estimate.valid);
		}
	}
}

bool Observer::quantity(const std::string &name, double &value) const
{
	const vehicle_odometry_s &t = _truth;

	if (name == "time") { value = hrt_absolute_time() * 1e-6; }

	else if (name == "altitude" || name == "z") { value = t.position_m[2]; }

	else if (name == "x") { value = t.position_m[0]; }

	else if (name == "y") { value = t.position_m[1]; }

	else if (name == "speed") { value = std::hypot(t.velocity_m_s[0], t.velocity_m_s[1], t.velocity_m_s[2]); }

	else if (name == "spin") { value = std::abs(t.angular_velocity_rad_s[2]); }

	else if (name == "error") { value = metrics.current_error_m(); }

	else if (name == "waypoints") { value = _planner.waypoints_reached; }

	else { return false; }

	return true;
}

bool Observer::keyword(const std::string &name, bool &value) const
{
	const bool armed = _vehicle_status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;

	if (name == "armed") { value = armed; }

	else if (name == "disarmed") { value = !armed; }

	else if (name == "landed") { value = _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDED; }

	else if (name == "flying") { value = _vehicle_status.flight_phase == vehicle_status_s::PHASE_FLYING; }

	else if (name == "crashed") { value = metrics.crashed(); }

	else if (name == "mission_complete") { value = _planner.state == planner_status_s::STATE_COMPLETE; }

	else { return false; }

	return true;
}

}  // namespace rfa::scenario
