// SPDX-License-Identifier: MIT
#include "PolynomialTrajectory.hpp"

#include <cmath>

namespace rfa::trajectory
{

bool PolynomialTrajectory::valid() const
{
	if (piece_count < 1 || piece_count > kMaxPieces || !std::isfinite(yaw_rad)) {
		return false;
	}

	for (int k = 0; k < piece_count; k++) {
		if (!(duration_s[k] > 0.0) || !std::isfinite(duration_s[k])) {
			return false;
		}

		for (const auto &axis : coefficients[k]) {
			for (double c : axis) {
				if (!std::isfinite(c)) {
					return false;
				}
			}
		}
	}

	return true;
}

double PolynomialTrajectory::total_duration_s() const
{
	double total = 0.0;

	for (int k = 0; k < piece_count; k++) {
		total += duration_s[k];
	}

	return total;
}

FlatState PolynomialTrajectory::evaluate(uint64_t time_us) const
{
	FlatState out;
	out.yaw_rad = yaw_rad;

	if (piece_count < 1) {
		return out;
	}

	double t = time_us > start_us ? (time_us - start_us) * 1e-6 : 0.0;
	int piece = 0;

	while (piece < piece_count - 1 && t > duration_s[piece]) {
		t -= duration_s[piece];
		piece++;
	}

	const bool past_end = t > duration_s[piece];
	t = past_end ? duration_s[piece] : t;

	for (int axis = 0; axis < 3; axis++) {
		const auto &c = coefficients[piece][axis];
		// Horner for the value and the Taylor coefficients of its first three derivatives.
		double p = 0, d1 = 0, d2 = 0, d3 = 0;

		for (int n = kCoefficients - 1; n >= 0; n--) {
			d3 = d3 * t + d2;
			d2 = d2 * t + d1;
			d1 = d1 * t + p;
			p = p * t + c[n];
		}

		out.position[axis] = p;

		if (!past_end) {
			out.velocity[axis] = d1;
			out.acceleration[axis] = 2.0 * d2;
			out.jerk[axis] = 6.0 * d3;
		}
	}

	return out;
}

}  // namespace rfa::trajectory
