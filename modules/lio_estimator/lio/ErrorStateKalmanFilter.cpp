// SPDX-License-Identifier: MIT
#include "ErrorStateKalmanFilter.hpp"

#include <Eigen/Cholesky>

#include "So3.hpp"

namespace rfa::lio
{

using namespace index;

void ErrorStateKalmanFilter::initialise(const LioState &state, const Covariance &covariance)
{
	_state = state;
	_covariance = covariance;
	_updating = false;
}

LioState ErrorStateKalmanFilter::propagate(const LioState &x, const Eigen::Vector3d &gyro_rad_s, const Eigen::Vector3d &accel_m_s2,
					   double dt_s)
{
	LioState next = x;
	const Eigen::Vector3d acceleration = x.attitude * (accel_m_s2 - x.accel_bias_m_s2) + x.gravity_m_s2;
	next.position_m = x.position_m + x.velocity_m_s * dt_s + 0.5 * acceleration * dt_s * dt_s;
	next.velocity_m_s = x.velocity_m_s + acceleration * dt_s;
	next.attitude = x.attitude * so3_exp((gyro_rad_s - x.gyro_bias_rad_s) * dt_s);
	return next;
}

ErrorStateKalmanFilter::Jacobian ErrorStateKalmanFilter::state_jacobian(const LioState &x, const Eigen::Vector3d &gyro_rad_s,
									 const Eigen::Vector3d &accel_m_s2, double dt_s)
{
	const Eigen::Vector3d rotation = (gyro_rad_s - x.gyro_bias_rad_s) * dt_s;
	const Eigen::Matrix3d R = x.attitude;
	// d acceleration / d (attitude, accel bias, gravity) of a = R (f - b_a) + g.
	const Eigen::Matrix3d d_attitude = -R * hat(accel_m_s2 - x.accel_bias_m_s2);
	const Eigen::Matrix3d d_accel_bias = -R;
	const Eigen::Matrix<double, 3, 2> d_gravity = -hat(x.gravity_m_s2) * x.gravity_basis();

	Jacobian F = Jacobian::Identity();
	const double half_dt2 = 0.5 * dt_s * dt_s;
	F.block<3, 3>(kPosition, kVelocity) = Eigen::Matrix3d::Identity() * dt_s;
	F.block<3, 3>(kPosition, kAttitude) = d_attitude * half_dt2;
	F.block<3, 3>(kPosition, kAccelBias) = d_accel_bias * half_dt2;
	F.block<3, 2>(kPosition, kGravity) = d_gravity * half_dt2;
	F.block<3, 3>(kAttitude, kAttitude) = so3_exp(-rotation);
	F.block<3, 3>(kAttitude, kGyroBias) = -so3_right_jacobian(rotation) * dt_s;
	F.block<3, 3>(kVelocity, kAttitude) = d_attitude * dt_s;
	F.block<3, 3>(kVelocity, kAccelBias) = d_accel_bias * dt_s;
	F.block<3, 2>(kVelocity, kGravity) = d_gravity * dt_s;
	return F;
}

ErrorStateKalmanFilter::NoiseJacobian ErrorStateKalmanFilter::noise_jacobian(const LioState &x, const Eigen::Vector3d &gyro_rad_s,
									      double dt_s)
{
	// Noises add to the measurements (gyro, accel) and drive the biases' random walks.
	const Eigen::Vector3d rotation = (gyro_rad_s - x.gyro_bias_rad_s) * dt_s;
	NoiseJacobian G = NoiseJacobian::Zero();
	G.block<3, 3>(kAttitude, 0) = so3_right_jacobian(rotation) * dt_s;
	G.block<3, 3>(kPosition, 3) = x.attitude * (0.5 * dt_s * dt_s);
	G.block<3, 3>(kVelocity, 3) = x.attitude * dt_s;
	G.block<3, 3>(kGyroBias, 6) = Eigen::Matrix3d::Identity() * dt_s;
	G.block<3, 3>(kAccelBias, 9) = Eigen::Matrix3d::Identity() * dt_s;
	return G;
}

bool ErrorStateKalmanFilter::predict(const Eigen::Vector3d &gyro_rad_s, const Eigen::Vector3d &accel_m_s2, double dt_s)
{
	if (!(dt_s > 0.0) || !gyro_rad_s.allFinite() || !accel_m_s2.allFinite()) {
		return false;
	}

	const Jacobian F = state_jacobian(_state, gyro_rad_s, accel_m_s2, dt_s);
	const NoiseJacobian G = noise_jacobian(_state, gyro_rad_s, dt_s);
	// White noise of density s over dt: variance s^2 / dt per sample, times the G above (dt^2).
	Eigen::Matrix<double, 12, 1> variance;
	variance << Eigen::Vector3d::Constant(_noise.gyro_rad_s_sqrt_hz * _noise.gyro_rad_s_sqrt_hz / dt_s),
		Eigen::Vector3d::Constant(_noise.accel_m_s2_sqrt_hz * _noise.accel_m_s2_sqrt_hz / dt_s),
		Eigen::Vector3d::Constant(_noise.gyro_bias_rad_s2_sqrt_hz * _noise.gyro_bias_rad_s2_sqrt_hz / dt_s),
		Eigen::Vector3d::Constant(_noise.accel_bias_m_s3_sqrt_hz * _noise.accel_bias_m_s3_sqrt_hz / dt_s);

	_state = propagate(_state, gyro_rad_s, accel_m_s2, dt_s);
	_covariance = F * _covariance * F.transpose() + G * variance.asDiagonal() * G.transpose();
	_covariance = 0.5 * (_covariance + _covariance.transpose());
	return true;
}

void ErrorStateKalmanFilter::begin_update()
{
	_prior = _state;
	_prior_information = _covariance.ldlt().solve(Covariance::Identity());
	_posterior = _covariance;
	_updating = true;
}

ErrorVector ErrorStateKalmanFilter::iterate(const Matrix6d &information, const Vector6d &information_vector)
{
	if (!_updating) {
		begin_update();
	}

	// MAP step at the iterate x_j: minimise |x_j [+] d [-] prior|^2_P + |r - H d|^2_R, with
	// x_j [+] d [-] prior ~ (x_j [-] prior) + d.
	const ErrorVector offset = _prior.minus_from(_state);
	Covariance A = _prior_information;
	A.topLeftCorner<6, 6>() += information;
	ErrorVector b = -_prior_information * offset;
	b.head<6>() += information_vector;
	const Eigen::LDLT<Covariance> solver(A);
	const ErrorVector step = solver.solve(b);

	if (!step.allFinite()) {
		return ErrorVector::Zero();
	}

	_state = _state.plus(step);
	_posterior = solver.solve(Covariance::Identity());
	return step;
}

void ErrorStateKalmanFilter::end_update()
{
	if (_updating) {
		_covariance = 0.5 * (_posterior + _posterior.transpose());
		_updating = false;
	}
}

}  // namespace rfa::lio
