// SPDX-License-Identifier: MIT
#include "Lidar.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace rfa::sim
{

namespace
{

// R2 sequence: 1/g and 1/g^2 with g the plastic number.
constexpr double kPlastic = 1.32471795724474602596;
constexpr double kAlpha1 = 1.0 / kPlastic;
constexpr double kAlpha2 = 1.0 / (kPlastic * kPlastic);

double fractional(double x)
{
	return x - std::floor(x);
}

}  // namespace

LidarModel::LidarModel(const LidarParams &params, uint64_t seed) :
	_params(params),
	_random(seed),
	_period_ns(1e9 / params.points_per_second),
	_sin_min(std::sin(params.elevation_min_deg * M_PI / 180.0)),
	_sin_max(std::sin(params.elevation_max_deg * M_PI / 180.0))
{
	// A physics step of up to 4 ms, with margin.
	_returns.reserve(static_cast<size_t>(params.points_per_second * 0.005) + 16);
}

Eigen::Vector3d LidarModel::direction(uint64_t k) const
{
	// In double, k * alpha keeps 1e-7 of fractional precision up to k ~ 1e9 (well over an hour).
	const double u = fractional(0.5 + static_cast<double>(k) * kAlpha1);
	const double v = fractional(0.5 + static_cast<double>(k) * kAlpha2);
	const double azimuth = 2.0 * M_PI * u;
	const double sin_elevation = _sin_min + v * (_sin_max - _sin_min);
	const double cos_elevation = std::sqrt(std::max(0.0, 1.0 - sin_elevation * sin_elevation));
	return {cos_elevation * std::cos(azimuth), cos_elevation * std::sin(azimuth), sin_elevation};
}

void LidarModel::scan(uint64_t t0_ns, uint64_t t1_ns, const RigidBodyState &before, const RigidBodyState &after,
		      const World &world)
{
	_returns.clear();

	if (t1_ns <= t0_ns) {
		return;
	}

	// Skip ahead to the first point at or after t0 (after a gap, or a simulation started late).
	if (point_time_ns(_next_point) < t0_ns) {
		_next_point = static_cast<uint64_t>(std::ceil(static_cast<double>(t0_ns) / _period_ns));

		while (_next_point > 0 && point_time_ns(_next_point - 1) >= t0_ns) {
			_next_point--;
		}

		while (point_time_ns(_next_point) < t0_ns) {
			_next_point++;
		}
	}

	const double span_ns = static_cast<double>(t1_ns - t0_ns);

	for (; point_time_ns(_next_point) < t1_ns; _next_point++) {
		const uint64_t time_ns = point_time_ns(_next_point);
		const double alpha = static_cast<double>(time_ns - t0_ns) / span_ns;
		const Eigen::Quaterniond attitude = before.attitude.slerp(alpha, after.attitude);
		const Eigen::Vector3d position = before.position_m + alpha * (after.position_m - before.position_m);
		const Eigen::Vector3d direction_sensor = direction(_next_point);
		const Eigen::Vector3d origin = position + attitude * _params.mount_position_m;
		const Eigen::Vector3d direction_world = attitude * (_params.mount_rotation * direction_sensor);
		RayHit hit{};

		if (!world.raycast(origin, direction_world, _params.range_max_m, time_ns * 1e-9, hit)
		    || hit.distance_m < _params.range_min_m) {
			continue;
		}

		if (_params.noise && _params.dropout > 0.0 && _random.uniform() < _params.dropout) {
			continue;
		}

		const double range = hit.distance_m + (_params.noise ? _params.range_noise_m * _random.normal() : 0.0);
		const double incidence = std::abs(hit.normal.dot(direction_world));
		LidarReturn point;
		point.time_ns = time_ns;
		point.point_m = (direction_sensor * range).cast<float>();
		point.frame_index = static_cast<uint32_t>(time_ns * 1e-9 * _params.frame_rate_hz);
		point.reflectivity = static_cast<uint8_t>(std::clamp(hit.reflectivity * (0.3 + 0.7 * incidence), 0.0, 255.0));
		_returns.push_back(point);
	}
}

}  // namespace rfa::sim
