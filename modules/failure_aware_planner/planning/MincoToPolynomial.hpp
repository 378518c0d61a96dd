// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include <minco/MincoJerk.hpp>
#include <trajectory/PolynomialTrajectory.hpp>

namespace rfa::planner
{

/// The MINCO trajectory as the trajectory topic carries it, starting at start_us.
inline trajectory::PolynomialTrajectory to_polynomial(const MincoJerk &minco, uint64_t start_us, double yaw_rad)
{
	trajectory::PolynomialTrajectory t;
	t.start_us = start_us;
	t.piece_count = minco.piece_count();
	t.yaw_rad = yaw_rad;

	for (int i = 0; i < t.piece_count; i++) {
		t.duration_s[static_cast<size_t>(i)] = minco.duration_s(i);
		const Eigen::Matrix<double, MincoJerk::kCoefficients, 3> c = minco.piece(i);

		for (int axis = 0; axis < 3; axis++) {
			for (int n = 0; n < MincoJerk::kCoefficients; n++) {
				t.coefficients[static_cast<size_t>(i)][static_cast<size_t>(axis)][static_cast<size_t>(n)] = c(n, axis);
			}
		}
	}

	return t;
}

}  // namespace rfa::planner
