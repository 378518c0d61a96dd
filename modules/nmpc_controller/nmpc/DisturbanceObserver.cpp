// SPDX-License-Identifier: MIT
#include "DisturbanceObserver.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::nmpc
{

const char *to_string(DisturbanceUpdate update)
{
	switch (update) {
	case DisturbanceUpdate::updated: return "updated";

	case DisturbanceUpdate::anchored: return "anchored";

	case DisturbanceUpdate::held: return "held";

	case DisturbanceUpdate::same_sample: return "same_sample";

	case DisturbanceUpdate::not_finite: return "not_finite";

	case DisturbanceUpdate::outlier: return "outlier";

	case DisturbanceUpdate::sudden_change: return "sudden_change";
	}

	return "?";
}

bool DisturbanceObserverParams::valid(std::string *reason) const
{
	const auto fail = [reason](const char *why) {
		if (reason != nullptr) {
			*reason = why;
		}

		return false;
	};
	const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };

	if (!positive(time_constant_s)) {
		return fail("the disturbance time constant must be positive");
	}

	if (!(std::isfinite(force_max_n) && force_max_n >= 0.0 && std::isfinite(torque_max_n_m) && torque_max_n_m >= 0.0)) {
		return fail("the disturbance bounds must be finite and not negative");
	}

	if (!positive(max_interval_s) || !positive(max_residual_m_s2) || !positive(max_residual_rad_s2)) {
		return fail("the sample interval and residual limits must be positive");
	}

	if (!positive(change_time_constant_s) || !positive(change_torque_n_m) || !positive(actuator_gap_n)
	    || !(std::isfinite(change_hold_s) && change_hold_s >= 0.0)) {
		return fail("the sudden-change filter and thresholds must be positive and its hold not negative");
	}

	return true;
}

bool DisturbanceObserver::configure(const ModelParams &model, const DisturbanceObserverParams &params)
{
	if (!model.valid() || !params.valid()) {
		return false;
	}

	_model = model;
	_model.force_disturbance_n.setZero();
	_model.torque_disturbance_n_m.setZero();
	_params = params;
	_failed_rotor = -1;
	reset();
	return true;
}

bool DisturbanceObserver::set_params(const DisturbanceObserverParams &params)
{
	if (!params.valid()) {
		return false;
	}

	_params = params;
	clamp_estimate();
	return true;
}

void DisturbanceObserver::reset()
{
	_have_anchor = false;
	_force_n.setZero();
	_torque_n_m.setZero();
	_raw_force_n.setZero();
	_raw_torque_n_m.setZero();
	_change_torque_n_m.setZero();
	_actuator_gap_n.setZero();
	_change_held_s = 0.0;
}

void DisturbanceObserver::set_failed_rotor(int rotor)
{
	const int failed = rotor >= 0 && rotor < 4 ? rotor : -1;

	if (failed != _failed_rotor) {
		// The force and the roll and pitch torque stay: a CoG offset, a heavier vehicle or a
		// misaligned thrust are the same airframe after the failure, and a three-rotor flight that
		// had to learn them again would have lost height by then (a CoG a few millimetres towards
		// the lost rotor). The yaw torque goes: it was the four rotors' kappa_t mismatch. The
		// transient before detection was held off (sudden_change), and the next sample only anchors.
		_failed_rotor = failed;
		_torque_n_m.z() = 0.0;
		_change_torque_n_m.setZero();
		_actuator_gap_n.setZero();
		_change_held_s = 0.0;
		restart_interval();
	}
}

void DisturbanceObserver::clamp_estimate()
{
	const double f = _params.force_max_n, t = _params.torque_max_n_m;
	_force_n = _force_n.cwiseMax(-f).cwiseMin(f);
	_torque_n_m = _torque_n_m.cwiseMax(-t).cwiseMin(t);
}

bool DisturbanceObserver::sudden_change(double dt_s, const Eigen::Vector3d &torque_n_m, const Eigen::Vector4d &actuator_gap_n)
{
	const double beta = std::min(dt_s / _params.change_time_constant_s, 1.0);
	_change_torque_n_m += beta * (torque_n_m - _change_torque_n_m);
	_actuator_gap_n += beta * (actuator_gap_n - _actuator_gap_n);
	const bool large = _change_torque_n_m.lpNorm<Eigen::Infinity>() > _params.change_torque_n_m
			   || _actuator_gap_n.maxCoeff() > _params.actuator_gap_n;

	if (!large) {
		_change_held_s = 0.0;
		return false;
	}

	_change_held_s += dt_s;
	return _change_held_s <= _params.change_hold_s;
}

