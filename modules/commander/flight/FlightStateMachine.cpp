// SPDX-License-Identifier: MIT
#include "FlightStateMachine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <timing/SampleTiming.hpp>

namespace rfa::commander
{

namespace
{

constexpr uint8_t kAllEscs = 0x0F;  // a quadrotor: four ESCs
constexpr double kEndlessLaps = 1e6;

}  // namespace

const char *to_string(ArmingState state)
{
	return state == ArmingState::armed ? "armed" : "disarmed";
}

const char *to_string(NavState state)
{
	switch (state) {
	case NavState::idle: return "idle";

	case NavState::takeoff: return "takeoff";

	case NavState::hold: return "hold";

	case NavState::goto_position: return "goto";

	case NavState::trajectory: return "trajectory";

	case NavState::land: return "land";

	case NavState::mission: return "mission";
	}

	return "?";
}

const char *to_string(FlightPhase phase)
{
	switch (phase) {
	case FlightPhase::landed: return "landed";

	case FlightPhase::takeoff: return "takeoff";

	case FlightPhase::flying: return "flying";

	case FlightPhase::landing: return "landing";
	}

	return "?";
}

const char *to_string(DisarmReason reason)
{
	switch (reason) {
	case DisarmReason::none: return "none";

	case DisarmReason::command: return "command";

	case DisarmReason::landed: return "landed";

	case DisarmReason::crash_tilt: return "crash: tilted over";

	case DisarmReason::crash_ground: return "crash: held on the ground below the reference";
	}

	return "?";
}

const char *to_string(Refusal refusal)
{
	switch (refusal) {
	case Refusal::none: return "";

	case Refusal::no_odometry: return "no valid odometry";

	case Refusal::no_imu: return "no IMU data";

	case Refusal::esc_offline: return "an ESC is offline";

	case Refusal::no_controller: return "no controller running (nmpc publishes no actuator_motors)";

	case Refusal::no_failure_detector: return "no failure detector running (fdd publishes no rotor_failure_status)";

	case Refusal::no_inertial_odometry: return "no inertial odometry running (nothing to land on if the odometry is lost)";

	case Refusal::no_planner: return "no planner running (failure_aware_planner publishes no planner_status)";

	case Refusal::not_armed: return "not armed";

	case Refusal::not_landed: return "not landed";

	case Refusal::bad_argument: return "bad argument";

	case Refusal::already_armed: return "already armed";

	case Refusal::not_flying: return "not flying";
	}

	return "";
}

bool FlightStateMachine::set_settings(const CommanderSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	return true;
}

const trajectory::ReferenceCurve *FlightStateMachine::curve() const
{
	return std::visit([](const auto &c) -> const trajectory::ReferenceCurve * {
		if constexpr (std::is_same_v<std::decay_t<decltype(c)>, std::monostate>) {
			return nullptr;

		} else {
			return &c;
		}
	}, _curve);
}

Eigen::Vector3d FlightStateMachine::reference_position(const VehicleInputs &vehicle, uint64_t now_us) const
{
	const trajectory::ReferenceCurve *c = curve();
	// In a mission the planner's trajectory is flown, not the commander's curve.
	return c == nullptr || _status.nav == NavState::mission ? vehicle.position_m : c->at(curve_time_s(now_us)).position;
}

Refusal FlightStateMachine::prearm_failure(const VehicleInputs &vehicle, uint64_t now_us) const
{
	const uint64_t max_age_us = _settings.prearm_max_age_us;

	if (!vehicle.odometry_valid || !timing::fresh(vehicle.odometry_us, now_us, max_age_us)) {
		return Refusal::no_odometry;
	}

	if (!timing::fresh(vehicle.imu_us, now_us, max_age_us)) {
		return Refusal::no_imu;
	}

	if (!timing::fresh(vehicle.esc_us, now_us, max_age_us) || (vehicle.esc_online_mask & kAllEscs) != kAllEscs) {
		return Refusal::esc_offline;
	}

	if (!timing::fresh(vehicle.controller_us, now_us, max_age_us)) {
		return Refusal::no_controller;
	}

	if (!timing::fresh(vehicle.failure_detector_us, now_us, max_age_us)) {
		return Refusal::no_failure_detector;
	}

	if (!timing::fresh(vehicle.inertial_us, now_us, max_age_us)) {
		return Refusal::no_inertial_odometry;
	}

	return Refusal::none;
}

Refusal FlightStateMachine::handle(const FlightCommand &command, const VehicleInputs &vehicle, uint64_t now_us)
{
	switch (command.type) {
	case FlightCommand::Type::arm: return arm(vehicle, now_us);

	case FlightCommand::Type::disarm: return disarm(command.force);

	case FlightCommand::Type::takeoff: return takeoff(command.altitude_m, vehicle, now_us);

	case FlightCommand::Type::land:
		if (!_status.armed() || _status.phase == FlightPhase::landed) {
			return _status.armed() ? Refusal::not_flying : Refusal::not_armed;
		}

		start_landing(vehicle, now_us);
		return Refusal::none;

	case FlightCommand::Type::hold:
	case FlightCommand::Type::goto_position:
	case FlightCommand::Type::lemniscate:
	case FlightCommand::Type::mission:
		return fly(command, vehicle, now_us);
	}

	return Refusal::bad_argument;
}

Refusal FlightStateMachine::arm(const VehicleInputs &vehicle, uint64_t now_us)
{
	if (_status.armed()) {
		return Refusal::already_armed;
	}

	if (const Refusal failure = prearm_failure(vehicle, now_us); failure != Refusal::none) {
		return failure;
	}

	_status.arming = ArmingState::armed;
	_status.armed_time_us = now_us;
	_status.disarm_reason = DisarmReason::none;
	_status.phase = FlightPhase::landed;
	_yaw_rad = vehicle.yaw_rad;
	// Idle on the ground: the reference sits where the vehicle is.
	follow<trajectory::HoldCurve>(NavState::idle, now_us, vehicle.position_m, _yaw_rad);
	return Refusal::none;
}

Refusal FlightStateMachine::disarm(bool force)
{
	if (!_status.armed()) {
		return Refusal::not_armed;
	}

	if (_status.phase != FlightPhase::landed && !force) {
		return Refusal::not_landed;
	}

	disarm_now(DisarmReason::command);
	return Refusal::none;
}

bool FlightStateMachine::arguments_valid(const FlightCommand &command, const CommanderSettings &settings, std::string *reason)
{
	char text[160];
	const auto fail = [&](int length) {
		if (reason != nullptr && length > 0) {
			*reason = text;
		}

		return false;
	};
	// In float, as the parameters are and as the command message carries the value: 0.1 is within
	// [0.1f, ...], and -360 deg stays within [-2 pi, 2 pi] through the message. NaN fails.
	const auto within = [](double v, double lo, double hi) {
		const float f = static_cast<float>(v);
		return f >= static_cast<float>(lo) && f <= static_cast<float>(hi);
	};
	const CommanderSettings &s = settings;

	switch (command.type) {
	case FlightCommand::Type::takeoff: {
			const double ceiling = std::min(s.takeoff_altitude_max_m, s.max_altitude_m);

			if (!std::isnan(command.altitude_m) && !within(command.altitude_m, s.takeoff_altitude_min_m, ceiling)) {
				return fail(std::snprintf(text, sizeof(text), "takeoff: altitude %g m outside [%g, %g] m (COM_TKO_ALT_MIN, %s)",
							  command.altitude_m, s.takeoff_altitude_min_m, ceiling,
							  ceiling == s.max_altitude_m ? "COM_MAX_ALT" : "COM_TKO_ALT_MAX"));
			}

			return true;
		}

	case FlightCommand::Type::goto_position: {
			const Eigen::Vector3d &t = command.target_m;

			if (!t.allFinite()) {
				return fail(std::snprintf(text, sizeof(text), "goto: the target must be finite"));
			}

			if (!within(t.z(), s.goto_altitude_min_m, s.max_altitude_m)) {
				return fail(std::snprintf(text, sizeof(text), "goto: altitude %g m outside [%g, %g] m (COM_GOTO_ALT_MIN, COM_MAX_ALT)",
							  t.z(), s.goto_altitude_min_m, s.max_altitude_m));
			}

			if (!(t.head<2>().norm() <= s.max_distance_m)) {
				return fail(std::snprintf(text, sizeof(text), "goto: %g m from the origin, beyond the geofence of %g m (COM_MAX_DIST)",
							  t.head<2>().norm(), s.max_distance_m));
			}

			if (!std::isnan(command.yaw_rad) && !within(command.yaw_rad, -2.0 * M_PI, 2.0 * M_PI)) {
				return fail(std::snprintf(text, sizeof(text), "goto: yaw %g deg outside [-360, 360] deg", command.yaw_rad * 180.0 / M_PI));
			}

			return true;
		}

	case FlightCommand::Type::lemniscate: {
			constexpr double kSmallest_m = 0.1;  // a narrower curve is no manoeuvre

			if (!within(command.ax_m, kSmallest_m, s.lemniscate_axy_max_m) || !within(command.ay_m, kSmallest_m, s.lemniscate_axy_max_m)) {
				return fail(std::snprintf(text, sizeof(text), "lemniscate: --ax %g, --ay %g m outside [%g, %g] m (COM_LEM_AXY_MAX)",
							  command.ax_m, command.ay_m, kSmallest_m, s.lemniscate_axy_max_m));
			}

			if (!within(command.az_m, 0.0, s.lemniscate_az_max_m)) {
				return fail(std::snprintf(text, sizeof(text), "lemniscate: --az %g m outside [0, %g] m (COM_LEM_AZ_MAX)", command.az_m,
							  s.lemniscate_az_max_m));
			}

			if (!(command.speed_m_s > 0.0 && command.speed_m_s <= s.lemniscate_speed_max_m_s)) {
				return fail(std::snprintf(text, sizeof(text), "lemniscate: --v %g m/s outside (0, %g] m/s (COM_LEM_VEL_MAX)",
							  command.speed_m_s, s.lemniscate_speed_max_m_s));
			}

			if (!within(command.laps, 0.0, 1e6)) {
				return fail(std::snprintf(text, sizeof(text), "lemniscate: --laps %g outside [0, 1e6] (0: until the next command)",
							  command.laps));
			}

			return true;
		}

	default:
		return true;
	}
}

Refusal FlightStateMachine::takeoff(double altitude_m, const VehicleInputs &vehicle, uint64_t now_us)
{
	const double altitude = std::isfinite(altitude_m) && altitude_m > 0.0 ? altitude_m : _settings.takeoff_altitude_m;

	if (!_status.armed()) {
		return Refusal::not_armed;
	}

	if (_status.phase != FlightPhase::landed) {
		return Refusal::not_landed;
	}

	if (!arguments_valid(FlightCommand::takeoff(altitude), _settings)) {
		return Refusal::bad_argument;
	}

	// Straight up from where the vehicle stands (not from the reference, which may have drifted
	// from it on the ground).
	const Eigen::Vector3d from = vehicle.position_m;
	_takeoff_altitude_m = altitude;
	follow<trajectory::RestToRestCurve>(NavState::takeoff, now_us, from, Eigen::Vector3d(from.x(), from.y(), altitude),
					    _settings.takeoff_speed_m_s, _yaw_rad);
	_status.phase = FlightPhase::takeoff;
	return Refusal::none;
}

Refusal FlightStateMachine::fly(const FlightCommand &command, const VehicleInputs &vehicle, uint64_t now_us)
{
	if (!_status.armed() || _status.phase == FlightPhase::landed) {
		return _status.armed() ? Refusal::not_flying : Refusal::not_armed;
	}

	const Eigen::Vector3d from = reference_position(vehicle, now_us);

	if (command.type == FlightCommand::Type::hold) {
		follow<trajectory::HoldCurve>(NavState::hold, now_us, from, _yaw_rad);

	} else if (command.type == FlightCommand::Type::mission) {
		if (!timing::fresh(vehicle.planner_us, now_us, _settings.planner_timeout_us)) {
			return Refusal::no_planner;
		}

		// The planner's trajectories are flown; this hold is where the vehicle stops if it goes.
		follow<trajectory::HoldCurve>(NavState::mission, now_us, from, _yaw_rad);

	} else if (command.type == FlightCommand::Type::goto_position) {
		if (!arguments_valid(command, _settings)) {
			return Refusal::bad_argument;
		}

		if (std::isfinite(command.yaw_rad)) {
			_yaw_rad = command.yaw_rad;
		}

		follow<trajectory::RestToRestCurve>(NavState::goto_position, now_us, from, command.target_m, _settings.goto_speed_m_s,
						    _yaw_rad);

	} else {
		const double ax = command.ax_m, ay = command.ay_m, az = command.az_m, speed = command.speed_m_s;

		// The curve about the reference must stay inside the geofence too, and above the lowest goto.
		if (!arguments_valid(command, _settings) || from.z() + az > _settings.max_altitude_m
		    || from.z() - az < _settings.goto_altitude_min_m || from.head<2>().norm() + std::max(ax, ay) > _settings.max_distance_m) {
			return Refusal::bad_argument;
		}

		const double laps = command.laps > 0 ? command.laps : kEndlessLaps;
		follow<trajectory::LemniscateCurve>(NavState::trajectory, now_us, from, ax, ay, az, speed, _yaw_rad, laps);
	}

	// A mode command during takeoff or landing ends that phase.
	_status.phase = FlightPhase::flying;
	return Refusal::none;
}

void FlightStateMachine::start_landing(const VehicleInputs &vehicle, uint64_t now_us)
{
	const Eigen::Vector3d from = reference_position(vehicle, now_us);
	// Aim below the ground so that the vehicle settles on it rather than hovering at 0; on the IMU
	// alone deeper, so that a drifted altitude still ends in contact at the descent speed.
	const double depth_m = vehicle.dead_reckoning ? _settings.dead_reckoning_land_depth_m : _settings.land_depth_m;
	follow<trajectory::RestToRestCurve>(NavState::land, now_us, from, Eigen::Vector3d(from.x(), from.y(), -depth_m),
					    _settings.land_speed_m_s, _yaw_rad);
	_status.phase = FlightPhase::landing;
	_on_ground_since_us = 0;
}

void FlightStateMachine::disarm_now(DisarmReason reason)
{
	_status.disarm_reason = reason;
	_status.arming = ArmingState::disarmed;
	_status.phase = FlightPhase::landed;
	_status.nav = NavState::idle;
	_status.armed_time_us = 0;
}

bool FlightStateMachine::crashed(const VehicleInputs &vehicle, uint64_t now_us)
{
	// Tilted over: NaN (no attitude) compares false and resets the timer.
	if (vehicle.tilt_rad > _settings.crash_tilt_rad) {
		_tilted_since_us = _tilted_since_us == 0 ? now_us : _tilted_since_us;

		if (now_us - _tilted_since_us >= _settings.crash_time_us) {
			disarm_now(DisarmReason::crash_tilt);
			return true;
		}

	} else {
		_tilted_since_us = 0;
	}

	// Flying, yet still on the ground while the reference is well above: it came down. Only with
	// the odometry's altitude (a drifted dead-reckoning altitude says nothing about the ground).
	const bool held_down = _status.phase == FlightPhase::flying && !vehicle.dead_reckoning
			       && vehicle.position_m.z() < _settings.touchdown_altitude_m
			       && vehicle.velocity_m_s.norm() < _settings.touchdown_speed_m_s
			       && reference_position(vehicle, now_us).z() - vehicle.position_m.z() > _settings.touchdown_lag_m;

	if (held_down) {
		_held_down_since_us = _held_down_since_us == 0 ? now_us : _held_down_since_us;

		if (now_us - _held_down_since_us >= _settings.crash_time_us) {
			disarm_now(DisarmReason::crash_ground);
			return true;
		}

	} else {
		_held_down_since_us = 0;
	}

	return false;
}

void FlightStateMachine::detect_touchdown(const VehicleInputs &vehicle, uint64_t now_us)
{
	// Slow, and either low or held up by the ground while the reference went on down. The second
	// is what a landing on the IMU alone ends with; the first needs a trustworthy altitude. On the
	// IMU alone only the vertical speed counts: its horizontal drift says nothing about the ground.
	const bool slow = std::abs(vehicle.velocity_m_s.z()) < _settings.touchdown_speed_m_s
			  && (vehicle.dead_reckoning || vehicle.velocity_m_s.head<2>().norm() < _settings.touchdown_horizontal_speed_m_s);
	const bool low = !vehicle.dead_reckoning && vehicle.position_m.z() < _settings.touchdown_altitude_m;
	const bool held_up = reference_position(vehicle, now_us).z() < vehicle.position_m.z() - _settings.touchdown_lag_m;

	if (!(slow && (low || held_up))) {
		_on_ground_since_us = 0;

	} else if (_on_ground_since_us == 0) {
		_on_ground_since_us = now_us;

	} else if (now_us - _on_ground_since_us > _settings.disarm_delay_us) {
		disarm_now(DisarmReason::landed);
	}
}

void FlightStateMachine::update(const VehicleInputs &vehicle, uint64_t now_us)
{
	if (!_status.armed()) {
		_tilted_since_us = 0;
		_held_down_since_us = 0;
		return;
	}

	const bool in_air = _status.phase == FlightPhase::takeoff || _status.phase == FlightPhase::flying;

	if (in_air && (!vehicle.odometry_valid || !timing::fresh(vehicle.odometry_us, now_us, _settings.odometry_timeout_us))) {
		// Failsafe: land from where the reference is, the last trustworthy place.
		start_landing(vehicle, now_us);
		_status.failsafe = true;
		return;
	}

	if (_status.phase != FlightPhase::landed && crashed(vehicle, now_us)) {
		return;
	}

	if (_status.nav == NavState::mission && !timing::fresh(vehicle.planner_us, now_us, _settings.planner_timeout_us)) {
		// The planner went quiet: hold where the vehicle is, on the commander's own reference.
		follow<trajectory::HoldCurve>(NavState::hold, now_us, vehicle.position_m, _yaw_rad);
	}

	if (_status.phase == FlightPhase::takeoff) {
		const trajectory::ReferenceCurve *c = curve();

		if (c != nullptr && curve_time_s(now_us) >= c->duration_s()
		    && std::abs(vehicle.position_m.z() - _takeoff_altitude_m) < _settings.takeoff_tolerance_m) {
			// The takeoff curve holds its end point, so it stays.
			_status.phase = FlightPhase::flying;
			_status.nav = NavState::hold;
		}

	} else if (_status.phase == FlightPhase::landing) {
		detect_touchdown(vehicle, now_us);
	}
}

}  // namespace rfa::commander
