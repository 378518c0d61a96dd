// SPDX-License-Identifier: MIT
#include "SensorModels.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::sim
{

Eigen::Vector3d ImuModel::noise(double std)
{
	return {std * _random.normal(), std * _random.normal(), std * _random.normal()};
}

ImuSample ImuModel::sample(const QuadrotorPlant &plant, double dt_s)
{
	const RigidBodyState &s = plant.state();
	const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
	const Eigen::Vector3d &w = s.angular_velocity_rad_s;
	const Eigen::Vector3d &alpha = plant.angular_acceleration_rad_s2();
	const Eigen::Vector3d r = _params.lever_arm_m - plant.truth().cog_offset_m;  // the IMU sits on the frame, the CoG moved

	// Specific force at the CoG, then at the lever arm: the spin shows as centripetal acceleration.
	const Eigen::Vector3d gravity{0.0, 0.0, -plant.params().gravity_m_s2};
	Eigen::Vector3d accel = R.transpose() * (plant.acceleration_m_s2() - gravity);

	if (plant.contact() == ContactState::on_ground) {
		accel = R.transpose() * -gravity;  // the ground carries the weight
	}

	// What a contact did within one step, as a deceleration and a rotation over the contact duration.
	const QuadrotorPlant::ContactImpulse &contact = plant.last_contact();
	Eigen::Vector3d impact_rate = Eigen::Vector3d::Zero();

	if (contact.count != _contacts_seen) {
		_contacts_seen = contact.count;
		_impact_acceleration_m_s2 = contact.velocity_change_m_s / _params.contact_duration_s;
		_impact_rate_rad_s = contact.rotation_rad / _params.contact_duration_s;
		_impact_left_s = _params.contact_duration_s;
	}

	if (_impact_left_s > 0.0 && dt_s > 0.0) {
		// Felt in the attitude the vehicle would have mid-way through this part of the contact,
		// as if the levelling took the whole contact duration too.
		const double felt_s = std::min(dt_s, _impact_left_s);
		const double elapsed_s = _params.contact_duration_s - _impact_left_s + 0.5 * felt_s;
		const Eigen::Vector3d still_to_turn = -_impact_rate_rad_s * (_params.contact_duration_s - elapsed_s);
		const double angle = still_to_turn.norm();
		const Eigen::Quaterniond turning = angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, still_to_turn / angle))
						   : Eigen::Quaterniond::Identity();
		const Eigen::Matrix3d R_contact = (s.attitude * turning).toRotationMatrix();
		accel += R_contact.transpose() * _impact_acceleration_m_s2 * (felt_s / dt_s);
		impact_rate = _impact_rate_rad_s * (felt_s / dt_s);
		_impact_left_s -= felt_s;
	}

	accel += alpha.cross(r) + w.cross(w.cross(r));

	for (int i = 0; i < 4; i++) {
		const Motor &motor = plant.motor(i);
		_rotor_phase_rad[i] = std::fmod(_rotor_phase_rad[i] + motor.speed_rad_s() * dt_s, 2.0 * M_PI);

		if (motor.thrust_loss() > 0.0 && motor.propeller_attached()) {
			const double amplitude = _params.vibration_gain * motor.thrust_loss() * motor.speed_rad_s() * motor.speed_rad_s();
			accel.x() += amplitude * std::cos(_rotor_phase_rad[i]);
			accel.y() += amplitude * std::sin(_rotor_phase_rad[i]);
		}

		if (_params.rotor_vibration && motor.propeller_attached()) {
			// A residual imbalance spins with the rotor: force m e w^2 (rotating unbalance, e.g. Rao,
			// "Mechanical Vibrations"); the blades add their passing harmonic.
			const double spin = -RotorGeometry::kYawSign[i];
			const double amplitude = _params.rotor_vibration_gain * motor.speed_rad_s() * motor.speed_rad_s();
			const double blade_phase_rad = _params.propeller_blades * _rotor_phase_rad[i];
			const double along_x = amplitude * (std::cos(_rotor_phase_rad[i]) + 0.5 * std::cos(blade_phase_rad));
			accel.x() += along_x;
			accel.y() += spin * amplitude * (std::sin(_rotor_phase_rad[i]) + 0.5 * std::sin(blade_phase_rad));
			accel.z() += 0.5 * along_x;
		}
	}

	Eigen::Vector3d gyro = w + impact_rate;

	// A sensor mounted a little rotated, with scale errors of its own (noise and bias are its own too).
	const VehicleDeviation &mounting = plant.params().deviation;

	if (!mounting.imu_exact()) {
		const double angle = mounting.imu_misalignment_rad.norm();
		Eigen::Matrix3d to_sensor = Eigen::Matrix3d::Identity();

		if (angle > 0.0) {
			to_sensor = Eigen::AngleAxisd(angle, mounting.imu_misalignment_rad / angle).toRotationMatrix().transpose();
		}

		accel = mounting.accel_scale.cwiseProduct(to_sensor * accel);
		gyro = mounting.gyro_scale.cwiseProduct(to_sensor * gyro);
	}

	if (_params.noise) {
		_accel_bias += noise(_params.accel_bias_walk_m_s2_sqrt_s * std::sqrt(dt_s));
		_gyro_bias += noise(_params.gyro_bias_walk_rad_s_sqrt_s * std::sqrt(dt_s));
		accel += _accel_bias + noise(_params.accel_noise_m_s2);
		gyro += _gyro_bias + noise(_params.gyro_noise_rad_s);
	}

	accel = accel.cwiseMax(-_params.accel_range_m_s2).cwiseMin(_params.accel_range_m_s2);
	return {accel, gyro};
}

RigidBodyState OdometryNoise::apply(const RigidBodyState &truth)
{
	if (!_params.noise) {
		return truth;
	}

	auto vec = [this](double std) { return Eigen::Vector3d(std * _random.normal(), std * _random.normal(), std * _random.normal()); };
	RigidBodyState out = truth;
	out.position_m += vec(_params.position_std_m);
	out.velocity_m_s += vec(_params.velocity_std_m_s);
	const Eigen::Vector3d rotation = vec(_params.attitude_std_rad);
	out.attitude = (truth.attitude * Eigen::Quaterniond(Eigen::AngleAxisd(rotation.norm(),
			rotation.norm() > 0 ? Eigen::Vector3d(rotation.normalized()) : Eigen::Vector3d::UnitZ()))).normalized();
	out.angular_velocity_rad_s += vec(_params.rate_std_rad_s);
	return out;
}

}  // namespace rfa::sim
