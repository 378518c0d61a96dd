// SPDX-License-Identifier: MIT
#pragma once

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/esc_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_angular_acceleration.hpp>
#include <uORB/topics/vehicle_imu.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include <ftc/PassiveController.hpp>
#include <trajectory/PolynomialTrajectory.hpp>

namespace rfa::ftc
{

/// `passive_ftc`: the UnifP baseline in place of `nmpc` (benchmarks only; the board starts it when
/// the startup script's CONTROLLER is passive_ftc). 200 Hz on rate_ctrl; reads no failure status.
class PassiveFtcModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	PassiveFtcModule();
	~PassiveFtcModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;

private:
	void Run() override;
	void publish(uint64_t now_us, const Eigen::Vector4d &thrust_n, bool idle);

	PassiveController _controller;
	double _thrust_coefficient{1.41e-8};
	double _rpm_idle{1500.0};
	double _rpm_max{25000.0};
	bool _active{false};
	trajectory::PolynomialTrajectory _trajectory{};
	bool _have_trajectory{false};

	uORB::Subscription<vehicle_odometry_s> _odometry_sub{topic::vehicle_odometry};
	uORB::Subscription<vehicle_imu_s> _imu_sub{topic::vehicle_imu};
	uORB::Subscription<vehicle_angular_acceleration_s> _angular_acceleration_sub{topic::vehicle_angular_acceleration};
	uORB::Subscription<esc_status_s> _esc_sub{topic::esc_status};
	uORB::Subscription<trajectory_s> _trajectory_sub{topic::trajectory};
	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};
	uORB::Publication<actuator_motors_s> _motors_pub{topic::actuator_motors};
};

}  // namespace rfa::ftc
