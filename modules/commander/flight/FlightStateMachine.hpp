// SPDX-License-Identifier: MIT
#pragma once

// The commander's decisions: arming with pre-arm checks, the flight phases (landed, takeoff,
// flying, landing), the modes and the odometry-lost failsafe. Time comes in as an argument; the
// reference curve is held by value in a variant, so no command or update allocates.

#include <cmath>
#include <cstdint>
#include <string>
#include <limits>
#include <type_traits>
#include <utility>
#include <variant>

#include <Eigen/Core>

#include <trajectory/ReferenceCurves.hpp>

#include "CommanderSettings.hpp"

namespace rfa::commander
{

// The values equal the vehicle_status and vehicle_command_ack constants, so that the module maps
// them one to one.
enum class ArmingState : uint8_t { disarmed = 0, armed = 1 };
enum class NavState : uint8_t { idle = 0, takeoff = 1, hold = 2, goto_position = 3, trajectory = 4, land = 5, mission = 6 };
enum class FlightPhase : uint8_t { landed = 0, takeoff = 1, flying = 2, landing = 3 };
/// Why the vehicle last disarmed; the values equal vehicle_status DISARM_REASON_*.
enum class DisarmReason : uint8_t { none = 0, command = 1, landed = 2, crash_tilt = 3, crash_ground = 4 };
enum class Refusal : uint8_t {
	none = 0,
	no_odometry = 1,
	no_imu = 2,
	esc_offline = 3,
	not_armed = 4,
	not_landed = 5,
	bad_argument = 6,
	already_armed = 7,
	not_flying = 8,
	no_controller = 9,
	no_failure_detector = 10,
	no_inertial_odometry = 11,
	no_planner = 12,
};

const char *to_string(ArmingState state);
const char *to_string(NavState state);
const char *to_string(FlightPhase phase);
const char *to_string(Refusal refusal);  ///< "" for none
const char *to_string(DisarmReason reason);

/// What the module read from the bus for this run.
struct VehicleInputs {
	static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

	uint64_t odometry_us{0};  ///< stamp of the latest odometry, 0: none yet
	bool odometry_valid{false};
	/// The state below is the IMU dead reckoning, because the odometry is lost: its altitude
	/// drifts, so touchdown is judged by the ground holding the vehicle, not by altitude.
	bool dead_reckoning{false};
	Eigen::Vector3d position_m{kNaN, kNaN, kNaN};        ///< world ENU
	Eigen::Vector3d velocity_m_s{kNaN, kNaN, kNaN};      ///< world ENU
	double yaw_rad{kNaN};
	double tilt_rad{kNaN};    ///< angle between body z and world z
	uint64_t imu_us{0};       ///< stamp of the latest IMU sample, 0: none yet
	uint64_t esc_us{0};       ///< stamp of the latest ESC status, 0: none yet
	uint8_t esc_online_mask{0};
	// The flight-critical modules, seen by what they publish at their rate also on the ground.
	uint64_t controller_us{0};        ///< latest actuator_motors (nmpc or passive_ftc)
	uint64_t failure_detector_us{0};  ///< latest rotor_failure_status (fdd)
	uint64_t inertial_us{0};          ///< latest vehicle_odometry_inertial (inertial_odometry)
	uint64_t planner_us{0};           ///< latest planner_status (failure_aware_planner), 0: none
};

/// One operator command. Build with the named constructors.
struct FlightCommand {
	static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
	/// mission: fly the uploaded waypoints by the planner's trajectories (the planner checked them).
	enum class Type : uint8_t { arm, disarm, takeoff, land, hold, goto_position, lemniscate, mission };

	Type type{Type::hold};
	bool force{false};                               ///< disarm: also in flight
	double altitude_m{kNaN};                         ///< takeoff: not finite or <= 0 takes COM_TKO_ALT
	Eigen::Vector3d target_m{kNaN, kNaN, kNaN};      ///< goto
	double yaw_rad{kNaN};                            ///< goto: not finite keeps the heading
	double ax_m{kNaN}, ay_m{kNaN}, az_m{kNaN};       ///< lemniscate half-widths
	double speed_m_s{kNaN};                          ///< lemniscate peak speed
	double laps{0.0};                                ///< lemniscate: <= 0 runs until the next command

