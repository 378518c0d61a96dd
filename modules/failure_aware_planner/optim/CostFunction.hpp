// SPDX-License-Identifier: MIT
#pragma once

#include <span>

namespace rfa::planner
{

/// A smooth-enough objective for the minimisers: the value at x and its gradient, written into
/// `gradient` (same size as x). A non-finite value tells the minimiser the point is unusable.
class CostFunction
{
public:
	virtual ~CostFunction() = default;
	virtual double evaluate(std::span<const double> x, std::span<double> gradient) = 0;
};

}  // namespace rfa::planner
