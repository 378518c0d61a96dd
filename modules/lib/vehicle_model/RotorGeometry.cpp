// SPDX-License-Identifier: MIT
#include "RotorGeometry.hpp"

#include <Eigen/Geometry>

namespace rfa
{

Eigen::Matrix4d effectiveness_matrix(const RotorGeometry &geometry)
{
	Eigen::Matrix4d m;

	for (int i = 0; i < RotorGeometry::kRotorCount; i++) {
		const Eigen::Vector3d torque_per_newton = geometry.position(i).cross(Eigen::Vector3d::UnitZ());
		m(0, i) = 1.0;
		m(1, i) = torque_per_newton.x();
		m(2, i) = torque_per_newton.y();
		m(3, i) = RotorGeometry::kYawSign[i] * geometry.yaw_torque_coefficient_m;
	}

	return m;
}

}  // namespace rfa
