// SPDX-License-Identifier: MIT
#include "SampledPenalties.hpp"

#include <algorithm>

namespace rfa::planner
{
namespace
{

/// The squared hinge on a squared norm, max(|x|^2 - limit^2, 0)^2, and its gradient 4 (|x|^2 - limit^2) x.
double squared_hinge(const Eigen::Vector3d &x, double limit, Eigen::Vector3d &gradient)
{
	const double excess = x.squaredNorm() - limit * limit;

	if (excess <= 0.0) {
		gradient.setZero();
		return 0.0;
	}

	gradient = 4.0 * excess * x;
	return excess * excess;
}

}  // namespace

PenaltyValues add_sampled_penalties(const MincoJerk &trajectory, int samples_per_piece, const DynamicLimits &limits,
				    const ObstaclePlanes &planes, double clearance_m, const PenaltyWeights &weights,
				    Eigen::Ref<MincoJerk::Coefficients> grad_coefficients, std::span<double> grad_durations)
{
	PenaltyValues values;
	const int k_samples = std::max(1, samples_per_piece);
	constexpr int kN = MincoJerk::kCoefficients;

	for (int i = 0; i < trajectory.piece_count(); i++) {
		const double duration = trajectory.duration_s(i);
		const Eigen::Matrix<double, kN, 3> c = trajectory.piece(i);
		const std::span<const ObstaclePlane> piece_planes = i < planes.max_pieces() ? planes.of_piece(i) : std::span<const ObstaclePlane>{};

		for (int j = 1; j <= k_samples; j++) {
			const double share = static_cast<double>(j) / k_samples;  // dt/dT of this sample
			const double t = share * duration;
			const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
			// Rows: the basis t^n and its first three derivatives.
			Eigen::Matrix<double, 4, kN> beta;
			beta << 1.0, t, t2, t3, t4, t5,
				0.0, 1.0, 2.0 * t, 3.0 * t2, 4.0 * t3, 5.0 * t4,
				0.0, 0.0, 2.0, 6.0 * t, 12.0 * t2, 20.0 * t3,
				0.0, 0.0, 0.0, 6.0, 24.0 * t, 60.0 * t2;
			const Eigen::Matrix<double, 4, 3> state = beta * c;  // position, velocity, acceleration, jerk (rows)
			const Eigen::Vector3d snap = (24.0 * c.row(4) + 120.0 * t * c.row(5)).transpose();

			Eigen::Matrix<double, 4, 3> d_state = Eigen::Matrix<double, 4, 3>::Zero();  // weighted d cost / d state
			Eigen::Vector3d g;
			values.velocity += squared_hinge(state.row(1).transpose(), limits.v_max_m_s, g);
			d_state.row(1) += weights.dynamics * g.transpose();
			values.acceleration += squared_hinge(state.row(2).transpose(), limits.a_max_m_s2, g);
			d_state.row(2) += weights.dynamics * g.transpose();
			values.jerk += squared_hinge(state.row(3).transpose(), limits.j_max_m_s3, g);
			d_state.row(3) += weights.dynamics * g.transpose();

			for (const ObstaclePlane &plane : piece_planes) {
				const double violation = clearance_m - (state.row(0).transpose() - plane.point_m).dot(plane.normal);

				if (violation > 0.0) {
					values.collision += violation * violation * violation;
					d_state.row(0) -= weights.collision * 3.0 * violation * violation * plane.normal.transpose();
				}
			}

			if (d_state.isZero(0.0)) {
				continue;
			}

			grad_coefficients.middleRows<kN>(kN * i) += beta.transpose() * d_state;
			// The sample moves with T: d/dT = share * (d/dp v + d/dv a + d/da j + d/dj snap).
			grad_durations[static_cast<size_t>(i)] += share * (d_state.row(0).dot(state.row(1)) + d_state.row(1).dot(state.row(2))
									   + d_state.row(2).dot(state.row(3)) + d_state.row(3).dot(snap));
		}
	}

	return values;
}

}  // namespace rfa::planner
