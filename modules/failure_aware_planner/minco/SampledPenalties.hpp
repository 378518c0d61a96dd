// SPDX-License-Identifier: MIT
#pragma once

#include <span>

#include "DynamicLimits.hpp"
#include "MincoJerk.hpp"
#include "ObstaclePlanes.hpp"

namespace rfa::planner
{

/// The sampled penalties of one trajectory, unweighted.
struct PenaltyValues {
	double velocity{0.0};      ///< J_d,v: sum of max(|v|^2 - v_max^2, 0)^2
	double acceleration{0.0};  ///< J_d,a
	double jerk{0.0};          ///< J_d,j
	double collision{0.0};     ///< J_c: sum of max(C_o - d_o, 0)^3 over each piece's planes

	double dynamics() const { return velocity + acceleration + jerk; }
};

struct PenaltyWeights {
	double dynamics{1e4};   ///< lambda_d
	double collision{1e4};  ///< lambda_c
};

/// Sums the feasibility penalties (paper Eqs. 26-29) and the clearance penalty (Eq. 37) at
/// `samples_per_piece` instants of each piece, t = T j / K for j = 1..K (the start of the first piece
/// is the vehicle's state, which no variable moves), and adds the weighted gradients in c and T.
/// The feasibility hinges are squared: the paper writes them to the first power, whose kink lies
/// where the optimum rides the limit; both L-BFGS back ends crawled along it (on the tests' 9-variable
/// problem 1755 evaluations, and NLopt stopped 10-15 % higher), squared they meet in about 250.
PenaltyValues add_sampled_penalties(const MincoJerk &trajectory, int samples_per_piece, const DynamicLimits &limits,
				    const ObstaclePlanes &planes, double clearance_m, const PenaltyWeights &weights,
				    Eigen::Ref<MincoJerk::Coefficients> grad_coefficients, std::span<double> grad_durations);

}  // namespace rfa::planner
