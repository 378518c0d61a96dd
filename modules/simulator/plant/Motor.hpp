// SPDX-License-Identifier: MIT
#pragma once

namespace rfa::sim
{

/// What happened to a rotor's drive (DESIGN.md section 6).
enum class MotorFailure { none, stop, freewheel, jam };

/// ESC + motor + propeller of one rotor. Speeds in rpm.
///
/// Spin-down models, each an exact solution over a step:
///  - driven: first order towards the clamped setpoint, time constant sigma (sigma * unloaded_factor
///    with the propeller gone: the unloaded motor gets there faster);
///  - stop (ESC fault, damped mode): active braking, w' = -w / brake_tau_s, 0 below stop_rpm
///    (6 ms: from hover speed to rest in about 40 ms);
///  - freewheel (drive lost): coasting against the propeller's drag torque kappa_t k_n w^2 with the
///    rotor inertia alone: w(t) = w0 / (1 + c w0 t), c = (60 / 2 pi) kappa_t k_n / I_r, about 0.3 s
///    to half speed from hover and 3 s to a tenth;
///  - jam (propeller hit): w' = -w / jam_tau_s (1 ms, stopped within a few ms) for the jam
///    duration, then driven again from rest.
struct MotorParams {
	double time_constant_s{0.030};
	double rpm_max{25000.0};
	double rpm_idle{1500.0};
	double thrust_coefficient_n_rpm2{1.41e-8};
	double yaw_torque_coefficient_m{0.0107};
	double rotor_inertia_kg_m2{6.0e-6};  ///< 5-inch propeller (4 g over 12.7 cm) and motor bell
	double unloaded_factor{0.25};
	double brake_tau_s{0.006};
	double jam_tau_s{0.001};
	double stop_rpm{30.0};
};

class Motor
{
public:
	explicit Motor(const MotorParams &params = {}) : _params(params), _rpm_max_effective(params.rpm_max) {}

	/// Also restores the top speed to rpm_max.
	void set_params(const MotorParams &params)
	{
		_params = params;
		_rpm_max_effective = params.rpm_max;
	}

	/// Top speed the supply allows from now on (a sagging battery), at least the idle speed [rpm].
	void set_rpm_max_effective(double rpm) { _rpm_max_effective = rpm > _params.rpm_idle ? rpm : _params.rpm_idle; }
	double rpm_max_effective() const { return _rpm_max_effective; }

	/// Advances by dt_s with the ESC's speed setpoint; a setpoint <= 0 means disarmed (no drive).
	void step(double dt_s, double setpoint_rpm);

	void fail_motor(MotorFailure failure, double duration_s = 0.0);
	void remove_propeller() { _propeller_attached = false; }
	void damage_propeller(double thrust_loss) { _thrust_loss = thrust_loss; }
	void repair();

	double speed_rpm() const { return _speed_rpm; }
	double speed_rad_s() const { return _speed_rpm * (2.0 * 3.14159265358979323846 / 60.0); }
	/// Rotor acceleration over the last step [rad/s^2], for the reaction torque on the body.
	double acceleration_rad_s2() const { return _acceleration_rad_s2; }

	/// k_n (1 - loss) w^2; 0 without propeller.
	double thrust_n() const;

	MotorFailure motor_failure() const { return _failure; }
	bool propeller_attached() const { return _propeller_attached; }
	double thrust_loss() const { return _thrust_loss; }

	/// Test hook: sets the speed directly.
	void set_speed_rpm(double rpm) { _speed_rpm = rpm; }

private:
	MotorParams _params;
	double _rpm_max_effective;  ///< rpm_max unless the supply limits it
	double _speed_rpm{0.0};
	double _acceleration_rad_s2{0.0};
	MotorFailure _failure{MotorFailure::none};
	double _jam_remaining_s{0.0};
	bool _propeller_attached{true};
	double _thrust_loss{0.0};
};

}  // namespace rfa::sim
