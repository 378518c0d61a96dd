// SPDX-License-Identifier: MIT
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "ScenarioMetrics.hpp"

namespace rfa::scenario
{

/// How the JSON summary writes a metric.
enum class SummaryFormat {
	kFlag,              ///< true or false
	kInteger,
	kFixed,             ///< `decimals` digits after the point; null if not finite
	kFixedZeroIfNone,   ///< the same, but 0 before the first sample (consumers take minima over runs)
	kRecords,           ///< through its records: the `failures` array, the `detection` object
};

/// One metric of a scenario: the name `expect` and the summary use, its unit ("" for counts,
/// flags and indices), one line for the docs, and its value at the end of the run.
struct Metric {
	std::string_view name;
	std::string_view unit;
	std::string_view description;
	double (*value)(const ScenarioMetrics &metrics);
	SummaryFormat summary;
	int decimals;
};

/// Every metric, in the order of the JSON summary.
std::span<const Metric> metric_table();

/// The metric called `name`, or nullptr.
const Metric *find_metric(std::string_view name);

/// The names, separated by spaces (for error messages).
std::string metric_names();

}  // namespace rfa::scenario
