// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rfa::scenario
{

/// One injected failure as the JSON reports it.
struct FailureRecord {
	double time_s;
	std::string unit;
	std::string type;
	int rotor;
};

/// A rotor the failure detection reported failed (rotor_failure_status).
struct DetectionRecord {
	double time_s;
	int rotor;
	uint8_t state;     ///< rotor_failure_status STATE_*
	uint8_t detector;  ///< rotor_failure_status DETECTOR_*
};

/// The metrics of DESIGN.md section 11 from ground-truth samples and the reference.
///
/// RMSE and max error cover the measuring window (`measure start` .. `measure stop`, or the
/// whole flight after the first `measure start`). After the first failure: the lowest altitude,
/// the highest |yaw rate|, and the largest error from 5 s after the failure on, which decides
/// success (<= 1 m, and no crash).
class ScenarioMetrics
{
public:
	static constexpr double kSettle_s = 5.0;
	static constexpr double kSuccessError_m = 1.0;

	/// A named window's RMSE and max error, kept when the window closes.
	struct Window {
		std::string name;
		double rmse_m;
		double max_error_m;
	};

	void start_window(const std::string &name);
	void stop_window();
	const std::vector<Window> &windows() const { return _windows; }
	void failure(const FailureRecord &record);
	void crash(bool collided);
	/// The speed of a ground contact the simulator reported [m/s].
	void touchdown(double impact_speed_m_s);

	/// The body sphere's gap to the nearest obstacle (the simulator's, infinity when far).
	void clearance(double gap_m) { _min_clearance_m = std::min(_min_clearance_m, gap_m); }
	/// The flown airframe's relaxed-hover cone with the first failed rotor lost (sim_vehicle), NaN
	/// when it has none: whether any controller could hold it on three rotors.
	void three_rotor_hover(double cone_rad) { _three_rotor_cone_rad = cone_rad; }

	/// The planner's mission: its waypoints reached and, once complete, its time.
	void mission(int waypoints_reached, double mission_time_s)
	{
		_waypoints_reached = std::max(_waypoints_reached, waypoints_reached);  // the mission ends when it is left
		_mission_time_s = mission_time_s > 0.0 ? mission_time_s : _mission_time_s;
	}
	/// A detection; `first`: the rotor's first report (a later one only re-types it).
	void detection(const DetectionRecord &record, bool first);

	/// One ground-truth sample with the reference position at the same instant. `landing`: the
	/// vehicle is on its way down on purpose, which does not count for the minimum altitude.
	void sample(double time_s, const Eigen::Vector3d &position, const Eigen::Vector3d &reference, double yaw_rate_rad_s,
		    bool landing = false);

	/// One sample of the state estimate (vehicle_odometry) with the truth at its instant; only
	/// valid estimates count.
	void estimate(const Eigen::Vector3d &estimated_position, double estimated_yaw_rad, const Eigen::Vector3d &true_position,
		      double true_yaw_rad, bool valid);

	double rmse_m() const { return _count > 0 ? std::sqrt(_sum_squared / _count) : 0.0; }
	/// Position and yaw RMSE of the valid estimates over the flight.
	double estimate_rmse_m() const { return _estimate_count > 0 ? std::sqrt(_estimate_sum_squared / _estimate_count) : 0.0; }
	double estimate_yaw_rmse_deg() const;
	/// The last valid estimate's position error over the distance flown (truth), in percent; 0
	/// below 1 m flown.
	double drift_percent() const;
	double distance_flown_m() const { return _distance_m; }
	/// Estimates published invalid after the first valid one (the estimator lost track).
	size_t estimate_invalid_samples() const { return _estimate_invalid; }
	double max_error_m() const { return _max_error_m; }
	double min_altitude_m() const { return _failures.empty() ? _min_altitude_all_m : _min_altitude_after_m; }
	double max_spin_rad_s() const { return _max_spin_rad_s; }
	/// Largest height below the reference from the first failure on (0 without a failure).
	double altitude_drop_m() const { return _altitude_drop_m; }
	double max_error_after_settle_m() const { return _max_error_after_settle_m; }
	double current_error_m() const { return _current_error_m; }
	bool crashed() const { return _crashed; }
	double max_touchdown_speed_m_s() const { return _max_touchdown_speed_m_s; }
	double min_clearance_m() const { return _min_clearance_m; }
	/// 1 without a failure or when a relaxed hover exists, 0 when it does not.
	bool three_rotor_hover_exists() const { return !std::isnan(_three_rotor_cone_rad); }
	/// Its cone [deg]; infinite without a failure or without a relaxed hover.
	double three_rotor_cone_deg() const
	{
		return std::isfinite(_three_rotor_cone_rad) ? _three_rotor_cone_rad * 57.29577951308232 : std::numeric_limits<double>::infinity();
	}
	int waypoints_reached() const { return _waypoints_reached; }
	double mission_time_s() const { return _mission_time_s; }
	bool collided() const { return _collided; }
	bool success() const { return !_crashed && _max_error_after_settle_m <= kSuccessError_m; }
	size_t samples() const { return _count; }
	const std::vector<FailureRecord> &failures() const { return _failures; }
	const std::vector<DetectionRecord> &detections() const { return _detections; }
	/// Detection time of the first failure: first correct detection minus injection [s]; infinite
	/// without a failure or without its detection.
	double fdd_time_s() const;
	/// Detections before any failure, or of a rotor other than the failed one.
	int false_alarms() const;

private:
	bool _measuring{false};
	std::string _window_name;
	double _window_sum_squared{0.0};
	size_t _window_count{0};
	double _window_max_m{0.0};
	std::vector<Window> _windows;
	double _sum_squared{0.0};
	size_t _count{0};
	double _max_error_m{0.0};
	double _current_error_m{0.0};
	double _min_altitude_all_m{std::numeric_limits<double>::infinity()};
	double _min_altitude_after_m{std::numeric_limits<double>::infinity()};
	double _altitude_drop_m{0.0};
	double _max_spin_rad_s{0.0};
	double _max_error_after_settle_m{0.0};
	bool _crashed{false};
	double _max_touchdown_speed_m_s{0.0};
	double _min_clearance_m{std::numeric_limits<double>::infinity()};
	double _three_rotor_cone_rad{std::numeric_limits<double>::infinity()};
	int _waypoints_reached{0};
	double _mission_time_s{std::numeric_limits<double>::infinity()};
	bool _collided{false};
	std::vector<FailureRecord> _failures;
	std::vector<DetectionRecord> _detections;
	double _estimate_sum_squared{0.0}, _estimate_yaw_sum_squared{0.0};
	size_t _estimate_count{0};
	size_t _estimate_invalid{0};
	double _last_estimate_error_m{0.0};
	double _distance_m{0.0};
	Eigen::Vector3d _last_position{Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())};
};

}  // namespace rfa::scenario
