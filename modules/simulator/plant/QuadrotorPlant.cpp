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

	if (on_ground) {
		rest_on_ground();
	}
}

QuadrotorPlant::Derivative QuadrotorPlant::derivative(const RigidBodyState &s, const Eigen::Vector4d &thrusts_n,
		const Eigen::Vector3d &rotor_momentum_body, const Eigen::Vector3d &reaction_torque_body) const
{
	const VehicleTruth &v = _truth;
	const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
	const Eigen::Vector4d wrench = _effectiveness * thrusts_n;
	const Eigen::Vector3d &drag_diag = v.drag_kg_s;
	const Eigen::Vector3d relative_velocity = s.velocity_m_s - _wind.velocity_m_s();

	// Eq. (1): m a = T z_B - R D R^T v + m g
	const Eigen::Vector3d drag_world = -R * drag_diag.asDiagonal() * (R.transpose() * relative_velocity);
	const Eigen::Vector3d acceleration = (R.col(2) * wrench[0] + drag_world) / v.mass_kg
					     - Eigen::Vector3d(0.0, 0.0, _params.gravity_m_s2);

	// Eq. (3): I alpha = tau - w x I w - A(r), plus the rotors' gyroscopic and reaction torques.
	const Eigen::Vector3d &w = s.angular_velocity_rad_s;
	Eigen::Vector3d torque = wrench.tail<3>();
	torque.z() -= v.yaw_damping_n_m_s * w.z();
	torque -= w.cross(_inertia_diag.cwiseProduct(w));

	if (_params.gyroscopic_effects) {
		torque -= w.cross(rotor_momentum_body);
		torque += reaction_torque_body;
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

	if (_contact == ContactState::on_ground) {
		const double lift_n = (_state.attitude * Eigen::Vector3d(0.0, 0.0, thrusts.sum())).z();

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
