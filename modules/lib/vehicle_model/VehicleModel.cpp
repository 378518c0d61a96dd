// SPDX-License-Identifier: MIT
#include "VehicleModel.hpp"

#include <cmath>

namespace rfa
{

bool VehicleModel::valid(std::string *reason) const
{
	auto fail = [&](const char *what) {
		if (reason != nullptr) {
			*reason = what;
		}

		return false;
	};

	const float values[] = {mass_kg, inertia_xx_kg_m2, inertia_yy_kg_m2, inertia_zz_kg_m2, rotor_distance_m,
				thrust_coefficient_n_rpm2, yaw_torque_coefficient_m, yaw_damping_n_m_s, drag_x_kg_s,
				drag_y_kg_s, drag_z_kg_s, motor_time_constant_s, rpm_max, rpm_idle
			       };

	for (float value : values) {
		if (!std::isfinite(value)) {
			return fail("a parameter is not finite");
		}
	}

	if (mass_kg <= 0.f || inertia_xx_kg_m2 <= 0.f || inertia_yy_kg_m2 <= 0.f || inertia_zz_kg_m2 <= 0.f) {
		return fail("mass and inertia must be positive");
	}

	// A rigid body's principal moments obey the triangle inequality.
	if (inertia_xx_kg_m2 + inertia_yy_kg_m2 < inertia_zz_kg_m2 || inertia_yy_kg_m2 + inertia_zz_kg_m2 < inertia_xx_kg_m2
	    || inertia_zz_kg_m2 + inertia_xx_kg_m2 < inertia_yy_kg_m2) {
		return fail("inertia violates the triangle inequality");
	}

	if (!std::isfinite(rotor_inertia_kg_m2) || rotor_inertia_kg_m2 < 0.0) {
		return fail("rotor inertia must be finite and not negative");
	}

	if (rpm_idle >= rpm_max) {
		return fail("idle rpm must be below max rpm");
	}

	if (motor_time_constant_s <= 0.f || thrust_coefficient_n_rpm2 <= 0.f || rotor_distance_m <= 0.f) {
		return fail("motor time constant, thrust coefficient and rotor distance must be positive");
	}

	// Hover must be possible on all four rotors.
	if (4.f * max_rotor_thrust_n() <= mass_kg * 9.80665f) {
		return fail("four rotors at max rpm cannot lift the mass");
	}

	return true;
}

}  // namespace rfa
