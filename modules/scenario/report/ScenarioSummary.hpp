// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <string_view>

#include <metrics/ScenarioMetrics.hpp>

namespace rfa::scenario
{

/// What the summary says about the run besides its metrics.
struct RunInfo {
	std::string scenario;      ///< the scenario's file name
	long seed{1};
	std::string_view result;   ///< "success", "failure" or "bad_scenario"
	double sim_time_s{0.0};
	double wall_time_s{0.0};   ///< host time of the run
	std::string log_file;      ///< the ULog when it outlives the run; empty: null
	std::string log_error;     ///< why the ULog could not be created or written; empty: null
	std::string unmet;         ///< the unmet expectations
};

/// The one-line JSON summary of a run (test/sitl/scenarios/README.md): the run, every metric of
/// metric_table(), the failures and the first detection, the named windows.
std::string summary_json(const RunInfo &run, const ScenarioMetrics &metrics);

}  // namespace rfa::scenario
