// SPDX-License-Identifier: MIT
#include "FailureDetector.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "TakeoffDetector.hpp"

namespace rfa::fdd
{

namespace
{

constexpr double kGravity_m_s2 = 9.80665;
/// A rotor the takeoff index names is a motor failure if it turns slower than a healthy motor
/// would by this much: a braking motor falls behind within milliseconds, a motor without its
/// propeller runs ahead.
constexpr double kTakeoffMotorResponse = 0.9;
constexpr double kClimbSpeed_m_s = 0.2;
constexpr double kClearance_m = 0.05;

/// Body-to-world rotation of a [w x y z] quaternion (normalised here).
Eigen::Matrix3d rotation_of(const Eigen::Vector4d &q)
{
	return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

}  // namespace

const char *to_string(RotorState state)
{
	switch (state) {
	case RotorState::ok: return "ok";

	case RotorState::motor_failed: return "motor failed";

	case RotorState::propeller_failed: return "propeller failed";

	case RotorState::degraded: return "degraded";

	case RotorState::esc_offline: return "esc offline";
	}

	return "?";
}

const char *to_string(Detector detector)
{
	switch (detector) {
	case Detector::none: return "-";

	case Detector::motor_index: return "motor index";

	case Detector::propeller_observer: return "propeller observer";

	case Detector::takeoff: return "takeoff";

	case Detector::oracle: return "oracle";

	case Detector::motor_response: return "motor response";

	case Detector::fixed_time_observer: return "fixed-time observer";
	}

	return "?";
}

bool DetectorSettings::valid(std::string *reason) const
{
	const auto fail = [reason](const char *why) {
		if (reason != nullptr) {
			*reason = why;
		}

		return false;
	};
	const auto in_unit = [](double v) { return v > 0.0 && v <= 1.0; };

	if (!in_unit(motor_index_threshold) || !in_unit(response_threshold)) {
		return fail("motor index thresholds (gamma_M, response) must be in (0, 1]");
	}

	if (!in_unit(propeller_threshold) || !in_unit(degraded_threshold)) {
		return fail("propeller thresholds (gamma_P, degraded) must be in (0, 1]");
	}

	if (!(propeller_isolation > 0.0 && propeller_isolation <= 1.0)) {
		return fail("the propeller isolation ratio must be in (0, 1]");
	}

	if (!(std::isfinite(propeller_min_thrust_n) && propeller_min_thrust_n >= 0.0)) {
		return fail("the propeller detector's minimum expected thrust must be finite and not negative");
	}

	if (!(degraded_threshold < propeller_threshold)) {
		return fail("the degraded threshold must stay below gamma_P");
	}

	if (!(motor_min_command_rpm >= 0.0)) {
		return fail("the minimum command for the motor index must not be negative");
	}

	if (!(motor_confirm_s >= 0.0 && response_confirm_s >= 0.0 && propeller_confirm_s >= 0.0 && degraded_confirm_s >= 0.0
	      && takeoff_confirm_s >= 0.0)) {
		return fail("confirmation windows must not be negative");
	}

	if (!(takeoff_angular_threshold_rad_s2 > 0.0 && takeoff_acceleration_threshold_m_s2 > 0.0)) {
		return fail("takeoff thresholds must be positive");
	}

	if (!(takeoff_relative_threshold >= 0.0 && takeoff_relative_threshold <= 1.0)) {
		return fail("the relative takeoff threshold must be in [0, 1]");
	}

	if (!(motor_time_constant_tolerance >= 1.0 && motor_time_constant_tolerance <= 10.0)) {
		return fail("motor time constant tolerance must be in [1, 10]");
	}

	if (!(motor_time_constant_s > 0.0 && rpm_max > 0.0)) {
		return fail("motor time constant and maximum rpm must be positive");
	}

	if (!(observer_cutoff_hz > 0.0)) {
		return fail("the observer cutoff must be positive");
	}

	if (!(std::isfinite(bias_time_constant_s) && bias_time_constant_s >= 0.0)) {
		return fail("the observer's bias time constant must be finite and not negative");
	}

	return true;
}

bool FailureDetector::set_thresholds(const DetectorSettings &settings, std::string *reason)
{
	if (!settings.valid(reason)) {
		return false;
	}

	if (settings.observer_cutoff_hz != _settings.observer_cutoff_hz
	    || settings.bias_time_constant_s != _settings.bias_time_constant_s) {
		if (reason != nullptr) {
			*reason = "the observer cutoff and bias time constant change only at configure (start)";
		}

		return false;
	}

	_settings = settings;
	return true;
}

bool FailureDetector::configure(const DetectorSettings &settings, const ObserverModel &model, double sample_hz)
{
	BiasSettings bias;
	bias.time_constant_s = settings.bias_time_constant_s;
	bias.suspicion = settings.degraded_threshold;  // a partial loss beginning is never learnt

	if (!settings.valid() || !(sample_hz > 0.0) || !_observer.configure(model, sample_hz, settings.observer_cutoff_hz, bias)) {
		return false;
	}

	_settings = settings;
	_dt_s = 1.0 / sample_hz;
	const double arm_m = model.rotor_distance_m * 0.70710678118654752;
	_arm_over_inertia = {arm_m / model.inertia_kg_m2.x(), arm_m / model.inertia_kg_m2.y()};
	reset();
	return true;
}

void FailureDetector::reset()
{
	_rotors = {};
	_observer.reset();
	_modelled_rpm.setConstant(-1.0);  // set from the first measurement
	_motor_timer_s = {};
	_response_timer_s = {};
	_propeller_timer_s = {};
	_degraded_timer_s = {};
	_takeoff_timer_s = {};
	_climbing = false;
	_takeoff_start_known = false;
	_failed_rotor = -1;
	_new_detection = false;
}

bool FailureDetector::confirmed(double &timer_s, bool condition, double confirm_s) const
{
	// Consecutive samples: the first one that meets the condition counts one period.
	timer_s = condition ? timer_s + _dt_s : 0.0;
	return condition && timer_s >= std::max(confirm_s, _dt_s) - 1e-9;
}

void FailureDetector::latch(int rotor, RotorState state, Detector detector, uint64_t time_us)
{
	RotorReport &r = _rotors[rotor];

	if (r.state == RotorState::motor_failed || r.state == RotorState::propeller_failed) {
		return;
	}

	r.state = state;
	r.detector = detector;
	r.detection_time_us = time_us;
	_new_detection = true;

	if (state == RotorState::motor_failed || state == RotorState::propeller_failed) {
		_failed_rotor = rotor;
		r.thrust_loss = 1.0;
	}
}

bool FailureDetector::accept(const DetectorInput &in)
{
	if (!in.command_rpm.allFinite() || !in.measured_rpm.allFinite() || !in.specific_force_m_s2.allFinite()
	    || !in.angular_acceleration_rad_s2.allFinite() || !in.angular_velocity_rad_s.allFinite()
	    || !in.attitude.allFinite() || !in.velocity_m_s.allFinite() || !std::isfinite(in.position_z_m)
	    || !(in.attitude.norm() > 0.5)) {
		_rejected++;
		return false;
	}

	return true;
}

void FailureDetector::update_motor_indices(const DetectorInput &in, const Eigen::Vector4d &command)
{
	const DetectorSettings &s = _settings;

	// The lowest speed a healthy motor could have now: the first-order lag of the plant's motors,
	// the slowest allowed time constant while speeding up and the fastest while slowing down (a
	// real motor is not its model; by comparison of the lag equations no healthy one falls below).
	if (_modelled_rpm[0] < 0.0 || !in.armed) {
		_modelled_rpm = in.measured_rpm;
	} else {
		const double k = s.motor_time_constant_tolerance;

		for (int i = 0; i < 4; i++) {
			const double tau_s = command[i] >= _modelled_rpm[i] ? s.motor_time_constant_s * k : s.motor_time_constant_s / k;
			_modelled_rpm[i] += (command[i] - _modelled_rpm[i]) * (1.0 - std::exp(-_dt_s / tau_s));
		}
	}

	for (int i = 0; i < 4; i++) {
		RotorReport &r = _rotors[i];
		// M_i against the speed the motor should have reached by now (the command through the motor
		// lag), not the raw command: a step of the command (spin-up at takeoff) is no failure. Only
		// while the motor is asked to turn.
		r.motor_index = _modelled_rpm[i] >= s.motor_min_command_rpm && command[i] >= s.motor_min_command_rpm
				? in.measured_rpm[i] / _modelled_rpm[i] : 1.0;
		const bool online = (in.esc_online_mask >> i) & 1;

		if (!online && r.state == RotorState::ok) {
			r.state = RotorState::esc_offline;
		} else if (online && r.state == RotorState::esc_offline) {
			r.state = RotorState::ok;
		}
	}
}

void FailureDetector::update_observer(const DetectorInput &in, const Eigen::Matrix3d &R)
{
	const bool airborne = in.armed && in.phase == FlightPhase::flying;
	const bool taking_off = in.armed && in.phase == FlightPhase::takeoff;

	if (airborne || taking_off) {
		ObserverSample sample;
		sample.dt_s = _dt_s;
		sample.rotor_rpm = in.measured_rpm;
		sample.specific_force_m_s2 = in.specific_force_m_s2;
		sample.angular_acceleration_rad_s2 = in.angular_acceleration_rad_s2;
		sample.angular_velocity_rad_s = in.angular_velocity_rad_s;
		sample.body_velocity_m_s = R.transpose() * in.velocity_m_s;
		// The airframe's residual is learnt in flight while every rotor is fine.
		_observer.update(sample, airborne && _failed_rotor < 0);

		for (int i = 0; i < 4; i++) {
			_rotors[i].propeller_index = airborne ? _observer.propeller_index()[i] : 0.0;
		}
	} else {
		_observer.reset();

		for (RotorReport &r : _rotors) {
			r.propeller_index = 0.0;
		}
	}
}

bool FailureDetector::detect_motor_stop(int i, const DetectorInput &in, double command_rpm)
{
	const DetectorSettings &s = _settings;
	const bool online = (in.esc_online_mask >> i) & 1;
	const bool stopped = command_rpm >= s.motor_min_command_rpm && _rotors[i].motor_index <= s.motor_index_threshold;

	if (online && confirmed(_motor_timer_s[i], stopped, s.motor_confirm_s)) {
		latch(i, RotorState::motor_failed, Detector::motor_index, in.time_us);
		return true;
	}

	return false;
}

bool FailureDetector::detect_motor_coasting(int i, const DetectorInput &in)
{
	const DetectorSettings &s = _settings;
	const bool online = (in.esc_online_mask >> i) & 1;
	const bool slow = _modelled_rpm[i] >= s.motor_min_command_rpm && _rotors[i].motor_index <= s.response_threshold;

	if (online && confirmed(_response_timer_s[i], slow, s.response_confirm_s)) {
		latch(i, RotorState::motor_failed, Detector::motor_response, in.time_us);
		return true;
	}

	return false;
}

bool FailureDetector::isolated_loss(int i) const
{
	const Eigen::Vector4d &loss_n = _observer.thrust_loss_n();

	for (int k = 0; k < 4; k++) {
		if (k != i && std::abs(loss_n[k]) > _settings.propeller_isolation * loss_n[i]) {
			return false;
		}
	}

	return true;
}

bool FailureDetector::detect_propeller_loss(int i, const DetectorInput &in, bool airborne)
{
	const DetectorSettings &s = _settings;
	const RotorReport &r = _rotors[i];
	// A rotor that turns as commanded but lifts (almost) nothing, alone.
	const bool turning = r.motor_index > s.response_threshold && _observer.expected_thrust_n()[i] >= s.propeller_min_thrust_n;
	const bool lost = turning && r.propeller_index > s.propeller_threshold && isolated_loss(i);

	if (airborne && confirmed(_propeller_timer_s[i], lost, s.propeller_confirm_s)) {
		latch(i, RotorState::propeller_failed, Detector::propeller_observer, in.time_us);
		return true;
	}

	return false;
}

void FailureDetector::detect_partial_loss(int i, const DetectorInput &in, bool airborne)
{
	const DetectorSettings &s = _settings;
	RotorReport &r = _rotors[i];
	const bool turning = r.motor_index > s.response_threshold && _observer.expected_thrust_n()[i] >= s.propeller_min_thrust_n;

	if (airborne && r.state == RotorState::ok
	    && confirmed(_degraded_timer_s[i], turning && r.propeller_index > s.degraded_threshold && isolated_loss(i),
			 s.degraded_confirm_s)) {
		latch(i, RotorState::degraded, Detector::propeller_observer, in.time_us);
	}

	if (airborne) {
		r.thrust_loss = std::clamp(r.propeller_index, 0.0, 1.0);
	}
}

bool FailureDetector::detect_takeoff_failure(const DetectorInput &in, const Eigen::Matrix3d &R)
{
	const DetectorSettings &s = _settings;

	// The takeoff index needs the vehicle clear of the ground: a leg lifting first in a gust rocks
	// the airframe by a torque no rotor explains.
	if (in.phase != FlightPhase::takeoff) {
		_takeoff_start_known = false;
	} else if (!_takeoff_start_known) {
		_takeoff_start_z_m = in.position_z_m;
		_takeoff_start_known = true;
	}

	// Not latched: a vehicle that lifts in a gust may settle back on a leg.
	_climbing = in.phase == FlightPhase::takeoff
		    && (in.velocity_m_s.z() >= kClimbSpeed_m_s || in.position_z_m - _takeoff_start_z_m >= kClearance_m);

	if (!_climbing) {
		_takeoff_timer_s = {};
		return false;
	}

	// Horizontal acceleration in the heading frame (yaw removed): R f + g.
	const Eigen::Vector3d acceleration = R * in.specific_force_m_s2 - Eigen::Vector3d(0.0, 0.0, kGravity_m_s2);
	const double yaw = std::atan2(R(1, 0), R(0, 0));
	const double c = std::cos(yaw), sn = std::sin(yaw);
	const Eigen::Vector2d horizontal(c * acceleration.x() + sn * acceleration.y(), -sn * acceleration.x() + c * acceleration.y());
	// The angular acceleration the rotor speeds do not explain: the controller's own roll and
	// pitch commands (gusts at liftoff) are explained, a lost rotor's torque is not.
	const Eigen::Vector2d unexplained = _observer.unexplained_angular_acceleration().head<2>();
	const Eigen::Vector2d lost_rotor_rad_s2 = _observer.expected_thrust_n().mean() * _arm_over_inertia;
	const Eigen::Vector2d threshold_rad_s2 =
		(s.takeoff_relative_threshold * lost_rotor_rad_s2).cwiseMax(s.takeoff_angular_threshold_rad_s2);
	const int rotor = takeoff_rotor(unexplained, horizontal, threshold_rad_s2, s.takeoff_acceleration_threshold_m_s2);

	for (int i = 0; i < 4; i++) {
		if (confirmed(_takeoff_timer_s[i], rotor == i, s.takeoff_confirm_s)) {
			const bool motor = _rotors[i].motor_index <= kTakeoffMotorResponse;
			latch(i, motor ? RotorState::motor_failed : RotorState::propeller_failed, Detector::takeoff, in.time_us);
			return true;
		}
	}

	return false;
}

bool FailureDetector::update(const DetectorInput &in)
{
	if (!accept(in)) {
		return false;
	}

	const Eigen::Vector4d command = in.command_rpm.cwiseMax(0.0).cwiseMin(_settings.rpm_max);
	const Eigen::Matrix3d R = rotation_of(in.attitude);
	update_motor_indices(in, command);
	update_observer(in, R);

	if (!in.armed || _failed_rotor >= 0) {
		return true;  // a failure is latched: nothing more to diagnose (see the class comment)
	}

	// Per rotor, the most direct evidence first; the first confirmed failure ends the diagnosis.
	const bool airborne = in.phase == FlightPhase::flying;

	for (int i = 0; i < 4; i++) {
		if (detect_motor_stop(i, in, command[i]) || detect_motor_coasting(i, in) || detect_propeller_loss(i, in, airborne)) {
			return true;
		}

		detect_partial_loss(i, in, airborne);
	}

	detect_takeoff_failure(in, R);
	return true;
}

}  // namespace rfa::fdd
