// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <span>

#include <world/World.hpp>

#include "FailureInjection.hpp"
#include "Lidar.hpp"
#include "QuadrotorPlant.hpp"
#include "SensorModels.hpp"
#include "Wind.hpp"

namespace rfa::sim
{

/// Everything the plant and its sensors are configured with.
struct SimulatorConfig {
	PlantParams plant{};
	ImuParams imu{};
	/// The LiDAR's own IMU (a MID-360's ICM-40609), at its place in the body frame.
	ImuParams lidar_imu{};
	uint32_t lidar_imu_interval_us{5000};   ///< 200 Hz
	/// Its clock minus the simulation's (the LiDAR's): what its time stamps are off by [us].
	int32_t lidar_imu_clock_offset_us{0};
	OdometryNoiseParams odometry{};
	WindParams wind{};
	LidarParams lidar{};
	bool lidar_enabled{true};
	uint64_t seed{1};
	/// Plant versus model (SIM_UNCERTAINTY): 0 the plant is the model; 1 a typical airframe, drawn
	/// per seed (UncertaintySpread) on top of plant.deviation.
	double uncertainty{0.0};
	uint32_t dt_us{1000};
	uint32_t imu_interval_us{3000};          ///< 333 Hz
	uint32_t groundtruth_interval_us{4000};  ///< 250 Hz, also the odometry stand-in
	uint32_t esc_delay_us{1000};
	uint32_t odometry_latency_us{4000};
};

/// What the sensors deliver at the current instant; each group only when it is due.
struct SensorOutputs {
	uint64_t time_us{0};

	bool imu_due{false};
	ImuSample imu{};

	bool lidar_imu_due{false};      ///< with the LiDAR on
	ImuSample lidar_imu{};
	uint64_t lidar_imu_stamp_us{0};  ///< its time stamp, on its own clock

	bool esc_due{false};
	std::array<uint16_t, 4> esc_words{};  ///< bidirectional-DShot telemetry words
	uint64_t esc_measured_us{0};

	bool groundtruth_due{false};
	RigidBodyState groundtruth{};

	bool odometry_due{false};
	RigidBodyState odometry{};
	uint64_t odometry_measured_us{0};

	/// LiDAR returns measured during the last step, in time order.
	std::span<const LidarReturn> lidar{};
};

/// The plant, its sensors and scheduled failures, stepped in fixed time steps: no bus, no
/// threads, so tests and the replay tool run it directly. Random streams are derived from one
/// seed: the same seed and inputs give identical outputs.
///
/// Each step: sensors() for the current time t, then step() with the rotor setpoints to t + dt
/// (failures scheduled at or before t act from t on).
class Simulation
{
public:
	explicit Simulation(const SimulatorConfig &config);

	Simulation(const Simulation &) = delete;
	Simulation &operator=(const Simulation &) = delete;

	/// The obstacles the vehicle can hit and the LiDAR sees (default: ground only).
	void set_world(World world);
	const World &world() const { return _world; }

	/// Places the vehicle; time restarts at `start_time_us` rounded up to a whole step (a simulator
	/// started again in a running system continues the system's time instead of going back to 0).
	void reset(const RigidBodyState &state, bool on_ground, uint64_t start_time_us = 0);

	const SensorOutputs &sensors();
	void step(const std::array<double, 4> &rpm_setpoints);

	/// A checked request; applied at the step reaching `at_time_s` (or the next step if negative).
	void schedule_failure(const FailureRequest &request);
	/// A LiDAR blackout: the sweeps go on, but no return reaches the outputs.
	void set_lidar_blocked(bool blocked) { _lidar_blocked = blocked; }
	size_t pending_failure_count() const { return _pending.size(); }
	/// Drops every scheduled failure that has not acted yet (injection switched off).
	void cancel_pending_failures() { _pending.clear(); }
	uint32_t failures_applied() const { return _failures_applied; }
	/// Sim time of the most recent failure applied, negative if none yet.
	double last_failure_time_s() const { return _last_failure_time_s; }
	const FailureRequest &last_failure() const { return _last_failure; }

	uint64_t time_us() const { return _time_us; }
	double time_s() const { return static_cast<double>(_time_us) * 1e-6; }
	/// The configuration as flown: plant.deviation includes the per-seed draw.
	const SimulatorConfig &config() const { return _config; }
	QuadrotorPlant &plant() { return _plant; }
	const QuadrotorPlant &plant() const { return _plant; }

private:
	static bool due(uint64_t time_us, uint32_t interval_us) { return interval_us > 0 && time_us % interval_us == 0; }

	SimulatorConfig _config;
	QuadrotorPlant _plant;
	ImuModel _imu;
	OdometryNoise _odometry_noise;
	LidarModel _lidar;
	World _world;
	DelayLine<std::array<uint16_t, 4>, 64> _esc_line;
	DelayLine<RigidBodyState, 128> _odometry_line;
	std::vector<FailureRequest> _pending;
	uint32_t _failures_applied{0};
	bool _lidar_blocked{false};
	ImuModel _lidar_imu;
	uint64_t _last_lidar_imu_us{0};
	bool _lidar_imu_started{false};
	double _last_failure_time_s{-1.0};
	FailureRequest _last_failure{};
	uint64_t _time_us{0};
	uint64_t _last_imu_us{0};
	bool _imu_started{false};
	SensorOutputs _outputs;
};

}  // namespace rfa::sim
