// SPDX-License-Identifier: MIT
#pragma once

#include <array>

#include <Eigen/Core>

namespace rfa
{

/// Rotor layout of DESIGN.md section 5: rotor i sits at (x, y) = a * position_sign[i], a = r_d * sqrt(2)/2,
/// and produces yaw torque yaw_sign[i] * kappa_t per newton of thrust.
struct RotorGeometry {
	static constexpr int kRotorCount = 4;
	static constexpr std::array<std::array<double, 2>, 4> kPositionSign{{{+1, -1}, {-1, +1}, {+1, +1}, {-1, -1}}};
	static constexpr std::array<double, 4> kYawSign{-1, -1, +1, +1};
	static constexpr std::array<int, 4> kOpposite{1, 0, 3, 2};

	double rotor_distance_m{0.063};          ///< r_d
	double yaw_torque_coefficient_m{0.0107}; ///< kappa_t

	double arm_m() const { return rotor_distance_m * 0.70710678118654752; }

	/// Rotor position in the body frame (FLU) [m], z = 0.
	Eigen::Vector3d position(int rotor) const
	{
		return {kPositionSign[rotor][0] * arm_m(), kPositionSign[rotor][1] * arm_m(), 0.0};
	}
};

/// M_t: [T, tau_x, tau_y, tau_z]^T = M_t * [T0, T1, T2, T3]^T (paper Eq. 4), built from the geometry
/// (tau = r x T z_B per rotor, yaw from kappa_t).
Eigen::Matrix4d effectiveness_matrix(const RotorGeometry &geometry);

}  // namespace rfa
