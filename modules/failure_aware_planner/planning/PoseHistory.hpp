// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Geometry>

namespace rfa::planner
{

/// The vehicle's recent poses, to put each LiDAR packet into the world at its own instant: at
/// 11 rad/s of post-failure spin a 10 Hz frame turns by more than a radian.
class PoseHistory
{
public:
	static constexpr size_t kCapacity = 512;  ///< two seconds of 250 Hz odometry

	struct Pose {
		uint64_t time_us{0};
		Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
		Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
	};

	/// Appends a pose; one older than the newest, or not finite, is refused.
	bool add(const Pose &pose);
	void clear() { _count = 0; }
	size_t size() const { return _count; }

	/// The pose at `time_us`, interpolated between the two around it; the newest (oldest) one up to
	/// `max_extrapolation_us` after (before) the history. False beyond, or when empty.
	bool at(uint64_t time_us, Pose &out, uint64_t max_extrapolation_us = 50000) const;

private:
	const Pose &get(size_t i) const { return _poses[(_first + i) % kCapacity]; }  ///< 0: oldest

	std::array<Pose, kCapacity> _poses;
	size_t _first{0};
	size_t _count{0};
};

}  // namespace rfa::planner
