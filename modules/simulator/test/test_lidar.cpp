// SPDX-License-Identifier: MIT
// The MID-360-like LiDAR: point rate, field of view, growing coverage, per-point poses.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <plant/Simulation.hpp>
#include <world/WorldFile.hpp>

namespace
{

using namespace rfa::sim;

World room()
{
	World world;
	const WorldLoad load = load_world_file(std::string(RFA_ROMFS_DIR) + "/worlds/room.world", world);
	EXPECT_TRUE(load.ok) << load.error;
	return world;
}

TEST(Lidar, AFrameInAClosedRoomHasTwentyThousandPoints)
{
	SimulatorConfig config;
	Simulation sim(config);
	sim.set_world(room());
	sim.reset(RigidBodyState{}, true);
	size_t frame0 = 0;

	while (sim.time_us() <= 110000) {
		for (const LidarReturn &p : sim.sensors().lidar) {
			frame0 += p.frame_index == 0 ? 1 : 0;
		}

		sim.step({0, 0, 0, 0});
	}

	EXPECT_NEAR(static_cast<double>(frame0), 20000.0, 200.0);
}

TEST(Lidar, FieldOfViewAndGrowingCoverage)
{
	LidarModel lidar;
	std::set<int> covered;
	size_t sizes[3] {};
	const uint64_t checkpoints[3] = {20000, 100000, 400000};  // 0.1 s, 0.5 s, 2 s
	int next = 0;

	for (uint64_t k = 0; k < checkpoints[2]; k++) {
		const Eigen::Vector3d d = lidar.direction(k);
		ASSERT_NEAR(d.norm(), 1.0, 1e-12);
		const double elevation = std::asin(d.z()) * 180.0 / M_PI;
		ASSERT_GE(elevation, -7.0 - 1e-9);
		ASSERT_LE(elevation, 52.0 + 1e-9);
		const int az_bin = static_cast<int>((std::atan2(d.y(), d.x()) + M_PI) / (2 * M_PI) * 720);  // 0.5 deg
		const int el_bin = static_cast<int>((elevation + 7.0) * 2);
		covered.insert(az_bin * 1000 + el_bin);

		if (k + 1 == checkpoints[next]) {
			sizes[next++] = covered.size();
		}
	}

	EXPECT_LT(sizes[0], sizes[1]);
	EXPECT_LT(sizes[1], sizes[2]) << "non-repetitive: coverage keeps growing";
}

TEST(Lidar, SpinningSensorPointsMatchThePoseAtTheirOwnTime)
{
	World world;
	world.add(Box{{10.0, 0.0, 2.0}, {0.2, 60.0, 10.0}});  // a wall whose face is the plane x = 9.9
	world.build();
	LidarParams params;
	params.noise = false;
	LidarModel lidar(params);

	// One long step of a constant 11 rad/s spin: 0.05 s turns the sensor by 0.55 rad.
	RigidBodyState before, after;
	before.position_m = {0, 0, 1};
	after.position_m = {0.1, 0, 1};
	after.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.55, Eigen::Vector3d::UnitZ()));
	lidar.scan(0, 50000000, before, after, world);
	ASSERT_GT(lidar.returns().size(), 1000u);
	int on_wall = 0;
	double worst_if_frame_start_pose = 0.0;

	for (const LidarReturn &p : lidar.returns()) {
		const double alpha = p.time_ns / 50e6;
		const Eigen::Quaterniond q = before.attitude.slerp(alpha, after.attitude);
		const Eigen::Vector3d position = before.position_m + alpha * (after.position_m - before.position_m);
		const Eigen::Vector3d world_point = position + q * (params.mount_position_m + p.point_m.cast<double>());
		const bool wall = std::abs(world_point.x() - 9.9) < 1e-4;
		const bool ground = std::abs(world_point.z()) < 1e-4;
		ASSERT_TRUE(wall || ground) << world_point.transpose();
		on_wall += wall;

		if (wall) {
			const Eigen::Vector3d naive = before.position_m + before.attitude * (params.mount_position_m + p.point_m.cast<double>());
			worst_if_frame_start_pose = std::max(worst_if_frame_start_pose, std::abs(naive.x() - 9.9));
		}
	}

	EXPECT_GT(on_wall, 100);
	EXPECT_GT(worst_if_frame_start_pose, 0.5) << "the frame is visibly distorted by the spin";
}

TEST(Lidar, RangeLimitsAndNoise)
{
	World world;  // ground only
	world.build();
	LidarModel lidar;
	RigidBodyState at_1m;
	at_1m.position_m = {0, 0, 1};
	lidar.scan(0, 100000000, at_1m, at_1m, world);
	double sum_sq = 0.0;
	int n = 0;

	for (const LidarReturn &p : lidar.returns()) {
		const double range = p.point_m.cast<double>().norm();
		EXPECT_LE(range, 40.2);
		const Eigen::Vector3d d = p.point_m.cast<double>().normalized();
		const double exact = (1.0 + LidarParams{}.mount_position_m.z()) / -d.z();  // the sensor on top
		sum_sq += (range - exact) * (range - exact);
		n++;
	}

	ASSERT_GT(n, 1000);
	EXPECT_NEAR(std::sqrt(sum_sq / n), 0.02, 0.003) << "2 cm range noise";
}

}  // namespace

namespace
{

TEST(Lidar, ItsOwnImuSamplesAt200HzOnItsClockAtItsMount)
{
	// At rest on the ground, then spinning in the air: the LiDAR's IMU, 2.3 cm off the yaw axis,
	// feels the centripetal acceleration w^2 r that the flight controller's IMU, nearer, feels less of.
	SimulatorConfig config;
	config.imu.noise = false;
	config.lidar_imu.noise = false;
	config.lidar_imu.lever_arm_m = {0.0, 0.0233, 0.05};
	config.lidar_imu_clock_offset_us = -800;
	Simulation sim(config);
	sim.set_world(room());
	RigidBodyState spinning;
	spinning.position_m = {0.0, 0.0, 1.0};
	spinning.angular_velocity_rad_s = {0.0, 0.0, 10.0};
	sim.reset(spinning, false, 1000000);
	int samples = 0;
	Eigen::Vector3d accel = Eigen::Vector3d::Zero();

	while (sim.time_us() < 2000000) {
		const SensorOutputs &out = sim.sensors();

		if (out.lidar_imu_due) {
			samples++;
			EXPECT_EQ(out.lidar_imu_stamp_us, out.time_us - 800);

			if (samples == 1) {
				accel = out.lidar_imu.accel_m_s2;
			}
		}

		sim.step({0, 0, 0, 0});
	}

	EXPECT_EQ(samples, 200);
	EXPECT_NEAR(accel.y(), -100.0 * 0.0233, 0.05) << "w^2 r towards the axis";
}

TEST(Lidar, DropoutLosesItsFractionOfTheReturns)
{
	const World world = room();
	RigidBodyState at_1m;
	at_1m.position_m = {0.0, 0.0, 1.0};
	LidarParams params;
	LidarModel full(params, 5);
	full.scan(0, 100000000, at_1m, at_1m, world);
	params.dropout = 0.1;
	LidarModel lossy(params, 5);
	lossy.scan(0, 100000000, at_1m, at_1m, world);
	const double kept = static_cast<double>(lossy.returns().size()) / static_cast<double>(full.returns().size());
	EXPECT_NEAR(kept, 0.9, 0.01);
}

}  // namespace
