// SPDX-License-Identifier: MIT
#include "FixedTimeDetector.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include <vehicle_model/RotorGeometry.hpp>

namespace rfa::fdd
{

namespace
{

constexpr int kSubsteps = 4;  ///< observer integration steps per sample (the fractional powers are stiff near 0)

double sig(double e, double power)
{
	return std::copysign(std::pow(std::abs(e), power), e);
}

}  // namespace

bool FixedTimeDetector::configure(const FixedTimeSettings &settings, const ObserverModel &model, double sample_hz)
{
	if (!settings.valid() || !(sample_hz > 0.0) || !(model.inertia_kg_m2.minCoeff() > 0.0) || !(model.mass_kg > 0.0)
	    || !filters::LowPassFilter2p::valid(sample_hz, settings.force_cutoff_hz)) {
		return false;
	}

	_settings = settings;
	_model = model;
	_dt_s = 1.0 / sample_hz;
	_force_filter.configure(sample_hz, settings.force_cutoff_hz);
	reset();
	return true;
}

void FixedTimeDetector::reset()
{
	_started = false;
	_rotors = {};
	_timer_s = {};
	_failed_rotor = -1;
	_new_detection = false;
	_d_hat.setZero();
	_force_filter.reset(Eigen::Vector3d::Zero());
}

bool FixedTimeDetector::update(const DetectorInput &in)
{
	if (!in.command_thrust_n.allFinite() || !in.angular_velocity_rad_s.allFinite() || !in.specific_force_m_s2.allFinite()
	    || !in.attitude.allFinite() || !in.velocity_m_s.allFinite() || !(in.attitude.norm() > 0.5)) {
		_rejected++;
		return false;
	}

	const FixedTimeSettings &s = _settings;
	const ObserverModel &m = _model;
	const Eigen::Vector3d &w = in.angular_velocity_rad_s;
	const Eigen::Vector4d command = in.command_thrust_n.cwiseMax(0.0);
	const bool airborne = in.armed && (in.phase == FlightPhase::flying || in.phase == FlightPhase::takeoff);

	if (!_started || !airborne) {
		_w_hat = w;
		_d_hat.setZero();
		_lagged_thrust_n = command;
		_force_filter.reset(Eigen::Vector3d::Zero());
		_started = true;
		return true;
	}

	_lagged_thrust_n += (command - _lagged_thrust_n) * (1.0 - std::exp(-_dt_s / s.motor_time_constant_s));

	// The model the observer predicts with: commanded thrusts, rigid body, yaw damping.
	const double a = m.rotor_distance_m * 0.70710678118654752;
	Eigen::Vector3d torque = Eigen::Vector3d::Zero();

	for (int i = 0; i < 4; i++) {
		const auto &sign = RotorGeometry::kPositionSign[i];
		torque += Eigen::Vector3d(sign[1] * a, -sign[0] * a, RotorGeometry::kYawSign[i] * m.yaw_torque_coefficient_m) * _lagged_thrust_n[i];
	}

	torque.z() -= m.yaw_damping_n_m_s * w.z();
	const Eigen::Vector3d &inertia = m.inertia_kg_m2;
	const Eigen::Vector3d model_alpha = (torque - w.cross(inertia.cwiseProduct(w))).cwiseQuotient(inertia);

	const double omega = s.bandwidth_rad_s;
	const double k1 = omega, k2 = omega, k3 = 0.5 * omega * omega, k4 = 0.5 * omega * omega;
	const double alpha = s.alpha, beta = 2.0 - s.alpha;
	const double h = _dt_s / kSubsteps;

	for (int step = 0; step < kSubsteps; step++) {
		for (int axis = 0; axis < 3; axis++) {
			const double e = w[axis] - _w_hat[axis];
			_w_hat[axis] += h * (model_alpha[axis] + _d_hat[axis] + k1 * sig(e, alpha) + k2 * sig(e, beta));
			_d_hat[axis] += h * (k3 * sig(e, 2.0 * alpha - 1.0) + k4 * sig(e, 2.0 * beta - 1.0));
		}
	}

	// Force channel: commanded collective thrust less rotor drag against the measured m f_z.
	const Eigen::Quaterniond attitude = Eigen::Quaterniond(in.attitude[0], in.attitude[1], in.attitude[2], in.attitude[3]).normalized();
	const double body_vz = (attitude.conjugate() * in.velocity_m_s).z();
	const double force_loss = _lagged_thrust_n.sum() - m.drag_kg_s.z() * body_vz - m.mass_kg * in.specific_force_m_s2.z();
	const double force_filtered = _force_filter.apply(Eigen::Vector3d(force_loss, 0.0, 0.0)).x();

	// Expected minus actual torque is -I d_hat. The yaw channel is left out of the isolation: a
	// braking or coasting rotor's reaction torque (I_r w') dwarfs the yaw torque of its thrust and is
	// invisible without speed telemetry. The thrust, roll and pitch rows of M_t are orthogonal for an
	// X quadrotor, so their minimum-norm solution is t_i = T/4 + roll_i tau_x/(4a) + pitch_i tau_y/(4a):
	// a lost rotor gets 3/4 of its loss and the other three +-1/4, hence the 4/3 below.
	const Eigen::Vector3d torque_loss = -inertia.cwiseProduct(_d_hat);
	Eigen::Vector4d loss;

	for (int i = 0; i < 4; i++) {
		const auto &sign = RotorGeometry::kPositionSign[i];
		const double share = force_filtered / 4.0 + sign[1] * torque_loss.x() / (4.0 * a) - sign[0] * torque_loss.y() / (4.0 * a);
		loss[i] = share * 4.0 / 3.0;
	}

	for (int i = 0; i < 4; i++) {
		RotorReport &r = _rotors[i];
		r.propeller_index = _lagged_thrust_n[i] > s.min_command_thrust_n ? loss[i] / _lagged_thrust_n[i] : 0.0;
		r.thrust_loss = std::clamp(r.propeller_index, 0.0, 1.0);

		if (_failed_rotor >= 0) {
			continue;
		}

		const bool lost = r.propeller_index > s.loss_threshold;
		_timer_s[i] = lost ? _timer_s[i] + _dt_s : 0.0;

		if (lost && _timer_s[i] >= std::max(s.confirm_s, _dt_s) - 1e-9) {
			r.state = RotorState::motor_failed;
			r.detector = Detector::fixed_time_observer;
			r.detection_time_us = in.time_us;
			_failed_rotor = i;
			_new_detection = true;
		}
	}

	return true;
}

}  // namespace rfa::fdd
