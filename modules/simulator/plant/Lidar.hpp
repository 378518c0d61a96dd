// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include <world/World.hpp>

#include "QuadrotorPlant.hpp"
#include "Random.hpp"

namespace rfa::sim
{

/// A Livox MID-360-like LiDAR: 360 deg x [-7, +52] deg, 200 000 points/s, 10 Hz frames,
/// 0.1-40 m, 2 cm range noise.
///
/// Pattern: point k looks along azimuth 2 pi frac(k a1) and elevation asin(s_min + frac(k a2) (s_max - s_min))
/// with (a1, a2) the R2 low-discrepancy sequence (plastic number): it never repeats, so the
/// covered part of the field of view keeps growing with integration time, and the sine spacing
/// gives every solid angle the same density. Each point is cast from the sensor pose at its own
/// instant (position interpolated, attitude slerped across the physics step), so a spinning
/// vehicle sees a distorted frame, as with the real sensor.
struct LidarParams {
	double points_per_second{200000.0};
	double frame_rate_hz{10.0};
	double elevation_min_deg{-7.0};
	double elevation_max_deg{52.0};
	double range_min_m{0.1};
	double range_max_m{40.0};
	double range_noise_m{0.02};
	Eigen::Vector3d mount_position_m{0.0, 0.0, 0.10};  ///< sensor origin in the body frame: on top
	Eigen::Matrix3d mount_rotation{Eigen::Matrix3d::Identity()};  ///< sensor axes to body axes
	double dropout{0.0};  ///< fraction of the returns lost at random (with noise on)
	bool noise{true};
};

struct LidarReturn {
	uint64_t time_ns;          ///< instant of the point since boot
	Eigen::Vector3f point_m;   ///< sensor frame
	uint32_t frame_index;
	uint8_t reflectivity;
};

class LidarModel
{
public:
	explicit LidarModel(const LidarParams &params = {}, uint64_t seed = 1);

	/// Sensor-frame unit direction of point number k.
	Eigen::Vector3d direction(uint64_t k) const;

	/// Casts every point whose instant lies in [t0, t1), the body moving from `before` (at t0)
	/// to `after` (at t1). Replaces returns(). Points without a return within range are dropped.
	void scan(uint64_t t0_ns, uint64_t t1_ns, const RigidBodyState &before, const RigidBodyState &after,
		  const World &world);

	std::span<const LidarReturn> returns() const { return _returns; }
	uint64_t points_cast() const { return _next_point; }
	const LidarParams &params() const { return _params; }

	/// Instant of point k [ns].
	uint64_t point_time_ns(uint64_t k) const { return static_cast<uint64_t>(static_cast<double>(k) * _period_ns); }

private:
	LidarParams _params;
	Random _random;
	double _period_ns;
	double _sin_min, _sin_max;
	uint64_t _next_point{0};
	std::vector<LidarReturn> _returns;
};

}  // namespace rfa::sim