DisturbanceUpdate DisturbanceObserver::update(uint64_t sample_us, const StateVector &x_measured, const InputVector &commanded_n,
		bool learn)
{
	const double norm = x_measured.segment<4>(idx::q).norm();

	if (!x_measured.allFinite() || !(norm > 0.5)) {
		return DisturbanceUpdate::not_finite;
	}

	StateVector x = x_measured;
	x.segment<4>(idx::q) /= norm;

	if (_failed_rotor >= 0) {
		x[idx::t + _failed_rotor] = 0.0;
	}

	const auto anchor = [this, sample_us, &x](DisturbanceUpdate result) {
		_anchor = x;
		_anchor_us = sample_us;
		_have_anchor = true;
		return result;
	};

	if (_have_anchor && sample_us == _anchor_us) {
		return DisturbanceUpdate::same_sample;
	}

	if (!_have_anchor || sample_us < _anchor_us) {
		return anchor(DisturbanceUpdate::anchored);
	}

	const double dt_s = static_cast<double>(sample_us - _anchor_us) * 1e-6;

	if (dt_s > _params.max_interval_s) {
		return anchor(DisturbanceUpdate::anchored);
	}

	if (!learn) {
		return anchor(DisturbanceUpdate::held);
	}

	// The model with the current estimate over the interval, with the thrusts flown: their mean,
	// held (the motor lag has nothing to do when its input equals its state). At the fixed point the
	// disturbed model predicts what was measured, drag and yaw damping on the prediction included.
	StateVector start = _anchor;
	const InputVector thrust = 0.5 * (_anchor.segment<4>(idx::t) + x.segment<4>(idx::t));
	start.segment<4>(idx::t) = thrust;
	_model.force_disturbance_n = _force_n;
	_model.torque_disturbance_n_m = _torque_n_m;
	const StateVector predicted = step(start, thrust, dt_s, 1, _model);

	const Eigen::Vector3d accel_m_s2 = (x.segment<3>(idx::v) - predicted.segment<3>(idx::v)) / dt_s;
	const Eigen::Vector3d ang_accel_rad_s2 = (x.segment<3>(idx::w) - predicted.segment<3>(idx::w)) / dt_s;
	// A non-finite prediction counts as implausible too.
	const bool plausible = accel_m_s2.allFinite() && ang_accel_rad_s2.allFinite()
			       && accel_m_s2.lpNorm<Eigen::Infinity>() <= _params.max_residual_m_s2
			       && ang_accel_rad_s2.lpNorm<Eigen::Infinity>() <= _params.max_residual_rad_s2;

	if (!plausible) {
		return anchor(DisturbanceUpdate::outlier);
	}

	const Eigen::Vector3d innovation_force_n = _model.mass_kg * accel_m_s2;
	const Eigen::Vector3d innovation_torque_n_m = _model.inertia_kg_m2.cwiseProduct(ang_accel_rad_s2);

	// How far each rotor's thrust is from its command (none for a failed rotor or unknown commands).
	Eigen::Vector4d gap_n = Eigen::Vector4d::Zero();

	for (int i = 0; i < 4; i++) {
		if (i != _failed_rotor && std::isfinite(commanded_n[i])) {
			gap_n[i] = std::abs(commanded_n[i] - x[idx::t + i]);
		}
	}

	if (sudden_change(dt_s, innovation_torque_n_m, gap_n)) {
		return anchor(DisturbanceUpdate::sudden_change);
	}

	_raw_force_n = _force_n + innovation_force_n;
	_raw_torque_n_m = _torque_n_m + innovation_torque_n_m;
	const double alpha = std::min(dt_s / _params.time_constant_s, 1.0);
	_force_n += alpha * (_raw_force_n - _force_n);
	_torque_n_m += alpha * (_raw_torque_n_m - _torque_n_m);
	clamp_estimate();
	return anchor(DisturbanceUpdate::updated);
}

}  // namespace rfa::nmpc
