// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ErrorStateKalmanFilter.hpp"
#include "ImuPoseTrack.hpp"
#include "ImuSample.hpp"
#include "PointDownsampler.hpp"
#include "VoxelMap.hpp"

namespace rfa::lio
{

/// The residual h = n'(R b + p) + d of body point b against the plane (n, d), and its Jacobian in
/// the error state's position and attitude (the residuals touch nothing else).
double point_to_plane_residual(const LioState &x, const Eigen::Vector3d &body, const Eigen::Vector3d &normal, double offset_m);
Eigen::Matrix<double, 1, 6> point_to_plane_jacobian(const LioState &x, const Eigen::Vector3d &body, const Eigen::Vector3d &normal);

/// One LiDAR return: sensor-frame point and its instant.
struct LidarPoint {
	Eigen::Vector3f point_m;
	uint64_t time_us;
};

struct LioSettings {
	/// LiDAR frame in the body frame: rotation LiDAR -> body and the LiDAR origin [m].
	Eigen::Matrix3d lidar_rotation{Eigen::Matrix3d::Identity()};
	Eigen::Vector3d lidar_position_m{0.0, 0.0, 0.10};
	/// The IMU's origin in the body frame (axes aligned): the filter runs in the IMU frame, the
	/// estimate is given for the body origin.
	Eigen::Vector3d imu_position_m{0.0, 0.0, 0.0};
	/// Where the body origin is at initialisation, in the world frame (heading: the world's x).
	Eigen::Vector3d start_position_m{0.0, 0.0, 0.0};
	ImuNoise imu_noise;
	VoxelMapSettings map;
	double min_range_m{0.3};               ///< nearer returns hit the airframe
	double scan_leaf_m{0.25};              ///< downsampling of the scan for the update
	size_t max_update_points{2500};        ///< the update uses at most this many (spread over the scan)
	int neighbours{5};
	double neighbour_distance_m{0.5};      ///< all neighbours of a plane within this of the point
	double plane_thickness_m{0.1};         ///< every neighbour within this of the fitted plane
	double point_sigma_m{0.03};            ///< residual standard deviation
	int max_iterations{4};
	double converged_position_m{1e-3};     ///< an iteration that moves less has converged
	double converged_attitude_rad{1e-3};
	/// An iteration that moves more than this searches the planes again (0: every iteration).
	double research_position_m{0.05};
	double research_attitude_rad{0.02};
	size_t min_residuals{60};              ///< fewer planes than this: the scan is not used
	/// Smallest eigenvalue of sum(n n') over the planes (points' worth along the weakest direction)
	/// below which the scan is degenerate (a long bare wall, a corridor).
	double degenerate_eigenvalue{15.0};
	/// Sweeps in a row without an update: track lost, until reset() (the vehicle lands on it; an
	/// estimate that drifted in the dark must not come back as valid on its own).
	int max_failed_scans{5};
	double max_update_age_s{0.5};          ///< the estimate is invalid this long after the last update
	double init_duration_s{1.0};           ///< static initialisation on the ground
	double init_max_gyro_rad_s{0.05};      ///< standing still: every gyro sample below this
	double max_imu_gap_s{0.05};            ///< a longer gap is counted (and propagated over)
	/// Variance the position may reach without LiDAR updates before the estimate is invalid [m^2].
	double max_position_variance_m2{0.25};

	bool valid() const;
};

/// What the last scan did (lio_status).
struct ScanReport {
	uint64_t time_us{0};          ///< end of the sweep
	uint32_t points_in{0};
	uint32_t points_rejected{0};  ///< not finite, or nearer than min_range_m
	uint32_t points_used{0};      ///< after downsampling and the update cap
	uint32_t residuals{0};        ///< planes found in the last iteration
	int iterations{0};
	double residual_rms_m{0.0};
	double min_eigenvalue{0.0};
	bool degenerate{false};
	bool updated{false};
	std::array<uint32_t, 5> phase_us{};  ///< de-skew, downsample, search, update, map (with a clock)
};

/// The estimate of the body origin at the newest IMU sample.
struct OdometryEstimate {
	uint64_t time_us{0};
	Eigen::Vector3d position_m{Eigen::Vector3d::Zero()};
	Eigen::Quaterniond attitude{Eigen::Quaterniond::Identity()};
	Eigen::Vector3d velocity_m_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d body_rate_rad_s{Eigen::Vector3d::Zero()};
	Eigen::Vector3d position_variance_m2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d attitude_variance_rad2{Eigen::Vector3d::Zero()};
	Eigen::Vector3d velocity_variance_m2_s2{Eigen::Vector3d::Zero()};
	bool valid{false};
};

/// LiDAR-inertial odometry, the FAST-LIO2 design (Xu et al., T-RO 2022) with an iVox-like map
/// (Bai et al., RA-L 2022): IMU propagation, per-point de-skew by back-propagation, iterated
/// point-to-plane update, incremental local map. Static initialisation on the ground.
///
/// The caller feeds IMU samples and whole sweeps in time order; a sweep is processed once the
/// IMU has reached its end (process_scan says when it has not).
class LidarInertialOdometry
{
public:
	enum class ScanResult : uint8_t { updated, mapped_first, skipped, waiting_for_imu, not_initialised, rejected };
	enum class State : uint8_t { initialising, tracking, lost };
	/// Microseconds from any monotonic clock, for the phase times (nullptr: not measured).
	using Clock = uint64_t (*)();

