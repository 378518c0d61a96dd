// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

namespace rfa::planner
{

/// The feasibility bounds of J_d (paper Eqs. 26-29).
struct DynamicLimits {
	double v_max_m_s{1.0};
	double a_max_m_s2{3.0};
	double j_max_m_s3{20.0};

	bool valid() const
	{
		return v_max_m_s > 0.0 && a_max_m_s2 > 0.0 && j_max_m_s3 > 0.0 && std::isfinite(v_max_m_s) && std::isfinite(a_max_m_s2)
		       && std::isfinite(j_max_m_s3);
	}
};

/// What Eq. (33) needs: the vehicle, its post-failure speed limit and the safety factor.
struct FailureAccelerationModel {
	double mass_kg{1.15};
	double rotor_max_thrust_n{8.0};  ///< T-bar: one rotor at its top speed
	double drag_max_kg_s{0.65};      ///< the largest of the drag coefficients D: |R D R'| = max(D)
	double v_max_m_s{1.0};           ///< the speed limit after the failure
	double safety_factor{0.8};       ///< gamma_a,f in (0, 1]
	double gravity_m_s2{9.81};
};

/// a_max,f of Eq. (33): the horizontal acceleration left with two rotors' thrust (the failed one
/// and, conservatively, its opposite), T_f,max = 2 T-bar, after the drag at v_max. The paper takes
/// the absolute value; here a deficit (no horizontal acceleration to spare) gives 0, not a limit.
inline double post_failure_acceleration_limit(const FailureAccelerationModel &m)
{
	const double thrust_n = 2.0 * m.rotor_max_thrust_n;
	const double weight_n = m.mass_kg * m.gravity_m_s2;

	if (!(thrust_n > weight_n) || !(m.mass_kg > 0.0)) {
		return 0.0;
	}

	const double horizontal_n = std::sqrt(thrust_n * thrust_n - weight_n * weight_n) - m.drag_max_kg_s * m.v_max_m_s;
	return m.safety_factor * std::max(0.0, horizontal_n / m.mass_kg);
}

}  // namespace rfa::planner
