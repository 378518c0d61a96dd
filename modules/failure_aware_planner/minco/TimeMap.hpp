// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

namespace rfa::planner
{

/// Durations T > 0 from unconstrained reals tau, by a C2 rational map (quadratic growth for tau > 0,
/// its reciprocal below): unlike e^tau it neither overflows for large tau nor flattens the gradient
/// of long pieces. T(0) = 1 s.
inline double duration_from_real(double tau)
{
	return tau > 0.0 ? (0.5 * tau + 1.0) * tau + 1.0 : 1.0 / ((0.5 * tau - 1.0) * tau + 1.0);
}

/// dT/dtau.
inline double duration_derivative(double tau)
{
	if (tau > 0.0) {
		return tau + 1.0;
	}

	const double den = (0.5 * tau - 1.0) * tau + 1.0;
	return (1.0 - tau) / (den * den);
}

/// The inverse map, for a start from known durations (duration_s > 0).
inline double real_from_duration(double duration_s)
{
	return duration_s > 1.0 ? std::sqrt(2.0 * duration_s - 1.0) - 1.0 : 1.0 - std::sqrt(2.0 / duration_s - 1.0);
}

}  // namespace rfa::planner
