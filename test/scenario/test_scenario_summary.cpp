// SPDX-License-Identifier: MIT
// The JSON summary of a run: valid JSON at any size, the fields and number formats its readers
// (Tools/sitl/run.sh, Tools/bench/ftc_benchmark.py, test/sitl) rely on.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include <metrics/MetricTable.hpp>
#include <report/ScenarioSummary.hpp>

#include "json_validator.hpp"

namespace
{

using rfa::scenario::RunInfo;
using rfa::scenario::ScenarioMetrics;
using rfa::scenario::summary_json;
using rfa::test::JsonValidator;

RunInfo run_info()
{
	RunInfo info;
	info.scenario = "failure_hover.rfa";
	info.seed = 7;
	info.result = "success";
	info.sim_time_s = 25.0;
	info.wall_time_s = 2.5;
	return info;
}

/// A failure at 10 s, its detection 55 ms later, a window around it.
ScenarioMetrics failure_flight()
{
	ScenarioMetrics m;
	m.start_window("before_failure");
	m.sample(9.0, {0.001, 0, 1}, {0, 0, 1}, 0.0);
	m.stop_window();
	m.failure({10.0, "propeller", "off", 0});
	m.detection({10.055, 0, 2, 2}, true);
	m.sample(10.5, {0, 0, 0.99111}, {0, 0, 1}, 10.9951);
	return m;
}

TEST(ScenarioSummary, FieldsAndNumberFormats)
{
	const std::string json = summary_json(run_info(), failure_flight());
	ASSERT_TRUE(JsonValidator::valid(json)) << json;
	// The fixed decimals of the readers: 3 for times and spin, 4 for distances, 1 for the speed-up.
	const char *expected[] = {
		R"({"scenario":"failure_hover.rfa","seed":7,"result":"success",)",
		R"("sim_time_s":25.000,"wall_time_s":2.500,"realtime_factor":10.0,)",
		R"("crashed":false,"collided":false,"min_altitude_m":0.9911,"max_spin_rad_s":10.995,)",
		R"("fdd_time_s":0.055,"false_alarms":0,)",
		R"("failures":[{"time_s":10.000,"unit":"propeller","type":"off","rotor":0}],)",
		R"("detection":{"detection_time_s":10.055,"rotor":0,"type":"propeller","detector":"propeller_observer"},)",
		R"("log":null,"log_error":null,"windows":{"before_failure":{"rmse_m":0.0010,"max_error_m":0.0010}},"unmet":""})",
	};

	for (const char *part : expected) {
		EXPECT_NE(json.find(part), std::string::npos) << part << "\nnot in\n" << json;
	}
}

TEST(ScenarioSummary, EveryScalarMetricIsAField)
{
	const std::string json = summary_json(run_info(), failure_flight());

	for (const rfa::scenario::Metric &metric : rfa::scenario::metric_table()) {
		const std::string key = "\"" + std::string(metric.name) + "\":";
		const bool written = json.find(key) != std::string::npos;
		EXPECT_EQ(written, metric.summary != rfa::scenario::SummaryFormat::kRecords || metric.name == "failures") << key;
	}
}

TEST(ScenarioSummary, WithoutFailureOrSamples)
{
	RunInfo info = run_info();
	info.result = "bad_scenario";
	info.wall_time_s = 0.0;
	const std::string json = summary_json(info, ScenarioMetrics{});
	ASSERT_TRUE(JsonValidator::valid(json)) << json;
	EXPECT_NE(json.find(R"("realtime_factor":0.0,)"), std::string::npos) << json;
	EXPECT_NE(json.find(R"("fdd_time_s":null,)"), std::string::npos) << "infinite: no detection of a failure";
	EXPECT_NE(json.find(R"("min_altitude_m":0.0000,)"), std::string::npos) << "no sample yet";
	EXPECT_NE(json.find(R"("failures":[],"detection":null,)"), std::string::npos) << json;
	EXPECT_NE(json.find(R"("windows":{},)"), std::string::npos) << json;
}

TEST(ScenarioSummary, ManyWindowsAndFailuresAndOddTextStayValid)
{
	ScenarioMetrics m;

	for (int i = 0; i < 300; i++) {
		m.start_window("window \"" + std::to_string(i) + "\"\t\\");
		m.sample(i, {0.01 * i, 0, 1}, {0, 0, 1}, 0.0);
	}

	m.stop_window();

	for (int i = 0; i < 120; i++) {
		m.failure({20.0 + i, i % 2 ? "motor" : "propeller", "off\n", i % 4});
	}

	RunInfo info = run_info();
	info.scenario = "odd \"name\"\x01.rfa";
	info.log_file = "/tmp/log\\2024.ulg";
	info.unmet = "rmse_m < 0.05 (is 0.07); crashed == 0 (is 1)";
	const std::string json = summary_json(info, m);
	EXPECT_GT(json.size(), 4095u) << "longer than a 4 KiB buffer holds";
	EXPECT_TRUE(JsonValidator::valid(json)) << json;
	EXPECT_NE(json.find(R"("window \"299\"\u0009\\":{"rmse_m":2.9900,)"), std::string::npos);
	EXPECT_NE(json.find(R"("type":"off\u000a","rotor":3}],"detection":null,)"), std::string::npos);
	EXPECT_NE(json.find(R"("log":"/tmp/log\\2024.ulg","log_error":null,)"), std::string::npos);
	EXPECT_TRUE(json.ends_with(R"j(,"unmet":"rmse_m < 0.05 (is 0.07); crashed == 0 (is 1)"})j"));
}

TEST(ScenarioSummary, LogErrorIsAStringWhenTheLogFailed)
{
	ScenarioMetrics m;
	RunInfo info = run_info();
	info.log_error = "logger: cannot create /ro/log/2024-01-01: Read-only file system\n";
	const std::string json = summary_json(info, m);
	EXPECT_TRUE(JsonValidator::valid(json)) << json;
	EXPECT_NE(json.find(R"("log":null,"log_error":"logger: cannot create /ro/log/2024-01-01: Read-only file system\u000a",)"),
		  std::string::npos) << json;
}

}  // namespace
