// SPDX-License-Identifier: MIT
// The plant with its sensors: determinism by seed, sensor rates and delays, failure timing.
#include <gtest/gtest.h>

#include <cstring>

#include <dshot/DShot.hpp>
#include <plant/Simulation.hpp>

namespace
{

using rfa::sim::FailureRequest;
using rfa::sim::RigidBodyState;
using rfa::sim::SimulatorConfig;
using rfa::sim::Simulation;

/// FNV-1a over every sensor output of a run: two runs are identical iff their hashes are.
struct Hash {
	uint64_t value{1469598103934665603ull};

	void add(const void *data, size_t size)
	{
		const auto *bytes = static_cast<const unsigned char *>(data);

		for (size_t i = 0; i < size; i++) {
			value = (value ^ bytes[i]) * 1099511628211ull;
		}
	}

	void add(const Eigen::Vector3d &v) { add(v.data(), sizeof(double) * 3); }
};

uint64_t run_and_hash(uint64_t seed, double seconds)
{
	SimulatorConfig config;
	config.seed = seed;
	config.wind.gust_std_m_s = 1.0;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true);
	FailureRequest failure;
	failure.unit = FailureRequest::Unit::propeller;
	failure.type = FailureRequest::Type::partial;
	failure.rotor = 1;
	failure.thrust_loss = 0.3;
	failure.at_time_s = 1.0;
	sim.schedule_failure(failure);
	Hash hash;
	const double rpm = 14800;  // a little over hover: it climbs

	while (sim.time_s() < seconds) {
		const auto &out = sim.sensors();

		if (out.imu_due) {
			hash.add(out.imu.accel_m_s2);
			hash.add(out.imu.gyro_rad_s);
		}

		if (out.esc_due) {
			hash.add(out.esc_words.data(), sizeof(out.esc_words));
		}

		if (out.odometry_due) {
			hash.add(out.odometry.position_m);
		}

		sim.step({rpm, rpm, rpm, rpm});
	}

	hash.add(sim.plant().state().position_m);
	return hash.value;
}

TEST(Simulation, SameSeedSameOutputsOtherSeedOtherNoise)
{
	const uint64_t first = run_and_hash(7, 3.0);
	EXPECT_EQ(first, run_and_hash(7, 3.0));
	EXPECT_NE(first, run_and_hash(8, 3.0));
}

TEST(Simulation, SensorRates)
{
	SimulatorConfig config;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true);
	int imu = 0, esc = 0, truth = 0, odometry = 0;

	while (sim.time_us() < 1000000) {
		const auto &out = sim.sensors();
		imu += out.imu_due;
		esc += out.esc_due;
		truth += out.groundtruth_due;
		odometry += out.odometry_due;
		sim.step({0, 0, 0, 0});
	}

	EXPECT_EQ(imu, 334);    // 333 Hz: every 3 ms from t = 0
	EXPECT_EQ(esc, 999);    // 1 kHz after the 1 ms telemetry delay
	EXPECT_EQ(truth, 250);
	EXPECT_EQ(odometry, 249);  // 4 ms latency: the first arrives at 4 ms
}

TEST(Simulation, StartedLateContinuesTheSystemTime)
{
	SimulatorConfig config;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true, 7200000500ull);  // two hours in, off the step grid
	EXPECT_EQ(sim.time_us(), 7200001000ull);
	int imu = 0;
	size_t points = 0;

	for (int k = 0; k < 1000; k++) {
		const auto &out = sim.sensors();
		imu += out.imu_due;
		points += out.lidar.size();
		sim.step({0, 0, 0, 0});
	}

	EXPECT_EQ(imu, 334);
	// On the ground in the empty world only the rays below the horizon return: 0.122 / 0.910 of
	// the band between -7 and +52 deg, of 200 000 points in one second.
	EXPECT_NEAR(static_cast<double>(points), 200000.0 * 0.1219 / 0.9098, 1500.0) << "the LiDAR picks up at the current time";
}

TEST(Simulation, ImuOnTheGroundReadsGravityUp)
{
	SimulatorConfig config;
	config.imu.noise = false;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true);
	const auto &out = sim.sensors();
	ASSERT_TRUE(out.imu_due);
	EXPECT_NEAR(out.imu.accel_m_s2.z(), config.plant.gravity_m_s2, 1e-9);
	EXPECT_NEAR(out.imu.accel_m_s2.head<2>().norm(), 0.0, 1e-9);
}

TEST(Simulation, SpinShowsCentripetalAccelerationAtTheLeverArm)
{
	SimulatorConfig config;
	config.imu.noise = false;
	config.imu.lever_arm_m = {0.05, 0.0, 0.0};
	config.plant.ground = false;
	Simulation sim(config);
	RigidBodyState s;
	s.position_m.z() = 10;
	s.angular_velocity_rad_s = {0, 0, 11.0};
	sim.reset(s, false);
	const auto &out = sim.sensors();
	// Free fall: the CoG feels nothing, the IMU 5 cm out feels -w^2 r towards the axis.
	EXPECT_NEAR(out.imu.accel_m_s2.x(), -11.0 * 11.0 * 0.05, 1e-6);
}

