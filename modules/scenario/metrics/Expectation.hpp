// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string>

#include "Comparison.hpp"
#include "MetricTable.hpp"
#include "ScenarioMetrics.hpp"

namespace rfa::scenario
{

/// `expect METRIC OP VALUE`, checked when the run ends.
struct Expectation {
	const Metric *metric;
	Comparison comparison;
	double value;
};

/// The expectations that do not hold, as "rmse_m < 0.05 (is 0.07)" joined by "; "; empty if all hold.
std::string unmet_expectations(std::span<const Expectation> expectations, const ScenarioMetrics &metrics);

}  // namespace rfa::scenario
