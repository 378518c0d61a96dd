// SPDX-License-Identifier: MIT
#pragma once

// A flight for the estimator's tests and benchmark: a motion integrated at 1 ms, the IMU sampled
// from it (noise and bias added), the simulated MID-360 cast along it in a world, sweep by sweep.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <lio/LidarInertialOdometry.hpp>
#include <lio/So3.hpp>
#include <test_helpers/SimulatedLidar.hpp>

namespace rfa::lio::test
{

constexpr double kGravity = 9.80665;
constexpr uint64_t kStepUs = 1000;   ///< the motion and the LiDAR advance 1 ms at a time
constexpr uint64_t kImuPeriodUs = 5000;

inline rfa::sim::World load_world(const char *name)
{
	rfa::sim::World world;
	const auto result = rfa::sim::load_world_file(std::string(RFA_TEST_WORLDS_DIR) + "/" + name, world);

	if (result.ok) {
		world.build();
	}

	return world;
}

/// A flight made of a rest, then a position that moves as A (1 - cos(w t)) per axis, roll and
/// pitch rates, and a yaw rate ramping to `spin_rad_s`: the motion is integrated at 1 ms,
/// the IMU sampled from it exactly (plus noise and bias), the LiDAR cast along it.
struct Motion {
	double rest_s{1.5};
	Eigen::Vector3d start_m{0.0, 0.0, 1.0};
	Eigen::Vector3d amplitude_m{0.0, 0.0, 0.0};
	Eigen::Vector3d omega_rad_s{0.8, 1.6, 0.5};
	double tilt_rate_rad_s{0.0};        ///< amplitude of the roll and pitch rates
	double spin_rad_s{0.0};             ///< yaw rate reached one second after the rest
	double yaw_rate_rad_s{0.0};         ///< a constant yaw rate after the rest

	Eigen::Vector3d rate(double t) const
	{
		const double m = std::max(0.0, t - rest_s);

		if (m <= 0.0) {
			return Eigen::Vector3d::Zero();
		}

		const double ramp = std::min(1.0, m);
		return {tilt_rate_rad_s * std::sin(2.0 * m), tilt_rate_rad_s * std::cos(1.7 * m) - tilt_rate_rad_s,
			yaw_rate_rad_s + spin_rad_s * ramp * ramp * (3.0 - 2.0 * ramp)};
	}

	Eigen::Vector3d position(double t) const
	{
		const double m = std::max(0.0, t - rest_s);
		return start_m + amplitude_m.cwiseProduct(Eigen::Vector3d(1 - std::cos(omega_rad_s.x() * m), 1 - std::cos(omega_rad_s.y() * m),
								      1 - std::cos(omega_rad_s.z() * m)));
	}

	Eigen::Vector3d velocity(double t) const
	{
		const double m = std::max(0.0, t - rest_s);
		const Eigen::Vector3d w = omega_rad_s;
		return amplitude_m.cwiseProduct(w).cwiseProduct(Eigen::Vector3d(std::sin(w.x() * m), std::sin(w.y() * m), std::sin(w.z() * m)));
	}

	Eigen::Vector3d acceleration(double t) const
	{
		const double m = std::max(0.0, t - rest_s);

		if (m <= 0.0) {
			return Eigen::Vector3d::Zero();
		}

		const Eigen::Vector3d w = omega_rad_s;
		return amplitude_m.cwiseProduct(w).cwiseProduct(w).cwiseProduct(Eigen::Vector3d(std::cos(w.x() * m), std::cos(w.y() * m), std::cos(w.z() * m)));
	}
};

struct FlightOptions {
	double duration_s{8.0};
	double gyro_noise_rad_s{0.003};
	double accel_noise_m_s2{0.03};
	Eigen::Vector3d gyro_bias_rad_s{0.004, -0.003, 0.002};
	Eigen::Vector3d accel_bias_m_s2{0.05, -0.04, 0.08};
	double blackout_from_s{1e9};       ///< no LiDAR returns in [from, to)
	double blackout_to_s{1e9};
	bool lidar_noise{true};
};

/// Flies `motion` in `world`: on_imu(sample, true attitude, t) every 5 ms, on_sweep(points,
/// end_us) for each complete sweep (points in the LiDAR frame with their instants).
template <class OnImu, class OnSweep>
void simulate_flight(const Motion &motion, const rfa::sim::World &world, const FlightOptions &options, OnImu on_imu, OnSweep on_sweep)
{
	rfa::sim::LidarParams lidar_params;
	lidar_params.noise = options.lidar_noise;
	rfa::sim::LidarModel lidar(lidar_params, 7);
	std::mt19937 rng(11);
	std::normal_distribution<double> gauss(0.0, 1.0);
	rfa::sim::RigidBodyState state;
	state.position_m = motion.start_m;
	Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();
	std::vector<LidarPoint> sweep;
	uint32_t sweep_index = 0;
	const uint64_t end_us = static_cast<uint64_t>(options.duration_s * 1e6);

	for (uint64_t t_us = 0; t_us < end_us; t_us += kStepUs) {
		const double t = t_us * 1e-6;

		if (t_us % kImuPeriodUs == 0) {
			const Eigen::Vector3d gyro = motion.rate(t) + options.gyro_bias_rad_s
						     + options.gyro_noise_rad_s * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
			const Eigen::Vector3d force = attitude.transpose() * (motion.acceleration(t) + Eigen::Vector3d(0, 0, kGravity))
						      + options.accel_bias_m_s2
						      + options.accel_noise_m_s2 * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
			on_imu(ImuSample{t_us, gyro, force}, attitude, t);
		}

		// Advance the motion by 1 ms (midpoint rate) and cast the LiDAR along it.
		rfa::sim::RigidBodyState before = state;
		before.attitude = Eigen::Quaterniond(attitude);
		attitude = attitude * so3_exp(motion.rate(t + 0.5e-3) * 1e-3);
		state.position_m = motion.position(t + 1e-3);
		state.velocity_m_s = motion.velocity(t + 1e-3);
		state.attitude = Eigen::Quaterniond(attitude);
		lidar.scan(t_us * 1000, (t_us + kStepUs) * 1000, before, state, world);
		const bool dark = t >= options.blackout_from_s && t < options.blackout_to_s;

		for (const rfa::sim::LidarReturn &r : lidar.returns()) {
			if (r.frame_index != sweep_index) {
				on_sweep(sweep, static_cast<uint64_t>(sweep_index + 1) * 100000);
				sweep.clear();
				sweep_index = r.frame_index;
			}

			if (!dark) {
				sweep.push_back({r.point_m, r.time_ns / 1000});
			}
		}
	}
}

}  // namespace rfa::lio::test
