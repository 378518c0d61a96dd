// SPDX-License-Identifier: MIT
#pragma once

// The solver's state from the simulated plant's truth (tests and bench_nmpc fly without a bus).

#include <nmpc/QuadrotorModel.hpp>
#include <plant/QuadrotorPlant.hpp>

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

}  // namespace rfa::nmpc
