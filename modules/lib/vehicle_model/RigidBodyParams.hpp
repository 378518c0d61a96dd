// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include <Eigen/Core>

#include "VehicleModel.hpp"

namespace rfa
{

/// The vehicle as the estimators and controllers compute with it (paper Eqs. 1-6, double precision):
/// the NMPC's model, the failure detector's observer and the passive controller all start from one
/// of these, built from the VehicleModel by rigid_body_params().
struct RigidBodyParams {
	double mass_kg{1.15};
	Eigen::Vector3d inertia_kg_m2{6.862e-3, 6.992e-3, 8.650e-3};
	double rotor_distance_m{0.063};            ///< r_d; rotors at (+-a, +-a), a = r_d sqrt(2)/2
	double yaw_torque_coefficient_m{0.0107};   ///< kappa_t
	double yaw_damping_n_m_s{0.011};           ///< k_dpsi
	Eigen::Vector3d drag_kg_s{0.48, 0.50, 0.65};
	double motor_time_constant_s{0.030};       ///< sigma
	double gravity_m_s2{9.80665};
	/// Rotor inertia for the rotors' gyroscopic torque and the spin-up reaction (0: left out, as in
	/// the paper). After a failure the body spins at ~11 rad/s and this torque is as large as w x I w.
	double rotor_inertia_kg_m2{6.0e-6};
	double thrust_coefficient_n_rpm2{1.41e-8}; ///< k_n: T = k_n w^2, w in rpm
	double rotor_thrust_max_n{8.81};           ///< k_n rpm_max^2

	/// Every invariant; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const
	{
		const auto fail = [reason](const char *why) {
			if (reason != nullptr) {
				*reason = why;
			}

			return false;
		};

		if (!(mass_kg > 0 && inertia_kg_m2.minCoeff() > 0)) {
			return fail("mass and inertia must be positive");
		}

		if (!(rotor_distance_m > 0 && motor_time_constant_s > 0)) {
			return fail("rotor distance and motor time constant must be positive");
		}

		if (!(thrust_coefficient_n_rpm2 > 0 && rotor_thrust_max_n > 0)) {
			return fail("thrust coefficient and maximum rotor thrust must be positive");
		}

		if (!(rotor_inertia_kg_m2 >= 0)) {
			return fail("rotor inertia must not be negative");
		}

		return true;
	}
};

/// The one conversion from the airframe description to what the algorithms use.
inline RigidBodyParams rigid_body_params(const VehicleModel &vehicle)
{
	RigidBodyParams p;
	p.mass_kg = vehicle.mass_kg;
	p.inertia_kg_m2 = {vehicle.inertia_xx_kg_m2, vehicle.inertia_yy_kg_m2, vehicle.inertia_zz_kg_m2};
	p.rotor_distance_m = vehicle.rotor_distance_m;
	p.yaw_torque_coefficient_m = vehicle.yaw_torque_coefficient_m;
	p.yaw_damping_n_m_s = vehicle.yaw_damping_n_m_s;
	p.drag_kg_s = {vehicle.drag_x_kg_s, vehicle.drag_y_kg_s, vehicle.drag_z_kg_s};
	p.motor_time_constant_s = vehicle.motor_time_constant_s;
	p.rotor_inertia_kg_m2 = vehicle.rotor_inertia_kg_m2;
	p.thrust_coefficient_n_rpm2 = vehicle.thrust_coefficient_n_rpm2;
	p.rotor_thrust_max_n = vehicle.max_rotor_thrust_n();
	return p;
}

}  // namespace rfa
