// SPDX-License-Identifier: MIT
// The estimator on the simulated MID-360 in the shipped room: de-skew of a spinning sweep,
// hovering, a figure-eight, the post-failure spin, bad input and a LiDAR blackout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <lio/LidarInertialOdometry.hpp>
#include <lio/So3.hpp>
#include <lio/test/simulated_flight.hpp>
#include <test_helpers/SimulatedLidar.hpp>

namespace
{

using namespace rfa::lio;
using namespace rfa::lio::test;
using rfa::sim::LidarModel;
using rfa::sim::LidarParams;
using rfa::sim::LidarReturn;
using rfa::sim::RigidBodyState;

rfa::sim::World load(const char *name)
{
	const rfa::sim::World world = load_world(name);
	EXPECT_GT(world.obstacle_count(), 0u) << name;
	return world;
}

struct FlightResult {
	double position_rmse_m{0.0};
	double yaw_rmse_deg{0.0};
	double max_position_error_m{0.0};
	int scans{0};
	int updates{0};
	int invalid_samples{0};  ///< odometry samples after initialisation that were not valid
	double first_invalid_s{-1.0};
};

/// Flies `motion` in `world` and compares the estimate with the truth at every IMU sample
/// once the filter has seen its first LiDAR update.
FlightResult fly(const Motion &motion, const rfa::sim::World &world, const FlightOptions &options, LidarInertialOdometry &lio)
{
	FlightResult result;
	double sum_p2 = 0.0, sum_yaw2 = 0.0;
	int compared = 0;
	bool tracking = false;

	auto on_imu = [&](const ImuSample &sample, const Eigen::Matrix3d &attitude, double t) {
		lio.add_imu(sample);

		if (!tracking) {
			return;
		}

		const OdometryEstimate e = lio.odometry();
		const Eigen::Vector3d error = e.position_m - (motion.position(t) - motion.start_m);
		const Eigen::Matrix3d R_error = attitude.transpose() * e.attitude.toRotationMatrix();
		const double yaw_error = std::atan2(R_error(1, 0), R_error(0, 0));
		sum_p2 += error.squaredNorm();
		sum_yaw2 += yaw_error * yaw_error;
		result.max_position_error_m = std::max(result.max_position_error_m, error.norm());
		result.invalid_samples += e.valid ? 0 : 1;

		if (!e.valid && result.first_invalid_s < 0.0) {
			result.first_invalid_s = t;
		}

		compared++;
	};
	auto on_sweep = [&](const std::vector<LidarPoint> &points, uint64_t end_us) {
		const auto outcome = lio.process_scan(points, end_us);
		result.scans++;
		result.updates += outcome == LidarInertialOdometry::ScanResult::updated ? 1 : 0;
		tracking = tracking || outcome == LidarInertialOdometry::ScanResult::updated;
	};
	simulate_flight(motion, world, options, on_imu, on_sweep);
	result.position_rmse_m = compared > 0 ? std::sqrt(sum_p2 / compared) : INFINITY;
	result.yaw_rmse_deg = compared > 0 ? std::sqrt(sum_yaw2 / compared) * 180.0 / M_PI : INFINITY;
	return result;
}

TEST(ImuPoseTrack, DeskewPutsASweepSpinningAt12RadSBackOnTheSurfaces)
{
	// 100 ms of a sweep while spinning at 12 rad/s (70 deg) and flying at 1 m/s: each point back
	// to the pose at the end of the sweep from the IMU poses (5 ms segments), against the truth.
	const rfa::sim::World room = load("room.world");
	LidarParams params;
	params.noise = false;  // the figure is the compensation's, not the range noise's
	LidarModel lidar(params, 3);
	const Eigen::Vector3d rate(0.6, -0.4, 12.0), velocity(1.0, 0.3, 0.0);
	const Eigen::Vector3d start(1.0, 0.5, 1.2);
	auto attitude_at = [&](double t) { return so3_exp(rate * t); };
	auto position_at = [&](double t) { return Eigen::Vector3d(start + velocity * t); };

	ImuPoseTrack track;

	for (int k = 0; k < 20; k++) {
		const double t = k * 0.005;
		track.add({static_cast<uint64_t>(k) * 5000, attitude_at(t), position_at(t), velocity, rate, Eigen::Vector3d::Zero()});
	}

	track.set_end(100000, attitude_at(0.1), position_at(0.1));
	std::vector<double> compensated, raw;

	for (uint64_t t_us = 0; t_us < 100000; t_us += kStepUs) {
		RigidBodyState before, after;
		before.position_m = position_at(t_us * 1e-6);
		before.attitude = Eigen::Quaterniond(attitude_at(t_us * 1e-6));
		after.position_m = position_at((t_us + kStepUs) * 1e-6);
		after.attitude = Eigen::Quaterniond(attitude_at((t_us + kStepUs) * 1e-6));
		lidar.scan(t_us * 1000, (t_us + kStepUs) * 1000, before, after, room);

		for (const LidarReturn &r : lidar.returns()) {
			const double t = r.time_ns * 1e-9;
			const Eigen::Vector3d body = r.point_m.cast<double>() + params.mount_position_m;
			const Eigen::Vector3d truth = attitude_at(t) * body + position_at(t);
			const Eigen::Vector3d at_end = track.to_end_frame(body, r.time_ns / 1000);
			compensated.push_back((attitude_at(0.1) * at_end + position_at(0.1) - truth).norm());
			raw.push_back((attitude_at(0.1) * body + position_at(0.1) - truth).norm());
		}
	}

	ASSERT_GT(compensated.size(), 15000u);
	auto percentile = [](std::vector<double> v, double q) {
		std::sort(v.begin(), v.end());
		return v[static_cast<size_t>(q * (v.size() - 1))];
	};
	EXPECT_LT(percentile(compensated, 0.95), 0.03) << "within 3 cm of the surface after compensation";
	EXPECT_GT(percentile(raw, 0.5), 0.5) << "without it, the sweep is smeared by metres";
	RecordProperty("deskew_p95_m", std::to_string(percentile(compensated, 0.95)));
	RecordProperty("raw_median_m", std::to_string(percentile(raw, 0.5)));
}

TEST(LidarInertialOdometry, InitialisesAtRestWithGravityAndGyroBias)
{
	LidarInertialOdometry lio;
	const Eigen::Vector3d tilt(0.05, -0.03, 0.0);
	const Eigen::Matrix3d R = so3_exp(tilt);
	const Eigen::Vector3d bias(0.01, -0.02, 0.005);

	for (uint64_t t = 0; t <= 1100000; t += 5000) {
		lio.add_imu({t, bias, R.transpose() * Eigen::Vector3d(0, 0, kGravity)});
	}

	ASSERT_EQ(lio.state(), LidarInertialOdometry::State::tracking);
	const LioState &x = lio.filter_state();
	EXPECT_LT((x.gyro_bias_rad_s - bias).norm(), 1e-9);
	const Eigen::Vector3d up_error = x.attitude * (R.transpose() * Eigen::Vector3d::UnitZ()) - Eigen::Vector3d::UnitZ();
	EXPECT_LT(up_error.norm(), 1e-9) << "roll and pitch from gravity";
	EXPECT_FALSE(lio.odometry().valid) << "no sweep in the map yet";
	EXPECT_LT(lio.odometry().position_m.norm(), 1e-9);
}

TEST(LidarInertialOdometry, HoversAndFliesAFigureEightInTheRoomWithin3cmAnd1Degree)
{
	const rfa::sim::World room = load("room.world");

	{
		LidarInertialOdometry lio;
		Motion hover;
		const FlightResult r = fly(hover, room, FlightOptions{.duration_s = 5.0}, lio);
		EXPECT_LE(r.position_rmse_m, 0.03) << "hover";
		EXPECT_LE(r.yaw_rmse_deg, 1.0);
		EXPECT_EQ(r.invalid_samples, 0);
		EXPECT_GE(r.updates, r.scans - 16) << "every scan after the 1.5 s rest updates";
	}

	LidarInertialOdometry lio;
	Motion eight;
	eight.amplitude_m = {1.5, 1.0, 0.3};
	eight.omega_rad_s = {0.67, 1.33, 0.5};  // a figure-eight at about 1 m/s
	eight.tilt_rate_rad_s = 0.3;
	eight.yaw_rate_rad_s = 0.3;
	const FlightResult r = fly(eight, room, FlightOptions{.duration_s = 12.0}, lio);
	EXPECT_LE(r.position_rmse_m, 0.03) << "figure-eight";
	EXPECT_LE(r.yaw_rmse_deg, 1.0);
	EXPECT_EQ(r.invalid_samples, 0);
	RecordProperty("figure_eight_rmse_m", std::to_string(r.position_rmse_m));
}

TEST(LidarInertialOdometry, HoldsThroughThePostFailureSpinAt12RadS)
{
	const rfa::sim::World room = load("room.world");
	LidarInertialOdometry lio;
	Motion spin;
	spin.amplitude_m = {1.0, 0.8, 0.2};
	spin.omega_rad_s = {0.5, 0.7, 0.9};
	spin.tilt_rate_rad_s = 0.6;
	spin.spin_rad_s = 12.0;
	const FlightResult r = fly(spin, room, FlightOptions{.duration_s = 10.0}, lio);
	EXPECT_LE(r.position_rmse_m, 0.05);
	EXPECT_LE(r.yaw_rmse_deg, 2.0);
	EXPECT_EQ(r.invalid_samples, 0);
	RecordProperty("spin_rmse_m", std::to_string(r.position_rmse_m));
}

TEST(LidarInertialOdometry, ABlackoutLosesTrackInsteadOfDivergingSilently)
{
	const rfa::sim::World room = load("room.world");
	LidarInertialOdometry lio;
	Motion hover;
	hover.amplitude_m = {0.5, 0.5, 0.1};
	FlightOptions options;
	options.duration_s = 6.0;
	options.blackout_from_s = 3.0;
	options.blackout_to_s = 5.5;
	const FlightResult r = fly(hover, room, options, lio);
	EXPECT_GE(r.first_invalid_s, 3.0);
	EXPECT_LE(r.first_invalid_s, 3.0 + 0.6) << "invalid within the update age of the blackout";
	EXPECT_EQ(lio.state(), LidarInertialOdometry::State::lost);
	EXPECT_FALSE(lio.odometry().valid) << "and it stays so when the LiDAR comes back, until a reset";
	lio.reset();
	EXPECT_EQ(lio.state(), LidarInertialOdometry::State::initialising);
}

TEST(LidarInertialOdometry, BadInputIsRejectedAndCountedAndChangesNothing)
{
	LidarInertialOdometry lio;

	for (uint64_t t = 0; t <= 1100000; t += 5000) {
		lio.add_imu({t, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kGravity)});
	}

