// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include "LioState.hpp"

namespace rfa::lio
{

/// Continuous-time noise densities of the IMU (ICM-40609 class defaults, inflated for vibration).
struct ImuNoise {
	double gyro_rad_s_sqrt_hz{1.0e-2};
	double accel_m_s2_sqrt_hz{1.0e-1};
	double gyro_bias_rad_s2_sqrt_hz{1.0e-4};
	double accel_bias_m_s3_sqrt_hz{1.0e-3};
};

/// The iterated error-state Kalman filter of FAST-LIO2 (Xu et al., T-RO 2022) on
/// R3 x SO(3) x R3 x R3 x R3 x S2: IMU propagation, and an iterated update that solves the
/// maximum a posteriori problem of the prior and the LiDAR residuals, re-linearised at each
/// iterate. The residuals touch position and attitude only, so the caller hands over their
/// normal equations (6 x 6) rather than the residuals themselves.
class ErrorStateKalmanFilter
{
public:
	using Matrix6d = Eigen::Matrix<double, 6, 6>;
	using Vector6d = Eigen::Matrix<double, 6, 1>;
	using Jacobian = Eigen::Matrix<double, index::kSize, index::kSize>;
	using NoiseJacobian = Eigen::Matrix<double, index::kSize, 12>;

	void initialise(const LioState &state, const Covariance &covariance);
	void set_noise(const ImuNoise &noise) { _noise = noise; }

	/// Propagates over `dt_s` with the sample held constant; false (nothing changed) if the
	/// sample is not finite or dt not positive.
	bool predict(const Eigen::Vector3d &gyro_rad_s, const Eigen::Vector3d &accel_m_s2, double dt_s);

	/// The state after dt_s of constant (gyro, accel) from `x`, without the covariance.
	static LioState propagate(const LioState &x, const Eigen::Vector3d &gyro_rad_s, const Eigen::Vector3d &accel_m_s2, double dt_s);
	/// d propagate(x [+] d) / d d at d = 0 (F), and the same for the noises [n_g, n_a, n_bg, n_ba] (G).
	static Jacobian state_jacobian(const LioState &x, const Eigen::Vector3d &gyro_rad_s, const Eigen::Vector3d &accel_m_s2, double dt_s);
	static NoiseJacobian noise_jacobian(const LioState &x, const Eigen::Vector3d &gyro_rad_s, double dt_s);

	/// The iterated update: begin_update() keeps the prior; each iterate() takes the normal
	/// equations of the residuals r = -h(x) evaluated at state() (information H'R^-1 H and
	/// H'R^-1 r over position and attitude), moves state() to the next iterate and returns the
	/// step; end_update() keeps the posterior covariance of the last iterate.
	void begin_update();
	ErrorVector iterate(const Matrix6d &information, const Vector6d &information_vector);
	void end_update();

	const LioState &state() const { return _state; }
	const Covariance &covariance() const { return _covariance; }

private:
	LioState _state;
	Covariance _covariance{Covariance::Identity()};
	ImuNoise _noise;
	LioState _prior;
	Covariance _prior_information{Covariance::Identity()};
	Covariance _posterior{Covariance::Identity()};
	bool _updating{false};
};

}  // namespace rfa::lio
