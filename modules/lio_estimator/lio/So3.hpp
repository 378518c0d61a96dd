// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rfa::lio
{

/// [v]x: the matrix of the cross product v x .
inline Eigen::Matrix3d hat(const Eigen::Vector3d &v)
{
	Eigen::Matrix3d m;
	m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
	return m;
}

/// Rotation of the rotation vector `phi` (Rodrigues), exact to the second order near zero.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d &phi)
{
	const double angle = phi.norm();

	if (angle < 1e-8) {
		return Eigen::Matrix3d::Identity() + hat(phi) + 0.5 * hat(phi) * hat(phi);
	}

	return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

/// Rotation vector of `R`, angle in [0, pi].
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d &R)
{
	const Eigen::AngleAxisd aa(R);
	Eigen::Vector3d phi = aa.angle() * aa.axis();
	return phi.allFinite() ? phi : Eigen::Vector3d::Zero();
}

/// Right Jacobian of SO(3): Exp(phi + d) ~ Exp(phi) Exp(J_r(phi) d).
inline Eigen::Matrix3d so3_right_jacobian(const Eigen::Vector3d &phi)
{
	const double angle = phi.norm();
	const Eigen::Matrix3d K = hat(phi);

	if (angle < 1e-6) {
		return Eigen::Matrix3d::Identity() - 0.5 * K;
	}

	const double a2 = angle * angle;
	return Eigen::Matrix3d::Identity() - (1.0 - std::cos(angle)) / a2 * K + (angle - std::sin(angle)) / (a2 * angle) * K * K;
}

}  // namespace rfa::lio
