// SPDX-License-Identifier: MIT
// Prints the summary of a run with 300 named windows and 120 failures, odd characters included.
#include <cstdio>
#include <string>

#include <report/ScenarioSummary.hpp>

int main()
{
	rfa::scenario::ScenarioMetrics metrics;

	for (int i = 0; i < 300; i++) {
		metrics.start_window("w" + std::to_string(i) + " \"quoted\"\n\x01");
		metrics.sample(i, {0.001 * i, 0, 1}, {0, 0, 1}, 0.0);
	}

	metrics.stop_window();

	for (int i = 0; i < 120; i++) {
		metrics.failure({300.0 + i, "motor", "off", i % 4});
	}

	rfa::scenario::RunInfo run;
	run.scenario = "many\\windows.rfa";
	run.result = "failure";
	run.unmet = "fdd_time_s < 0.1 (is inf)";
	std::printf("%s\n", rfa::scenario::summary_json(run, metrics).c_str());
	return 0;
}