	ASSERT_EQ(lio.state(), LidarInertialOdometry::State::tracking);
	const Eigen::Vector3d position = lio.odometry().position_m;

	// IMU: NaN, a repeated and an older time stamp; then a gap.
	EXPECT_FALSE(lio.add_imu({1105000, Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d(0, 0, kGravity)}));
	EXPECT_FALSE(lio.add_imu({1100000, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kGravity)}));
	EXPECT_FALSE(lio.add_imu({900000, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kGravity)}));
	EXPECT_EQ(lio.rejected_imu(), 3u);
	EXPECT_TRUE(lio.add_imu({1400000, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kGravity)}));
	EXPECT_EQ(lio.imu_gaps(), 1u);

	// Scans: empty, only NaN points, one ending before the last.
	EXPECT_EQ(lio.process_scan({}, 1200000), LidarInertialOdometry::ScanResult::rejected);
	std::vector<LidarPoint> nan_points(100, LidarPoint{Eigen::Vector3f(NAN, 1, 1), 1150000});
	EXPECT_EQ(lio.process_scan(nan_points, 1200000), LidarInertialOdometry::ScanResult::rejected);
	EXPECT_EQ(lio.rejected_points(), 100u);
	std::vector<LidarPoint> wall(100, LidarPoint{Eigen::Vector3f(2, 0, 0), 1150000});
	EXPECT_EQ(lio.process_scan(wall, 1000000), LidarInertialOdometry::ScanResult::rejected) << "time going backwards";
	EXPECT_EQ(lio.process_scan(wall, 1500000), LidarInertialOdometry::ScanResult::waiting_for_imu);
	EXPECT_EQ(lio.rejected_scans(), 3u);
	EXPECT_TRUE(lio.odometry().position_m.isApprox(position) || lio.odometry().position_m.norm() < 1e-6);

	LioSettings invalid;
	invalid.neighbours = 50;
	EXPECT_FALSE(lio.configure(invalid));
	EXPECT_EQ(lio.state(), LidarInertialOdometry::State::tracking) << "a refused configuration resets nothing";
}

}  // namespace