	explicit LidarInertialOdometry(const LioSettings &settings = {});
	/// New settings, and a reset; false (nothing changed) if invalid.
	bool configure(const LioSettings &settings);
	/// Back to initialisation: the map, the filter and the counters of this run are cleared.
	void reset();

	/// Adds an IMU sample; false (counted, nothing changed) if not finite or not newer.
	bool add_imu(const ImuSample &sample);
	/// Processes the sweep ending at `end_us`: points in the LiDAR frame with their instants.
	ScanResult process_scan(std::span<const LidarPoint> points, uint64_t end_us, Clock clock = nullptr);

	OdometryEstimate odometry() const;
	State state() const { return _state; }
	const ScanReport &last_scan() const { return _report; }
	const VoxelMap &map() const { return _map; }
	const LioState &filter_state() const { return _filter.state(); }
	uint64_t newest_imu_us() const { return _imu_count > 0 ? imu_at(_imu_count - 1).time_us : 0; }

	// Counters of rejected input since the last reset.
	uint32_t rejected_imu() const { return _rejected_imu; }
	uint32_t imu_gaps() const { return _imu_gaps; }
	uint32_t rejected_scans() const { return _rejected_scans; }
	uint32_t rejected_points() const { return _rejected_points; }

private:
	static constexpr size_t kImuCapacity = 1024;

	const ImuSample &imu_at(size_t i) const { return _imu[(_imu_first + i) % kImuCapacity]; }
	void drop_imu_before(uint64_t time_us);
	void initialise_from_rest();
	/// Propagates the filter from its time to `end_us` over the buffered IMU, recording the poses
	/// from `record_from_us` on (the sweep's first point: after a LiDAR gap the propagation is
	/// longer than the sweep, and the track holds only what de-skew needs).
	void propagate_filter_to(uint64_t end_us, uint64_t record_from_us);
	void repropagate_output();
	void fail_scan();  ///< a sweep without an update; enough in a row lose the track
	/// A plane of the map for each update point that has one, at the filter's iterate.
	void find_planes();
	/// Normal equations of the point-to-plane residuals at the filter's iterate.
	size_t build_normal_equations(ErrorStateKalmanFilter::Matrix6d &information, ErrorStateKalmanFilter::Vector6d &vector,
				      double &sum_squared, Eigen::Matrix3d &normals) const;

	LioSettings _settings;
	ErrorStateKalmanFilter _filter;
	uint64_t _filter_time_us{0};
	LioState _output;                 ///< the filter state propagated to the newest IMU sample
	uint64_t _output_time_us{0};
	State _state{State::initialising};
	VoxelMap _map;
	ImuPoseTrack _track;
	PointDownsampler _downsampler;

	std::array<ImuSample, kImuCapacity> _imu{};
	size_t _imu_first{0}, _imu_count{0};
	uint64_t _last_imu_us{0};
	bool _have_imu{false};

	// Static initialisation: sums over the samples since init start.
	Eigen::Vector3d _init_gyro_sum{Eigen::Vector3d::Zero()}, _init_accel_sum{Eigen::Vector3d::Zero()};
	uint32_t _init_samples{0};
	uint64_t _init_start_us{0};

	std::vector<Eigen::Vector3f> _body_points;   ///< de-skewed sweep, body frame at its end
	std::vector<Eigen::Vector3f> _update_points; ///< the downsampled ones the update uses
	std::vector<Eigen::Vector3f> _world_points;
	struct Plane {
		uint32_t point;          ///< into _update_points
		Eigen::Vector3d normal;  ///< n'q + offset = 0, |n| = 1
		double offset_m;
	};
	std::vector<Plane> _planes;
	int _failed_scans{0};
	bool _mapped{false};  ///< a sweep is in the map: the estimate is anchored
	uint64_t _last_update_us{0};
	ScanReport _report;

	uint32_t _rejected_imu{0}, _imu_gaps{0}, _rejected_scans{0}, _rejected_points{0};
};

}  // namespace rfa::lio
