// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

namespace rfa::lio
{

/// The error state of the filter, in this order: position, attitude (right perturbation, body
/// frame), velocity, gyro bias, accelerometer bias, gravity on S2 (two tangent coordinates).
namespace index
{
constexpr int kPosition = 0;
constexpr int kAttitude = 3;
constexpr int kVelocity = 6;
constexpr int kGyroBias = 9;
constexpr int kAccelBias = 12;
constexpr int kGravity = 15;
constexpr int kSize = 17;
}  // namespace index

using ErrorVector = Eigen::Matrix<double, index::kSize, 1>;
using Covariance = Eigen::Matrix<double, index::kSize, index::kSize>;

/// The IMU-frame state in the world frame (z up): p, R (body to world), v, the IMU biases and
/// gravity. Gravity is a state of fixed length, so that the filter finds the world's vertical
/// and an accelerometer bias does not tilt it (FAST-LIO2's S2 state).
struct LioState {
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Matrix3d attitude{Eigen::Matrix3d::Identity()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d gyro_bias_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d accel_bias_m_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d gravity_m_s2{0.0, 0.0, -9.80665};

	/// x [+] d.
	LioState plus(const ErrorVector &d) const;
	/// The error d with other = this [+] d.
	ErrorVector minus_from(const LioState &other) const;
	/// Two unit vectors spanning the plane normal to gravity: the S2 tangent basis.
	Eigen::Matrix<double, 3, 2> gravity_basis() const;
};

}  // namespace rfa::lio
