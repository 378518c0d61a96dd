// SPDX-License-Identifier: MIT
// The one table of scenario metrics: lookup for `expect`, the unmet text, and the docs in
// test/sitl/scenarios/README.md, which must list exactly the metrics of the table.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <string>

#include <metrics/Expectation.hpp>
#include <metrics/MetricTable.hpp>

namespace
{

using namespace rfa::scenario;

/// `| \`name\` | unit | meaning |` rows of the README's metric table: name -> unit ("-" is none).
std::map<std::string, std::string> documented_metrics()
{
	std::ifstream readme(RFA_SCENARIO_README);
	std::map<std::string, std::string> rows;
	std::string line;
	bool in_table = false;

	while (std::getline(readme, line)) {
		if (line.rfind("| metric | unit |", 0) == 0) {
			in_table = true;
			continue;
		}

		if (!in_table || line.rfind("|---", 0) == 0) {
			continue;
		}

		if (line.rfind("| `", 0) != 0) {
			break;
		}

		const size_t name_end = line.find('`', 3);
		const size_t unit_start = line.find('|', name_end) + 1;
		const size_t unit_end = line.find('|', unit_start);
		std::string unit = line.substr(unit_start, unit_end - unit_start);
		unit = unit.substr(unit.find_first_not_of(' '));
		unit = unit.substr(0, unit.find_last_not_of(' ') + 1);
		rows[line.substr(3, name_end - 3)] = unit == "-" ? "" : unit;
	}

	return rows;
}

TEST(MetricTable, EveryMetricIsDocumentedAndEveryDocumentedOneExists)
{
	const std::map<std::string, std::string> documented = documented_metrics();
	ASSERT_FALSE(documented.empty()) << "no `| metric | unit | meaning |` table in " << RFA_SCENARIO_README;

	for (const Metric &metric : metric_table()) {
		const auto row = documented.find(std::string(metric.name));

		if (row == documented.end()) {
			ADD_FAILURE() << metric.name << " is not documented in " << RFA_SCENARIO_README;
			continue;
		}

		EXPECT_EQ(row->second, metric.unit) << metric.name << ": the README's unit";
	}

	for (const auto &[name, unit] : documented) {
		EXPECT_NE(find_metric(name), nullptr) << name << " is documented but not a metric";
	}
}

TEST(MetricTable, NamesAreUniqueAndCarryTheirUnit)
{
	std::set<std::string_view> names;

	for (const Metric &metric : metric_table()) {
		EXPECT_TRUE(names.insert(metric.name).second) << metric.name;
		EXPECT_FALSE(metric.description.empty()) << metric.name;
		ASSERT_NE(metric.value, nullptr) << metric.name;

		if (metric.unit == "m" || metric.unit == "s") {
			EXPECT_TRUE(metric.name.ends_with("_" + std::string(metric.unit))) << metric.name;
		}

		if (metric.unit == "rad/s") {
			EXPECT_TRUE(metric.name.ends_with("_rad_s")) << metric.name;
		}
	}

	EXPECT_EQ(find_metric("rmse_m"), &metric_table()[4]);
	EXPECT_EQ(find_metric("rmse"), nullptr);
	EXPECT_EQ(metric_names().substr(0, 31), "crashed collided min_altitude_m");
}

TEST(MetricTable, ValuesAtTheEndOfARun)
{
	ScenarioMetrics m;
	auto value = [&m](const char *name) { return find_metric(name)->value(m); };
	EXPECT_EQ(value("detected_rotor"), -1.0) << "no detection";
	EXPECT_EQ(value("detected_state"), 0.0);
	EXPECT_EQ(value("fdd_time_s"), std::numeric_limits<double>::infinity());
	m.start_window("");
	m.failure({10.0, "motor", "off", 2});
	m.detection({10.02, 2, 1, 1}, true);
	m.detection({10.5, 1, 2, 2}, true);  // another rotor: a false alarm
	m.sample(10.1, {0, 0, 0.8}, {0, 0, 1}, -3.0);
	m.crash(false);
	EXPECT_EQ(value("crashed"), 1.0);
	EXPECT_EQ(value("collided"), 0.0);
	EXPECT_EQ(value("failures"), 1.0);
	EXPECT_EQ(value("detected_rotor"), 2.0);
	EXPECT_EQ(value("detected_state"), 1.0);
	EXPECT_NEAR(value("fdd_time_s"), 0.02, 1e-9);
	EXPECT_EQ(value("false_alarms"), 1.0);
	EXPECT_NEAR(value("min_altitude_m"), 0.8, 1e-12);
	EXPECT_NEAR(value("max_spin_rad_s"), 3.0, 1e-12);
	EXPECT_NEAR(value("rmse_m"), 0.2, 1e-12);
}

TEST(Expectation, UnmetOnesAreListedWithTheirValue)
{
	ScenarioMetrics m;
	m.start_window("");
	m.sample(1.0, {0.07, 0, 1}, {0, 0, 1}, 0.0);
	m.crash(true);
	const Expectation expectations[] = {
		{find_metric("rmse_m"), Comparison::kLess, 0.05},
		{find_metric("false_alarms"), Comparison::kEqual, 0.0},  // holds
		{find_metric("crashed"), Comparison::kEqual, 0.0},
	};
	EXPECT_EQ(unmet_expectations(expectations, m), "rmse_m < 0.05 (is 0.07); crashed == 0 (is 1)");
	EXPECT_EQ(unmet_expectations(std::span(expectations).subspan(1, 1), m), "");
}

TEST(Comparison, ParsesTheSixOperatorsOnly)
{
	for (const char *text : {"<", "<=", ">", ">=", "==", "!="}) {
		const std::optional<Comparison> op = parse_comparison(text);
		ASSERT_TRUE(op.has_value()) << text;
		EXPECT_STREQ(to_string(*op), text);
	}

	EXPECT_FALSE(parse_comparison("=").has_value());
	EXPECT_FALSE(parse_comparison("<>").has_value());
	EXPECT_TRUE(holds(1.0, Comparison::kLessEqual, 1.0));
	EXPECT_FALSE(holds(1.0, Comparison::kLess, 1.0));
	EXPECT_TRUE(holds(std::numeric_limits<double>::infinity(), Comparison::kGreater, 1e300));
	EXPECT_TRUE(holds(std::numeric_limits<double>::quiet_NaN(), Comparison::kNotEqual, 0.0));
	EXPECT_FALSE(holds(std::numeric_limits<double>::quiet_NaN(), Comparison::kGreaterEqual, 0.0));
}

}  // namespace
