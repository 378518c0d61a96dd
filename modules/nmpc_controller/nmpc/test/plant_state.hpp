// SPDX-License-Identifier: MIT
#pragma once

// The solver's state from the simulated plant's truth (tests and bench_nmpc fly without a bus).

#include <array>
#include <cmath>

#include <nmpc/QuadrotorModel.hpp>
#include <test_helpers/SimulatedPlant.hpp>

namespace rfa::nmpc
{

inline StateVector state_of(const sim::QuadrotorPlant &plant)
{
	const auto &s = plant.state();
	const double kn = plant.params().vehicle.thrust_coefficient_n_rpm2;
	StateVector x;
	x.segment<3>(idx::p) = s.position_m;
	x.segment<4>(idx::q) << s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z();
	x.segment<3>(idx::v) = s.velocity_m_s;
	x.segment<3>(idx::w) = s.angular_velocity_rad_s;

	for (int i = 0; i < 4; i++) {
		x[idx::t + i] = kn * plant.motor(i).speed_rpm() * plant.motor(i).speed_rpm();
	}

	return x;
}

/// Flies commanded rotor thrusts [N] for `steps` plant steps of 1 ms (one 200 Hz tick by default).
inline void fly_thrusts(sim::QuadrotorPlant &plant, const InputVector &thrust, int steps = 5)
{
	const double kn = plant.params().vehicle.thrust_coefficient_n_rpm2;
	std::array<double, 4> rpm;

	for (int i = 0; i < 4; i++) {
		rpm[i] = thrust[i] > 0 ? std::sqrt(thrust[i] / kn) : 0.0;
	}

	for (int k = 0; k < steps; k++) {
		plant.step(0.001, rpm);
	}
}

}  // namespace rfa::nmpc
