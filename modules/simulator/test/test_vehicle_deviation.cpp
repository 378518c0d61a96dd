// SPDX-License-Identifier: MIT
// The flown airframe against its model: per-seed draws, and what each deviation does to the physics.
#include <gtest/gtest.h>

#include <cmath>

#include <plant/QuadrotorPlant.hpp>
#include <plant/Random.hpp>
#include <plant/SensorModels.hpp>
#include <plant/Simulation.hpp>
#include <plant/VehicleDeviation.hpp>

namespace
{

using namespace rfa::sim;

constexpr double kDt = 0.001;

TEST(VehicleDeviation, UncertaintyZeroIsTheModel)
{
	EXPECT_TRUE(draw_deviation(0.0, 42).exact());
	EXPECT_TRUE(VehicleDeviation{}.exact());
	EXPECT_TRUE(VehicleDeviation{}.combined(VehicleDeviation{}).exact());
}

TEST(VehicleDeviation, TheSameSeedDrawsTheSameVehicle)
{
	const VehicleDeviation a = draw_deviation(1.0, 7);
	const VehicleDeviation b = draw_deviation(1.0, 7);
	const VehicleDeviation c = draw_deviation(1.0, 8);
	EXPECT_FALSE(a.exact());
	EXPECT_EQ(a.mass_scale, b.mass_scale);
	EXPECT_EQ(a.cog_offset_m, b.cog_offset_m);
	EXPECT_EQ(a.thrust_coefficient_scale, b.thrust_coefficient_scale);
	EXPECT_EQ(a.gyro_scale, b.gyro_scale);
	EXPECT_NE(a.mass_scale, c.mass_scale);
	EXPECT_NE(a.thrust_coefficient_scale, c.thrust_coefficient_scale);
}

TEST(VehicleDeviation, TheDrawOrderIsFixed)
{
	// The first draws of seed 1, as documented by the draw order (mass, CoG x, y, z, the common inertia, ...):
	// the same numbers from any compiler, so a seed names one vehicle everywhere.
	rfa::sim::Random random(1);
	const double mass = 1.0 + random.uniform(-1.0, 1.0) * 0.05;
	const double cog_x = random.uniform(-1.0, 1.0) * 0.002;
	const double cog_y = random.uniform(-1.0, 1.0) * 0.002;
	const VehicleDeviation d = draw_deviation(1.0, 1);
	EXPECT_EQ(d.mass_scale, mass);
	EXPECT_EQ(d.cog_offset_m.x(), cog_x);
	EXPECT_EQ(d.cog_offset_m.y(), cog_y);
}

TEST(VehicleDeviation, DrawsStayWithinTheirDocumentedSpreads)
{
	const UncertaintySpread spread;
	double max_mass = 0.0, max_kn = 0.0, max_cog_horizontal = 0.0, max_cog_vertical = 0.0, sum_kn = 0.0;
	constexpr int kSeeds = 2000;

	for (int seed = 1; seed <= kSeeds; seed++) {
		const VehicleDeviation d = draw_deviation(1.0, static_cast<uint64_t>(seed));
		max_mass = std::max(max_mass, std::abs(d.mass_scale - 1.0));
		max_cog_horizontal = std::max(max_cog_horizontal, d.cog_offset_m.head<2>().cwiseAbs().maxCoeff());
		max_cog_vertical = std::max(max_cog_vertical, std::abs(d.cog_offset_m.z()));
		// The axes share most of the inertia error: their ratios stay within the per-axis spread.
		EXPECT_LE(std::abs(d.inertia_scale.z() / d.inertia_scale.x() - 1.0), 2.0 * spread.inertia_axis / (1.0 - spread.inertia_axis));
		EXPECT_LE(d.inertia_scale.maxCoeff(), (1.0 + spread.inertia) * (1.0 + spread.inertia_axis));

		for (double k : d.thrust_coefficient_scale) {
			max_kn = std::max(max_kn, std::abs(k - 1.0));
			sum_kn += k - 1.0;
		}
	}

	// Uniform: bounded by the half-width and reaching close to it over 2000 draws; mean about 0.
	EXPECT_LE(max_mass, spread.mass);
	EXPECT_GT(max_mass, 0.98 * spread.mass);
	EXPECT_LE(max_kn, spread.thrust_coefficient);
	EXPECT_GT(max_kn, 0.98 * spread.thrust_coefficient);
	EXPECT_LE(max_cog_horizontal, spread.cog_horizontal_m);
	EXPECT_GT(max_cog_horizontal, 0.98 * spread.cog_horizontal_m);
	EXPECT_LE(max_cog_vertical, spread.cog_vertical_m);
	EXPECT_GT(max_cog_vertical, 0.98 * spread.cog_vertical_m);
	EXPECT_NEAR(sum_kn / (4 * kSeeds), 0.0, 0.003);

	// Half the uncertainty: the same draw at half the distance from the model.
	const VehicleDeviation full = draw_deviation(1.0, 3), half = draw_deviation(0.5, 3);
	EXPECT_NEAR(half.mass_scale - 1.0, 0.5 * (full.mass_scale - 1.0), 1e-15);
	EXPECT_NEAR(half.cog_offset_m.x(), 0.5 * full.cog_offset_m.x(), 1e-15);
}

TEST(VehicleDeviation, HeavierVehicleHoversAtItsOwnEquilibrium)
{
	PlantParams params;
	params.deviation.mass_scale = 1.05;
	params.deviation.thrust_coefficient_scale = {0.95, 1.0, 1.0, 1.0};
	QuadrotorPlant plant(params);
	const VehicleTruth &truth = plant.truth();
	EXPECT_NEAR(truth.mass_kg, 1.05 * params.vehicle.mass_kg, 1e-6);

	// Equal thrusts from per-rotor speeds w_i = sqrt(m g / 4 / k_n,i).
	std::array<double, 4> rpm{};

	for (int i = 0; i < 4; i++) {
		rpm[i] = std::sqrt(truth.mass_kg * params.gravity_m_s2 / 4.0 / truth.rotors[i].thrust_coefficient_n_rpm2);
		plant.motor(i).set_speed_rpm(rpm[i]);
	}

	RigidBodyState start;
	start.position_m.z() = 1.0;
	plant.reset(start, false);

	for (int k = 0; k < 2000; k++) {
		plant.step(kDt, rpm);
	}

	EXPECT_NEAR(plant.state().position_m.z(), 1.0, 1e-6);
	// The slow rotor turns faster for the same thrust, and yaw torque follows thrust: no net roll or pitch.
	EXPECT_LT(plant.state().angular_velocity_rad_s.head<2>().norm(), 1e-9);

	// The model's hover speed no longer carries the vehicle: it sinks.
	QuadrotorPlant model_speed(params);
	model_speed.reset(start, false);
	const double model_rpm = std::sqrt(params.vehicle.mass_kg * params.gravity_m_s2 / 4.0 / params.vehicle.thrust_coefficient_n_rpm2);
	const std::array<double, 4> model_setpoints{model_rpm, model_rpm, model_rpm, model_rpm};

	for (int i = 0; i < 4; i++) {
		model_speed.motor(i).set_speed_rpm(model_rpm);
	}

	for (int k = 0; k < 1000; k++) {
		model_speed.step(kDt, model_setpoints);
	}

	EXPECT_LT(model_speed.state().position_m.z(), 0.9);
}

TEST(VehicleDeviation, CogOffsetMakesTheThrustATorque)
{
	// Equal thrusts T at rotors around a CoG moved by c: tau = sum (r_i - c) x T z = -4 T c x z.
	PlantParams params;
	params.deviation.cog_offset_m = {0.004, -0.003, 0.0};
	QuadrotorPlant plant(params);
	const double thrust_n = 2.5;
	const QuadrotorPlant::Derivative d = plant.derivative(RigidBodyState{}, Eigen::Vector4d::Constant(thrust_n),
					     Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
	const Eigen::Vector3d expected_torque = -4.0 * thrust_n * params.deviation.cog_offset_m.cross(Eigen::Vector3d::UnitZ());
	const Eigen::Vector3d inertia = plant.truth().inertia_kg_m2;
	EXPECT_NEAR(d.angular_acceleration.x() * inertia.x(), expected_torque.x(), 1e-9);  // -4 T c_y
	EXPECT_NEAR(d.angular_acceleration.y() * inertia.y(), expected_torque.y(), 1e-9);  // +4 T c_x
	EXPECT_NEAR(expected_torque.x(), 4.0 * thrust_n * 0.003, 1e-12);
}

TEST(VehicleDeviation, ThreeRotorHoverOfTheFlownAirframe)
{
	const rfa::VehicleModel model;
	const double r_d = model.rotor_distance_m;
	// The model itself: a level spin with any rotor lost.
	const VehicleTruth exact = flown_vehicle(model, 6e-6, VehicleDeviation{});

	for (int rotor = 0; rotor < 4; rotor++) {
		const rfa::RelaxedHover hover = three_rotor_hover(exact, r_d, rotor, 9.80665);
		EXPECT_TRUE(hover.feasible) << rotor;
		EXPECT_NEAR(hover.cone_rad, 0.0, 1e-9) << rotor;
	}

	// The CoG 2 mm and 5 mm towards rotor 0 at (a, -a): a cone of about 20 deg, then none; with rotor 1
	// lost instead its opposite, rotor 0, holds the torque and the spin stays level.
	for (const double offset_m : {0.002, 0.005}) {
		VehicleDeviation d;
		d.cog_offset_m = offset_m * Eigen::Vector3d(1, -1, 0).normalized();
		const VehicleTruth truth = flown_vehicle(model, 6e-6, d);
		const rfa::RelaxedHover towards = three_rotor_hover(truth, r_d, 0, 9.80665);
		const rfa::RelaxedHover away = three_rotor_hover(truth, r_d, 1, 9.80665);
		EXPECT_EQ(towards.feasible, offset_m < 0.003) << offset_m;
		EXPECT_TRUE(away.feasible);
		EXPECT_NEAR(away.cone_rad, 0.0, 1e-9);
		EXPECT_GT(away.thrust_n[0], 0.0) << "rotor 0 lifts its side";

		if (towards.feasible) {
			EXPECT_NEAR(towards.cone_rad * 57.29578, 20.5, 2.0);
		}
	}

	EXPECT_FALSE(three_rotor_hover(exact, r_d, 4, 9.80665).feasible);
}

TEST(VehicleDeviation, YawTorqueAndInertiaPerRotorAndAxis)
{
	PlantParams params;
	params.deviation.yaw_torque_scale = {1.2, 1.0, 1.0, 1.0};
	params.deviation.inertia_scale = {1.0, 1.0, 1.15};
	QuadrotorPlant plant(params);
	// Equal thrusts: the yaw torques cancel but for rotor 0's extra 20 % (its yaw sign is -1).
	const double thrust_n = 2.0;
	const QuadrotorPlant::Derivative d = plant.derivative(RigidBodyState{}, Eigen::Vector4d::Constant(thrust_n),
					     Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
	const double expected_torque = -0.2 * params.vehicle.yaw_torque_coefficient_m * thrust_n;
	EXPECT_NEAR(d.angular_acceleration.z(), expected_torque / (1.15 * params.vehicle.inertia_zz_kg_m2), 1e-9);
}

TEST(VehicleDeviation, MotorTimeConstantAndTopSpeedPerRotor)
{
	PlantParams params;
	params.deviation.time_constant_scale = {2.0, 1.0, 1.0, 1.0};
	params.deviation.rpm_max_scale = {1.0, 0.9, 1.0, 1.0};
	QuadrotorPlant plant(params);
	plant.reset(RigidBodyState{}, true);
	const std::array<double, 4> full{1e6, 1e6, 1e6, 1e6};
	const double sigma = params.vehicle.motor_time_constant_s;

	for (int k = 0; k < static_cast<int>(std::lround(sigma / kDt)); k++) {
		plant.step(kDt, full);
	}

	// After one model time constant: rotor 1 at 63 % of its own (lower) top speed, rotor 0 only 39 %.
	EXPECT_NEAR(plant.motor(1).speed_rpm(), 0.9 * params.vehicle.rpm_max * (1.0 - std::exp(-1.0)), 5.0);
	EXPECT_NEAR(plant.motor(0).speed_rpm(), params.vehicle.rpm_max * (1.0 - std::exp(-0.5)), 5.0);
}

TEST(VehicleDeviation, MisalignedImuSeesGravityTilted)
{
	PlantParams params;
	params.deviation.imu_misalignment_rad = {0.02, 0.0, 0.0};
	params.deviation.accel_scale = {1.0, 1.0, 1.01};
	QuadrotorPlant plant(params);
	plant.reset(RigidBodyState{}, true);
	ImuParams imu_params;
	imu_params.noise = false;
	ImuModel imu(imu_params, 1);
	const ImuSample sample = imu.sample(plant, 0.003);
	// At rest: specific force +g z in the body; in sensor axes rotated by +0.02 rad about x it reads
	// (0, g sin 0.02, g cos 0.02), then the z axis 1 % long.
	const double g = params.gravity_m_s2;
	EXPECT_NEAR(sample.accel_m_s2.x(), 0.0, 1e-9);
	EXPECT_NEAR(sample.accel_m_s2.y(), g * std::sin(0.02), 1e-9);
	EXPECT_NEAR(sample.accel_m_s2.z(), 1.01 * g * std::cos(0.02), 1e-9);
}

TEST(VehicleDeviation, SimulationDrawsItsVehicleFromTheSeed)
{
	SimulatorConfig config;
	config.uncertainty = 1.0;
	config.seed = 11;
	const Simulation a(config), b(config);
	config.seed = 12;
	const Simulation c(config);
	EXPECT_FALSE(a.config().plant.deviation.exact());
	EXPECT_EQ(a.plant().truth().mass_kg, b.plant().truth().mass_kg);
	EXPECT_EQ(a.plant().truth().rotors[2].thrust_coefficient_n_rpm2, b.plant().truth().rotors[2].thrust_coefficient_n_rpm2);
	EXPECT_NE(a.plant().truth().mass_kg, c.plant().truth().mass_kg);

	// An explicit deviation stays, the draw comes on top.
	config.uncertainty = 0.0;
	config.plant.deviation.mass_scale = 1.1;
	const Simulation explicit_only(config);
	EXPECT_DOUBLE_EQ(explicit_only.plant().truth().mass_kg, 1.1 * static_cast<double>(config.plant.vehicle.mass_kg));
}

}  // namespace
