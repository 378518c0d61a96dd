// SPDX-License-Identifier: MIT
#include "VehicleDeviation.hpp"

#include <algorithm>

#include <Eigen/Geometry>

#include <vehicle_model/RotorGeometry.hpp>

#include "Random.hpp"

namespace rfa::sim
{

namespace
{

bool ones(const Eigen::Vector3d &v) { return v == Eigen::Vector3d::Ones(); }
bool ones(const std::array<double, 4> &a) { return a == std::array<double, 4> {1.0, 1.0, 1.0, 1.0}; }

std::array<double, 4> times(const std::array<double, 4> &a, const std::array<double, 4> &b)
{
	return {a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]};
}

}  // namespace

bool VehicleDeviation::exact() const
{
	return mass_scale == 1.0 && cog_offset_m.isZero(0.0) && ones(inertia_scale) && ones(thrust_coefficient_scale)
	       && ones(yaw_torque_scale) && ones(time_constant_scale) && ones(rpm_max_scale) && ones(drag_scale)
	       && yaw_damping_scale == 1.0 && rotor_inertia_scale == 1.0 && imu_exact();
}

bool VehicleDeviation::imu_exact() const
{
	return imu_misalignment_rad.isZero(0.0) && ones(accel_scale) && ones(gyro_scale);
}

VehicleDeviation VehicleDeviation::combined(const VehicleDeviation &o) const
{
	VehicleDeviation d;
	d.mass_scale = mass_scale * o.mass_scale;
	d.cog_offset_m = cog_offset_m + o.cog_offset_m;
	d.inertia_scale = inertia_scale.cwiseProduct(o.inertia_scale);
	d.thrust_coefficient_scale = times(thrust_coefficient_scale, o.thrust_coefficient_scale);
	d.yaw_torque_scale = times(yaw_torque_scale, o.yaw_torque_scale);
	d.time_constant_scale = times(time_constant_scale, o.time_constant_scale);
	d.rpm_max_scale = times(rpm_max_scale, o.rpm_max_scale);
	d.drag_scale = drag_scale.cwiseProduct(o.drag_scale);
	d.yaw_damping_scale = yaw_damping_scale * o.yaw_damping_scale;
	d.rotor_inertia_scale = rotor_inertia_scale * o.rotor_inertia_scale;
	d.imu_misalignment_rad = imu_misalignment_rad + o.imu_misalignment_rad;
	d.accel_scale = accel_scale.cwiseProduct(o.accel_scale);
	d.gyro_scale = gyro_scale.cwiseProduct(o.gyro_scale);
	return d;
}

VehicleDeviation draw_deviation(double uncertainty, uint64_t seed, const UncertaintySpread &s)
{
	VehicleDeviation d;

	if (!(uncertainty > 0.0)) {
		return d;
	}

	Random random(seed);
	// The order of the draws is part of the format: a seed names one vehicle for good.
	auto offset = [&](double half_width) { return random.uniform(-1.0, 1.0) * uncertainty * half_width; };
	auto scale = [&](double half_width) { return 1.0 + offset(half_width); };
	// One statement per draw: the order of a constructor's arguments is the compiler's choice.
	auto vector_offset = [&](double half_width) {
		Eigen::Vector3d v;
		v.x() = offset(half_width);
		v.y() = offset(half_width);
		v.z() = offset(half_width);
		return v;
	};
	auto vector_scale = [&](double half_width) { return Eigen::Vector3d(Eigen::Vector3d::Ones() + vector_offset(half_width)); };

	d.mass_scale = scale(s.mass);
	d.cog_offset_m.x() = offset(s.cog_horizontal_m);
	d.cog_offset_m.y() = offset(s.cog_horizontal_m);
	d.cog_offset_m.z() = offset(s.cog_vertical_m);
	const double inertia_common = scale(s.inertia);
	d.inertia_scale = inertia_common * vector_scale(s.inertia_axis);

	for (int i = 0; i < 4; i++) {
		d.thrust_coefficient_scale[i] = scale(s.thrust_coefficient);
		d.yaw_torque_scale[i] = scale(s.yaw_torque);
		d.time_constant_scale[i] = scale(s.time_constant);
		d.rpm_max_scale[i] = scale(s.rpm_max);
	}

	d.drag_scale = vector_scale(s.drag);
	d.yaw_damping_scale = scale(s.yaw_damping);
	d.rotor_inertia_scale = scale(s.rotor_inertia);
	d.imu_misalignment_rad = vector_offset(s.imu_misalignment_rad);
	d.accel_scale = vector_scale(s.accel_scale);
	d.gyro_scale = vector_scale(s.gyro_scale);
	return d;
}

