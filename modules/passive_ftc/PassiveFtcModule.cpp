// SPDX-License-Identifier: MIT
#include "PassiveFtcModule.hpp"

#include <algorithm>
#include <cmath>

#include <module/ModuleRegistry.hpp>
#include <time/hrt.hpp>
#include <trajectory/TrajectoryMessage.hpp>
#include <vehicle_model/params/VehicleParams.hpp>

namespace rfa::ftc
{

namespace
{

constexpr uint32_t kInterval_us = 5000;  // 200 Hz

}  // namespace

PassiveFtcModule::PassiveFtcModule() : ScheduledWorkItem("passive_ftc", wq_configurations::rate_ctrl) {}

PassiveFtcModule::~PassiveFtcModule()
{
	stop();
}

int PassiveFtcModule::start(const CommandArgs &args, Console &console)
{
	if (!args.empty()) {
		console.error("[passive_ftc] start takes no options");
		return kCommandUsage;
	}

	const VehicleModel vehicle = vehicle_model_from_params();
	std::string reason;

	if (!vehicle.valid(&reason)) {
		console.error("[passive_ftc] vehicle parameters: %s", reason.c_str());
		return kCommandFailed;
	}

	const PassiveParams params{rigid_body_params(vehicle)};

	if (!_controller.configure(params, 1e6 / kInterval_us)) {
		console.error("[passive_ftc] invalid controller parameters");
		return kCommandFailed;
	}

	_thrust_coefficient = vehicle.thrust_coefficient_n_rpm2;
	_rpm_idle = vehicle.rpm_idle;
	_rpm_max = vehicle.rpm_max;
	_motors_pub.advertise();
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

void PassiveFtcModule::stop()
{
	ScheduleClear();
	deinit();
}

int PassiveFtcModule::status(Console &console)
{
	console.print("UnifP baseline (passive: reduced attitude, incremental loops, no failure information): %s\n",
		      _active ? "flying" : "idle");
	return kCommandOk;
}

void PassiveFtcModule::publish(uint64_t now_us, const Eigen::Vector4d &thrust_n, bool idle)
{
	actuator_motors_s motors{};
	motors.timestamp = now_us;
	motors.timestamp_sample = now_us;

	for (int i = 0; i < 4; i++) {
		const double rpm = idle ? _rpm_idle : std::clamp(std::sqrt(std::max(thrust_n[i], 0.0) / _thrust_coefficient), _rpm_idle, _rpm_max);
		motors.rpm_setpoint[i] = static_cast<float>(rpm);
		motors.thrust_setpoint_n[i] = static_cast<float>(idle ? 0.0 : thrust_n[i]);
	}

	_motors_pub.publish(motors);
}

void PassiveFtcModule::Run()
{
	const uint64_t now = hrt_absolute_time();
	vehicle_status_s status{};
	_status_sub.copy(status);
	trajectory_s message{};

	if (_trajectory_sub.update(message)) {
		_have_trajectory = trajectory::from_message(message, _trajectory) || _have_trajectory;
	}

	const bool armed = status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;

	if (!armed) {
		_active = false;
		publish(now, Eigen::Vector4d::Zero(), false);
		return;
	}

	vehicle_odometry_s odometry{};
	vehicle_imu_s imu{};
	vehicle_angular_acceleration_s angular{};
	esc_status_s esc{};

	if (status.flight_phase == vehicle_status_s::PHASE_LANDED || !_odometry_sub.copy(odometry) || !odometry.valid
	    || !_imu_sub.copy(imu) || !_angular_acceleration_sub.copy(angular) || !_esc_sub.copy(esc)) {
		_active = false;
		_controller.reset();
		publish(now, Eigen::Vector4d::Zero(), true);
		return;
	}

	PassiveInput in;

	for (int i = 0; i < 3; i++) {
		in.position_m[i] = odometry.position_m[i];
		in.velocity_m_s[i] = odometry.velocity_m_s[i];
		in.angular_velocity_rad_s[i] = odometry.angular_velocity_rad_s[i];
		in.angular_acceleration_rad_s2[i] = angular.xyz_rad_s2[i];
		in.specific_force_m_s2[i] = imu.accel_m_s2[i];
	}

	for (int i = 0; i < 4; i++) {
		in.attitude[i] = odometry.q[i];
		in.measured_thrust_n[i] = _thrust_coefficient * esc.rpm[i] * esc.rpm[i];
	}

	if (_have_trajectory) {
		const trajectory::FlatState flat = _trajectory.evaluate(now);
		in.reference_position_m = flat.position;
		in.reference_velocity_m_s = flat.velocity;
		in.reference_acceleration_m_s2 = flat.acceleration;
	} else {
		in.reference_position_m = in.position_m;
	}

	_active = true;
	publish(now, _controller.update(in), false);
}

}  // namespace rfa::ftc

namespace rfa
{

void rfa_register_passive_ftc(ModuleRegistry &registry)
{
	registry.add(ModuleDescriptor{.command = "passive_ftc",
		.description = "UnifP baseline: passive fault-tolerant control without failure information",
		.custom_commands = {},
		.create = []() -> std::unique_ptr<ModuleBase> { return std::make_unique<ftc::PassiveFtcModule>(); },
		.flight_critical = true});
}

}  // namespace rfa
