// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include <Eigen/Core>

#include "Minimizer.hpp"

namespace rfa::planner
{

/// L-BFGS (two-loop recursion) with the Lewis-Overton weak-Wolfe line search: bisection and
/// doubling on the Armijo and curvature tests, no interpolation. Interpolating line searches assume a
/// smooth cost; the planner's hinge penalties have kinks where they stall, bisection does not.
/// All work space is allocated at construction for up to `max_dimension` variables.
class LewisOvertonLbfgs final : public Minimizer
{
public:
	LewisOvertonLbfgs(int max_dimension, const LbfgsSettings &settings = {});

	MinimizeReport minimize(CostFunction &cost, std::span<double> x) override;

	/// Armijo (sufficient decrease) and curvature constants, 0 < armijo < curvature < 1.
	static constexpr double kArmijo = 1e-4;
	static constexpr double kCurvature = 0.9;
	static constexpr int kMaxLineSearchSteps = 64;

private:
	using Vector = Eigen::VectorXd;

	void direction(int n, int pairs, int newest);

	int _max_dimension;
	LbfgsSettings _settings;
	Vector _x, _g, _trial_x, _trial_g, _d, _alpha;
	Eigen::MatrixXd _s, _y;  ///< correction pairs, one column each, a ring of `memory`
	Vector _rho;
	std::vector<double> _history;  ///< the last `past` costs, a ring
};

}  // namespace rfa::planner
