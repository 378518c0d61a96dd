// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

namespace rfa
{

/// Physical description of the quadrotor (DESIGN.md section 5). Defaults are 4001_rfa250.
struct VehicleModel {
	float mass_kg{1.15f};
	float inertia_xx_kg_m2{6.862e-3f};
	float inertia_yy_kg_m2{6.992e-3f};
	float inertia_zz_kg_m2{8.650e-3f};
	float rotor_distance_m{0.063f};            ///< r_d; rotor arm offsets a = r_d * sqrt(2)/2
	float thrust_coefficient_n_rpm2{1.41e-8f}; ///< k_n: T = k_n * w^2, w in rpm
	float yaw_torque_coefficient_m{0.0107f};   ///< kappa_t: yaw torque per newton of thrust
	float yaw_damping_n_m_s{0.011f};           ///< k_dpsi
	float drag_x_kg_s{0.48f};
	float drag_y_kg_s{0.50f};
	float drag_z_kg_s{0.65f};
	float motor_time_constant_s{0.030f};       ///< sigma
	/// Propeller and bell, for the gyroscopic torques the controller and detector model. Not a VEH_*
	/// parameter: the plant's own value is SIM_ROTOR_INER (same default).
	double rotor_inertia_kg_m2{6.0e-6};
	float rpm_max{25000.f};
	float rpm_idle{1500.f};
	int32_t motor_pole_count{14};

	/// Maximum thrust of one rotor, k_n * rpm_max^2 [N].
	float max_rotor_thrust_n() const { return thrust_coefficient_n_rpm2 * rpm_max * rpm_max; }

	/// Physical invariants; on failure `reason` names the first one violated.
	bool valid(std::string *reason = nullptr) const;
};

}  // namespace rfa
