// SPDX-License-Identifier: MIT
#include "ScenarioMetrics.hpp"

#include <algorithm>
#include <cmath>

namespace rfa::scenario
{

void ScenarioMetrics::start_window(const std::string &name)
{
	if (_measuring) {
		stop_window();
	}

	_measuring = true;
	_window_name = name;
	_window_sum_squared = 0.0;
	_window_count = 0;
	_window_max_m = 0.0;
}

void ScenarioMetrics::stop_window()
{
	if (!_measuring) {
		return;
	}

	_measuring = false;

	if (!_window_name.empty()) {
		_windows.push_back({_window_name, _window_count > 0 ? std::sqrt(_window_sum_squared / _window_count) : 0.0, _window_max_m});
	}
}

void ScenarioMetrics::failure(const FailureRecord &record)
{
	_failures.push_back(record);
}

void ScenarioMetrics::crash(bool collided)
{
	_crashed = true;
	_collided = _collided || collided;
}

void ScenarioMetrics::touchdown(double impact_speed_m_s)
{
	if (std::isfinite(impact_speed_m_s)) {
		_max_touchdown_speed_m_s = std::max(_max_touchdown_speed_m_s, impact_speed_m_s);
	}
}

void ScenarioMetrics::sample(double time_s, const Eigen::Vector3d &position, const Eigen::Vector3d &reference,
			     double yaw_rate_rad_s, bool landing)
{
	const double error = (position - reference).norm();
	_current_error_m = error;

	if (_last_position.allFinite()) {
		_distance_m += (position - _last_position).norm();
	}

	_last_position = position;
	_min_altitude_all_m = std::min(_min_altitude_all_m, position.z());

	if (_measuring) {
		_sum_squared += error * error;
		_count++;
		_max_error_m = std::max(_max_error_m, error);
		_window_sum_squared += error * error;
		_window_count++;
		_window_max_m = std::max(_window_max_m, error);
	}

	if (!_failures.empty() && time_s >= _failures.front().time_s) {
		if (!landing) {
			_min_altitude_after_m = std::min(_min_altitude_after_m, position.z());
			_altitude_drop_m = std::max(_altitude_drop_m, reference.z() - position.z());
		}
		_max_spin_rad_s = std::max(_max_spin_rad_s, std::abs(yaw_rate_rad_s));

		if (time_s >= _failures.front().time_s + kSettle_s) {
			_max_error_after_settle_m = std::max(_max_error_after_settle_m, error);
		}
	}
}

void ScenarioMetrics::estimate(const Eigen::Vector3d &estimated_position, double estimated_yaw_rad, const Eigen::Vector3d &true_position,
			       double true_yaw_rad, bool valid)
{
	if (!valid || !estimated_position.allFinite() || !std::isfinite(estimated_yaw_rad)) {
		_estimate_invalid += _estimate_count > 0 ? 1 : 0;
		return;
	}

	const double error = (estimated_position - true_position).norm();
	const double yaw_error = std::remainder(estimated_yaw_rad - true_yaw_rad, 2.0 * M_PI);
	_estimate_sum_squared += error * error;
	_estimate_yaw_sum_squared += yaw_error * yaw_error;
	_estimate_count++;
	_last_estimate_error_m = error;
}

double ScenarioMetrics::estimate_yaw_rmse_deg() const
{
	return _estimate_count > 0 ? std::sqrt(_estimate_yaw_sum_squared / _estimate_count) * 180.0 / M_PI : 0.0;
}

double ScenarioMetrics::drift_percent() const
{
	return _distance_m >= 1.0 ? 100.0 * _last_estimate_error_m / _distance_m : 0.0;
}

void ScenarioMetrics::detection(const DetectionRecord &record, bool first)
{
	for (DetectionRecord &d : _detections) {
		if (d.rotor == record.rotor) {
			d.state = record.state;  // re-typed
			return;
		}
	}

	if (first) {
		_detections.push_back(record);
	}
}

double ScenarioMetrics::fdd_time_s() const
{
	if (_failures.empty()) {
		return std::numeric_limits<double>::infinity();
	}

	for (const DetectionRecord &d : _detections) {
		if (d.rotor == _failures.front().rotor && d.time_s >= _failures.front().time_s) {
			return std::round((d.time_s - _failures.front().time_s) * 1e6) * 1e-6;  // whole microseconds
		}
	}

	return std::numeric_limits<double>::infinity();
}

int ScenarioMetrics::false_alarms() const
{
	int count = 0;

	for (const DetectionRecord &d : _detections) {
		bool explained = false;

		for (const FailureRecord &f : _failures) {
			explained = explained || (f.rotor == d.rotor && f.type != "ok" && d.time_s >= f.time_s);
		}

		count += explained ? 0 : 1;
	}

	return count;
}

}  // namespace rfa::scenario
