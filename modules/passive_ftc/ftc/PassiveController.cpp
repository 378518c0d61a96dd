// SPDX-License-Identifier: MIT
#include "PassiveController.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace rfa::ftc
{

namespace
{

/// Rotor i at (x, y) = a (sx, sy) (DESIGN.md section 5): roll torque a sy T, pitch torque -a sx T.
constexpr double kSx[4] = {1, -1, 1, -1};
constexpr double kSy[4] = {-1, 1, 1, -1};

/// Body-to-world rotation of a [w x y z] quaternion (normalised here).
Eigen::Matrix3d rotation_of(const Eigen::Vector4d &q)
{
	return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

}  // namespace

bool PassiveController::configure(const PassiveParams &params, double sample_hz)
{
	if (!params.valid() || !filters::LowPassFilter2p::valid(sample_hz, params.filter_cutoff_hz)) {
		return false;
	}

	_params = params;
	_dt_s = 1.0 / sample_hz;
	_torque_filter.configure(sample_hz, params.filter_cutoff_hz);
	_force_filter.configure(sample_hz, params.filter_cutoff_hz);
	reset();
	return true;
}

void PassiveController::reset()
{
	_started = false;
	_last_output.setZero();
	_integral_m_s2.setZero();
}

Eigen::Vector4d PassiveController::update(const PassiveInput &in)
{
	if (!in.position_m.allFinite() || !in.velocity_m_s.allFinite() || !in.attitude.allFinite() || !(in.attitude.norm() > 0.5)
	    || !in.angular_velocity_rad_s.allFinite() || !in.angular_acceleration_rad_s2.allFinite()
	    || !in.specific_force_m_s2.allFinite() || !in.measured_thrust_n.allFinite() || !in.reference_position_m.allFinite()
	    || !in.reference_velocity_m_s.allFinite() || !in.reference_acceleration_m_s2.allFinite()) {
		return _last_output;
	}

	const PassiveParams &p = _params;
	const double a = p.rotor_distance_m * 0.70710678118654752;
	const Eigen::Matrix3d R = rotation_of(in.attitude);
	const Eigen::Vector4d &T = in.measured_thrust_n;

	// What the measured rotor speeds produce, through the filter the IMU signals went through.
	Eigen::Vector3d produced_torque = Eigen::Vector3d::Zero();

	for (int i = 0; i < 4; i++) {
		produced_torque += Eigen::Vector3d(a * kSy[i], -a * kSx[i], 0.0) * T[i];
	}

	if (!_started) {
		_torque_filter.reset(produced_torque);
		_force_filter.reset(Eigen::Vector3d(T.sum(), 0.0, 0.0));
		_started = true;
	}

	const Eigen::Vector3d torque_f = _torque_filter.apply(produced_torque);
	const double thrust_f = _force_filter.apply(Eigen::Vector3d(T.sum(), 0.0, 0.0)).x();

	// Position loop: the acceleration the thrust must give, tilt limited. The integral takes the
	// steady tilt bias a spinning airframe's inner loops leave.
	const Eigen::Vector3d position_error = in.reference_position_m - in.position_m;
	_integral_m_s2 = (_integral_m_s2 + p.integral_gain * _dt_s * position_error)
			 .cwiseMax(-p.integral_limit_m_s2).cwiseMin(p.integral_limit_m_s2);
	Eigen::Vector3d force = in.reference_acceleration_m_s2 + p.position_gain * position_error
				+ p.velocity_gain * (in.reference_velocity_m_s - in.velocity_m_s) + _integral_m_s2;
	force.z() = std::max(force.z() + p.gravity_m_s2, 0.2 * p.gravity_m_s2);
	const double horizontal = force.head<2>().norm(), horizontal_max = force.z() * std::tan(p.tilt_max_rad);

	if (horizontal > horizontal_max) {
		force.head<2>() *= horizontal_max / horizontal;
	}

	const Eigen::Vector3d n_body = R.transpose() * force.normalized();

	// Incremental collective: produced thrust plus what closes the specific-force gap along z_B.
	const double collective = thrust_f + p.mass_kg * (force.dot(R.col(2)) - in.specific_force_m_s2.z());

	// Reduced attitude: turn z_B onto n. In the body frame n' = -w x n, so the rates
	// w_x = w_z n_x - k n_y, w_y = w_z n_y + k n_x drive n_x, n_y to 0 at any spin rate w_z.
	const Eigen::Vector3d &w = in.angular_velocity_rad_s;
	const double wx_des = w.z() * n_body.x() - p.attitude_gain * n_body.y();
	const double wy_des = w.z() * n_body.y() + p.attitude_gain * n_body.x();
	const Eigen::Vector2d alpha_des = p.rate_gain * (Eigen::Vector2d(wx_des, wy_des) - w.head<2>());

	// Incremental torque about x and y: the disturbance observer of the method.
	const Eigen::Vector2d torque = torque_f.head<2>()
				       + p.inertia_kg_m2.head<2>().cwiseProduct(alpha_des - in.angular_acceleration_rad_s2.head<2>());

	// Minimum-norm allocation of [T, tau_x, tau_y] (rows orthogonal for an X quadrotor); no yaw.
	Eigen::Vector4d out;

	for (int i = 0; i < 4; i++) {
		out[i] = std::clamp(collective / 4.0 + kSy[i] * torque.x() / (4.0 * a) - kSx[i] * torque.y() / (4.0 * a), 0.0,
				    p.rotor_thrust_max_n);
	}

	_last_output = out;
	return out;
}

}  // namespace rfa::ftc