	static FlightCommand arm() { return {.type = Type::arm}; }
	static FlightCommand disarm(bool force = false) { return {.type = Type::disarm, .force = force}; }
	static FlightCommand takeoff(double altitude_m = kNaN) { return {.type = Type::takeoff, .altitude_m = altitude_m}; }
	static FlightCommand land() { return {.type = Type::land}; }
	static FlightCommand hold() { return {.type = Type::hold}; }
	static FlightCommand mission() { return {.type = Type::mission}; }
	static FlightCommand go_to(const Eigen::Vector3d &target_m, double yaw_rad = kNaN)
	{
		return {.type = Type::goto_position, .target_m = target_m, .yaw_rad = yaw_rad};
	}
	static FlightCommand lemniscate(double ax_m, double ay_m, double az_m, double speed_m_s, double laps = 0.0)
	{
		return {.type = Type::lemniscate, .ax_m = ax_m, .ay_m = ay_m, .az_m = az_m, .speed_m_s = speed_m_s, .laps = laps};
	}
};

struct FlightStatus {
	ArmingState arming{ArmingState::disarmed};
	NavState nav{NavState::idle};
	FlightPhase phase{FlightPhase::landed};
	bool failsafe{false};        ///< set by the odometry-lost landing, kept until restart
	DisarmReason disarm_reason{DisarmReason::none};  ///< why it last disarmed
	uint64_t armed_time_us{0};   ///< instant of arming, 0 when disarmed

	bool armed() const { return arming == ArmingState::armed; }
};

/// handle() answers each command (Refusal::none: accepted and applied; otherwise nothing changed),
/// update() runs once per tick after the commands. The module publishes status() and windows of
/// curve() from curve_start_us(), at once whenever curve_generation() moved.
class FlightStateMachine
{
public:
	using Curve = std::variant<std::monostate, trajectory::HoldCurve, trajectory::RestToRestCurve, trajectory::LemniscateCurve>;

	FlightStateMachine() = default;
	explicit FlightStateMachine(const CommanderSettings &settings) { set_settings(settings); }

	/// Takes `settings` if they are valid; otherwise keeps the current ones and returns false.
	/// A change applies to the next command; the curve being flown is kept.
	bool set_settings(const CommanderSettings &settings);
	const CommanderSettings &settings() const { return _settings; }

	Refusal handle(const FlightCommand &command, const VehicleInputs &vehicle, uint64_t now_us);

	/// The command's own arguments against the limits and the geofence, whatever the vehicle's
	/// state: false with the range in `reason` ("goto: altitude 500 m outside [0.1, 30] m
	/// (COM_GOTO_ALT_MIN, COM_MAX_ALT)"). handle() refuses the same commands as bad_argument; the
	/// shell asks first, to say why.
	static bool arguments_valid(const FlightCommand &command, const CommanderSettings &settings, std::string *reason = nullptr);

	/// Odometry-lost failsafe, end of takeoff, touchdown and the disarm after it, crash disarm.
	void update(const VehicleInputs &vehicle, uint64_t now_us);

	/// Why arming would be refused now (Refusal::none: it would not).
	Refusal prearm_failure(const VehicleInputs &vehicle, uint64_t now_us) const;

	const FlightStatus &status() const { return _status; }

	/// The curve to follow, nullptr before the first arming (it is kept after disarming).
	const trajectory::ReferenceCurve *curve() const;
	uint64_t curve_start_us() const { return _curve_start_us; }
	uint32_t curve_generation() const { return _curve_generation; }  ///< counts curve changes

	/// Where the reference is at `now_us`; the vehicle's position while there is no curve.
	Eigen::Vector3d reference_position(const VehicleInputs &vehicle, uint64_t now_us) const;

private:
	Refusal arm(const VehicleInputs &vehicle, uint64_t now_us);
	Refusal disarm(bool force);
	Refusal takeoff(double altitude_m, const VehicleInputs &vehicle, uint64_t now_us);
	Refusal fly(const FlightCommand &command, const VehicleInputs &vehicle, uint64_t now_us);
	void start_landing(const VehicleInputs &vehicle, uint64_t now_us);
	void disarm_now(DisarmReason reason);
	/// Tilted over, or held on the ground below the reference while flying: disarms.
	bool crashed(const VehicleInputs &vehicle, uint64_t now_us);
	/// Touchdown while landing (and the disarm after COM_DISARM_LAND).
	void detect_touchdown(const VehicleInputs &vehicle, uint64_t now_us);
	double curve_time_s(uint64_t now_us) const { return (now_us - _curve_start_us) * 1e-6; }

	template<class T, class... Args>
	void follow(NavState nav, uint64_t now_us, Args &&...args)
	{
		_curve.emplace<T>(std::forward<Args>(args)...);
		_curve_start_us = now_us;
		_curve_generation++;
		_status.nav = nav;
	}

	CommanderSettings _settings;
	FlightStatus _status;
	Curve _curve;
	uint64_t _curve_start_us{0};
	uint32_t _curve_generation{0};
	double _takeoff_altitude_m{0.0};
	double _yaw_rad{0.0};              ///< heading of every curve, from arming or the last goto
	uint64_t _on_ground_since_us{0};   ///< 0: not on the ground while landing
	uint64_t _tilted_since_us{0};      ///< 0: not tilted beyond COM_CRASH_TILT
	uint64_t _held_down_since_us{0};   ///< 0: not held on the ground while flying
};

}  // namespace rfa::commander
