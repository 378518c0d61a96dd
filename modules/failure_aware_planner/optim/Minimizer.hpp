// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <span>

#include "CostFunction.hpp"

namespace rfa::planner
{

/// Shared by both L-BFGS back ends, so that a comparison of the two compares the methods.
struct LbfgsSettings {
	int memory{8};                       ///< correction pairs kept
	int max_iterations{200};
	int max_evaluations{1000};           ///< value-and-gradient calls in all, line searches included
	double gradient_tolerance{1e-6};     ///< stop when |g|_inf <= this * max(1, |x|_inf)
	double relative_decrease{1e-7};      ///< stop when the cost fell less than this (relative) over `past` iterations
	int past{3};

	bool valid() const
	{
		return memory >= 1 && memory <= 64 && max_iterations >= 1 && max_evaluations >= 1 && gradient_tolerance >= 0.0
		       && relative_decrease >= 0.0 && past >= 1;
	}
};

enum class MinimizeResult : uint8_t {
	converged,           ///< the gradient test passed
	stopped_decreasing,  ///< the relative-decrease test passed
	max_iterations,      ///< iteration or evaluation budget used up; x is the best point found
	line_search_failed,  ///< no step along the direction was acceptable; x is the best point found
	invalid_input,       ///< non-finite start, cost or gradient at the start, or a dimension beyond capacity
};

const char *to_string(MinimizeResult result);

struct MinimizeReport {
	MinimizeResult result{MinimizeResult::invalid_input};
	double cost{0.0};
	int iterations{0};
	int evaluations{0};

	/// A point to use: every result but invalid_input leaves x at the best point found.
	bool usable() const { return result != MinimizeResult::invalid_input; }
};

/// One interface, two back ends (LewisOvertonLbfgs, NloptLbfgs): chosen by the planner's parameter.
/// minimize() moves x to the best point it found.
class Minimizer
{
public:
	virtual ~Minimizer() = default;
	virtual MinimizeReport minimize(CostFunction &cost, std::span<double> x) = 0;
};

}  // namespace rfa::planner
