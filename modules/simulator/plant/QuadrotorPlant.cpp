// SPDX-License-Identifier: MIT
#include "QuadrotorPlant.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::sim
{

const char *to_string(CrashReason reason)
{
	switch (reason) {
	case CrashReason::none: return "none";

	case CrashReason::impact_speed: return "ground impact too fast";

	case CrashReason::tilt: return "ground contact tilted over 70 deg";

	case CrashReason::obstacle: return "obstacle contact";
	}

	return "?";
}

double ground_effect_ratio(double height_m, double radius_m)
{
	const double h = std::max(height_m, 0.5 * radius_m);
	const double x = radius_m / (4.0 * h);
	return 1.0 / (1.0 - x * x);
}

QuadrotorPlant::QuadrotorPlant(const PlantParams &params)
{
	set_params(params);
}

void QuadrotorPlant::set_params(const PlantParams &params)
{
	_params = params;
	const VehicleModel &v = params.vehicle;
	_truth = flown_vehicle(v, params.motor.rotor_inertia_kg_m2, params.deviation);
	_geometry.rotor_distance_m = v.rotor_distance_m;
	_geometry.yaw_torque_coefficient_m = v.yaw_torque_coefficient_m;
	_effectiveness = effectiveness_matrix(_geometry);
	_inertia_diag = _truth.inertia_kg_m2;

	for (int i = 0; i < 4; i++) {
		const RotorTruth &rotor = _truth.rotors[i];
		// Thrust acts at the rotor, torques are about the (possibly offset) CoG.
		const Eigen::Vector3d arm = _geometry.position(i) - _truth.cog_offset_m;
		const Eigen::Vector3d torque_per_newton = arm.cross(Eigen::Vector3d::UnitZ());
		_effectiveness(1, i) = torque_per_newton.x();
		_effectiveness(2, i) = torque_per_newton.y();
		_effectiveness(3, i) = RotorGeometry::kYawSign[i] * rotor.yaw_torque_coefficient_m;

		MotorParams motor = params.motor;
		motor.time_constant_s = rotor.time_constant_s;
		motor.rpm_max = rotor.rpm_max;
		motor.rpm_idle = v.rpm_idle;
		motor.thrust_coefficient_n_rpm2 = rotor.thrust_coefficient_n_rpm2;
		motor.yaw_torque_coefficient_m = rotor.yaw_torque_coefficient_m;
		motor.rotor_inertia_kg_m2 = _truth.rotor_inertia_kg_m2;
		_motors[i].set_params(motor);
	}

	_battery.set_params(params.effects.battery);
}

void QuadrotorPlant::reset(const RigidBodyState &state, bool on_ground)
{
	_state = state;
	_state.attitude.normalize();
	on_ground = on_ground && _params.ground;  // without a ground there is nothing to rest on
	_contact = on_ground ? ContactState::on_ground : ContactState::airborne;
	_crash_reason = CrashReason::none;
	_impact_speed_m_s = 0.0;
	_acceleration_m_s2.setZero();
	_angular_acceleration_rad_s2.setZero();
	_battery.reset();

	if (on_ground) {
		rest_on_ground();
	}
}

QuadrotorPlant::RotorLoads QuadrotorPlant::rotor_loads(const RigidBodyState &s, const Eigen::Vector4d &thrusts_n) const
{
	const UnmodelledEffects &e = _params.effects;
	const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
	const Eigen::Vector3d air_velocity_body = R.transpose() * (s.velocity_m_s - _wind.velocity_m_s());
	RotorLoads loads{thrusts_n, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};

	for (int i = 0; i < 4; i++) {
		const Motor &motor = _motors[i];

		if (!motor.propeller_attached()) {
			continue;
		}

		// What is left of the blades scales their drag and inflow terms as it scales k_n.
		const double blades = 1.0 - motor.thrust_loss();
		const double w_rad_s = motor.speed_rad_s();
		const Eigen::Vector3d r = _geometry.position(i) - _truth.cog_offset_m;  // hub from the CoG
		const Eigen::Vector3d v = air_velocity_body + s.angular_velocity_rad_s.cross(r);

		// Blade element theory, linear in the inflow (Hoffmann et al. 2007, AIAA GNC): climbing
		// through the rotor disc lowers the blades' angle of attack.
		double thrust_n = std::max(0.0, thrusts_n[i] - blades * e.inflow_n_s2_m * w_rad_s * v.z());

		// Ground effect, Cheeseman & Bennett 1955 (ARC R&M 3021), from the hub's height.
		if (e.ground_effect && _params.ground) {
			const double height_m = s.position_m.z() + (R * r).z() + e.gear_height_m;
			thrust_n *= ground_effect_ratio(height_m, e.propeller_radius_m);
		}

		loads.thrusts_n[i] = thrust_n;

		// Rotor drag / blade flapping, F = -k_rd w v_inplane (Mahony, Kumar, Corke 2012, IEEE RAM;
		// Faessler et al. 2018, RA-L), applied at the hub.
		const Eigen::Vector3d force_n = -blades * e.rotor_drag_n_s2_m * w_rad_s * Eigen::Vector3d(v.x(), v.y(), 0.0);
		loads.force_n += force_n;
		loads.torque_n_m += r.cross(force_n);
	}

	return loads;
}

QuadrotorPlant::Derivative QuadrotorPlant::derivative(const RigidBodyState &s, const Eigen::Vector4d &thrusts_n,
		const Eigen::Vector3d &rotor_momentum_body, const Eigen::Vector3d &reaction_torque_body) const
{
	const VehicleTruth &v = _truth;
	const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
	RotorLoads loads;

	if (_params.effects.enabled) {
		loads = rotor_loads(s, thrusts_n);
	}

	// The yaw torque stays kappa_t times each rotor's actual thrust.
	const Eigen::Vector4d &thrusts = _params.effects.enabled ? loads.thrusts_n : thrusts_n;
	const Eigen::Vector4d wrench = _effectiveness * thrusts;
	const Eigen::Vector3d &drag_diag = v.drag_kg_s;
	const Eigen::Vector3d relative_velocity = s.velocity_m_s - _wind.velocity_m_s();

	// Eq. (1): m a = T z_B - R D R^T v + m g
	const Eigen::Vector3d drag_world = -R * drag_diag.asDiagonal() * (R.transpose() * relative_velocity);
	Eigen::Vector3d acceleration = (R.col(2) * wrench[0] + drag_world) / v.mass_kg
				       - Eigen::Vector3d(0.0, 0.0, _params.gravity_m_s2);

	if (_params.effects.enabled) {
		acceleration += R * loads.force_n / v.mass_kg;
	}

	// Eq. (3): I alpha = tau - w x I w - A(r), plus the rotors' gyroscopic and reaction torques.
	const Eigen::Vector3d &w = s.angular_velocity_rad_s;
	Eigen::Vector3d torque = wrench.tail<3>();
	torque.z() -= v.yaw_damping_n_m_s * w.z();
	torque -= w.cross(_inertia_diag.cwiseProduct(w));

	if (_params.gyroscopic_effects) {
		torque -= w.cross(rotor_momentum_body);
		torque += reaction_torque_body;
	}

	if (_params.effects.enabled) {
		torque += loads.torque_n_m;
	}

	// Eq. (2): q' = 1/2 q (x) [0, w]
	const Eigen::Quaterniond &q = s.attitude;
	const Eigen::Vector4d attitude_rate = 0.5 * Eigen::Vector4d(
			-q.x() * w.x() - q.y() * w.y() - q.z() * w.z(),
			q.w() * w.x() + q.y() * w.z() - q.z() * w.y(),
			q.w() * w.y() - q.x() * w.z() + q.z() * w.x(),
			q.w() * w.z() + q.x() * w.y() - q.y() * w.x());

	return {s.velocity_m_s, acceleration, attitude_rate, torque.cwiseQuotient(_inertia_diag)};
}

void QuadrotorPlant::step(double dt_s, const std::array<double, 4> &rpm_setpoints)
{
	if (_contact == ContactState::crashed) {
		return;
	}

	Eigen::Vector4d thrusts;
	Eigen::Vector3d rotor_momentum = Eigen::Vector3d::Zero();
	Eigen::Vector3d reaction = Eigen::Vector3d::Zero();

	if (battery_modelled()) {
		// Top speed follows the terminal voltage of the last step (motor speed ~ KV * V).
		const double supply = _battery.voltage_v() / _params.effects.battery_reference_v;

		for (int i = 0; i < 4; i++) {
			_motors[i].set_rpm_max_effective(_truth.rotors[i].rpm_max * supply);
		}
	}

	for (int i = 0; i < 4; i++) {
		_motors[i].step(dt_s, rpm_setpoints[i]);
		thrusts[i] = _motors[i].thrust_n();
		// Rotors with yaw torque -kappa_t spin about +z_B, and the other way round.
		const double spin = -RotorGeometry::kYawSign[i];
		rotor_momentum.z() += spin * _truth.rotor_inertia_kg_m2 * _motors[i].speed_rad_s();
		reaction.z() -= spin * _truth.rotor_inertia_kg_m2 * _motors[i].acceleration_rad_s2();
	}

	_wind.step(dt_s);
	_time_s += dt_s;

	double total_thrust_n = thrusts.sum();

	if (_params.effects.enabled) {
		const RotorLoads loads = rotor_loads(_state, thrusts);
		total_thrust_n = loads.thrusts_n.sum();

		if (battery_modelled()) {
			// Shaft power: the propeller's drag torque kappa_t T_i times its speed.
			double shaft_power_w = 0.0;

			for (int i = 0; i < 4; i++) {
				shaft_power_w += _truth.rotors[i].yaw_torque_coefficient_m * loads.thrusts_n[i] * _motors[i].speed_rad_s();
			}

			_battery.step(dt_s, shaft_power_w / _params.effects.drive_efficiency);
		}
	}

	if (_contact == ContactState::on_ground) {
		const double lift_n = (_state.attitude * Eigen::Vector3d(0.0, 0.0, total_thrust_n)).z();

		if (lift_n <= _truth.mass_kg * _params.gravity_m_s2) {
			_acceleration_m_s2.setZero();
			_angular_acceleration_rad_s2.setZero();
			return;
		}

		_contact = ContactState::airborne;
	}

	const RigidBodyState before = _state;
	auto add = [](const RigidBodyState & s, const Derivative & d, double h) {
		RigidBodyState out;
		out.position_m = s.position_m + h * d.velocity;
		out.velocity_m_s = s.velocity_m_s + h * d.acceleration;
		out.attitude = Eigen::Quaterniond(s.attitude.coeffs() + h * Eigen::Vector4d(d.attitude_rate[1], d.attitude_rate[2],
						  d.attitude_rate[3], d.attitude_rate[0]));
		out.angular_velocity_rad_s = s.angular_velocity_rad_s + h * d.angular_acceleration;
		return out;
	};

	const Derivative k1 = derivative(before, thrusts, rotor_momentum, reaction);
	const Derivative k2 = derivative(add(before, k1, dt_s / 2), thrusts, rotor_momentum, reaction);
	const Derivative k3 = derivative(add(before, k2, dt_s / 2), thrusts, rotor_momentum, reaction);
	const Derivative k4 = derivative(add(before, k3, dt_s), thrusts, rotor_momentum, reaction);
	Derivative sum;
	sum.velocity = (k1.velocity + 2 * k2.velocity + 2 * k3.velocity + k4.velocity) / 6.0;
	sum.acceleration = (k1.acceleration + 2 * k2.acceleration + 2 * k3.acceleration + k4.acceleration) / 6.0;
	sum.attitude_rate = (k1.attitude_rate + 2 * k2.attitude_rate + 2 * k3.attitude_rate + k4.attitude_rate) / 6.0;
	sum.angular_acceleration = (k1.angular_acceleration + 2 * k2.angular_acceleration + 2 * k3.angular_acceleration
				    + k4.angular_acceleration) / 6.0;
	_state = add(before, sum, dt_s);
	_state.attitude.normalize();
	_acceleration_m_s2 = sum.acceleration;
	_angular_acceleration_rad_s2 = sum.angular_acceleration;

	update_contact(before);
}

void QuadrotorPlant::update_contact(const RigidBodyState &before)
{
	if (_obstacle_contact && _obstacle_contact(_state.position_m, _params.body_radius_m, _time_s)) {
		_contact = ContactState::crashed;
		_crash_reason = CrashReason::obstacle;
		_impact_speed_m_s = _state.velocity_m_s.norm();
		const RigidBodyState arrived = _state;
		_state.velocity_m_s.setZero();
		_state.angular_velocity_rad_s.setZero();
		record_contact(arrived.velocity_m_s, arrived.attitude);
		return;
	}

	if (!_params.ground || _state.position_m.z() > 0.0) {
		return;
	}

	// Touchdown: judge the contact with the velocity and attitude it arrived with.
	_impact_speed_m_s = before.velocity_m_s.norm();
	const RigidBodyState arrived = _state;
	const double tilt = std::acos(std::clamp((_state.attitude * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));

	if (_impact_speed_m_s > _params.crash_speed_m_s || tilt > _params.crash_tilt_rad) {
		_contact = ContactState::crashed;
		_crash_reason = _impact_speed_m_s > _params.crash_speed_m_s ? CrashReason::impact_speed : CrashReason::tilt;
		_state.position_m.z() = 0.0;
		_state.velocity_m_s.setZero();
		_state.angular_velocity_rad_s.setZero();
		record_contact(arrived.velocity_m_s, arrived.attitude);
		return;
	}

	_contact = ContactState::on_ground;
	rest_on_ground();
	record_contact(arrived.velocity_m_s, arrived.attitude);
}

void QuadrotorPlant::record_contact(const Eigen::Vector3d &velocity_m_s, const Eigen::Quaterniond &attitude)
{
	const Eigen::AngleAxisd rotation(attitude.conjugate() * _state.attitude);
	_last_contact.count++;
	_last_contact.velocity_change_m_s = _state.velocity_m_s - velocity_m_s;
	_last_contact.rotation_rad = rotation.angle() * rotation.axis();
}

void QuadrotorPlant::rest_on_ground()
{
	// Level on the skids, keeping the heading.
	const Eigen::Vector3d forward = _state.attitude * Eigen::Vector3d::UnitX();
	const double yaw = std::atan2(forward.y(), forward.x());
	_state.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
	_state.position_m.z() = 0.0;
	_state.velocity_m_s.setZero();
	_state.angular_velocity_rad_s.setZero();
	_acceleration_m_s2.setZero();
	_angular_acceleration_rad_s2.setZero();
}

}  // namespace rfa::sim
