// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rfa::inertial
{

/// Loop bandwidths of the complementary filter and how long it may run on the IMU alone.
struct InertialOdometrySettings {
	/// Poles of position, velocity and accelerometer bias (a third-order loop on the position
	/// residual, all three at -bandwidth) [rad/s].
	double position_bandwidth_rad_s{1.0};
	/// Poles of attitude and gyro bias (a critically damped loop on the attitude residual) [rad/s].
	double attitude_bandwidth_rad_s{0.5};
	/// Longest time on the IMU alone that is still reported valid [s].
	double max_dead_reckoning_s{60.0};
	double gravity_m_s2{9.81};
	/// IMU position from the centre of gravity, body frame: the spin's centripetal acceleration
	/// there is taken off before integrating (angular acceleration terms are left: transient).
	Eigen::Vector3d imu_position_m{Eigen::Vector3d::Zero()};

	bool valid(std::string *reason = nullptr) const;
};

/// World frame ENU, body frame FLU (DESIGN.md section 4).
struct InertialState {
	uint64_t time_us{0};  ///< instant of the last IMU sample
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};  ///< body to world
	Eigen::Vector3d angular_velocity_rad_s{Eigen::Vector3d::Zero()};  ///< body, bias removed
};

/// Strapdown inertial navigation held to an odometry source by a complementary filter.
///
/// While odometry arrives, each one corrects the state at the instant it was measured (a short
/// history of past states absorbs the source's latency) and, slowly, the accelerometer and gyro
/// biases. When it stops, the IMU alone carries the state on from there, with the biases learnt
/// until then. The centripetal acceleration of an IMU off the centre of gravity is removed with
/// the configured IMU position, so that the learnt accelerometer bias is the sensor's own and still
/// holds when the spin stops (on the ground after a landing with a failed rotor).
///
/// No heap, no exceptions: fixed-size history, every call refuses non-finite input.
class InertialOdometry
{
public:
	InertialOdometry() = default;
	explicit InertialOdometry(const InertialOdometrySettings &settings) { configure(settings); }

	/// Takes valid settings (false: keeps the current ones). Keeps the state.
	bool configure(const InertialOdometrySettings &settings);
	const InertialOdometrySettings &settings() const { return _settings; }

	/// Forgets everything: the next odometry initialises the state again.
	void reset();

	/// One IMU sample (specific force and angular rate in the body frame) measured at `time_us`,
	/// `dt_s` after the previous one. False (nothing changed) before the first odometry, for a
	/// non-finite sample, a dt outside (0, 0.1] s or a time that does not move forward.
	bool predict(uint64_t time_us, double dt_s, const Eigen::Vector3d &accel_m_s2, const Eigen::Vector3d &gyro_rad_s);

	/// One odometry measurement of position, velocity and attitude taken at `sample_us`. The first
	/// one initialises the state; later ones correct it. False (nothing changed) for non-finite
	/// values, a degenerate quaternion, or a sample older than the history or the last correction.
	bool correct(uint64_t sample_us, const Eigen::Vector3d &position_m, const Eigen::Vector3d &velocity_m_s,
		     const Eigen::Quaterniond &attitude);

	bool initialised() const { return _initialised; }
	const InertialState &state() const { return _state; }

	/// Instant of the newest odometry taken in, 0 before the first one.
	uint64_t last_correction_us() const { return _last_correction_us; }

	/// Time the state has been carried by the IMU alone at `now_us` [s].
	double dead_reckoning_s(uint64_t now_us) const;

	/// Initialised and not on the IMU alone for longer than max_dead_reckoning_s at `now_us`.
	bool valid(uint64_t now_us) const;

	const Eigen::Vector3d &accel_bias_m_s2() const { return _accel_bias_m_s2; }
	const Eigen::Vector3d &gyro_bias_rad_s() const { return _gyro_bias_rad_s; }

private:
	struct PastState {
		uint64_t time_us;
		Eigen::Vector3d position_m;
		Eigen::Quaterniond attitude;
	};

	/// Past state at or just before `time_us`; nullptr if the history does not reach back that far.
	PastState *past_state(uint64_t time_us);
	void remember();

	InertialOdometrySettings _settings{};
	bool _initialised{false};
	InertialState _state{};
	Eigen::Vector3d _accel_bias_m_s2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d _gyro_bias_rad_s{Eigen::Vector3d::Zero()};
	uint64_t _last_correction_us{0};

	// About 0.4 s at 333 Hz: longer than any odometry latency worth correcting with.
	static constexpr size_t kHistory = 128;
	std::array<PastState, kHistory> _history{};
	size_t _history_head{0};
	size_t _history_count{0};
};

}  // namespace rfa::inertial
