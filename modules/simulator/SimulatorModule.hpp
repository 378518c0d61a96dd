// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <limits>
#include <thread>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/actuator_motors.hpp>
#include <uORB/topics/esc_telemetry.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/sensor_imu.hpp>
#include <uORB/topics/sensor_lidar_points.hpp>
#include <uORB/topics/sim_vehicle.hpp>
#include <uORB/topics/simulator_status.hpp>
#include <uORB/topics/vehicle_command.hpp>
#include <uORB/topics/vehicle_command_ack.hpp>
#include <uORB/topics/vehicle_odometry.hpp>

#include <plant/Simulation.hpp>

namespace rfa::sim
{

/// `sim`: the SITL plant and the owner of lockstep time. One thread steps the simulation and,
/// after each step, advances the scheduler, so every module runs at its deadlines in sim time.
///
/// Per step at time t: apply injected-failure commands, publish the sensors due at t and run
/// their consumers, read actuator_motors, step the plant to t + dt, run every timer due in
/// (t, t + dt]. With --speed F > 0 the loop waits to keep F simulated seconds per host second.
/// With --driven there is no thread: the simulator installs the time pump (TimePump.hpp) and
/// whoever waits in system time steps it (the scenario runner).
class SimulatorModule final : public ModuleBase
{
public:
	SimulatorModule();
	~SimulatorModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;

private:
	void run();
	void step_once();
	void publish_oracle();
	void handle_commands();
	void publish_sensors(const SensorOutputs &outputs);
	void print_vehicle(Console &console);
	static void print_three_rotor_hover(Console &console, const sim_vehicle_s &vehicle);
	void publish_status(bool force);
	void publish_lidar(std::span<const LidarReturn> returns);
	std::array<double, 4> rotor_setpoints();

	std::unique_ptr<Simulation> _simulation;
	double _speed{0.0};
	std::atomic<bool> _realtime_priority{false};  ///< the paced thread runs SCHED_FIFO
	bool _driven{false};
	std::atomic<bool> _running{false};
	std::thread _thread;
	double _realtime_factor{0.0};
	uint8_t _last_contact{255};
	double _clearance_since_status_m{std::numeric_limits<double>::infinity()};
	uint32_t _last_failures_applied{0};
	/// The simulated battery for `sim status`, written by the simulation thread.
	std::atomic<bool> _battery_modelled{false};
	std::atomic<double> _battery_voltage_v{0.0};
	std::atomic<double> _battery_current_a{0.0};
	std::atomic<double> _battery_soc{0.0};

	uORB::Subscription<actuator_motors_s> _actuator_sub{topic::actuator_motors};
	uORB::Subscription<vehicle_command_s> _command_sub{topic::vehicle_command};
	uORB::Publication<sensor_imu_s> _imu_pub{topic::sensor_imu};
	uORB::Publication<sensor_imu_s> _lidar_imu_pub{topic::sensor_imu_lidar};
	uORB::Publication<esc_telemetry_s> _esc_pub{topic::esc_telemetry};
	uORB::Publication<vehicle_odometry_s> _groundtruth_pub{topic::vehicle_odometry_groundtruth};
	uORB::Publication<vehicle_odometry_s> _odometry_pub{topic::vehicle_odometry};
	uORB::Publication<simulator_status_s> _status_pub{topic::simulator_status};
	uORB::Publication<sim_vehicle_s> _vehicle_pub{topic::sim_vehicle};
	uORB::Publication<sensor_lidar_points_s> _lidar_pub{topic::sensor_lidar_points};
	uORB::Publication<rotor_failure_status_s> _oracle_pub{topic::rotor_failure_oracle};
	rotor_failure_status_s _oracle{};
	bool _oracle_active{false};
	sensor_lidar_points_s _lidar_packet{};
	uORB::Publication<vehicle_command_ack_s> _ack_pub{topic::vehicle_command_ack};
	uORB::Subscription<simulator_status_s> _status_sub{topic::simulator_status};
	uORB::Subscription<sim_vehicle_s> _vehicle_sub{topic::sim_vehicle};
};

}  // namespace rfa::sim
