// SPDX-License-Identifier: MIT
#include "ThrustLossObserver.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <vehicle_model/RotorGeometry.hpp>

namespace rfa::fdd
{

namespace
{

constexpr double kRpmToRadS = 2.0 * 3.14159265358979323846 / 60.0;
constexpr double kMinExpectedThrust_n = 0.2;  ///< below this a rotor's P_i is not meaningful
constexpr std::array<double, 4> kSpin{1.0, 1.0, -1.0, -1.0};  ///< rotor spin about z_B (yaw sign reversed)

}  // namespace

bool ThrustLossObserver::configure(const ObserverModel &model, double sample_hz, double cutoff_hz, const BiasSettings &bias)
{
	if (!(bias.time_constant_s >= 0.0) || !std::isfinite(bias.time_constant_s) || !(bias.suspicion > 0.0) || !(bias.rollback_s > 0.0)) {
		return false;
	}

	if (!(model.mass_kg > 0.0) || !(model.inertia_kg_m2.minCoeff() > 0.0) || !(model.thrust_coefficient_n_rpm2 > 0.0)
	    || !filters::LowPassFilter2p::valid(sample_hz, cutoff_hz)
	    || !filters::LowPassFilter2p::valid(sample_hz, model.angular_acceleration_cutoff_hz)
	    || !filters::LowPassFilter2p::valid(sample_hz, model.specific_force_cutoff_hz)) {
		return false;
	}

	RotorGeometry geometry;
	geometry.rotor_distance_m = model.rotor_distance_m;
	geometry.yaw_torque_coefficient_m = model.yaw_torque_coefficient_m;
	_effectiveness_inverse = effectiveness_matrix(geometry).inverse();
	_model = model;
	_force_filter.configure(sample_hz, cutoff_hz);
	_torque_filter.configure(sample_hz, cutoff_hz);
	_expected_alpha_filter.configure(sample_hz, model.angular_acceleration_cutoff_hz);
	_expected_torque_filter.configure(sample_hz, model.angular_acceleration_cutoff_hz);
	_expected_force_filter.configure(sample_hz, model.specific_force_cutoff_hz);
	_bias_settings = bias;
	reset();
	reset_bias();
	return true;
}

void ThrustLossObserver::reset_bias()
{
	_bias_n.setZero();
	_bias_history.fill(Eigen::Vector4d::Zero());
	_history_timer_s = 0.0;
	_frozen_s = 0.0;
}

void ThrustLossObserver::learn(const Eigen::Vector4d &raw_loss_n, double dt_s)
{
	const BiasSettings &b = _bias_settings;
	const bool suspicious = (_index.array() > b.suspicion).any();

	if (suspicious) {
		if (_frozen_s <= 0.0) {
			_bias_n = _bias_history.front();  // from before the loss began
			_bias_history.fill(_bias_n);
		}

		_frozen_s = b.rollback_s;
		return;
	}

	if (_frozen_s > 0.0) {
		_frozen_s -= dt_s;
		return;
	}

	_bias_n += (raw_loss_n - _bias_n) * std::min(1.0, dt_s / b.time_constant_s);
	_history_timer_s += dt_s;

	if (_history_timer_s >= b.rollback_s / kHistory) {
		_history_timer_s = 0.0;

		for (int k = 0; k + 1 < kHistory; k++) {
			_bias_history[k] = _bias_history[k + 1];
		}

		_bias_history[kHistory - 1] = _bias_n;
	}
}

void ThrustLossObserver::reset()
{
	_force_filter.reset(Eigen::Vector3d::Zero());
	_torque_filter.reset(Eigen::Vector3d::Zero());
	_started = false;
	_unexplained_rad_s2.setZero();
	_loss_n.setZero();
	_index.setZero();
	_expected_n.setZero();
}

bool ThrustLossObserver::update(const ObserverSample &s, bool learn_bias)
{
	if (!(s.dt_s > 0.0) || !s.rotor_rpm.allFinite() || !s.specific_force_m_s2.allFinite()
	    || !s.angular_acceleration_rad_s2.allFinite() || !s.angular_velocity_rad_s.allFinite()
	    || !s.body_velocity_m_s.allFinite()) {
		return false;
	}

	const ObserverModel &m = _model;
	const Eigen::Vector4d thrust = m.thrust_coefficient_n_rpm2 * s.rotor_rpm.cwiseAbs2();

	const bool first = !_started;

	if (!_started) {
		// Start from the first sample as steady: no filter transient, no speed derivative.
		_previous_rpm = s.rotor_rpm;
		_started = true;
	}

	const Eigen::Vector4d rpm_rate = (s.rotor_rpm - _previous_rpm) / s.dt_s;
	_previous_rpm = s.rotor_rpm;
	const Eigen::Vector3d &w = s.angular_velocity_rad_s;
	const Eigen::Vector3d inertia = m.inertia_kg_m2;

	// Eq. 19 along z_B: expected force (thrusts less rotor drag) minus the measured m f.
	const double expected_force = thrust.sum() - m.drag_kg_s.z() * s.body_velocity_m_s.z();

	// Eq. 20: expected torque of the measured thrusts (with yaw damping, the rotors' spin-up
	// reaction and their gyroscopic torque: the paper's A(r)) minus the measured I alpha + w x I w.
	RotorGeometry geometry;
	geometry.rotor_distance_m = m.rotor_distance_m;
	geometry.yaw_torque_coefficient_m = m.yaw_torque_coefficient_m;
	double momentum_z = 0.0, reaction_z = 0.0;

	for (int i = 0; i < 4; i++) {
		momentum_z += kSpin[i] * m.rotor_inertia_kg_m2 * s.rotor_rpm[i] * kRpmToRadS;
		reaction_z -= kSpin[i] * m.rotor_inertia_kg_m2 * rpm_rate[i] * kRpmToRadS;
	}

	const double a = geometry.arm_m();
	Eigen::Vector3d expected_torque = Eigen::Vector3d::Zero();

	for (int i = 0; i < 4; i++) {
		const auto &sign = RotorGeometry::kPositionSign[i];
		expected_torque += Eigen::Vector3d(sign[1] * a, -sign[0] * a, RotorGeometry::kYawSign[i] * m.yaw_torque_coefficient_m) * thrust[i];
	}

	expected_torque.z() += -m.yaw_damping_n_m_s * w.z() + reaction_z;
	expected_torque -= w.cross(Eigen::Vector3d(0.0, 0.0, momentum_z));
	const Eigen::Vector3d measured_torque = inertia.cwiseProduct(s.angular_acceleration_rad_s2) + w.cross(inertia.cwiseProduct(w));

	const Eigen::Vector3d expected_alpha = (expected_torque - w.cross(inertia.cwiseProduct(w))).cwiseQuotient(inertia);

	if (first) {
		_expected_alpha_filter.reset(expected_alpha);
		_expected_torque_filter.reset(expected_torque);
		_expected_force_filter.reset(Eigen::Vector3d(expected_force, 0.0, 0.0));
	}

	_unexplained_rad_s2 = s.angular_acceleration_rad_s2 - _expected_alpha_filter.apply(expected_alpha);

	const double force_loss = _expected_force_filter.apply(Eigen::Vector3d(expected_force, 0.0, 0.0)).x()
				  - m.mass_kg * s.specific_force_m_s2.z();
	const Eigen::Vector3d torque_loss = _expected_torque_filter.apply(expected_torque) - measured_torque;
	const double force_filtered = _force_filter.apply(Eigen::Vector3d(force_loss, 0.0, 0.0)).x();
	const Eigen::Vector3d torque_filtered = _torque_filter.apply(torque_loss);
	const Eigen::Vector4d residual(force_filtered, torque_filtered.x(), torque_filtered.y(), torque_filtered.z());
	const Eigen::Vector4d raw_loss_n = _effectiveness_inverse * residual;
	_loss_n = raw_loss_n - _bias_n;

	_expected_n = thrust;

	for (int i = 0; i < 4; i++) {
		_index[i] = thrust[i] > kMinExpectedThrust_n ? _loss_n[i] / thrust[i] : 0.0;
	}

	if (learn_bias && _bias_settings.time_constant_s > 0.0) {
		learn(raw_loss_n, s.dt_s);
	}

	return true;
}

}  // namespace rfa::fdd
