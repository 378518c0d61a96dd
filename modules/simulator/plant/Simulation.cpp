// SPDX-License-Identifier: MIT
#include "Simulation.hpp"

#include <dshot/DShot.hpp>

namespace rfa::sim
{

namespace
{

/// Independent streams per random process, all from one seed.
uint64_t stream_seed(uint64_t seed, uint64_t stream)
{
	return seed * 0x9E3779B97F4A7C15ull + stream * 0xD1B54A32D192ED03ull + 1;
}

SimulatorConfig with_drawn_vehicle(SimulatorConfig config)
{
	const VehicleDeviation drawn = draw_deviation(config.uncertainty, stream_seed(config.seed, 5));
	config.plant.deviation = config.plant.deviation.combined(drawn);
	return config;
}

}  // namespace

Simulation::Simulation(const SimulatorConfig &config) :
	_config(with_drawn_vehicle(config)),
	_plant(_config.plant),
	_imu(config.imu, stream_seed(config.seed, 1)),
	_odometry_noise(config.odometry, stream_seed(config.seed, 2)),
	_lidar(config.lidar, stream_seed(config.seed, 4)),
	_lidar_imu(config.lidar_imu, stream_seed(config.seed, 6))
{
	_plant.set_wind(config.wind, stream_seed(config.seed, 3));
	_world.build();
	_plant.set_obstacle_contact([this](const Eigen::Vector3d & centre, double radius, double time_s) {
		return _world.touches_obstacle(centre, radius, time_s);
	});
	_pending.reserve(16);
}

void Simulation::set_world(World world)
{
	_world = std::move(world);
	_world.build();
}

void Simulation::reset(const RigidBodyState &state, bool on_ground, uint64_t start_time_us)
{
	_plant.reset(state, on_ground);
	_time_us = (start_time_us + _config.dt_us - 1) / _config.dt_us * _config.dt_us;
	_imu_started = false;
	_lidar_imu_started = false;
}

const SensorOutputs &Simulation::sensors()
{
	SensorOutputs &out = _outputs;
	out.time_us = _time_us;
	const RigidBodyState &truth = _plant.state();

	const bool first_imu = !_imu_started;
	out.imu_due = first_imu || _time_us - _last_imu_us >= _config.imu_interval_us;

	if (out.imu_due) {
		const double dt_s = first_imu ? _config.imu_interval_us * 1e-6 : (_time_us - _last_imu_us) * 1e-6;
		out.imu = _imu.sample(_plant, dt_s);
		_last_imu_us = _time_us;
		_imu_started = true;
	}

	out.lidar_imu_due = _config.lidar_enabled
			    && (!_lidar_imu_started || _time_us - _last_lidar_imu_us >= _config.lidar_imu_interval_us);

	if (out.lidar_imu_due) {
		const double dt_s = _lidar_imu_started ? (_time_us - _last_lidar_imu_us) * 1e-6 : _config.lidar_imu_interval_us * 1e-6;
		out.lidar_imu = _lidar_imu.sample(_plant, dt_s);
		const int64_t stamp = static_cast<int64_t>(_time_us) + _config.lidar_imu_clock_offset_us;
		out.lidar_imu_stamp_us = stamp > 0 ? static_cast<uint64_t>(stamp) : 0;
		_last_lidar_imu_us = _time_us;
		_lidar_imu_started = true;
	}

	// The ESC measures every step; the frame reaches the flight controller esc_delay_us later.
	std::array<uint16_t, 4> words{};
	const uint32_t pole_pairs = static_cast<uint32_t>(_config.plant.vehicle.motor_pole_count / 2);

	for (int i = 0; i < 4; i++) {
		words[i] = dshot::encode_rpm(_plant.motor(i).speed_rpm(), pole_pairs);
	}

	_esc_line.push(_time_us, words);
	out.esc_due = _time_us >= _config.esc_delay_us
		      && _esc_line.newest_before(_time_us - _config.esc_delay_us, out.esc_words, out.esc_measured_us);

	out.groundtruth_due = due(_time_us, _config.groundtruth_interval_us);

	if (out.groundtruth_due) {
		out.groundtruth = truth;
		_odometry_line.push(_time_us, _odometry_noise.apply(truth));
	}

	out.odometry_due = out.groundtruth_due && _time_us >= _config.odometry_latency_us
			   && _odometry_line.newest_before(_time_us - _config.odometry_latency_us, out.odometry,
					   out.odometry_measured_us);
	out.lidar = _lidar_blocked ? std::span<const LidarReturn>{} : _lidar.returns();
	return out;
}

void Simulation::step(const std::array<double, 4> &rpm_setpoints)
{
	const uint64_t next_us = _time_us + _config.dt_us;

	for (size_t i = 0; i < _pending.size();) {
		const FailureRequest &request = _pending[i];

		if (request.at_time_s < 0.0 || request.at_time_s * 1e6 <= static_cast<double>(_time_us)) {
			apply_failure(request, _plant);
			_failures_applied++;
			_last_failure_time_s = time_s();
			_last_failure = request;
			_pending.erase(_pending.begin() + static_cast<long>(i));

		} else {
			i++;
		}
	}

	const RigidBodyState before = _plant.state();
	_plant.step(_config.dt_us * 1e-6, rpm_setpoints);

	if (_config.lidar_enabled) {
		_lidar.scan(_time_us * 1000, next_us * 1000, before, _plant.state(), _world);
	}

	_time_us = next_us;
}

void Simulation::schedule_failure(const FailureRequest &request)
{
	_pending.push_back(request);
}

}  // namespace rfa::sim
