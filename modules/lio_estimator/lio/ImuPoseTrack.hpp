// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

namespace rfa::lio
{

/// The IMU poses of one LiDAR sweep, for de-skewing (FAST-LIO2's back-propagation): each point
/// is moved from the pose at its own instant to the pose at the end of the sweep, so that a
/// frame taken while spinning at 12 rad/s is not smeared over a rotation of 70 degrees.
class ImuPoseTrack
{
public:
	static constexpr size_t kCapacity = 256;  ///< 0.5 s of a 500 Hz IMU

	/// One propagation step from `time_us` on: the pose then, and the rate, world acceleration
	/// and velocity held over the step (the filter's zero-order hold).
	struct Segment {
		uint64_t time_us;
		Eigen::Matrix3d attitude;
		Eigen::Vector3d position_m;
		Eigen::Vector3d velocity_m_s;
		Eigen::Vector3d rate_rad_s;          ///< body rate less the gyro bias
		Eigen::Vector3d acceleration_m_s2;   ///< world frame, gravity included
	};

	void clear() { _size = 0; }
	/// Appends a segment (times increasing); false when full or out of order.
	bool add(const Segment &segment);
	/// The pose at the end of the sweep.
	void set_end(uint64_t time_us, const Eigen::Matrix3d &attitude, const Eigen::Vector3d &position_m);

	/// `point` (body frame, at `time_us`) in the body frame at the end of the sweep. Points before
	/// the first segment use it, points after the end the end pose.
	Eigen::Vector3d to_end_frame(const Eigen::Vector3d &point, uint64_t time_us) const;

	size_t size() const { return _size; }

private:
	std::array<Segment, kCapacity> _segments{};
	size_t _size{0};
	uint64_t _end_us{0};
	Eigen::Matrix3d _end_attitude{Eigen::Matrix3d::Identity()};
	Eigen::Vector3d _end_position_m{Eigen::Vector3d::Zero()};
	mutable size_t _cursor{0};  ///< last segment found: points come in time order
};

}  // namespace rfa::lio
