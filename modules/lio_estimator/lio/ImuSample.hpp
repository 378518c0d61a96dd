// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace rfa::lio
{

/// One IMU sample in the IMU frame: the estimator's body frame.
struct ImuSample {
	uint64_t time_us{0};
	Eigen::Vector3d gyro_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d accel_m_s2{Eigen::Vector3d::Zero()};  ///< specific force
};

}  // namespace rfa::lio
