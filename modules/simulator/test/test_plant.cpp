// SPDX-License-Identifier: MIT
// Physics of the plant: equilibria, conservation laws, motor and failure dynamics, ground contact.
#include <gtest/gtest.h>

#include <cmath>

#include <plant/QuadrotorPlant.hpp>

namespace
{

using rfa::sim::ContactState;
using rfa::sim::MotorFailure;
using rfa::sim::PlantParams;
using rfa::sim::QuadrotorPlant;
using rfa::sim::RigidBodyState;

constexpr double kDt = 0.001;

double hover_rpm(const PlantParams &p)
{
	return std::sqrt(p.vehicle.mass_kg * p.gravity_m_s2 / 4.0 / p.vehicle.thrust_coefficient_n_rpm2);
}

RigidBodyState at_altitude(double z)
{
	RigidBodyState s;
	s.position_m = {0.0, 0.0, z};
	return s;
}

void spin_up(QuadrotorPlant &plant, const std::array<double, 4> &rpm)
{
	for (int i = 0; i < 4; i++) {
		plant.motor(i).set_speed_rpm(rpm[i]);
	}
}

TEST(Plant, HoverAtTheEquilibriumRpmHoldsAltitude)
{
	PlantParams params;
	const double rpm = hover_rpm(params);
	EXPECT_NEAR(rpm, 14140, 10) << "DESIGN.md: about 14 140 rpm";
	QuadrotorPlant plant(params);
	plant.reset(at_altitude(1.0), false);
	const std::array<double, 4> setpoints{rpm, rpm, rpm, rpm};
	spin_up(plant, setpoints);

	for (int k = 0; k < 5000; k++) {
		plant.step(kDt, setpoints);
		ASSERT_NEAR(plant.state().position_m.z(), 1.0, 0.01) << "t = " << k * kDt;
	}

	EXPECT_LT(plant.state().position_m.head<2>().norm(), 1e-9);
	EXPECT_LT(plant.state().angular_velocity_rad_s.norm(), 1e-9);
}

TEST(Plant, FreeFallMatchesGravity)
{
	PlantParams params;
	params.vehicle.drag_x_kg_s = params.vehicle.drag_y_kg_s = params.vehicle.drag_z_kg_s = 0.0;
	params.ground = false;
	QuadrotorPlant plant(params);
	plant.reset(at_altitude(100.0), false);

	for (int k = 0; k < 2000; k++) {
		plant.step(kDt, {0, 0, 0, 0});
	}

	const double t = 2.0;
	EXPECT_NEAR(plant.state().position_m.z(), 100.0 - 0.5 * params.gravity_m_s2 * t * t, 1e-9);
	EXPECT_NEAR(plant.state().velocity_m_s.z(), -params.gravity_m_s2 * t, 1e-9);
	EXPECT_NEAR(plant.acceleration_m_s2().z(), -params.gravity_m_s2, 1e-12);
}

TEST(Plant, TorqueFreeRotationConservesMomentumAndEnergy)
{
	PlantParams params;
	params.vehicle.yaw_damping_n_m_s = 0.0;
	params.ground = false;
	QuadrotorPlant plant(params);
	RigidBodyState s = at_altitude(1000.0);
	s.angular_velocity_rad_s = {3.0, -2.0, 5.0};
	plant.reset(s, false);
	const Eigen::Vector3d inertia{params.vehicle.inertia_xx_kg_m2, params.vehicle.inertia_yy_kg_m2,
				      params.vehicle.inertia_zz_kg_m2};

	auto momentum = [&] { return Eigen::Vector3d(plant.state().attitude * inertia.cwiseProduct(plant.state().angular_velocity_rad_s)); };
	auto energy = [&] { return 0.5 * plant.state().angular_velocity_rad_s.dot(inertia.cwiseProduct(plant.state().angular_velocity_rad_s)); };
	const Eigen::Vector3d h0 = momentum();
	const double e0 = energy();

	for (int k = 0; k < 10000; k++) {
		plant.step(kDt, {0, 0, 0, 0});
	}

	EXPECT_LT((momentum() - h0).norm() / h0.norm(), 1e-6);
	EXPECT_LT(std::abs(energy() - e0) / e0, 1e-6);
	EXPECT_NEAR(plant.state().attitude.norm(), 1.0, 1e-12);
}

TEST(Plant, MotorStepResponseHasTheTimeConstant)
{
	PlantParams params;
	QuadrotorPlant plant(params);
	plant.reset(at_altitude(0.0), true);
	spin_up(plant, {5000, 5000, 5000, 5000});
	const double target = 15000;
	const double threshold = 5000 + (target - 5000) * (1.0 - std::exp(-1.0));
	double previous = 5000;

	for (int k = 1; k < 1000; k++) {
		plant.step(kDt, {target, target, target, target});
		const double now = plant.motor(0).speed_rpm();

		if (now >= threshold) {
			const double crossing_s = (k - 1 + (threshold - previous) / (now - previous)) * kDt;
			EXPECT_NEAR(crossing_s, params.vehicle.motor_time_constant_s, 0.05 * params.vehicle.motor_time_constant_s);
			return;
		}

		previous = now;
	}

	FAIL() << "never reached 63 % of the step";
}

TEST(Plant, SteadySpinWithTwoRotorsStoppedIsTheYawBalance)
{
	PlantParams params;
	params.ground = false;
	QuadrotorPlant plant(params);
	plant.reset(at_altitude(100.0), false);
	const double rpm = std::sqrt(5.64 / params.vehicle.thrust_coefficient_n_rpm2);  // 5.64 N each
	const std::array<double, 4> setpoints{0, 0, rpm, rpm};
	spin_up(plant, setpoints);

	for (int k = 0; k < 10000; k++) {
		plant.step(kDt, setpoints);
	}

	double thrust[4];

	for (int i = 0; i < 4; i++) {
		thrust[i] = plant.motor(i).thrust_n();
	}

	const double expected = params.vehicle.yaw_torque_coefficient_m * (-thrust[0] - thrust[1] + thrust[2] + thrust[3])
				/ params.vehicle.yaw_damping_n_m_s;
	EXPECT_NEAR(expected, 11.0, 0.1) << "the paper's post-failure spin";
	EXPECT_NEAR(plant.state().angular_velocity_rad_s.z(), expected, 0.02 * expected);
}

TEST(Plant, MotorStopBrakesWithinTensOfMilliseconds)
{
	QuadrotorPlant plant;
	plant.reset(at_altitude(0.0), true);
	spin_up(plant, {14000, 14000, 14000, 14000});
	plant.motor(0).fail_motor(MotorFailure::stop);
	int steps = 0;

	while (plant.motor(0).speed_rpm() > 0.0 && steps < 1000) {
		plant.step(kDt, {14000, 14000, 14000, 14000});
		steps++;
	}

	EXPECT_LE(steps, 50) << "stopped after " << steps << " ms";
	EXPECT_GE(steps, 20);
	EXPECT_NEAR(plant.motor(1).speed_rpm(), 14000, 1.0) << "the others keep running";
}

TEST(Plant, FreewheelCoastsDownOverSeconds)
{
	QuadrotorPlant plant;
	plant.reset(at_altitude(0.0), true);
	spin_up(plant, {14140, 0, 0, 0});
	plant.motor(0).fail_motor(MotorFailure::freewheel);

	for (int k = 0; k < 1000; k++) {
		plant.step(kDt, {20000, 0, 0, 0});  // the command rises, the rotor does not follow
	}

	// w0 / (1 + c w0 t) with c w0 = 3.4 /s: 23 % of the speed left after 1 s.
	EXPECT_GT(plant.motor(0).speed_rpm(), 0.18 * 14140) << "still turning after 1 s";
	EXPECT_LT(plant.motor(0).speed_rpm(), 0.28 * 14140);

	for (int k = 0; k < 9000; k++) {
		plant.step(kDt, {20000, 0, 0, 0});
	}

	EXPECT_LT(plant.motor(0).speed_rpm(), 0.05 * 14140) << "slow after 10 s";
	EXPECT_GT(plant.motor(0).speed_rpm(), 0.0);
}

TEST(Plant, JamStopsWithinMillisecondsThenRecovers)
{
	QuadrotorPlant plant;
	plant.reset(at_altitude(0.0), true);
	spin_up(plant, {14000, 14000, 14000, 14000});
	plant.motor(0).fail_motor(MotorFailure::jam, 0.3);

	for (int k = 0; k < 10; k++) {
		plant.step(kDt, {14000, 14000, 14000, 14000});
	}

	EXPECT_EQ(plant.motor(0).speed_rpm(), 0.0) << "stopped within 10 ms";

	for (int k = 0; k < 280; k++) {
		plant.step(kDt, {14000, 14000, 14000, 14000});
	}

	EXPECT_EQ(plant.motor(0).speed_rpm(), 0.0) << "still jammed at 290 ms";

	for (int k = 0; k < 300; k++) {
		plant.step(kDt, {14000, 14000, 14000, 14000});
	}

	EXPECT_NEAR(plant.motor(0).speed_rpm(), 14000, 100) << "recovered";
	EXPECT_EQ(plant.motor(0).motor_failure(), MotorFailure::none);
}

TEST(Plant, PropellerLossKeepsTheRpmAndLosesTheThrust)
{
	QuadrotorPlant plant;
	plant.reset(at_altitude(0.0), true);
	spin_up(plant, {10000, 10000, 10000, 10000});
	plant.motor(0).remove_propeller();
	plant.motor(1).damage_propeller(0.4);

	for (int k = 0; k < 30; k++) {
		plant.step(kDt, {15000, 15000, 15000, 15000});
	}

	EXPECT_EQ(plant.motor(0).thrust_n(), 0.0);
	EXPECT_GT(plant.motor(0).speed_rpm(), plant.motor(2).speed_rpm() + 1500) << "the unloaded motor is faster";
	EXPECT_NEAR(plant.motor(1).thrust_n(), 0.6 * plant.motor(2).thrust_n(), 1e-9);
}

TEST(Plant, RestsOnTheGroundUntilThrustLiftsIt)
{
	PlantParams params;
	QuadrotorPlant plant(params);
	plant.reset(at_altitude(0.0), true);
	const double rpm = hover_rpm(params);

	for (int k = 0; k < 1000; k++) {
		plant.step(kDt, {0.95 * rpm, 0.95 * rpm, 0.95 * rpm, 0.95 * rpm});
	}

	EXPECT_EQ(plant.contact(), ContactState::on_ground);
	EXPECT_EQ(plant.state().position_m.z(), 0.0);

	for (int k = 0; k < 1000; k++) {
		plant.step(kDt, {1.1 * rpm, 1.1 * rpm, 1.1 * rpm, 1.1 * rpm});
	}

	EXPECT_EQ(plant.contact(), ContactState::airborne);
	EXPECT_GT(plant.state().position_m.z(), 0.05);
}

TEST(Plant, SoftTouchdownLandsHardImpactCrashes)
{
	PlantParams params;
	const double rpm = hover_rpm(params);

	QuadrotorPlant soft(params);
	RigidBodyState s = at_altitude(0.05);
	s.velocity_m_s.z() = -0.5;
	soft.reset(s, false);
	spin_up(soft, {rpm, rpm, rpm, rpm});

	for (int k = 0; k < 500; k++) {
		soft.step(kDt, {rpm, rpm, rpm, rpm});
	}

	EXPECT_EQ(soft.contact(), ContactState::on_ground);

	QuadrotorPlant hard(params);
	hard.reset(at_altitude(2.0), false);

	for (int k = 0; k < 2000; k++) {
		hard.step(kDt, {0, 0, 0, 0});
	}

	EXPECT_EQ(hard.contact(), ContactState::crashed);
	EXPECT_EQ(hard.crash_reason(), rfa::sim::CrashReason::impact_speed);
	EXPECT_GT(hard.impact_speed_m_s(), 1.5);
	const Eigen::Vector3d where = hard.state().position_m;
	hard.step(kDt, {rpm * 2, rpm * 2, rpm * 2, rpm * 2});
	EXPECT_EQ(hard.state().position_m, where) << "stays where it fell";
}

TEST(Plant, ObstacleContactCrashes)
{
	QuadrotorPlant plant;
	plant.set_obstacle_contact([](const Eigen::Vector3d & c, double r, double) { return c.x() + r > 1.0; });
	RigidBodyState s = at_altitude(1.0);
	s.velocity_m_s.x() = 1.0;
	plant.reset(s, false);
	const double rpm = hover_rpm(plant.params());
	spin_up(plant, {rpm, rpm, rpm, rpm});

	for (int k = 0; k < 2000 && plant.contact() != ContactState::crashed; k++) {
		plant.step(kDt, {rpm, rpm, rpm, rpm});
	}

	EXPECT_EQ(plant.crash_reason(), rfa::sim::CrashReason::obstacle);
}

}  // namespace
