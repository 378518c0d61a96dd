// SPDX-License-Identifier: MIT
#include "Motor.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::sim
{

void Motor::step(double dt_s, double setpoint_rpm)
{
	const double before = _speed_rpm;

	if (_failure == MotorFailure::jam) {
		_jam_remaining_s -= dt_s;

		if (_jam_remaining_s <= 0.0) {
			_failure = MotorFailure::none;
		}
	}

	switch (_failure) {
	case MotorFailure::none: {
			const bool armed = setpoint_rpm > 0.0 && std::isfinite(setpoint_rpm);
			const double target = armed ? std::clamp(setpoint_rpm, _params.rpm_idle, _rpm_max_effective) : 0.0;
			const double tau = _propeller_attached ? _params.time_constant_s : _params.time_constant_s * _params.unloaded_factor;
			_speed_rpm = target + (_speed_rpm - target) * std::exp(-dt_s / tau);
			break;
		}

	case MotorFailure::stop:
		_speed_rpm *= std::exp(-dt_s / _params.brake_tau_s);
		break;

	case MotorFailure::jam:
		_speed_rpm *= std::exp(-dt_s / _params.jam_tau_s);
		break;

	case MotorFailure::freewheel: {
			const double drag = _propeller_attached ? _params.yaw_torque_coefficient_m * _params.thrust_coefficient_n_rpm2
					    * (1.0 - _thrust_loss) : 0.0;
			const double c = (60.0 / (2.0 * 3.14159265358979323846)) * drag / _params.rotor_inertia_kg_m2;
			_speed_rpm = _speed_rpm / (1.0 + c * _speed_rpm * dt_s);
			break;
		}
	}

	if (_failure != MotorFailure::none && _failure != MotorFailure::freewheel && _speed_rpm < _params.stop_rpm) {
		_speed_rpm = 0.0;
	}

	_acceleration_rad_s2 = (_speed_rpm - before) * (2.0 * 3.14159265358979323846 / 60.0) / dt_s;
}

void Motor::fail_motor(MotorFailure failure, double duration_s)
{
	_failure = failure;
	_jam_remaining_s = failure == MotorFailure::jam ? duration_s : 0.0;
}

void Motor::repair()
{
	_failure = MotorFailure::none;
	_propeller_attached = true;
	_thrust_loss = 0.0;
}

double Motor::thrust_n() const
{
	if (!_propeller_attached) {
		return 0.0;
	}

	return _params.thrust_coefficient_n_rpm2 * (1.0 - _thrust_loss) * _speed_rpm * _speed_rpm;
}

}  // namespace rfa::sim
