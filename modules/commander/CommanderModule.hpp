// SPDX-License-Identifier: MIT
#pragma once

#include <mutex>
#include <vector>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/planner_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_command.hpp>
#include <uORB/topics/vehicle_command_ack.hpp>
#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include <flight/FlightStateMachine.hpp>

namespace rfa::commander
{

/// `commander`: the bus and the COM_* parameters around FlightStateMachine (arming with pre-arm
/// checks, flight phases, modes, the odometry-lost failsafe). Publishes the `trajectory` reference
/// as 4 s polynomial windows, renewed every second and on every change. Commands arrive as
/// vehicle_command (from the shell or a bridge) and are acknowledged. Parameter changes apply live
/// when the new set is valid; otherwise they are refused with a log message and the old set stays.
class CommanderModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	CommanderModule();
	~CommanderModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;
	int custom_command(const CommandArgs &args, Console &console) override;

private:
	/// The shell's check before sending: a refused argument is printed with its range.
	static bool arguments_valid(const FlightCommand &command, Console &console);
	/// `goal` and `mission`: uploads the waypoints, has the planner check them, then switches to
	/// the mission mode. Runs on the shell's thread.
	static int fly_mission(const std::vector<Eigen::Vector3d> &waypoints, Console &console);
	void Run() override;
	void apply_parameter_change(uint64_t now);
	VehicleInputs vehicle_inputs(uint64_t now_us) const;
	/// Log messages for the odometry-lost failsafe and for each disarm with its reason.
	void report_events(const VehicleInputs &vehicle, uint64_t now);
	void handle_command(const vehicle_command_s &command, const VehicleInputs &vehicle, uint64_t now);
	void publish_trajectory(uint64_t now);
	void publish_status(uint64_t now, bool force);

	FlightStateMachine _machine;
	uint32_t _published_curve_generation{0};
	uint64_t _last_trajectory_us{0};
	vehicle_status_s _status{};
	vehicle_status_s _published{};
	uint64_t _last_status_us{0};

	std::mutex _rejection_mutex;  ///< guards the two below against `commander status` on the shell thread
	char _rejection[sizeof(log_message_s::text)]{};  ///< reason of the last refused parameter change
	bool _rejection_current{false};  ///< the settings in use still differ from the parameters

	vehicle_odometry_s _odometry{};
	vehicle_odometry_s _inertial{};
	DisarmReason _reported_disarm{DisarmReason::none};
	bool _reported_failsafe{false};
	vehicle_imu_s _imu{};
	esc_status_s _esc{};
	actuator_motors_s _motors{};
	rotor_failure_status_s _failure{};
	planner_status_s _planner{};
	uORB::Subscription<vehicle_command_s> _command_sub{topic::vehicle_command};
	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<vehicle_odometry_s> _inertial_sub{topic::vehicle_odometry_inertial};
	uORB::Subscription<vehicle_imu_s> _imu_sub{topic::vehicle_imu};
	uORB::Subscription<esc_status_s> _esc_sub{topic::esc_status};
	uORB::Subscription<actuator_motors_s> _motors_sub{topic::actuator_motors};
	uORB::Subscription<rotor_failure_status_s> _failure_sub{topic::rotor_failure_status};
	uORB::Subscription<planner_status_s> _planner_sub{topic::planner_status};
	uORB::Subscription<parameter_update_s> _parameter_update_sub{topic::parameter_update};
	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};  ///< for `commander status`
	uORB::Publication<vehicle_command_ack_s> _ack_pub{topic::vehicle_command_ack};
	uORB::Publication<trajectory_s> _trajectory_pub{topic::trajectory};
	uORB::Publication<vehicle_status_s> _status_pub{topic::vehicle_status};
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
};

}  // namespace rfa::commander
