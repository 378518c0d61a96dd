// SPDX-License-Identifier: MIT
#pragma once

// The trajectory topic <-> PolynomialTrajectory (glue between the bus and the plain library).

#include <uORB/topics/trajectory.hpp>

#include <trajectory/PolynomialTrajectory.hpp>

namespace rfa::trajectory
{

inline trajectory_s to_message(const PolynomialTrajectory &t, uint64_t now_us)
{
	trajectory_s m{};
	m.timestamp = now_us;
	m.start_time_us = t.start_us;
	m.piece_count = static_cast<uint8_t>(t.piece_count);
	m.yaw_rad = static_cast<float>(t.yaw_rad);

	for (int k = 0; k < t.piece_count; k++) {
		m.duration_s[k] = static_cast<float>(t.duration_s[k]);

		for (int axis = 0; axis < 3; axis++) {
			for (int n = 0; n < PolynomialTrajectory::kCoefficients; n++) {
				m.coefficients[(k * 3 + axis) * 8 + n] = static_cast<float>(t.coefficients[k][axis][n]);
			}
		}
	}

	return m;
}

/// False (and `out` untouched) for a message that does not describe a valid trajectory.
inline bool from_message(const trajectory_s &m, PolynomialTrajectory &out)
{
	PolynomialTrajectory t;
	t.start_us = m.start_time_us;
	t.piece_count = m.piece_count;
	t.yaw_rad = m.yaw_rad;

	if (t.piece_count < 1 || t.piece_count > PolynomialTrajectory::kMaxPieces) {
		return false;
	}

	for (int k = 0; k < t.piece_count; k++) {
		t.duration_s[k] = m.duration_s[k];

		for (int axis = 0; axis < 3; axis++) {
			for (int n = 0; n < PolynomialTrajectory::kCoefficients; n++) {
				t.coefficients[k][axis][n] = m.coefficients[(k * 3 + axis) * 8 + n];
			}
		}
	}

	if (!t.valid()) {
		return false;
	}

	out = t;
	return true;
}

}  // namespace rfa::trajectory
