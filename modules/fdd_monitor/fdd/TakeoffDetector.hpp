// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

#include <vehicle_model/RotorGeometry.hpp>

namespace rfa::fdd
{

/// The sign pattern a lost rotor leaves, from the geometry of DESIGN.md section 5: rotor i at
/// (x, y) = a (sx, sy) stops pushing up, so the body gains the torque -(r_i x T z_B) = T a (-sy, sx, .):
/// angular acceleration sign (-sy, sx). The thrust vector tilts with it: a roll rate about +x turns
/// z_B towards -y and a pitch rate about +y turns it towards +x, so the horizontal acceleration in
/// the heading frame has the sign (sx, sy), towards the lost rotor's corner.
struct LossPattern {
	std::array<int, 2> angular_acceleration;  ///< signs of alpha_x, alpha_y
	std::array<int, 2> acceleration;          ///< signs of a_x, a_y (heading frame)
};

constexpr LossPattern loss_pattern(int rotor)
{
	const auto &sign = RotorGeometry::kPositionSign[rotor];
	const int sx = sign[0] > 0 ? 1 : -1, sy = sign[1] > 0 ? 1 : -1;
	return {{-sy, sx}, {sx, sy}};
}

/// The paper's takeoff index Q_i (Eq. 22): during takeoff, filtered roll/pitch angular
/// acceleration both beyond gamma_alpha with rotor i's signs, or filtered horizontal acceleration
/// both beyond gamma_a with its signs. Returns the rotor, -1 for none.
inline int takeoff_rotor(const Eigen::Vector2d &angular_acceleration_rad_s2, const Eigen::Vector2d &acceleration_m_s2,
			 const Eigen::Vector2d &angular_threshold_rad_s2, double acceleration_threshold_m_s2)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		const LossPattern p = loss_pattern(rotor);
		bool angular = true, linear = true;

		for (int axis = 0; axis < 2; axis++) {
			angular = angular && p.angular_acceleration[axis] * angular_acceleration_rad_s2[axis] >= angular_threshold_rad_s2[axis];
			linear = linear && p.acceleration[axis] * acceleration_m_s2[axis] >= acceleration_threshold_m_s2;
		}

		if (angular || linear) {
			return rotor;
		}
	}

	return -1;
}

}  // namespace rfa::fdd