VehicleTruth flown_vehicle(const VehicleModel &m, double rotor_inertia_kg_m2, const VehicleDeviation &d)
{
	VehicleTruth t;
	t.mass_kg = m.mass_kg * d.mass_scale;
	t.cog_offset_m = d.cog_offset_m;
	t.inertia_kg_m2 = Eigen::Vector3d(m.inertia_xx_kg_m2, m.inertia_yy_kg_m2, m.inertia_zz_kg_m2).cwiseProduct(d.inertia_scale);

	for (int i = 0; i < 4; i++) {
		t.rotors[i].thrust_coefficient_n_rpm2 = m.thrust_coefficient_n_rpm2 * d.thrust_coefficient_scale[i];
		t.rotors[i].yaw_torque_coefficient_m = m.yaw_torque_coefficient_m * d.yaw_torque_scale[i];
		t.rotors[i].time_constant_s = m.motor_time_constant_s * d.time_constant_scale[i];
		t.rotors[i].rpm_max = m.rpm_max * d.rpm_max_scale[i];
	}

	t.drag_kg_s = Eigen::Vector3d(m.drag_x_kg_s, m.drag_y_kg_s, m.drag_z_kg_s).cwiseProduct(d.drag_scale);
	t.yaw_damping_n_m_s = m.yaw_damping_n_m_s * d.yaw_damping_scale;
	t.rotor_inertia_kg_m2 = rotor_inertia_kg_m2 * d.rotor_inertia_scale;
	return t;
}

RelaxedHover three_rotor_hover(const VehicleTruth &t, double rotor_distance_m, int failed_rotor, double gravity_m_s2)
{
	if (failed_rotor < 0 || failed_rotor > 3) {
		RelaxedHover none;
		none.feasible = false;
		return none;
	}

	const int opposite = RotorGeometry::kOpposite[failed_rotor];
	RigidBodyParams body;
	body.mass_kg = t.mass_kg;
	body.inertia_kg_m2 = t.inertia_kg_m2;
	body.rotor_distance_m = rotor_distance_m;
	body.yaw_damping_n_m_s = t.yaw_damping_n_m_s;
	body.rotor_inertia_kg_m2 = t.rotor_inertia_kg_m2;
	body.gravity_m_s2 = gravity_m_s2;
	double kappa = 0.0, kn = 0.0, thrust_max = 1e9;

	for (int i = 0; i < 4; i++) {
		if (i != failed_rotor && i != opposite) {
			const RotorTruth &r = t.rotors[i];
			kappa += 0.5 * r.yaw_torque_coefficient_m;
			kn += 0.5 * r.thrust_coefficient_n_rpm2;
			thrust_max = std::min(thrust_max, r.thrust_coefficient_n_rpm2 * r.rpm_max * r.rpm_max);
		}
	}

	body.yaw_torque_coefficient_m = kappa;
	body.thrust_coefficient_n_rpm2 = kn;
	body.rotor_thrust_max_n = thrust_max;
	// The thrust acts at r_i - c from the CoG: beyond the rotors' own torque, -c x T z_B.
	const double weight_n = t.mass_kg * gravity_m_s2;
	const Eigen::Vector3d cog_torque = -t.cog_offset_m.cross(Eigen::Vector3d(0.0, 0.0, weight_n));
	return relaxed_hover(body, cog_torque, failed_rotor, weight_n);
}

}  // namespace rfa::sim