TEST(Simulation, ImuFeelsTheTouchdownThePlantResolvesInOneStep)
{
	// The plant stops and levels the vehicle within one step at contact; integrated over the
	// contact, the IMU must show the same change of velocity and attitude, or an estimator on the
	// IMU alone would fly on through the ground.
	SimulatorConfig config;
	config.imu.noise = false;
	config.imu.lever_arm_m.setZero();
	Simulation sim(config);
	RigidBodyState s;
	s.position_m.z() = 0.02;
	s.velocity_m_s = {0.1, 0.0, -0.6};
	s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
	sim.reset(s, false);
	const double g = config.plant.gravity_m_s2;
	Eigen::Vector3d velocity = s.velocity_m_s;
	Eigen::Quaterniond attitude = s.attitude;
	uint64_t last_imu_us = sim.time_us();

	for (int k = 0; k < 200; k++) {
		const auto &out = sim.sensors();

		if (out.imu_due && k > 0) {
			// Strapdown on the simulated IMU (what inertial_odometry does).
			const double dt = (sim.time_us() - last_imu_us) * 1e-6;
			const Eigen::Vector3d w = out.imu.gyro_rad_s;
			const Eigen::Quaterniond after = (attitude * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * dt,
							  w.norm() > 0 ? w.normalized() : Eigen::Vector3d::UnitZ()))).normalized();
			velocity += (0.5 * (attitude * out.imu.accel_m_s2 + after * out.imu.accel_m_s2) - Eigen::Vector3d(0, 0, g)) * dt;
			attitude = after;
		}

		if (out.imu_due) {
			last_imu_us = sim.time_us();
		}

		sim.step({0, 0, 0, 0});
	}

	ASSERT_EQ(sim.plant().contact(), rfa::sim::ContactState::on_ground);
	EXPECT_LT(velocity.norm(), 0.03) << velocity.transpose();
	EXPECT_LT(attitude.angularDistance(sim.plant().state().attitude), 0.005);
}

TEST(Simulation, ImuClipsAtItsRange)
{
	SimulatorConfig config;
	config.imu.noise = false;
	config.imu.lever_arm_m = {0.05, 0.0, 0.0};
	config.plant.ground = false;
	Simulation sim(config);
	RigidBodyState s;
	s.position_m.z() = 10;
	s.angular_velocity_rad_s = {0, 0, 80.0};  // 320 m/s^2 at 5 cm
	sim.reset(s, false);
	EXPECT_DOUBLE_EQ(sim.sensors().imu.accel_m_s2.x(), -config.imu.accel_range_m_s2);
}

TEST(Simulation, EscTelemetryIsDelayedAndQuantised)
{
	SimulatorConfig config;
	config.esc_delay_us = 2000;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true);
	sim.plant().motor(0).set_speed_rpm(10000);
	const auto &first = sim.sensors();
	EXPECT_FALSE(first.esc_due) << "nothing has arrived yet";

	for (int k = 0; k < 2; k++) {
		sim.step({10000, 0, 0, 0});
		sim.sensors();
	}

	sim.step({10000, 0, 0, 0});
	const auto &out = sim.sensors();
	ASSERT_TRUE(out.esc_due);
	EXPECT_EQ(out.esc_measured_us, out.time_us - 2000);
	const auto telemetry = dshot::decode_telemetry(out.esc_words[0]);
	ASSERT_TRUE(telemetry);
	EXPECT_NEAR(dshot::telemetry_rpm(*telemetry, 7), 10000, 20) << "DShot quantisation";
	EXPECT_TRUE(dshot::decode_telemetry(out.esc_words[1])->stopped);
}

TEST(Simulation, ScheduledFailureActsAtItsTime)
{
	SimulatorConfig config;
	Simulation sim(config);
	sim.reset(RigidBodyState{}, true);
	FailureRequest failure;
	failure.type = FailureRequest::Type::off;
	failure.rotor = 2;
	failure.at_time_s = 0.5;
	sim.schedule_failure(failure);

	while (sim.time_us() < 500000) {
		sim.sensors();
		sim.step({14000, 14000, 14000, 14000});
		EXPECT_EQ(sim.failures_applied(), 0u);
	}

	sim.step({14000, 14000, 14000, 14000});
	EXPECT_EQ(sim.failures_applied(), 1u);
	EXPECT_DOUBLE_EQ(sim.last_failure_time_s(), 0.5);
	EXPECT_EQ(sim.plant().motor(2).motor_failure(), rfa::sim::MotorFailure::stop);
}

}  // namespace
