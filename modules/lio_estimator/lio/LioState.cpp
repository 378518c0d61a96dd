// SPDX-License-Identifier: MIT
#include "LioState.hpp"

#include <cmath>

#include "So3.hpp"

namespace rfa::lio
{

Eigen::Matrix<double, 3, 2> LioState::gravity_basis() const
{
	const Eigen::Vector3d e = gravity_m_s2.normalized();
	// Any axis not close to gravity: the world's x unless gravity nearly lies along it.
	const Eigen::Vector3d reference = std::abs(e.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
	const Eigen::Vector3d a = e.cross(reference).normalized();
	Eigen::Matrix<double, 3, 2> basis;
	basis.col(0) = a;
	basis.col(1) = e.cross(a);
	return basis;
}

LioState LioState::plus(const ErrorVector &d) const
{
	using namespace index;
	LioState x = *this;
	x.position_m += d.segment<3>(kPosition);
	x.attitude = attitude * so3_exp(d.segment<3>(kAttitude));
	x.velocity_m_s += d.segment<3>(kVelocity);
	x.gyro_bias_rad_s += d.segment<3>(kGyroBias);
	x.accel_bias_m_s2 += d.segment<3>(kAccelBias);
	x.gravity_m_s2 = so3_exp(gravity_basis() * d.segment<2>(kGravity)) * gravity_m_s2;
	return x;
}

ErrorVector LioState::minus_from(const LioState &other) const
{
	using namespace index;
	ErrorVector d;
	d.segment<3>(kPosition) = other.position_m - position_m;
	d.segment<3>(kAttitude) = so3_log(attitude.transpose() * other.attitude);
	d.segment<3>(kVelocity) = other.velocity_m_s - velocity_m_s;
	d.segment<3>(kGyroBias) = other.gyro_bias_rad_s - gyro_bias_rad_s;
	d.segment<3>(kAccelBias) = other.accel_bias_m_s2 - accel_bias_m_s2;
	// The rotation turning this gravity into the other's, about an axis normal to both.
	const Eigen::Vector3d from = gravity_m_s2.normalized(), to = other.gravity_m_s2.normalized();
	const Eigen::Vector3d axis = from.cross(to);
	const double sine = axis.norm();
	const Eigen::Vector3d rotation = sine > 1e-12 ? Eigen::Vector3d(axis / sine * std::atan2(sine, from.dot(to))) : Eigen::Vector3d::Zero();
	d.segment<2>(kGravity) = gravity_basis().transpose() * rotation;
	return d;
}

}  // namespace rfa::lio
