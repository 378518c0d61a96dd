// SPDX-License-Identifier: MIT
#include "ScenarioSummary.hpp"

#include <algorithm>
#include <cmath>

#include <metrics/MetricTable.hpp>

#include "JsonWriter.hpp"

namespace rfa::scenario
{

namespace
{

/// rotor_failure_status STATE_* and DETECTOR_* as the summary names them.
constexpr const char *kStates[] = {"ok", "motor", "propeller", "degraded", "esc_offline"};
constexpr const char *kDetectors[] = {"none", "motor_index", "propeller_observer", "takeoff", "oracle", "motor_response",
				      "fixed_time_observer"
				     };

void write_metric(JsonWriter &json, const Metric &metric, const ScenarioMetrics &metrics)
{
	const double value = metric.value(metrics);

	switch (metric.summary) {
	case SummaryFormat::kFlag:
		json.key(metric.name).boolean(value != 0.0);
		break;

	case SummaryFormat::kInteger:
		json.key(metric.name).integer(static_cast<int64_t>(value));
		break;

	case SummaryFormat::kFixed:
		json.key(metric.name).fixed(value, metric.decimals);
		break;

	case SummaryFormat::kFixedZeroIfNone:
		json.key(metric.name).fixed(std::isfinite(value) ? value : 0.0, metric.decimals);
		break;

	case SummaryFormat::kRecords:
		break;  // written by write_records
	}
}

void write_records(JsonWriter &json, const ScenarioMetrics &metrics)
{
	json.key("failures").begin_array();

	for (const FailureRecord &f : metrics.failures()) {
		json.begin_object();
		json.key("time_s").fixed(f.time_s, 3);
		json.key("unit").string(f.unit);
		json.key("type").string(f.type);
		json.key("rotor").integer(f.rotor);
		json.end_object();
	}

	json.end_array();
	json.key("detection");

	if (metrics.detections().empty()) {
		json.null();

	} else {
		const DetectionRecord &d = metrics.detections().front();
		json.begin_object();
		json.key("detection_time_s").fixed(d.time_s, 3);
		json.key("rotor").integer(d.rotor);
		json.key("type").string(kStates[std::min<int>(d.state, 4)]);
		json.key("detector").string(kDetectors[std::min<int>(d.detector, 6)]);
		json.end_object();
	}
}

}  // namespace

std::string summary_json(const RunInfo &run, const ScenarioMetrics &metrics)
{
	JsonWriter json;
	json.begin_object();
	json.key("scenario").string(run.scenario);
	json.key("seed").integer(run.seed);
	json.key("result").string(run.result);
	json.key("sim_time_s").fixed(run.sim_time_s, 3);
	json.key("wall_time_s").fixed(run.wall_time_s, 3);
	json.key("realtime_factor").fixed(run.wall_time_s > 0 ? run.sim_time_s / run.wall_time_s : 0.0, 1);

	for (const Metric &metric : metric_table()) {
		write_metric(json, metric, metrics);
	}

	write_records(json, metrics);
	json.key("log");

	if (run.log_file.empty()) {
		json.null();

	} else {
		json.string(run.log_file);
	}

	json.key("log_error");

	if (run.log_error.empty()) {
		json.null();

	} else {
		json.string(run.log_error);
	}

	json.key("windows").begin_object();

	for (const ScenarioMetrics::Window &w : metrics.windows()) {
		json.key(w.name).begin_object();
		json.key("rmse_m").fixed(w.rmse_m, 4);
		json.key("max_error_m").fixed(w.max_error_m, 4);
		json.end_object();
	}

	json.end_object();
	json.key("unmet").string(run.unmet);
	json.end_object();
	return json.text();
}

}  // namespace rfa::scenario
