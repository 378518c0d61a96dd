// SPDX-License-Identifier: MIT
#include "InertialOdometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfa::inertial
{

namespace
{

// A correction after a longer gap re-anchors the state to the odometry instead of pulling it
// over: the loop gains assume the odometry rate, not a source coming back after an outage.
constexpr double kReanchorGap_s = 1.0;
constexpr double kMaxImuDt_s = 0.1;

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond &q)
{
	const Eigen::AngleAxisd angle_axis(q);
	return angle_axis.angle() * angle_axis.axis();
}

Eigen::Quaterniond exp_map(const Eigen::Vector3d &rotation)
{
	const double angle = rotation.norm();
	return angle < 1e-12 ? Eigen::Quaterniond::Identity() : Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle));
}

bool finite_positive(double value)
{
	return std::isfinite(value) && value > 0.0;
}

}  // namespace

bool InertialOdometrySettings::valid(std::string *reason) const
{
	const char *problem = nullptr;

	if (!finite_positive(position_bandwidth_rad_s) || position_bandwidth_rad_s > 20.0) {
		problem = "position bandwidth must be in (0, 20] rad/s";

	} else if (!finite_positive(attitude_bandwidth_rad_s) || attitude_bandwidth_rad_s > 20.0) {
		problem = "attitude bandwidth must be in (0, 20] rad/s";

	} else if (!finite_positive(max_dead_reckoning_s)) {
		problem = "maximum dead-reckoning time must be > 0 s";

	} else if (!finite_positive(gravity_m_s2)) {
		problem = "gravity must be > 0";

	} else if (!imu_position_m.allFinite() || imu_position_m.lpNorm<Eigen::Infinity>() > 0.5) {
		problem = "IMU position must be within 0.5 m of the centre of gravity";
	}

	if (problem != nullptr && reason != nullptr) {
		*reason = problem;
	}

	return problem == nullptr;
}

bool InertialOdometry::configure(const InertialOdometrySettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	return true;
}

void InertialOdometry::reset()
{
	_initialised = false;
	_state = {};
	_accel_bias_m_s2.setZero();
	_gyro_bias_rad_s.setZero();
	_last_correction_us = 0;
	_history_head = 0;
	_history_count = 0;
}

bool InertialOdometry::predict(uint64_t time_us, double dt_s, const Eigen::Vector3d &accel_m_s2,
			       const Eigen::Vector3d &gyro_rad_s)
{
	if (!_initialised || !(dt_s > 0.0 && dt_s <= kMaxImuDt_s) || !accel_m_s2.allFinite() || !gyro_rad_s.allFinite()
	    || time_us <= _state.time_us) {
		return false;
	}

	const Eigen::Vector3d rate = gyro_rad_s - _gyro_bias_rad_s;
	const Eigen::Quaterniond before = _state.attitude;
	const Eigen::Quaterniond after = (before * exp_map(rate * dt_s)).normalized();
	const Eigen::Vector3d &r = _settings.imu_position_m;
	const Eigen::Vector3d specific_force = accel_m_s2 - _accel_bias_m_s2 - rate.cross(rate.cross(r));
	// Rotated with the mean of the attitudes at both ends: second order in the rotation per sample.
	const Eigen::Vector3d acceleration = 0.5 * (before * specific_force + after * specific_force)
					     - Eigen::Vector3d(0.0, 0.0, _settings.gravity_m_s2);

	_state.position_m += _state.velocity_m_s * dt_s + 0.5 * acceleration * dt_s * dt_s;
	_state.velocity_m_s += acceleration * dt_s;
	_state.attitude = after;
	_state.angular_velocity_rad_s = rate;
	_state.time_us = time_us;
	remember();
	return true;
}

bool InertialOdometry::correct(uint64_t sample_us, const Eigen::Vector3d &position_m, const Eigen::Vector3d &velocity_m_s,
			       const Eigen::Quaterniond &attitude)
{
	const double norm = attitude.coeffs().norm();

	if (!position_m.allFinite() || !velocity_m_s.allFinite() || !attitude.coeffs().allFinite() || norm < 0.5) {
		return false;
	}

	const Eigen::Quaterniond measured(attitude.coeffs() / norm);

	if (_initialised && sample_us <= _last_correction_us) {
		return false;
	}

	const double gap_s = (sample_us - _last_correction_us) * 1e-6;

	if (!_initialised || gap_s > kReanchorGap_s) {
		// Biases learnt before an outage are kept: they are what the IMU alone flew on.
		_state.time_us = std::max(_state.time_us, sample_us);
		_state.position_m = position_m;
		_state.velocity_m_s = velocity_m_s;
		_state.attitude = measured;
		_initialised = true;
		_last_correction_us = sample_us;
		_history_count = 0;
		remember();
		return true;
	}

	PastState *past = past_state(sample_us);

	if (past == nullptr) {
		return false;
	}

	const double wp = _settings.position_bandwidth_rad_s;
	const double wq = _settings.attitude_bandwidth_rad_s;
	const Eigen::Vector3d position_error = position_m - past->position_m;
	const Eigen::Vector3d attitude_error = rotation_vector(past->attitude.conjugate() * measured);

	const Eigen::Vector3d position_step = 3.0 * wp * position_error * gap_s;
	const Eigen::Quaterniond attitude_step = exp_map(2.0 * wq * attitude_error * gap_s);
	_state.position_m += position_step;
	_state.velocity_m_s += 3.0 * wp * wp * position_error * gap_s;
	_accel_bias_m_s2 -= wp * wp * wp * (_state.attitude.conjugate() * position_error) * gap_s;
	_gyro_bias_rad_s -= wq * wq * attitude_error * gap_s;
	_state.attitude = (_state.attitude * attitude_step).normalized();

	// The remembered states from the measured instant on move with the state, so that the next
	// residual does not count this correction a second time.
	for (size_t i = 0; i < _history_count; i++) {
		PastState &entry = _history[(_history_head + kHistory - 1 - i) % kHistory];

		if (entry.time_us < past->time_us) {
			break;
		}

		entry.position_m += position_step;
		entry.attitude = (entry.attitude * attitude_step).normalized();
	}

	_last_correction_us = sample_us;
	return true;
}

double InertialOdometry::dead_reckoning_s(uint64_t now_us) const
{
	if (!_initialised) {
		return std::numeric_limits<double>::infinity();
	}

	return now_us > _last_correction_us ? (now_us - _last_correction_us) * 1e-6 : 0.0;
}

bool InertialOdometry::valid(uint64_t now_us) const
{
	return _initialised && dead_reckoning_s(now_us) <= _settings.max_dead_reckoning_s;
}

InertialOdometry::PastState *InertialOdometry::past_state(uint64_t time_us)
{
	for (size_t i = 0; i < _history_count; i++) {
		PastState &entry = _history[(_history_head + kHistory - 1 - i) % kHistory];

		if (entry.time_us <= time_us) {
			return &entry;
		}
	}

	return nullptr;
}

void InertialOdometry::remember()
{
	_history[_history_head] = {_state.time_us, _state.position_m, _state.attitude};
	_history_head = (_history_head + 1) % kHistory;
	_history_count = std::min(_history_count + 1, kHistory);
}

}  // namespace rfa::inertial
