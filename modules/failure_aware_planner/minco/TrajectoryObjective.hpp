// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <vector>

#include <optim/CostFunction.hpp>
#include "MincoJerk.hpp"
#include "SampledPenalties.hpp"

namespace rfa::planner
{

/// lambda = [lambda_t, lambda_s, lambda_d, lambda_c] of the paper, by name.
struct TrajectoryWeights {
	double time{10.0};
	double smoothness{1.0};
	double dynamics{1e4};
	double collision{1e4};
};

struct TrajectoryCostSettings {
	TrajectoryWeights weights;
	DynamicLimits limits;
	double clearance_m{0.3};  ///< C_o
	int samples_per_piece{16};

	bool valid() const
	{
		return limits.valid() && clearance_m >= 0.0 && samples_per_piece >= 1 && samples_per_piece <= 256 && weights.time >= 0.0
		       && weights.smoothness >= 0.0 && weights.dynamics >= 0.0 && weights.collision >= 0.0;
	}
};

/// The terms of the last evaluation, weighted as they enter the total.
struct CostBreakdown {
	double time{0.0};
	double smoothness{0.0};
	double dynamics{0.0};
	double collision{0.0};
	double total{0.0};
};

/// min over (q, T) of lambda . [J_t, J_s, J_d, J_c] (paper Eq. 23), as an unconstrained problem:
/// x = [q_1 .. q_{M-1} (x, y, z each), tau_1 .. tau_M] with T = duration_from_real(tau).
/// Everything is allocated at construction for up to max_pieces.
class TrajectoryObjective final : public CostFunction
{
public:
	explicit TrajectoryObjective(int max_pieces);

	/// The fixed part of the problem. False for bad settings, piece counts or boundary states.
	bool set_problem(const BoundaryState &head, const BoundaryState &tail, int pieces, const TrajectoryCostSettings &settings);

	/// The planes of each piece (cleared by set_problem); the caller fills them from the guide path.
	ObstaclePlanes &planes() { return _planes; }

	int pieces() const { return _pieces; }
	int dimension() const { return 3 * (_pieces - 1) + _pieces; }

	/// x from waypoints (3 x (M - 1)) and positive durations, and back.
	void pack(const Eigen::Ref<const Eigen::Matrix3Xd> &waypoints, std::span<const double> durations_s, std::span<double> x) const;
	void unpack(std::span<const double> x, Eigen::Ref<Eigen::Matrix3Xd> waypoints, std::span<double> durations_s) const;

	double evaluate(std::span<const double> x, std::span<double> gradient) override;

	const CostBreakdown &last_breakdown() const { return _breakdown; }
	const PenaltyValues &last_penalties() const { return _penalties; }

	/// The trajectory of the last evaluation: after a minimisation, evaluate the final x once to have it.
	const MincoJerk &trajectory() const { return _minco; }

private:
	int _max_pieces;
	int _pieces{0};
	BoundaryState _head, _tail;
	TrajectoryCostSettings _settings;
	MincoJerk _minco;
	ObstaclePlanes _planes;
	Eigen::Matrix3Xd _waypoints, _grad_waypoints;
	MincoJerk::Coefficients _grad_coefficients;
	std::vector<double> _durations_s, _grad_durations;
	CostBreakdown _breakdown;
	PenaltyValues _penalties;
};

}  // namespace rfa::planner
