// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "QuadrotorPlant.hpp"
#include "Random.hpp"

namespace rfa::sim
{

/// IMU noise: white noise per sample and bias random walk per axis; lever arm from the CoG.
struct ImuParams {
	double accel_noise_m_s2{0.02};
	double gyro_noise_rad_s{0.002};
	double accel_bias_walk_m_s2_sqrt_s{1e-3};   ///< random-walk density
	double gyro_bias_walk_rad_s_sqrt_s{1e-4};
	Eigen::Vector3d lever_arm_m{0.01, 0.0, 0.02};  ///< IMU position in the body frame
	/// Vibration of a damaged propeller: amplitude = gain * loss * w^2 (w in rad/s) [m/s^2],
	/// in the body x-y plane at the rotor's frequency (about 3 m/s^2 for 40 % loss at hover).
	double vibration_gain{3.4e-6};
	/// Vibration of every rotor with a propeller (imbalance, blade pass), only with
	/// `rotor_vibration` on (SIM_UNCERTAINTY > 0): amplitude gain * w^2 [m/s^2] rotating in body
	/// x-y at the rotor frequency (half of it in z), half of all that at the blade-pass frequency.
	bool rotor_vibration{false};
	double rotor_vibration_gain{4.56e-7};  ///< m/s^2 / (rad/s)^2: 1.0 m/s^2 for one rotor at hover speed
	int propeller_blades{3};
	/// A contact stops (and levels) the vehicle within one plant step; the skids spread that over
	/// this long, which is what the accelerometer and gyro feel [s].
	double contact_duration_s{0.02};
	double accel_range_m_s2{16.0 * 9.80665};  ///< per axis; beyond it the sensor clips
	bool noise{true};
};

struct ImuSample {
	Eigen::Vector3d accel_m_s2;  ///< specific force in the body frame
	Eigen::Vector3d gyro_rad_s;
};

class ImuModel
{
public:
	ImuModel(const ImuParams &params = {}, uint64_t seed = 1) : _params(params), _random(seed) {}

	/// Measurement of the plant's current state; dt_s is the time since the previous sample.
	ImuSample sample(const QuadrotorPlant &plant, double dt_s);

private:
	Eigen::Vector3d noise(double std);

	ImuParams _params;
	Random _random;
	Eigen::Vector3d _accel_bias{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _gyro_bias{Eigen::Vector3d::Zero()};
	std::array<double, 4> _rotor_phase_rad{};
	uint32_t _contacts_seen{0};
	Eigen::Vector3d _impact_acceleration_m_s2{Eigen::Vector3d::Zero()};  ///< world frame, while it lasts
	Eigen::Vector3d _impact_rate_rad_s{Eigen::Vector3d::Zero()};         ///< body frame, while it lasts
	double _impact_left_s{0.0};
};

/// A fixed delay line of samples: what a sensor reports `delay` after it measured.
template<typename T, size_t Capacity>
class DelayLine
{
public:
	/// Stores `value` measured at `time_us`.
	void push(uint64_t time_us, const T &value)
	{
		_entries[_head] = {time_us, value};
		_head = (_head + 1) % Capacity;
		_count = _count < Capacity ? _count + 1 : Capacity;
	}

	/// The newest value measured at or before `time_us`, false if none is old enough.
	bool newest_before(uint64_t time_us, T &out, uint64_t &measured_us) const
	{
		for (size_t i = 0; i < _count; i++) {
			const Entry &e = _entries[(_head + Capacity - 1 - i) % Capacity];

			if (e.time_us <= time_us) {
				out = e.value;
				measured_us = e.time_us;
				return true;
			}
		}

		return false;
	}

private:
	struct Entry {
		uint64_t time_us;
		T value;
	};

	std::array<Entry, Capacity> _entries{};
	size_t _head{0};
	size_t _count{0};
};

/// Odometry derived from ground truth, standing in for the LiDAR odometry until it exists:
/// white noise on position, velocity, attitude and rates.
struct OdometryNoiseParams {
	double position_std_m{0.003};
	double velocity_std_m_s{0.01};
	double attitude_std_rad{0.003};
	double rate_std_rad_s{0.005};
	bool noise{true};
};

class OdometryNoise
{
public:
	OdometryNoise(const OdometryNoiseParams &params = {}, uint64_t seed = 1) : _params(params), _random(seed) {}

	RigidBodyState apply(const RigidBodyState &truth);

private:
	OdometryNoiseParams _params;
	Random _random;
};

}  // namespace rfa::sim
