// SPDX-License-Identifier: MIT
#pragma once

#include <memory>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_command.hpp>
#include <uORB/topics/vehicle_command_ack.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include <trajectory/ReferenceCurves.hpp>

namespace rfa::commander
{

/// `commander`: arming with pre-arm checks, flight phases (landed, takeoff, flying, landing),
/// modes (takeoff, hold, goto, lemniscate, land) and the odometry-lost failsafe. Publishes the
/// `trajectory` reference as 4 s polynomial windows, renewed every second and on every change.
/// Commands arrive as vehicle_command (from the shell or a bridge) and are acknowledged.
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
	void Run() override;
	void handle_command(const vehicle_command_s &command, uint64_t now);
	uint8_t prearm_failure(uint64_t now) const;
	void follow(std::unique_ptr<trajectory::ReferenceCurve> curve, uint8_t nav_state, uint64_t now);
	Eigen::Vector3d position() const;
	Eigen::Vector3d reference_position(uint64_t now) const;
	void update_phase(uint64_t now);
	void publish_trajectory(uint64_t now);
	void publish_status(uint64_t now, bool force);

	std::unique_ptr<trajectory::ReferenceCurve> _curve;
	uint64_t _curve_start_us{0};
	uint64_t _last_trajectory_us{0};
	bool _trajectory_changed{false};
	double _takeoff_altitude_m{1.0};
	double _yaw_rad{0.0};
	uint64_t _landed_since_us{0};
	vehicle_status_s _status{};
	vehicle_status_s _published{};
	uint64_t _last_status_us{0};

	vehicle_odometry_s _odometry{};
	vehicle_imu_s _imu{};
	esc_status_s _esc{};
	uORB::Subscription<vehicle_command_s> _command_sub{topic::vehicle_command};
	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<vehicle_imu_s> _imu_sub{topic::vehicle_imu};
	uORB::Subscription<esc_status_s> _esc_sub{topic::esc_status};
	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};  ///< for `commander status`
	uORB::Publication<vehicle_command_ack_s> _ack_pub{topic::vehicle_command_ack};
	uORB::Publication<trajectory_s> _trajectory_pub{topic::trajectory};
	uORB::Publication<vehicle_status_s> _status_pub{topic::vehicle_status};
};

}  // namespace rfa::commander
