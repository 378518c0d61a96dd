// SPDX-License-Identifier: MIT
#include "CommanderModule.hpp"

#include <cmath>
#include <cstdlib>

#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <shell/VehicleCommandClient.hpp>
#include <time/hrt.hpp>

#include <trajectory/TrajectoryMessage.hpp>

namespace rfa::commander
{

namespace
{

constexpr uint32_t kInterval_us = 20000;        // 50 Hz
constexpr uint64_t kStatusInterval_us = 100000;  // 10 Hz
constexpr uint64_t kWindowRenewal_us = 1000000;  // new 4 s window every second
constexpr uint64_t kFresh_us = 100000;           // pre-arm: data younger than this

using Ack = vehicle_command_ack_s;
using Command = vehicle_command_s;

const char *reason_text(uint8_t reason)
{
	switch (reason) {
	case Ack::REASON_NO_ODOMETRY: return "no valid odometry";

	case Ack::REASON_NO_IMU: return "no IMU data";

	case Ack::REASON_ESC_OFFLINE: return "an ESC is offline";

	case Ack::REASON_NOT_ARMED: return "not armed";

	case Ack::REASON_NOT_LANDED: return "not landed";

	case Ack::REASON_BAD_ARGUMENT: return "bad argument";

	case Ack::REASON_ALREADY_ARMED: return "already armed";

	case Ack::REASON_NOT_FLYING: return "not flying";
	}

	return "";
}

const char *phase_name(uint8_t phase)
{
	const char *names[] = {"landed", "takeoff", "flying", "landing"};
	return phase < 4 ? names[phase] : "?";
}

const char *nav_name(uint8_t nav)
{
	const char *names[] = {"idle", "takeoff", "hold", "goto", "trajectory", "land"};
	return nav < 6 ? names[nav] : "?";
}

bool parse_double(const std::string &text, double &out)
{
	char *end = nullptr;
	out = std::strtod(text.c_str(), &end);
	return !text.empty() && *end == '\0' && std::isfinite(out);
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

	_ack_pub.advertise();
	_trajectory_pub.advertise();
	_status_pub.advertise();
	_command_sub.subscribe();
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

Eigen::Vector3d CommanderModule::position() const
{
	return {_odometry.position_m[0], _odometry.position_m[1], _odometry.position_m[2]};
}

Eigen::Vector3d CommanderModule::reference_position(uint64_t now) const
{
	if (!_curve) {
		return position();
	}

	return _curve->at((now - _curve_start_us) * 1e-6).position;
}

uint8_t CommanderModule::prearm_failure(uint64_t now) const
{
	if (!_odometry.valid || _odometry.timestamp + kFresh_us < now || _odometry.timestamp == 0) {
		return Ack::REASON_NO_ODOMETRY;
	}

	if (_imu.timestamp == 0 || _imu.timestamp + kFresh_us < now) {
		return Ack::REASON_NO_IMU;
	}

	if (_esc.timestamp == 0 || _esc.timestamp + kFresh_us < now || (_esc.online_mask & 0x0F) != 0x0F) {
		return Ack::REASON_ESC_OFFLINE;
	}

	return Ack::REASON_NONE;
}

void CommanderModule::follow(std::unique_ptr<trajectory::ReferenceCurve> curve, uint8_t nav_state, uint64_t now)
{
	_curve = std::move(curve);
	_curve_start_us = now;
	_status.nav_state = nav_state;
	_trajectory_changed = true;
}

void CommanderModule::handle_command(const Command &command, uint64_t now)
{
	using params::ParamId;
	Ack ack{};
	ack.timestamp = now;
	ack.command = command.command;
	ack.command_sequence = command.sequence;
	ack.result = Ack::RESULT_ACCEPTED;
	const bool armed = _status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
	const bool landed = _status.flight_phase == vehicle_status_s::PHASE_LANDED;
	auto deny = [&](uint8_t reason) {
		ack.result = Ack::RESULT_DENIED;
		ack.reason = reason;
	};

	switch (command.command) {
	case Command::VEHICLE_CMD_COMPONENT_ARM_DISARM:
		if (command.param1 > 0.5f) {
			if (armed) {
				deny(Ack::REASON_ALREADY_ARMED);

			} else if (const uint8_t reason = prearm_failure(now); reason != Ack::REASON_NONE) {
				deny(reason);

			} else {
				_status.arming_state = vehicle_status_s::ARMING_STATE_ARMED;
				_status.armed_time_us = now;
				_status.flight_phase = vehicle_status_s::PHASE_LANDED;
				_yaw_rad = std::atan2(2.0 * (_odometry.q[0] * _odometry.q[3] + _odometry.q[1] * _odometry.q[2]),
						      1.0 - 2.0 * (_odometry.q[2] * _odometry.q[2] + _odometry.q[3] * _odometry.q[3]));
				follow(std::make_unique<trajectory::HoldCurve>(position(), _yaw_rad), vehicle_status_s::NAV_STATE_IDLE, now);
			}

		} else if (!armed) {
			deny(Ack::REASON_NOT_ARMED);

		} else if (!landed && command.param2 < 0.5f) {
			deny(Ack::REASON_NOT_LANDED);  // -f (param2 = 1) forces it

		} else {
			_status.arming_state = vehicle_status_s::ARMING_STATE_DISARMED;
			_status.flight_phase = vehicle_status_s::PHASE_LANDED;
			_status.nav_state = vehicle_status_s::NAV_STATE_IDLE;
			_status.armed_time_us = 0;
		}

		break;

	case Command::VEHICLE_CMD_NAV_TAKEOFF: {
			const double altitude = std::isfinite(command.param7) && command.param7 > 0.f ? command.param7
						: param_get<ParamId::COM_TKO_ALT>();

			if (!armed) {
				deny(Ack::REASON_NOT_ARMED);

			} else if (!landed) {
				deny(Ack::REASON_NOT_LANDED);

			} else if (altitude < 0.2 || altitude > 20.0) {
				deny(Ack::REASON_BAD_ARGUMENT);

			} else {
				const Eigen::Vector3d from = position();
				_takeoff_altitude_m = altitude;
				follow(std::make_unique<trajectory::RestToRestCurve>(from, Eigen::Vector3d(from.x(), from.y(), altitude),
						param_get<ParamId::COM_TKO_SPEED>(), _yaw_rad), vehicle_status_s::NAV_STATE_TAKEOFF, now);
				_status.flight_phase = vehicle_status_s::PHASE_TAKEOFF;
			}

			break;
		}

	case Command::VEHICLE_CMD_NAV_LAND:
		if (!armed || landed) {
			deny(armed ? Ack::REASON_NOT_FLYING : Ack::REASON_NOT_ARMED);

		} else {
			const Eigen::Vector3d from = reference_position(now);
			// Aim 10 cm below the ground so that the vehicle settles on it rather than hovering at 0.
			follow(std::make_unique<trajectory::RestToRestCurve>(from, Eigen::Vector3d(from.x(), from.y(), -0.1),
					param_get<ParamId::COM_LAND_SPEED>(), _yaw_rad), vehicle_status_s::NAV_STATE_LAND, now);
			_status.flight_phase = vehicle_status_s::PHASE_LANDING;
			_landed_since_us = 0;
		}

		break;

	case Command::VEHICLE_CMD_NAV_HOLD:
	case Command::VEHICLE_CMD_NAV_GOTO:
	case Command::VEHICLE_CMD_NAV_LEMNISCATE:
		if (!armed || landed) {
			deny(armed ? Ack::REASON_NOT_FLYING : Ack::REASON_NOT_ARMED);
			break;
		}

		_status.flight_phase = vehicle_status_s::PHASE_FLYING;

		if (command.command == Command::VEHICLE_CMD_NAV_HOLD) {
			follow(std::make_unique<trajectory::HoldCurve>(reference_position(now), _yaw_rad), vehicle_status_s::NAV_STATE_HOLD, now);

		} else if (command.command == Command::VEHICLE_CMD_NAV_GOTO) {
			const Eigen::Vector3d target(command.param5, command.param6, command.param7);

			if (!target.allFinite() || target.z() < 0.1) {
				deny(Ack::REASON_BAD_ARGUMENT);
				break;
			}

			if (std::isfinite(command.param4)) {
				_yaw_rad = command.param4;
			}

			follow(std::make_unique<trajectory::RestToRestCurve>(reference_position(now), target, param_get<ParamId::COM_MAX_VEL>(),
					_yaw_rad), vehicle_status_s::NAV_STATE_GOTO, now);

		} else {
			const double ax = command.param1, ay = command.param2, az = command.param3, speed = command.param4;
			const double laps = command.param5 > 0 ? command.param5 : 1e6;

			if (!(ax > 0 && ay > 0 && az >= 0 && speed > 0 && speed <= 5.0) || ax > 50 || ay > 50 || az > 10) {
				deny(Ack::REASON_BAD_ARGUMENT);
				break;
			}

			follow(std::make_unique<trajectory::LemniscateCurve>(reference_position(now), ax, ay, az, speed, _yaw_rad, laps),
			       vehicle_status_s::NAV_STATE_TRAJECTORY, now);
		}

		break;

	default:
		return;  // not ours: the simulator and others answer their own commands
	}

	_ack_pub.publish(ack);
}

void CommanderModule::update_phase(uint64_t now)
{
	using params::ParamId;
	const bool armed = _status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;

	if (!armed) {
		return;
	}

	const bool flying = _status.flight_phase == vehicle_status_s::PHASE_TAKEOFF || _status.flight_phase == vehicle_status_s::PHASE_FLYING;
	const uint64_t odometry_timeout = static_cast<uint64_t>(param_get<ParamId::COM_ODOM_TOUT>()) * 1000;

	if (flying && (!_odometry.valid || _odometry.timestamp + odometry_timeout < now)) {
		// Failsafe: land from where the reference is.
		const Eigen::Vector3d from = reference_position(now);
		follow(std::make_unique<trajectory::RestToRestCurve>(from, Eigen::Vector3d(from.x(), from.y(), -0.1),
				param_get<ParamId::COM_LAND_SPEED>(), _yaw_rad), vehicle_status_s::NAV_STATE_LAND, now);
		_status.flight_phase = vehicle_status_s::PHASE_LANDING;
		_status.failsafe = true;
		return;
	}

	if (_status.flight_phase == vehicle_status_s::PHASE_TAKEOFF && _curve
	    && (now - _curve_start_us) * 1e-6 >= _curve->duration_s() && std::abs(position().z() - _takeoff_altitude_m) < 0.1) {
		_status.flight_phase = vehicle_status_s::PHASE_FLYING;
		_status.nav_state = vehicle_status_s::NAV_STATE_HOLD;
	}

	if (_status.flight_phase == vehicle_status_s::PHASE_LANDING) {
		const Eigen::Vector3d v(_odometry.velocity_m_s[0], _odometry.velocity_m_s[1], _odometry.velocity_m_s[2]);
		const bool on_ground = position().z() < 0.05 && v.norm() < 0.15;

		if (!on_ground) {
			_landed_since_us = 0;

		} else if (_landed_since_us == 0) {
			_landed_since_us = now;

		} else if (now - _landed_since_us > 1000000) {
			// Down for a second: landed, disarm.
			_status.flight_phase = vehicle_status_s::PHASE_LANDED;
			_status.arming_state = vehicle_status_s::ARMING_STATE_DISARMED;
			_status.nav_state = vehicle_status_s::NAV_STATE_IDLE;
			_status.armed_time_us = 0;
		}
	}
}

void CommanderModule::publish_trajectory(uint64_t now)
{
	if (!_curve || (!_trajectory_changed && now < _last_trajectory_us + kWindowRenewal_us)) {
		return;
	}

	const trajectory::PolynomialTrajectory window = trajectory::fit_window(*_curve, (now - _curve_start_us) * 1e-6, now);
	_trajectory_pub.publish(trajectory::to_message(window, now));
	_last_trajectory_us = now;
	_trajectory_changed = false;
}

void CommanderModule::publish_status(uint64_t now, bool force)
{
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
	_imu_sub.copy(_imu);
	_esc_sub.copy(_esc);
	vehicle_command_s command{};

	while (_command_sub.update(command)) {
		handle_command(command, now);
	}

	update_phase(now);
	publish_trajectory(now);
	publish_status(now, false);
}

int CommanderModule::status(Console &console)
{
	vehicle_status_s s{};
	_status_sub.copy(s);
	console.print("%s, phase %s, mode %s%s\n", s.arming_state == vehicle_status_s::ARMING_STATE_ARMED ? "armed" : "disarmed",
		      phase_name(s.flight_phase), nav_name(s.nav_state), s.failsafe ? ", FAILSAFE" : "");
	return kCommandOk;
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

		if (!number(1, 0.0, altitude)) {
			console.error("[commander] takeoff [ALTITUDE_M]");
			return kCommandUsage;
		}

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

		command.command = Command::VEHICLE_CMD_NAV_LEMNISCATE;
		command.param1 = static_cast<float>(ax);
		command.param2 = static_cast<float>(ay);
		command.param3 = static_cast<float>(az);
		command.param4 = static_cast<float>(speed);
		command.param5 = laps;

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
		console.error("[commander] %s refused: %s", verb.c_str(), reason_text(ack.reason));
		return kCommandFailed;
	}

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
	};
	registry.add(ModuleDescriptor{"commander", "arming, flight phases, modes and failsafes", kUsage,
		[]() -> std::unique_ptr<ModuleBase> { return std::make_unique<commander::CommanderModule>(); }});
}

}  // namespace rfa
