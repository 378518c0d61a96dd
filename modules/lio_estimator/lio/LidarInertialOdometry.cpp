// SPDX-License-Identifier: MIT
#include "LidarInertialOdometry.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "So3.hpp"

namespace rfa::lio
{

namespace
{

constexpr double kGravity_m_s2 = 9.80665;
constexpr size_t kMaxScanPoints = 65536;  ///< a 10 Hz MID-360 sweep is ~20 000

uint32_t elapsed_us(LidarInertialOdometry::Clock clock, uint64_t &since_us)
{
	if (clock == nullptr) {
		return 0;
	}

	const uint64_t now = clock();
	const uint32_t elapsed = static_cast<uint32_t>(std::min<uint64_t>(now - since_us, UINT32_MAX));
	since_us = now;
	return elapsed;
}

}  // namespace

double point_to_plane_residual(const LioState &x, const Eigen::Vector3d &body, const Eigen::Vector3d &normal, double offset_m)
{
	return normal.dot(x.attitude * body + x.position_m) + offset_m;
}

Eigen::Matrix<double, 1, 6> point_to_plane_jacobian(const LioState &x, const Eigen::Vector3d &body, const Eigen::Vector3d &normal)
{
	// R Exp(dtheta) b ~ R b - R [b]x dtheta.
	Eigen::Matrix<double, 1, 6> h;
	h.head<3>() = normal.transpose();
	h.tail<3>() = -normal.transpose() * x.attitude * hat(body);
	return h;
}

bool LioSettings::valid() const
{
	const bool rotation_ok = (lidar_rotation.transpose() * lidar_rotation - Eigen::Matrix3d::Identity()).norm() < 1e-6
				 && lidar_rotation.determinant() > 0.0;
	return rotation_ok && lidar_position_m.allFinite() && imu_position_m.allFinite() && start_position_m.allFinite() && map.valid() && min_range_m >= 0.0 && scan_leaf_m > 0.0
	       && max_update_points >= 10 && neighbours >= 3 && neighbours <= VoxelMap::kMaxNeighbours && neighbour_distance_m > 0.0
	       && neighbour_distance_m <= map.voxel_size_m && plane_thickness_m > 0.0 && point_sigma_m > 0.0 && max_iterations >= 1
	       && max_iterations <= 20 && converged_position_m > 0.0 && converged_attitude_rad > 0.0 && research_position_m >= 0.0 && research_attitude_rad >= 0.0 && min_residuals >= 6
	       && degenerate_eigenvalue >= 0.0 && max_failed_scans >= 1 && init_duration_s > 0.0 && init_max_gyro_rad_s > 0.0
	       && max_imu_gap_s > 0.0 && max_position_variance_m2 > 0.0 && max_update_age_s > 0.0 && imu_noise.gyro_rad_s_sqrt_hz > 0.0
	       && imu_noise.accel_m_s2_sqrt_hz > 0.0 && imu_noise.gyro_bias_rad_s2_sqrt_hz >= 0.0 && imu_noise.accel_bias_m_s3_sqrt_hz >= 0.0;
}

LidarInertialOdometry::LidarInertialOdometry(const LioSettings &settings) : _downsampler(kMaxScanPoints)
{
	_body_points.reserve(kMaxScanPoints);
	_update_points.reserve(kMaxScanPoints);
	_planes.reserve(kMaxScanPoints);
	_world_points.reserve(kMaxScanPoints);

	if (!configure(settings)) {
		configure(LioSettings{});
	}
}

bool LidarInertialOdometry::configure(const LioSettings &settings)
{
	if (!settings.valid()) {
		return false;
	}

	_settings = settings;
	_map.configure(settings.map);
	_filter.set_noise(settings.imu_noise);
	reset();
	return true;
}

void LidarInertialOdometry::reset()
{
	_map.clear();
	_state = State::initialising;
	_imu_first = _imu_count = 0;
	_have_imu = false;
	_init_gyro_sum.setZero();
	_init_accel_sum.setZero();
	_init_samples = 0;
	_filter_time_us = _output_time_us = 0;
	_failed_scans = 0;
	_mapped = false;
	_last_update_us = 0;
	_report = {};
	_rejected_imu = _imu_gaps = _rejected_scans = _rejected_points = 0;
}

bool LidarInertialOdometry::add_imu(const ImuSample &sample)
{
	if (!sample.gyro_rad_s.allFinite() || !sample.accel_m_s2.allFinite() || (_have_imu && sample.time_us <= _last_imu_us)) {
		_rejected_imu++;
		return false;
	}

	if (_have_imu && static_cast<double>(sample.time_us - _last_imu_us) * 1e-6 > _settings.max_imu_gap_s) {
		_imu_gaps++;
	}

	const ImuSample previous = _imu_count > 0 ? imu_at(_imu_count - 1) : sample;

	if (_imu_count == kImuCapacity) {
		_imu_first = (_imu_first + 1) % kImuCapacity;
		_imu_count--;
	}

	_imu[(_imu_first + _imu_count) % kImuCapacity] = sample;
	_imu_count++;
	_last_imu_us = sample.time_us;
	_have_imu = true;

	if (_state == State::initialising) {
		// Standing still: every sample turns slower than the limit; any motion starts over.
		if (sample.gyro_rad_s.norm() > _settings.init_max_gyro_rad_s || _init_samples == 0) {
			_init_gyro_sum.setZero();
			_init_accel_sum.setZero();
			_init_samples = 0;
			_init_start_us = sample.time_us;
		}

		if (sample.gyro_rad_s.norm() <= _settings.init_max_gyro_rad_s) {
			_init_gyro_sum += sample.gyro_rad_s;
			_init_accel_sum += sample.accel_m_s2;
			_init_samples++;
		}

		if (_init_samples >= 10 && static_cast<double>(sample.time_us - _init_start_us) * 1e-6 >= _settings.init_duration_s) {
			initialise_from_rest();
		}

		return true;
	}

	// The output follows every sample: the state the controller flies on between sweeps.
	_output = ErrorStateKalmanFilter::propagate(_output, previous.gyro_rad_s, previous.accel_m_s2,
						     static_cast<double>(sample.time_us - _output_time_us) * 1e-6);
	_output_time_us = sample.time_us;
	return true;
}

void LidarInertialOdometry::initialise_from_rest()
{
	const Eigen::Vector3d gyro = _init_gyro_sum / _init_samples;
	const Eigen::Vector3d force = _init_accel_sum / _init_samples;
	LioState x;
	// At rest the accelerometer measures -g in the body frame: it gives roll and pitch; the
	// heading of the start is the world's x axis. The length beyond |g| is accelerometer bias.
	x.attitude = Eigen::Quaterniond::FromTwoVectors(force.normalized(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
	x.gravity_m_s2 = {0.0, 0.0, -kGravity_m_s2};
	x.gyro_bias_rad_s = gyro;
	x.accel_bias_m_s2 = force - kGravity_m_s2 * force.normalized();
	x.position_m = _settings.start_position_m + x.attitude * _settings.imu_position_m;

	Covariance P = Covariance::Zero();
	P.diagonal().segment<3>(index::kPosition).setConstant(1e-6);
	P.diagonal().segment<3>(index::kAttitude) << 1e-4, 1e-4, 1e-6;
	P.diagonal().segment<3>(index::kVelocity).setConstant(1e-4);
	P.diagonal().segment<3>(index::kGyroBias).setConstant(1e-6);
	P.diagonal().segment<3>(index::kAccelBias).setConstant(1e-3);
	P.diagonal().segment<2>(index::kGravity).setConstant(1e-5);
	_filter.initialise(x, P);
	_filter_time_us = _last_imu_us;
	_output = x;
	_output_time_us = _last_imu_us;
	_state = State::tracking;
	_failed_scans = 0;
}

void LidarInertialOdometry::drop_imu_before(uint64_t time_us)
{
	// Keeps the newest sample at or before time_us: it holds over the next interval.
	while (_imu_count >= 2 && imu_at(1).time_us <= time_us) {
		_imu_first = (_imu_first + 1) % kImuCapacity;
		_imu_count--;
	}
}

void LidarInertialOdometry::propagate_filter_to(uint64_t end_us, uint64_t record_from_us)
{
	_track.clear();

	uint64_t t = _filter_time_us;
	size_t hold = 0;

	while (hold + 1 < _imu_count && imu_at(hold + 1).time_us <= t) {
		hold++;
	}

	auto step_to = [&](uint64_t next_us) {
		const ImuSample &s = imu_at(hold);
		const LioState &x = _filter.state();

		// The step that holds the sweep's first point, and every later one.
		if (next_us > record_from_us) {
			_track.add({t, x.attitude, x.position_m, x.velocity_m_s, s.gyro_rad_s - x.gyro_bias_rad_s,
				    x.attitude * (s.accel_m_s2 - x.accel_bias_m_s2) + x.gravity_m_s2});
		}

		_filter.predict(s.gyro_rad_s, s.accel_m_s2, static_cast<double>(next_us - t) * 1e-6);
		t = next_us;
	};

	for (size_t k = hold + 1; k < _imu_count && imu_at(k).time_us <= end_us; k++) {
		if (imu_at(k).time_us > t) {
			step_to(imu_at(k).time_us);
		}

		hold = k;
	}

	if (end_us > t) {
		step_to(end_us);
	}

	_track.set_end(end_us, _filter.state().attitude, _filter.state().position_m);
	_filter_time_us = end_us;
}

void LidarInertialOdometry::repropagate_output()
{
	_output = _filter.state();
	_output_time_us = _filter_time_us;

	for (size_t k = 0; k < _imu_count; k++) {
		const ImuSample &s = imu_at(k);

		if (s.time_us <= _output_time_us) {
			continue;
		}

		const ImuSample &held = imu_at(k > 0 ? k - 1 : 0);
		_output = ErrorStateKalmanFilter::propagate(_output, held.gyro_rad_s, held.accel_m_s2,
							     static_cast<double>(s.time_us - _output_time_us) * 1e-6);
		_output_time_us = s.time_us;
	}
}

void LidarInertialOdometry::find_planes()
{
	const LioState &x = _filter.state();
	const int k = _settings.neighbours;
	std::array<Eigen::Vector3f, VoxelMap::kMaxNeighbours> near;
	std::array<float, VoxelMap::kMaxNeighbours> near_d2;
	_planes.clear();

	for (uint32_t index = 0; index < _update_points.size(); index++) {
		const Eigen::Vector3d world = x.attitude * _update_points[index].cast<double>() + x.position_m;

		if (_map.nearest(world.cast<float>(), k, static_cast<float>(_settings.neighbour_distance_m), near, near_d2) < k) {
			continue;
		}

		// Plane n'q + d = 0 through the neighbours: least squares of A (n / d) = -1.
		Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
		Eigen::Vector3d Atb = Eigen::Vector3d::Zero();

		for (int i = 0; i < k; i++) {
			const Eigen::Vector3d q = near[i].cast<double>();
			AtA += q * q.transpose();
			Atb -= q;
		}

		const Eigen::Vector3d solution = AtA.ldlt().solve(Atb);
		const double length = solution.norm();

		if (!solution.allFinite() || length < 1e-9) {
			continue;
		}

		const Eigen::Vector3d n = solution / length;
		const double d = 1.0 / length;
		bool planar = true;

		for (int i = 0; i < k && planar; i++) {
			planar = std::abs(n.dot(near[i].cast<double>()) + d) <= _settings.plane_thickness_m;
		}

		if (planar) {
			_planes.push_back({index, n, d});
		}
	}
}

size_t LidarInertialOdometry::build_normal_equations(ErrorStateKalmanFilter::Matrix6d &information,
						     ErrorStateKalmanFilter::Vector6d &vector, double &sum_squared,
						     Eigen::Matrix3d &normals) const
{
	const LioState &x = _filter.state();
	const double weight = 1.0 / (_settings.point_sigma_m * _settings.point_sigma_m);
	information.setZero();
	vector.setZero();
	normals.setZero();
	sum_squared = 0.0;
	size_t residuals = 0;

	for (const Plane &plane : _planes) {
		const Eigen::Vector3d body = _update_points[plane.point].cast<double>();
		const double r = point_to_plane_residual(x, body, plane.normal, plane.offset_m);

		// FAST-LIO2's gate: far points may lie farther from the plane (their beam is wider).
		if (std::abs(r) * 9.0 > std::sqrt(body.norm())) {
			continue;
		}

		const Eigen::Matrix<double, 1, 6> h = point_to_plane_jacobian(x, body, plane.normal);
		information += weight * h.transpose() * h;
		vector -= weight * h.transpose() * r;
		normals += plane.normal * plane.normal.transpose();
		sum_squared += r * r;
		residuals++;
	}

	return residuals;
}

LidarInertialOdometry::ScanResult LidarInertialOdometry::process_scan(std::span<const LidarPoint> points, uint64_t end_us, Clock clock)
{
	if (_state == State::initialising) {
		return ScanResult::not_initialised;
	}

	if (end_us <= _filter_time_us) {
		_rejected_scans++;
		return ScanResult::rejected;
	}

	if (newest_imu_us() < end_us) {
		return ScanResult::waiting_for_imu;
	}

	const double min_range2 = _settings.min_range_m * _settings.min_range_m;
	auto usable = [&](const LidarPoint &p) {
		const double range2 = p.point_m.cast<double>().squaredNorm();
		return p.point_m.allFinite() && range2 >= min_range2 && range2 <= 1e6;
	};

	if (std::none_of(points.begin(), points.end(), usable)) {
		// A sweep with nothing in it still says the LiDAR sees nothing: it counts towards lost.
		_rejected_points += static_cast<uint32_t>(points.size());
		_rejected_scans++;
		fail_scan();
		return ScanResult::rejected;
	}

	uint64_t since_us = clock != nullptr ? clock() : 0;
	_report = {};
	_report.time_us = end_us;
	_report.points_in = static_cast<uint32_t>(points.size());

	// De-skew: every point to the body frame at the end of the sweep.
	uint64_t first_point_us = end_us;

	for (const LidarPoint &p : points) {
		first_point_us = usable(p) ? std::min(first_point_us, p.time_us) : first_point_us;
	}

	propagate_filter_to(end_us, first_point_us);
	_body_points.clear();

	for (const LidarPoint &p : points) {
		if (_body_points.size() == kMaxScanPoints || !usable(p)) {
			_report.points_rejected++;
			continue;
		}

		const Eigen::Vector3d body =
			_settings.lidar_rotation * p.point_m.cast<double>() + _settings.lidar_position_m - _settings.imu_position_m;
		_body_points.push_back(_track.to_end_frame(body, std::min(p.time_us, end_us)).cast<float>());
	}

	_rejected_points += _report.points_rejected;
	_report.phase_us[0] = elapsed_us(clock, since_us);

	// Downsample for the update, then spread the cap over the whole sweep.
	const auto kept = _downsampler.filter(_body_points, static_cast<float>(_settings.scan_leaf_m));
	const size_t stride = std::max<size_t>(1, (kept.size() + _settings.max_update_points - 1) / _settings.max_update_points);
	_update_points.clear();

	for (size_t i = 0; i < kept.size(); i += stride) {
		_update_points.push_back(_body_points[kept[i]]);
	}

	_report.points_used = static_cast<uint32_t>(_update_points.size());
	_report.phase_us[1] = elapsed_us(clock, since_us);
	ScanResult result = ScanResult::skipped;

	if (_map.point_count() == 0) {
		result = ScanResult::mapped_first;
	} else {
		ErrorStateKalmanFilter::Matrix6d information;
		ErrorStateKalmanFilter::Vector6d vector;
		Eigen::Matrix3d normals;
		double sum_squared = 0.0;
		bool stepped = false;
		uint32_t search_us = 0, update_us = 0;

		bool search = true;

		for (int it = 0; it < _settings.max_iterations; it++) {
			// The planes are searched again only after a large step: a small one keeps every
			// point by the same map points (FAST-LIO2 searches each iteration; this is the cost).
			if (search) {
				find_planes();
			}

			const size_t residuals = build_normal_equations(information, vector, sum_squared, normals);
			search_us += elapsed_us(clock, since_us);
			_report.residuals = static_cast<uint32_t>(residuals);
			_report.residual_rms_m = residuals > 0 ? std::sqrt(sum_squared / residuals) : 0.0;

			if (residuals < _settings.min_residuals) {
				break;
			}

			if (!stepped) {
				_filter.begin_update();
			}

			const ErrorVector step = _filter.iterate(information, vector);
			stepped = true;
			_report.iterations = it + 1;
			update_us += elapsed_us(clock, since_us);

			if (step.segment<3>(index::kPosition).norm() < _settings.converged_position_m
			    && step.segment<3>(index::kAttitude).norm() < _settings.converged_attitude_rad) {
				break;
			}

			search = step.segment<3>(index::kPosition).norm() > _settings.research_position_m
				 || step.segment<3>(index::kAttitude).norm() > _settings.research_attitude_rad;
		}

		if (stepped) {
			_filter.end_update();
			const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(normals, Eigen::EigenvaluesOnly);
			_report.min_eigenvalue = eigen.eigenvalues().minCoeff();
			_report.degenerate = _report.min_eigenvalue < _settings.degenerate_eigenvalue;
			_report.updated = true;
			result = ScanResult::updated;
		}

		_report.phase_us[2] = search_us;
		_report.phase_us[3] = update_us;
	}

	if (result == ScanResult::updated || result == ScanResult::mapped_first) {
		const LioState &x = _filter.state();
		_world_points.clear();

		for (const Eigen::Vector3f &b : _body_points) {
			_world_points.push_back((x.attitude * b.cast<double>() + x.position_m).cast<float>());
		}

		_map.insert(_world_points);
		_map.drop_far_voxels(x.position_m.cast<float>());
		_failed_scans = 0;
		_mapped = true;
		_last_update_us = end_us;
	} else {
		fail_scan();
	}

	_report.phase_us[4] = elapsed_us(clock, since_us);
	drop_imu_before(end_us);
	repropagate_output();
	return result;
}

void LidarInertialOdometry::fail_scan()
{
	if (++_failed_scans >= _settings.max_failed_scans) {
		_state = State::lost;
	}
}

OdometryEstimate LidarInertialOdometry::odometry() const
{
	OdometryEstimate e;

	if (_state == State::initialising) {
		return e;
	}

	const Covariance &P = _filter.covariance();
	// The filter's frame is the IMU's: the body origin sits at -imu_position_m from it.
	const Eigen::Vector3d rate = _imu_count > 0 ? Eigen::Vector3d(imu_at(_imu_count - 1).gyro_rad_s - _output.gyro_bias_rad_s)
						    : Eigen::Vector3d::Zero();
	e.time_us = _output_time_us;
	e.position_m = _output.position_m - _output.attitude * _settings.imu_position_m;
	e.attitude = Eigen::Quaterniond(_output.attitude).normalized();
	e.velocity_m_s = _output.velocity_m_s - _output.attitude * rate.cross(_settings.imu_position_m);
	e.body_rate_rad_s = rate;
	e.position_variance_m2 = P.diagonal().segment<3>(index::kPosition);
	e.attitude_variance_rad2 = P.diagonal().segment<3>(index::kAttitude);
	e.velocity_variance_m2_s2 = P.diagonal().segment<3>(index::kVelocity);
	const bool recent = static_cast<double>(_output_time_us - std::min(_output_time_us, _last_update_us)) * 1e-6 <= _settings.max_update_age_s;
	e.valid = _state == State::tracking && _mapped && recent && e.position_variance_m2.maxCoeff() <= _settings.max_position_variance_m2
		  && e.position_m.allFinite() && e.attitude.coeffs().allFinite();
	return e;
}

}  // namespace rfa::lio
