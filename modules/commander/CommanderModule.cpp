// SPDX-License-Identifier: MIT
#include "CommanderModule.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <shell/VehicleCommandClient.hpp>
#include <text/DecimalNumber.hpp>
#include <time/hrt.hpp>
#include <timing/SampleTiming.hpp>

#include <file/RegularFile.hpp>
#include <trajectory/TrajectoryMessage.hpp>
#include <uORB/Publication.hpp>
#include <uORB/topics/planner_mission.hpp>

#include "flight/MissionFile.hpp"

namespace rfa::commander
{

namespace
{

constexpr uint32_t kInterval_us = 20000;        // 50 Hz
constexpr uint64_t kStatusInterval_us = 100000;  // 10 Hz
constexpr uint64_t kWindowRenewal_us = 1000000;  // new 4 s window every second

using Ack = vehicle_command_ack_s;
using Command = vehicle_command_s;

// The library's enums carry the message constants' values.
static_assert(static_cast<uint8_t>(ArmingState::armed) == vehicle_status_s::ARMING_STATE_ARMED);
static_assert(static_cast<uint8_t>(ArmingState::disarmed) == vehicle_status_s::ARMING_STATE_DISARMED);
static_assert(static_cast<uint8_t>(FlightPhase::landed) == vehicle_status_s::PHASE_LANDED);
static_assert(static_cast<uint8_t>(FlightPhase::takeoff) == vehicle_status_s::PHASE_TAKEOFF);
static_assert(static_cast<uint8_t>(FlightPhase::flying) == vehicle_status_s::PHASE_FLYING);
static_assert(static_cast<uint8_t>(FlightPhase::landing) == vehicle_status_s::PHASE_LANDING);
static_assert(static_cast<uint8_t>(NavState::idle) == vehicle_status_s::NAV_STATE_IDLE);
static_assert(static_cast<uint8_t>(NavState::takeoff) == vehicle_status_s::NAV_STATE_TAKEOFF);
static_assert(static_cast<uint8_t>(NavState::hold) == vehicle_status_s::NAV_STATE_HOLD);
static_assert(static_cast<uint8_t>(NavState::goto_position) == vehicle_status_s::NAV_STATE_GOTO);
static_assert(static_cast<uint8_t>(NavState::trajectory) == vehicle_status_s::NAV_STATE_TRAJECTORY);
static_assert(static_cast<uint8_t>(NavState::land) == vehicle_status_s::NAV_STATE_LAND);
static_assert(static_cast<uint8_t>(NavState::mission) == vehicle_status_s::NAV_STATE_MISSION);
static_assert(static_cast<uint8_t>(Refusal::none) == Ack::REASON_NONE);
static_assert(static_cast<uint8_t>(Refusal::no_odometry) == Ack::REASON_NO_ODOMETRY);
static_assert(static_cast<uint8_t>(Refusal::no_imu) == Ack::REASON_NO_IMU);
static_assert(static_cast<uint8_t>(Refusal::esc_offline) == Ack::REASON_ESC_OFFLINE);
static_assert(static_cast<uint8_t>(Refusal::not_armed) == Ack::REASON_NOT_ARMED);
static_assert(static_cast<uint8_t>(Refusal::not_landed) == Ack::REASON_NOT_LANDED);
static_assert(static_cast<uint8_t>(Refusal::bad_argument) == Ack::REASON_BAD_ARGUMENT);
static_assert(static_cast<uint8_t>(Refusal::already_armed) == Ack::REASON_ALREADY_ARMED);
static_assert(static_cast<uint8_t>(Refusal::not_flying) == Ack::REASON_NOT_FLYING);
static_assert(static_cast<uint8_t>(Refusal::no_controller) == Ack::REASON_NO_CONTROLLER);
static_assert(static_cast<uint8_t>(Refusal::no_failure_detector) == Ack::REASON_NO_FAILURE_DETECTOR);
static_assert(static_cast<uint8_t>(Refusal::no_inertial_odometry) == Ack::REASON_NO_INERTIAL_ODOMETRY);
static_assert(static_cast<uint8_t>(Refusal::no_planner) == Ack::REASON_NO_PLANNER);

/// The COM_* parameters as settings (milliseconds and seconds to microseconds).
CommanderSettings settings_from_params()
{
	using params::ParamId;
	auto ms_to_us = [](int32_t ms) { return ms > 0 ? static_cast<uint64_t>(ms) * 1000 : 0; };
	const float disarm_delay_s = param_get<ParamId::COM_DISARM_LAND>();

	CommanderSettings s;
	s.takeoff_altitude_m = param_get<ParamId::COM_TKO_ALT>();
	s.takeoff_altitude_min_m = param_get<ParamId::COM_TKO_ALT_MIN>();
	s.takeoff_altitude_max_m = param_get<ParamId::COM_TKO_ALT_MAX>();
	s.takeoff_speed_m_s = param_get<ParamId::COM_TKO_SPEED>();
	s.takeoff_tolerance_m = param_get<ParamId::COM_TKO_ALT_TOL>();
	s.land_speed_m_s = param_get<ParamId::COM_LAND_SPEED>();
	s.land_depth_m = param_get<ParamId::COM_LAND_DEPTH>();
	s.touchdown_altitude_m = param_get<ParamId::COM_TD_ALT_MAX>();
	s.touchdown_speed_m_s = param_get<ParamId::COM_TD_VEL_MAX>();
	s.touchdown_horizontal_speed_m_s = param_get<ParamId::COM_TD_XY_MAX>();
	s.touchdown_lag_m = param_get<ParamId::COM_TD_LAG>();
	s.dead_reckoning_land_depth_m = param_get<ParamId::COM_DR_LAND_DEP>();
	s.crash_tilt_rad = param_get<ParamId::COM_CRASH_TILT>() * M_PI / 180.0;
	s.crash_time_us = ms_to_us(param_get<ParamId::COM_CRASH_TIME>());
	s.disarm_delay_us = disarm_delay_s > 0.f ? static_cast<uint64_t>(std::llround(disarm_delay_s * 1e6)) : 0;
	s.goto_speed_m_s = param_get<ParamId::COM_MAX_VEL>();
	s.goto_altitude_min_m = param_get<ParamId::COM_GOTO_ALT_MIN>();
	s.lemniscate_speed_max_m_s = param_get<ParamId::COM_LEM_VEL_MAX>();
	s.lemniscate_axy_max_m = param_get<ParamId::COM_LEM_AXY_MAX>();
	s.lemniscate_az_max_m = param_get<ParamId::COM_LEM_AZ_MAX>();
	s.max_altitude_m = param_get<ParamId::COM_MAX_ALT>();
	s.max_distance_m = param_get<ParamId::COM_MAX_DIST>();
	s.prearm_max_age_us = ms_to_us(param_get<ParamId::COM_ARM_MAXAGE>());
	s.odometry_timeout_us = ms_to_us(param_get<ParamId::COM_ODOM_TOUT>());
	s.planner_timeout_us = ms_to_us(param_get<ParamId::COM_PLAN_TOUT>());
	return s;
}

/// The library's command for a vehicle_command; false for commands that are not the commander's.
bool decode(const Command &command, FlightCommand &out)
{
	switch (command.command) {
	case Command::VEHICLE_CMD_COMPONENT_ARM_DISARM:
		out = command.param1 > 0.5f ? FlightCommand::arm() : FlightCommand::disarm(command.param2 >= 0.5f);
		return true;

	case Command::VEHICLE_CMD_NAV_TAKEOFF:
		out = FlightCommand::takeoff(command.param7);
		return true;

	case Command::VEHICLE_CMD_NAV_LAND:
		out = FlightCommand::land();
		return true;

	case Command::VEHICLE_CMD_NAV_HOLD:
		out = FlightCommand::hold();
		return true;

	case Command::VEHICLE_CMD_NAV_GOTO:
		out = FlightCommand::go_to(Eigen::Vector3d(command.param5, command.param6, command.param7), command.param4);
		return true;

	case Command::VEHICLE_CMD_NAV_LEMNISCATE:
		out = FlightCommand::lemniscate(command.param1, command.param2, command.param3, command.param4, command.param5);
		return true;

	case Command::VEHICLE_CMD_NAV_MISSION:
		out = FlightCommand::mission();
		return true;
	}

	return false;  // the simulator and others answer their own commands
}

bool parse_double(const std::string &text, double &out)
{
	return parse_decimal(text, out);
}

}  // namespace

CommanderModule::CommanderModule() : ScheduledWorkItem("commander", wq_configurations::nav_and_controllers) {}

CommanderModule::~CommanderModule()
{
	stop();
}

int CommanderModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[commander] start takes no options");
		return kCommandUsage;
	}

	const CommanderSettings settings = settings_from_params();
	std::string reason;

	if (!settings.valid(&reason)) {
		console.error("[commander] parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	_machine = FlightStateMachine(settings);
	_published_curve_generation = _machine.curve_generation();
	{
		std::lock_guard<std::mutex> lock(_rejection_mutex);
		_rejection[0] = '\0';
		_rejection_current = false;
	}

	_ack_pub.advertise();
	_trajectory_pub.advertise();
	_status_pub.advertise();
	_log_pub.advertise();
	_command_sub.subscribe();
	_parameter_update_sub.subscribe();  // from here on: start() has read the current values
	_status = vehicle_status_s{};
	_status.arming_state = vehicle_status_s::ARMING_STATE_DISARMED;
	_status.flight_phase = vehicle_status_s::PHASE_LANDED;
	_status.nav_state = vehicle_status_s::NAV_STATE_IDLE;
	publish_status(hrt_absolute_time(), true);
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

void CommanderModule::stop()
{
	ScheduleClear();
	deinit();
}

void CommanderModule::apply_parameter_change(uint64_t now)
{
	const CommanderSettings settings = settings_from_params();
	std::string reason;

	if (settings.valid(&reason)) {
		_machine.set_settings(settings);
		std::lock_guard<std::mutex> lock(_rejection_mutex);
		_rejection_current = false;
		return;
	}

	log_message_s message{};
	message.timestamp = now;
	message.severity = log_message_s::LEVEL_WARNING;
	std::snprintf(message.text, sizeof(message.text), "commander: parameter change rejected: %s; previous settings kept",
		      reason.c_str());
	{
		std::lock_guard<std::mutex> lock(_rejection_mutex);
		std::snprintf(_rejection, sizeof(_rejection), "%s", reason.c_str());
		_rejection_current = true;
	}
	_log_pub.publish(message);
}

VehicleInputs CommanderModule::vehicle_inputs(uint64_t now_us) const
{
	VehicleInputs v;
	v.odometry_us = _odometry.timestamp;
	v.odometry_valid = _odometry.valid;
	// Past the odometry timeout the state is the IMU dead reckoning, while that is valid.
	const bool odometry_fresh = _odometry.valid && timing::fresh(_odometry.timestamp, now_us, _machine.settings().odometry_timeout_us);
	v.dead_reckoning = !odometry_fresh && _inertial.valid
			   && timing::fresh(_inertial.timestamp, now_us, _machine.settings().odometry_timeout_us);
	const vehicle_odometry_s &o = v.dead_reckoning ? _inertial : _odometry;
	v.position_m = Eigen::Vector3d(o.position_m[0], o.position_m[1], o.position_m[2]);
	v.velocity_m_s = Eigen::Vector3d(o.velocity_m_s[0], o.velocity_m_s[1], o.velocity_m_s[2]);
	v.yaw_rad = std::atan2(2.0 * (o.q[0] * o.q[3] + o.q[1] * o.q[2]), 1.0 - 2.0 * (o.q[2] * o.q[2] + o.q[3] * o.q[3]));
	// Body z in the world: its z component is 1 - 2 (qx^2 + qy^2) for a unit quaternion.
	const double norm2 = static_cast<double>(o.q[0]) * o.q[0] + o.q[1] * o.q[1] + o.q[2] * o.q[2] + o.q[3] * o.q[3];
	const double cos_tilt = norm2 > 0.25 ? 1.0 - 2.0 * (o.q[1] * o.q[1] + o.q[2] * o.q[2]) / norm2 : std::nan("");
	v.tilt_rad = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
	v.imu_us = _imu.timestamp;
	v.esc_us = _esc.timestamp;
	v.esc_online_mask = _esc.online_mask;
	v.controller_us = _motors.timestamp;
	v.failure_detector_us = _failure.timestamp;
	v.inertial_us = _inertial.timestamp;
	v.planner_us = _planner.timestamp;
	return v;
}

void CommanderModule::handle_command(const Command &command, const VehicleInputs &vehicle, uint64_t now)
{
	FlightCommand flight_command;

	if (!decode(command, flight_command)) {
		return;
	}

	const Refusal refusal = _machine.handle(flight_command, vehicle, now);
	Ack ack{};
	ack.timestamp = now;
	ack.command = command.command;
	ack.command_sequence = command.sequence;
	ack.result = refusal == Refusal::none ? Ack::RESULT_ACCEPTED : Ack::RESULT_DENIED;
	ack.reason = static_cast<uint8_t>(refusal);
	_ack_pub.publish(ack);
}

void CommanderModule::report_events(const VehicleInputs &vehicle, uint64_t now)
{
	const FlightStatus &flight = _machine.status();
	log_message_s message{};
	message.timestamp = now;

	if (flight.failsafe && !_reported_failsafe) {
		message.severity = log_message_s::LEVEL_WARNING;
		std::snprintf(message.text, sizeof(message.text), "commander: odometry lost, landing %s",
			      vehicle.dead_reckoning ? "on the IMU dead reckoning" : "without a state estimate");
		_log_pub.publish(message);
	}

	if (flight.disarm_reason != _reported_disarm && flight.disarm_reason != DisarmReason::none) {
		const bool crash = flight.disarm_reason == DisarmReason::crash_tilt || flight.disarm_reason == DisarmReason::crash_ground;
		message.severity = crash ? log_message_s::LEVEL_ERROR : log_message_s::LEVEL_INFO;
		std::snprintf(message.text, sizeof(message.text), "commander: disarmed (%s)", to_string(flight.disarm_reason));
		_log_pub.publish(message);
	}

	_reported_failsafe = flight.failsafe;
	_reported_disarm = flight.disarm_reason;
}

void CommanderModule::publish_trajectory(uint64_t now)
{
	const trajectory::ReferenceCurve *curve = _machine.curve();
	const bool changed = _machine.curve_generation() != _published_curve_generation;

	// In a mission the planner publishes the trajectory.
	if (curve == nullptr || _machine.status().nav == NavState::mission || (!changed && now < _last_trajectory_us + kWindowRenewal_us)) {
		return;
	}

	const double t0_s = (now - _machine.curve_start_us()) * 1e-6;
	const trajectory::PolynomialTrajectory window = trajectory::fit_window(*curve, t0_s, now);
	_trajectory_pub.publish(trajectory::to_message(window, now));
	_last_trajectory_us = now;
	_published_curve_generation = _machine.curve_generation();
}

void CommanderModule::publish_status(uint64_t now, bool force)
{
	const FlightStatus &flight = _machine.status();
	_status.arming_state = static_cast<uint8_t>(flight.arming);
	_status.nav_state = static_cast<uint8_t>(flight.nav);
	_status.flight_phase = static_cast<uint8_t>(flight.phase);
	_status.failsafe = flight.failsafe;
	_status.disarm_reason = static_cast<uint8_t>(flight.disarm_reason);
	_status.armed_time_us = flight.armed_time_us;
	const bool changed = _status.arming_state != _published.arming_state || _status.flight_phase != _published.flight_phase
			     || _status.nav_state != _published.nav_state || _status.failsafe != _published.failsafe;

	if (force || changed || now >= _last_status_us + kStatusInterval_us) {
		_status.timestamp = now;
		_status_pub.publish(_status);
		_published = _status;
		_last_status_us = now;
	}
}

void CommanderModule::Run()
{
	const uint64_t now = hrt_absolute_time();
	_odometry_sub.copy(_odometry);
	_inertial_sub.copy(_inertial);
	_imu_sub.copy(_imu);
	_motors_sub.copy(_motors);
	_failure_sub.copy(_failure);
	_esc_sub.copy(_esc);
	_planner_sub.copy(_planner);

	if (_parameter_update_sub.updated()) {
		parameter_update_s update{};
		_parameter_update_sub.copy(update);
		apply_parameter_change(now);
	}

	const VehicleInputs vehicle = vehicle_inputs(now);
	vehicle_command_s command{};

	while (_command_sub.update(command)) {
		handle_command(command, vehicle, now);
	}

	_machine.update(vehicle, now);
	report_events(vehicle, now);
	publish_trajectory(now);
	publish_status(now, false);
}

int CommanderModule::status(Console &console)
{
	vehicle_status_s s{};
	_status_sub.copy(s);
	console.print("%s, phase %s, mode %s%s\n", to_string(static_cast<ArmingState>(s.arming_state)),
		      to_string(static_cast<FlightPhase>(s.flight_phase)), to_string(static_cast<NavState>(s.nav_state)),
		      s.failsafe ? ", FAILSAFE" : "");

	if (s.disarm_reason != vehicle_status_s::DISARM_REASON_NONE) {
		console.print("last disarm: %s\n", to_string(static_cast<DisarmReason>(s.disarm_reason)));
	}
	char rejection[sizeof(_rejection)];
	bool current = false;
	{
		std::lock_guard<std::mutex> lock(_rejection_mutex);
		std::memcpy(rejection, _rejection, sizeof(rejection));
		current = _rejection_current;
	}

	if (rejection[0] != '\0') {
		console.print("last parameter change rejected: %s (%s)\n", rejection,
			      current ? "previous settings in use" : "since superseded by a valid change");
	}

	return kCommandOk;
}

bool CommanderModule::arguments_valid(const FlightCommand &command, Console &console)
{
	std::string reason;

	if (FlightStateMachine::arguments_valid(command, settings_from_params(), &reason)) {
		return true;
	}

	console.error("[commander] %s", reason.c_str());
	return false;
}

int CommanderModule::custom_command(const CommandArgs &args, Console &console)
{
	Command command{};
	const std::string &verb = args[0];
	auto number = [&](size_t i, double fallback, double &out) {
		return i >= args.size() ? (out = fallback, true) : parse_double(args[i], out);
	};

	if (verb == "arm" && args.size() == 1) {
		command.command = Command::VEHICLE_CMD_COMPONENT_ARM_DISARM;
		command.param1 = 1.f;

	} else if (verb == "disarm" && (args.size() == 1 || (args.size() == 2 && args[1] == "-f"))) {
		command.command = Command::VEHICLE_CMD_COMPONENT_ARM_DISARM;
		command.param2 = args.size() == 2 ? 1.f : 0.f;

	} else if (verb == "takeoff" && args.size() <= 2) {
		double altitude = 0.0;

		if (!number(1, NAN, altitude)) {
			console.error("[commander] takeoff [ALTITUDE_M]");
			return kCommandUsage;
		}

		if (!arguments_valid(FlightCommand::takeoff(altitude), console)) {
			return kCommandUsage;
		}

		altitude = std::isnan(altitude) ? 0.0 : altitude;  // 0 on the bus: COM_TKO_ALT

		command.command = Command::VEHICLE_CMD_NAV_TAKEOFF;
		command.param7 = static_cast<float>(altitude);

	} else if ((verb == "land" || verb == "hold") && args.size() == 1) {
		command.command = verb == "land" ? Command::VEHICLE_CMD_NAV_LAND : Command::VEHICLE_CMD_NAV_HOLD;

	} else if (verb == "goto" && (args.size() == 4 || args.size() == 5)) {
		double x, y, z, yaw_deg;

		if (!number(1, 0, x) || !number(2, 0, y) || !number(3, 0, z) || !number(4, NAN, yaw_deg)) {
			console.error("[commander] goto X Y Z [YAW_DEG] (metres, degrees)");
			return kCommandUsage;
		}

		if (!arguments_valid(FlightCommand::go_to(Eigen::Vector3d(x, y, z), yaw_deg * M_PI / 180.0), console)) {
			return kCommandUsage;
		}

		command.command = Command::VEHICLE_CMD_NAV_GOTO;
		command.param5 = x;
		command.param6 = y;
		command.param7 = static_cast<float>(z);
		command.param4 = static_cast<float>(yaw_deg * M_PI / 180.0);

	} else if (verb == "lemniscate") {
		double ax = 3.0, ay = 1.5, az = 0.5, speed = 1.0, laps = 0.0;

		for (size_t i = 1; i < args.size(); i += 2) {
			double value = 0.0;
			const bool ok = i + 1 < args.size() && parse_double(args[i + 1], value);
			double *target = args[i] == "--ax" ? &ax : args[i] == "--ay" ? &ay : args[i] == "--az" ? &az
					 : args[i] == "--v" ? &speed : args[i] == "--laps" ? &laps : nullptr;

			if (!ok || target == nullptr) {
				console.error("[commander] lemniscate [--ax M] [--ay M] [--az M] [--v M_S] [--laps N]");
				return kCommandUsage;
			}

			*target = value;
		}

		if (!arguments_valid(FlightCommand::lemniscate(ax, ay, az, speed, laps), console)) {
			return kCommandUsage;
		}

		command.command = Command::VEHICLE_CMD_NAV_LEMNISCATE;
		command.param1 = static_cast<float>(ax);
		command.param2 = static_cast<float>(ay);
		command.param3 = static_cast<float>(az);
		command.param4 = static_cast<float>(speed);
		command.param5 = laps;

	} else if (verb == "goal" && args.size() == 4) {
		double x, y, z;

		if (!number(1, 0, x) || !number(2, 0, y) || !number(3, 0, z)) {
			console.error("[commander] goal X Y Z (metres)");
			return kCommandUsage;
		}

		return fly_mission({Eigen::Vector3d(x, y, z)}, console);

	} else if (verb == "mission" && args.size() == 2) {
		std::string text, error;
		std::vector<Eigen::Vector3d> waypoints;

		if (!read_regular_file(args[1], kMaxShellFileBytes, text, error) || !parse_mission(text, waypoints, error)) {
			console.error("[commander] mission %s: %s", args[1].c_str(), error.c_str());
			return kCommandUsage;
		}

		return fly_mission(waypoints, console);

	} else {
		console.error("[commander] unknown or malformed command '%s' (try 'commander help')", verb.c_str());
		return kCommandUsage;
	}

	Ack ack{};

	if (!send_vehicle_command(command, ack)) {
		console.error("[commander] no answer (is time running?)");
		return kCommandFailed;
	}

	if (ack.result != Ack::RESULT_ACCEPTED) {
		console.error("[commander] %s refused: %s", verb.c_str(), to_string(static_cast<Refusal>(ack.reason)));
		return kCommandFailed;
	}

	return kCommandOk;
}

int CommanderModule::fly_mission(const std::vector<Eigen::Vector3d> &waypoints, Console &console)
{
	for (size_t i = 0; i < waypoints.size(); i++) {
		if (!arguments_valid(FlightCommand::go_to(waypoints[i]), console)) {
			console.error("[commander] waypoint %zu refused", i + 1);
			return kCommandUsage;
		}
	}

	// Shell clients run concurrently: the id is atomic, the publication advertised once.
	static std::atomic<uint32_t> next_id{0};
	static uORB::Publication<planner_mission_s> mission_pub{topic::planner_mission};
	[[maybe_unused]] static const bool advertised = mission_pub.advertise();
	planner_mission_s mission{};
	mission.timestamp = hrt_absolute_time();
	mission.mission_id = next_id.fetch_add(1, std::memory_order_relaxed) + 1;
	mission.waypoint_count = static_cast<uint8_t>(waypoints.size());

	for (size_t i = 0; i < waypoints.size(); i++) {
		mission.x_m[i] = static_cast<float>(waypoints[i].x());
		mission.y_m[i] = static_cast<float>(waypoints[i].y());
		mission.z_m[i] = static_cast<float>(waypoints[i].z());
	}

	mission_pub.publish(mission);

	// The planner checks the waypoints against its map first, then the commander switches mode.
	Command check{};
	check.command = Command::VEHICLE_CMD_MISSION_CHECK;
	check.param1 = static_cast<float>(mission.mission_id);
	Ack ack{};

	if (!send_vehicle_command(check, ack)) {
		console.error("[commander] the planner does not answer (is failure_aware_planner running?)");
		return kCommandFailed;
	}

	if (ack.result != Ack::RESULT_ACCEPTED) {
		if (ack.reason == Ack::REASON_WAYPOINT_BLOCKED && ack.result_param1 >= 0 && static_cast<size_t>(ack.result_param1) < waypoints.size()) {
			const Eigen::Vector3d &w = waypoints[static_cast<size_t>(ack.result_param1)];
			console.error("[commander] waypoint %d (%.2f, %.2f, %.2f) refused by the planner: inside an obstacle or within its clearance",
				      ack.result_param1 + 1, w.x(), w.y(), w.z());
		} else {
			console.error("[commander] the planner refused the mission (reason %u)", ack.reason);
		}

		return kCommandFailed;
	}

	Command start{};
	start.command = Command::VEHICLE_CMD_NAV_MISSION;
	start.param1 = static_cast<float>(mission.mission_id);

	if (!send_vehicle_command(start, ack)) {
		console.error("[commander] no answer (is time running?)");
		return kCommandFailed;
	}

	if (ack.result != Ack::RESULT_ACCEPTED) {
		console.error("[commander] mission refused: %s", to_string(static_cast<Refusal>(ack.reason)));
		return kCommandFailed;
	}

	console.print("mission %u: %zu waypoint%s, flown by the planner\n", mission.mission_id, waypoints.size(), waypoints.size() == 1 ? "" : "s");
	return kCommandOk;
}

}  // namespace rfa::commander

namespace rfa
{

void rfa_register_commander(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"arm", "", "arm after the pre-arm checks (odometry, IMU, ESCs)"},
		{"disarm", "[-f]", "disarm when landed (-f: at once)"},
		{"takeoff", "[ALTITUDE_M]", "climb to ALTITUDE_M (COM_TKO_ALT)"},
		{"land", "", "descend and disarm on the ground"},
		{"hold", "", "stay where the reference is"},
		{"goto", "X Y Z [YAW_DEG]", "fly to a point (COM_MAX_VEL)"},
		{"lemniscate", "[--ax 3] [--ay 1.5] [--az 0.5] [--v 1.0] [--laps N]", "the paper's figure-eight around here"},
		{"goal", "X Y Z", "fly to a point by the planner, around the obstacles it sees"},
		{"mission", "FILE", "fly FILE's waypoints (one X Y Z per line) by the planner"},
	};
	registry.add(ModuleDescriptor{.command = "commander",
		.description = "arming, flight phases, modes and failsafes",
		.custom_commands = kUsage,
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<commander::CommanderModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
