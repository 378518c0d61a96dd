// SPDX-License-Identifier: MIT
#pragma once

// Our frames (world ENU-like, z up; body FLU) to PX4's (local NED; body FRD), DESIGN.md section 5.

#include <cmath>

#include <Eigen/Geometry>

namespace rfa::logger::px4
{

/// A world vector: (east, north, up) to (north, east, down).
inline Eigen::Vector3d ned_from_enu(const Eigen::Vector3d &v) { return {v.y(), v.x(), -v.z()}; }

/// A body vector: (forward, left, up) to (forward, right, down).
inline Eigen::Vector3d frd_from_flu(const Eigen::Vector3d &v) { return {v.x(), -v.y(), -v.z()}; }

/// The attitude body FRD to world NED from body FLU to world ENU: q_ned_enu q q_flu_frd, where
/// both frame turns are half turns (about (1, 1, 0)/sqrt 2 and about x).
inline Eigen::Quaterniond ned_frd_from_enu_flu(const Eigen::Quaterniond &q_enu_flu)
{
	const double h = std::sqrt(0.5);
	const Eigen::Quaterniond q_ned_enu(0.0, h, h, 0.0);
	const Eigen::Quaterniond q_flu_frd(0.0, 1.0, 0.0, 0.0);
	return (q_ned_enu * q_enu_flu * q_flu_frd).normalized();
}

/// A yaw angle about up from east to a heading about down from north [rad], in (-pi, pi].
inline double heading_from_enu_yaw(double yaw_rad) { return std::remainder(M_PI_2 - yaw_rad, 2.0 * M_PI); }

}  // namespace rfa::logger::px4
