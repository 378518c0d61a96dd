// SPDX-License-Identifier: MIT
// The plant's unmodelled effects against their closed forms: rotor drag, inflow, ground effect,
// battery sag and top speed, rotor vibration; and that none of it acts while they are disabled.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include <plant/QuadrotorPlant.hpp>
#include <plant/SensorModels.hpp>

namespace
{

using rfa::RotorGeometry;
using rfa::sim::ground_effect_ratio;
using rfa::sim::ImuModel;
using rfa::sim::ImuParams;
using rfa::sim::PlantParams;
using rfa::sim::QuadrotorPlant;
using rfa::sim::RigidBodyState;

constexpr double kDt = 0.001;
constexpr double kRpmToRadS = 2.0 * M_PI / 60.0;

double hover_rpm(const PlantParams &p)
{
	return std::sqrt(p.vehicle.mass_kg * p.gravity_m_s2 / 4.0 / p.vehicle.thrust_coefficient_n_rpm2);
}

/// The effects on, no ground (so no ground effect) unless a test wants one.
PlantParams with_effects()
{
	PlantParams p;
	p.effects.enabled = true;
	p.ground = false;
	return p;
}

RigidBodyState flying(const Eigen::Vector3d &velocity_m_s, const Eigen::Vector3d &rates_rad_s = Eigen::Vector3d::Zero())
{
	RigidBodyState s;
	s.position_m = {0.0, 0.0, 10.0};
	s.velocity_m_s = velocity_m_s;
	s.angular_velocity_rad_s = rates_rad_s;
	return s;
}

void spin(QuadrotorPlant &plant, const std::array<double, 4> &rpm)
{
	for (int i = 0; i < 4; i++) {
		plant.motor(i).set_speed_rpm(rpm[i]);
	}
}

/// The rotor positions of the plant's airframe.
RotorGeometry geometry(const PlantParams &p)
{
	RotorGeometry g;
	g.rotor_distance_m = p.vehicle.rotor_distance_m;
	return g;
}

Eigen::Vector4d motor_thrusts(const QuadrotorPlant &plant)
{
	return {plant.motor(0).thrust_n(), plant.motor(1).thrust_n(), plant.motor(2).thrust_n(), plant.motor(3).thrust_n()};
}

TEST(RotorDrag, AtTwoMetresPerSecondIsTheSumOverRotors)
{
	const PlantParams params = with_effects();
	QuadrotorPlant plant(params);
	plant.reset(flying({2.0, 0.0, 0.0}), false);
	spin(plant, {14000, 14500, 13500, 15000});
	const QuadrotorPlant::RotorLoads loads = plant.rotor_loads(plant.state(), motor_thrusts(plant));

	double sum_w = 0.0;
	double sum_y_w = 0.0;

	for (int i = 0; i < 4; i++) {
		const double w = plant.motor(i).speed_rad_s();
		sum_w += w;
		sum_y_w += geometry(params).position(i).y() * w;
	}

	const double k = params.effects.rotor_drag_n_s2_m;
	EXPECT_NEAR(loads.force_n.x(), -k * sum_w * 2.0, 1e-12);
	EXPECT_NEAR(loads.force_n.y(), 0.0, 1e-12);
	EXPECT_EQ(loads.force_n.z(), 0.0);
	// Hubs in the CoG plane: r_i x F_i is a yaw torque only, y_i k w_i v from each rotor.
	EXPECT_NEAR(loads.torque_n_m.z(), k * 2.0 * sum_y_w, 1e-12);
	EXPECT_NEAR(loads.torque_n_m.head<2>().norm(), 0.0, 1e-15);
	EXPECT_EQ(loads.thrusts_n, motor_thrusts(plant)) << "no axial flow, no ground: thrust as k_n w^2";

	// Four rotors at hover speed: about 0.2 kg/s of horizontal drag.
	EXPECT_NEAR(4.0 * k * hover_rpm(params) * kRpmToRadS, 0.2, 0.005);
}

TEST(RotorDrag, AddsToTheModelsDragInTheDynamics)
{
	PlantParams on = with_effects();
	on.effects.inflow_n_s2_m = 0.0;
	PlantParams off = on;
	off.effects.enabled = false;
	const double rpm = hover_rpm(on);
	QuadrotorPlant with(on);
	QuadrotorPlant without(off);
	const Eigen::Vector3d velocity_m_s{2.0, -1.0, 0.0};
	const Eigen::Vector3d zero = Eigen::Vector3d::Zero();

	for (QuadrotorPlant *plant : {&with, &without}) {
		plant->reset(flying(velocity_m_s), false);
		spin(*plant, {rpm, rpm, rpm, rpm});
	}

	// The model's drag D stays; the rotors' adds -4 k_rd w v / m at the state.
	const double drag_kg_s = 4.0 * on.effects.rotor_drag_n_s2_m * rpm * kRpmToRadS;
	const Eigen::Vector3d expected = -drag_kg_s * velocity_m_s / on.vehicle.mass_kg;
	const Eigen::Vector3d at_state = with.derivative(with.state(), motor_thrusts(with), zero, zero).acceleration
					 - without.derivative(without.state(), motor_thrusts(without), zero, zero).acceleration;
	EXPECT_NEAR((at_state - expected).norm(), 0.0, 1e-12);

	// Over a step the velocity (and so the drag) falls a little.
	for (QuadrotorPlant *plant : {&with, &without}) {
		plant->step(kDt, {rpm, rpm, rpm, rpm});
	}

	const Eigen::Vector3d over_step = with.acceleration_m_s2() - without.acceleration_m_s2();
	EXPECT_LT((over_step - expected).norm(), 1e-3 * expected.norm());
}

TEST(RotorDrag, SeesTheVehiclesOwnYawRate)
{
	const PlantParams params = with_effects();
	QuadrotorPlant plant(params);
	const double r = 5.0;
	plant.reset(flying(Eigen::Vector3d::Zero(), {0.0, 0.0, r}), false);
	const double rpm = hover_rpm(params);
	spin(plant, {rpm, rpm, rpm, rpm});
	const QuadrotorPlant::RotorLoads loads = plant.rotor_loads(plant.state(), motor_thrusts(plant));

	// Each hub moves at r x r_i, tangential: a yaw damping of k w r_d^2 per rotor.
	const double w = rpm * kRpmToRadS;
	const double r_d = params.vehicle.rotor_distance_m;
	EXPECT_NEAR(loads.torque_n_m.z(), -4.0 * params.effects.rotor_drag_n_s2_m * w * r * r_d * r_d, 1e-12);
	EXPECT_NEAR(loads.force_n.norm(), 0.0, 1e-12);
}

TEST(Inflow, ClimbAtTwoMetresPerSecondLosesThrustLinearly)
{
	const PlantParams params = with_effects();
	QuadrotorPlant plant(params);
	const double rpm = hover_rpm(params);
	const double k = params.effects.inflow_n_s2_m;

	for (const double climb : {2.0, -2.0}) {
		plant.reset(flying({0.0, 0.0, climb}), false);
		spin(plant, {rpm, 0.9 * rpm, 1.1 * rpm, rpm});
		const Eigen::Vector4d k_n_w2 = motor_thrusts(plant);
		const QuadrotorPlant::RotorLoads loads = plant.rotor_loads(plant.state(), k_n_w2);

		for (int i = 0; i < 4; i++) {
			EXPECT_NEAR(loads.thrusts_n[i], k_n_w2[i] - k * plant.motor(i).speed_rad_s() * climb, 1e-12) << i;
		}
	}

	// The default: a 2 m/s climb at hover speed loses about 8 %.
	plant.reset(flying({0.0, 0.0, 2.0}), false);
	spin(plant, {rpm, rpm, rpm, rpm});
	const QuadrotorPlant::RotorLoads climbing = plant.rotor_loads(plant.state(), motor_thrusts(plant));
	EXPECT_NEAR(1.0 - climbing.thrusts_n[0] / plant.motor(0).thrust_n(), 0.08, 0.002);

	// Fast enough, the thrust would turn negative: it stops at 0.
	plant.reset(flying({0.0, 0.0, 50.0}), false);
	EXPECT_EQ(plant.rotor_loads(plant.state(), motor_thrusts(plant)).thrusts_n, Eigen::Vector4d::Zero());
}

TEST(Inflow, RollRateUnloadsTheRisingRotors)
{
	const PlantParams params = with_effects();
	QuadrotorPlant plant(params);
	const double p = 2.0;
	plant.reset(flying(Eigen::Vector3d::Zero(), {p, 0.0, 0.0}), false);
	const double rpm = hover_rpm(params);
	spin(plant, {rpm, rpm, rpm, rpm});
	const Eigen::Vector4d k_n_w2 = motor_thrusts(plant);
	const QuadrotorPlant::RotorLoads loads = plant.rotor_loads(plant.state(), k_n_w2);
	const double w = rpm * kRpmToRadS;

	// Hub i moves along z_B at p y_i: the left rotors (1, 2) climb into their inflow.
	for (int i = 0; i < 4; i++) {
		const double y = geometry(params).position(i).y();
		EXPECT_NEAR(loads.thrusts_n[i], k_n_w2[i] - params.effects.inflow_n_s2_m * w * p * y, 1e-12) << i;
	}

	EXPECT_LT(loads.thrusts_n[1], k_n_w2[1]);
	EXPECT_GT(loads.thrusts_n[0], k_n_w2[0]);
}

TEST(Inflow, YawTorqueIsKappaTimesTheActualThrust)
{
	const PlantParams params = with_effects();
	QuadrotorPlant plant(params);
	plant.reset(flying({0.0, 0.0, 3.0}), false);
	spin(plant, {15000, 13000, 14000, 12000});
	const Eigen::Vector4d k_n_w2 = motor_thrusts(plant);
	const Eigen::Vector4d thrusts = plant.rotor_loads(plant.state(), k_n_w2).thrusts_n;
	const QuadrotorPlant::Derivative d = plant.derivative(plant.state(), k_n_w2, Eigen::Vector3d::Zero(),
					     Eigen::Vector3d::Zero());
	double yaw_n_m = 0.0;

	for (int i = 0; i < 4; i++) {
		yaw_n_m += RotorGeometry::kYawSign[i] * params.vehicle.yaw_torque_coefficient_m * thrusts[i];
	}

	EXPECT_NEAR(d.angular_acceleration.z() * params.vehicle.inertia_zz_kg_m2, yaw_n_m, 1e-12);
	EXPECT_NEAR(d.acceleration.z(), (thrusts.sum() - params.vehicle.drag_z_kg_s * 3.0) / params.vehicle.mass_kg
		    - params.gravity_m_s2, 1e-12);
}

TEST(GroundEffect, RatioHasTheCheesemanBennettClosedForm)
{
	const double radius_m = 0.0635;
	EXPECT_NEAR(ground_effect_ratio(radius_m, radius_m), 16.0 / 15.0, 1e-15);
	EXPECT_NEAR(ground_effect_ratio(10.0 * radius_m, radius_m), 1.0, 1e-3);
	EXPECT_GT(ground_effect_ratio(10.0 * radius_m, radius_m), 1.0);
	EXPECT_NEAR(ground_effect_ratio(0.5 * radius_m, radius_m), 4.0 / 3.0, 1e-15);
	EXPECT_NEAR(ground_effect_ratio(0.1 * radius_m, radius_m), 4.0 / 3.0, 1e-15) << "clamped at h = R / 2";
	EXPECT_NEAR(ground_effect_ratio(-1.0, radius_m), 4.0 / 3.0, 1e-15);

	for (double h = 0.5 * radius_m; h < 20.0 * radius_m; h += 0.1 * radius_m) {
		EXPECT_GT(ground_effect_ratio(h, radius_m), ground_effect_ratio(h + 0.1 * radius_m, radius_m)) << h;
	}
}

TEST(GroundEffect, ActsFromTheHubHeightAndLiftsOffEarlier)
{
	PlantParams params = with_effects();
	params.ground = true;
	const double gear_m = params.effects.gear_height_m;
	const double radius_m = params.effects.propeller_radius_m;
	QuadrotorPlant plant(params);
	plant.reset(RigidBodyState{}, true);
	const double rpm = hover_rpm(params);
	spin(plant, {rpm, rpm, rpm, rpm});
	Eigen::Vector4d thrusts = plant.rotor_loads(plant.state(), motor_thrusts(plant)).thrusts_n;
	EXPECT_NEAR(thrusts[0] / plant.motor(0).thrust_n(), ground_effect_ratio(gear_m, radius_m), 1e-12);

	// Rolled by 0.2 rad: the right rotors (y < 0) come down by a sin(0.2).
	RigidBodyState rolled;
	rolled.position_m.z() = 0.5;
	rolled.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
	thrusts = plant.rotor_loads(rolled, motor_thrusts(plant)).thrusts_n;
	const double a = geometry(params).arm_m();
	EXPECT_NEAR(thrusts[0] / plant.motor(0).thrust_n(), ground_effect_ratio(0.5 - a * std::sin(0.2) + gear_m, radius_m), 1e-12);
	EXPECT_NEAR(thrusts[2] / plant.motor(2).thrust_n(), ground_effect_ratio(0.5 + a * std::sin(0.2) + gear_m, radius_m), 1e-12);

	// 95 % of the hover thrust lifts off the ground with the effect, not without.
	const double rpm_95 = rpm * std::sqrt(0.95);
	PlantParams without_params = params;
	without_params.effects.ground_effect = false;
	QuadrotorPlant without(without_params);

	std::array<double, 2> highest_m{0.0, 0.0};

	for (int j = 0; j < 2; j++) {
		QuadrotorPlant &p = j == 0 ? plant : without;
		p.reset(RigidBodyState{}, true);
		spin(p, {rpm_95, rpm_95, rpm_95, rpm_95});

		for (int k = 0; k < 1000; k++) {
			p.step(kDt, {rpm_95, rpm_95, rpm_95, rpm_95});
			highest_m[j] = std::max(highest_m[j], p.state().position_m.z());
		}
	}

	// It rises to where the effect has faded to 1 / 0.95 (about 7 cm of rotor height) and not far past.
	EXPECT_GT(highest_m[0], 0.01);
	EXPECT_LT(highest_m[0], 0.1);
	EXPECT_EQ(highest_m[1], 0.0);
	EXPECT_EQ(without.contact(), rfa::sim::ContactState::on_ground);
}

TEST(BatterySag, TerminalVoltageFollowsTheRotorsPowerAndLimitsTheTopSpeed)
{
	PlantParams params = with_effects();
	params.effects.battery.initial_soc = 0.5;
	QuadrotorPlant plant(params);
	ASSERT_TRUE(plant.battery_modelled());
	plant.reset(flying(Eigen::Vector3d::Zero()), false);
	const double rpm = hover_rpm(params);
	spin(plant, {rpm, rpm, rpm, rpm});
	const double v_oc = 4 * 3.83;
	EXPECT_DOUBLE_EQ(plant.battery().voltage_v(), v_oc);
	plant.step(kDt, {rpm, rpm, rpm, rpm});

	// The four rotors' shaft power kappa_t T w over the drive efficiency, drawn at V = V_oc - I R.
	const double w = rpm * kRpmToRadS;
	const double thrust_n = params.vehicle.thrust_coefficient_n_rpm2 * rpm * rpm;
	const double power_w = 4.0 * params.vehicle.yaw_torque_coefficient_m * thrust_n * w / params.effects.drive_efficiency;
	const double r_ohm = params.effects.battery.resistance_ohm;
	const double current_a = (v_oc - std::sqrt(v_oc * v_oc - 4.0 * r_ohm * power_w)) / (2.0 * r_ohm);
	EXPECT_NEAR(plant.battery().current_a(), current_a, 1e-6);
	EXPECT_NEAR(plant.battery().voltage_v(), v_oc - current_a * r_ohm, 1e-6);
	EXPECT_NEAR(current_a, 17.0, 2.0) << "a 5-inch quad hovers on about 15-20 A";
	EXPECT_LT(plant.battery().state_of_charge(), 0.5);

	// The next step limits every motor to rpm_max V / V_ref: flat out, it settles there.
	const double voltage_v = plant.battery().voltage_v();
	plant.step(kDt, {rpm, rpm, rpm, rpm});

	for (int i = 0; i < 4; i++) {
		EXPECT_NEAR(plant.motor(i).rpm_max_effective(), params.vehicle.rpm_max * voltage_v / params.effects.battery_reference_v, 1e-9);
	}

	const double full = 2.0 * params.vehicle.rpm_max;

	for (int k = 0; k < 500; k++) {
		plant.step(kDt, {full, full, full, full});
	}

	const double ratio = plant.motor(0).speed_rpm() / params.vehicle.rpm_max;
	EXPECT_NEAR(ratio, plant.battery().voltage_v() / params.effects.battery_reference_v, 1e-3);
	EXPECT_LT(plant.battery().voltage_v(), voltage_v) << "more current, more sag";
	EXPECT_LT(ratio, 1.0);
}

TEST(BatterySag, ZeroResistanceIsAnIdealSupply)
{
	PlantParams params = with_effects();
	params.effects.battery.resistance_ohm = 0.0;
	QuadrotorPlant plant(params);
	EXPECT_FALSE(plant.battery_modelled());
	plant.reset(flying(Eigen::Vector3d::Zero()), false);
	const double full = 2.0 * params.vehicle.rpm_max;

	for (int k = 0; k < 500; k++) {
		plant.step(kDt, {full, full, full, full});
	}

	EXPECT_EQ(plant.motor(0).rpm_max_effective(), params.vehicle.rpm_max);
	EXPECT_NEAR(plant.motor(0).speed_rpm(), params.vehicle.rpm_max, 1.0);
}

/// Amplitude of the component at `frequency_hz` of a signal sampled every dt_s.
double amplitude_at(const std::vector<double> &x, double dt_s, double frequency_hz)
{
	std::complex<double> sum{0.0, 0.0};

	for (size_t k = 0; k < x.size(); k++) {
		sum += x[k] * std::exp(std::complex<double>(0.0, -2.0 * M_PI * frequency_hz * dt_s * static_cast<double>(k)));
	}

	return 2.0 * std::abs(sum) / static_cast<double>(x.size());
}

TEST(RotorVibration, AccelSpectrumPeaksAtTheRotorAndBladePassFrequencies)
{
	PlantParams params;
	QuadrotorPlant plant(params);
	plant.reset(RigidBodyState{}, true);  // resting: the accelerometer feels gravity and the vibration
	plant.motor(2).set_speed_rpm(15000);   // 250 Hz, spinning about -z_B
	ImuParams imu_params;
	imu_params.noise = false;
	imu_params.rotor_vibration = true;
	ImuModel imu(imu_params);

	// 1 s at 10 kHz: whole periods of 250 Hz and 750 Hz, so no leakage from gravity.
	const double dt_s = 1e-4;
	std::vector<double> x, y, z;

	for (int k = 0; k < 10000; k++) {
		const rfa::sim::ImuSample sample = imu.sample(plant, dt_s);
		x.push_back(sample.accel_m_s2.x());
		y.push_back(sample.accel_m_s2.y());
		z.push_back(sample.accel_m_s2.z());
	}

	const double w = 15000 * kRpmToRadS;
	const double a = imu_params.rotor_vibration_gain * w * w;
	EXPECT_NEAR(amplitude_at(x, dt_s, 250.0), a, 1e-6);
	EXPECT_NEAR(amplitude_at(y, dt_s, 250.0), a, 1e-6);
	EXPECT_NEAR(amplitude_at(z, dt_s, 250.0), 0.5 * a, 1e-6);
	EXPECT_NEAR(amplitude_at(x, dt_s, 750.0), 0.5 * a, 1e-6) << "blade pass, 3 blades";
	EXPECT_NEAR(amplitude_at(z, dt_s, 0.0) / 2.0, params.gravity_m_s2, 1e-9) << "the mean is still gravity";

	double peak_hz = 0.0;
	double peak = 0.0;

	for (double f = 10.0; f <= 2000.0; f += 10.0) {
		const double amplitude = amplitude_at(x, dt_s, f);

		if (amplitude > peak) {
			peak = amplitude;
			peak_hz = f;
		}
	}

	EXPECT_EQ(peak_hz, 250.0);

	// The default gain: one rotor at hover speed shakes the IMU by about 1 m/s^2.
	const double hover_w = hover_rpm(params) * kRpmToRadS;
	EXPECT_NEAR(imu_params.rotor_vibration_gain * hover_w * hover_w, 1.0, 0.01);

	// The direction of rotation: rotor 2 spins about -z_B, so y leads x by -90 deg.
	std::complex<double> sx{0.0, 0.0};
	std::complex<double> sy{0.0, 0.0};

	for (size_t k = 0; k < x.size(); k++) {
		const std::complex<double> e = std::exp(std::complex<double>(0.0, -2.0 * M_PI * 250.0 * dt_s * static_cast<double>(k)));
		sx += x[k] * e;
		sy += y[k] * e;
	}

	EXPECT_NEAR(std::arg(sy / sx), M_PI / 2.0 * RotorGeometry::kYawSign[2], 1e-6);
}

TEST(RotorVibration, OffLeavesTheSamplesAsTheyWere)
{
	PlantParams params;
	QuadrotorPlant plant(params);
	plant.reset(RigidBodyState{}, true);
	plant.motor(0).set_speed_rpm(15000);
	ImuParams off;
	off.noise = false;
	ImuParams off_but_tuned = off;
	off_but_tuned.rotor_vibration_gain = 1e-3;
	off_but_tuned.propeller_blades = 5;
	ImuModel a(off);
	ImuModel b(off_but_tuned);

	for (int k = 0; k < 100; k++) {
		const rfa::sim::ImuSample sa = a.sample(plant, 0.003);
		const rfa::sim::ImuSample sb = b.sample(plant, 0.003);
		ASSERT_EQ(sa.accel_m_s2, sb.accel_m_s2);
		ASSERT_EQ(sa.accel_m_s2, Eigen::Vector3d(0.0, 0.0, params.gravity_m_s2));
	}
}

TEST(UnmodelledEffects, DisabledTheyChangeNoBitOfTheFlight)
{
	// Every effect turned up, but not enabled: the same flight as the default plant, to the bit.
	PlantParams model;
	PlantParams tuned = model;
	tuned.effects.rotor_drag_n_s2_m = 1e-3;
	tuned.effects.inflow_n_s2_m = 1e-3;
	tuned.effects.gear_height_m = 0.0;
	tuned.effects.battery.resistance_ohm = 0.5;
	tuned.effects.battery.initial_soc = 0.1;
	ASSERT_FALSE(tuned.effects.enabled);
	QuadrotorPlant a(model);
	QuadrotorPlant b(tuned);
	double highest_m = 0.0;
	a.set_wind({{1.0, 2.0, 0.0}, 0.5, 1.0}, 3);
	b.set_wind({{1.0, 2.0, 0.0}, 0.5, 1.0}, 3);
	a.reset(RigidBodyState{}, true);
	b.reset(RigidBodyState{}, true);
	EXPECT_FALSE(b.battery_modelled());
	const double rpm = hover_rpm(model);

	for (int k = 0; k < 5000; k++) {
		const double t = k * kDt;
		const std::array<double, 4> setpoints{1.05 * rpm + 500 * std::sin(5 * t), 1.05 * rpm, 1.05 * rpm - 300 * std::sin(3 * t),
						      k > 3000 ? 2.0 * model.vehicle.rpm_max : rpm};
		a.step(kDt, setpoints);
		b.step(kDt, setpoints);
		ASSERT_EQ(a.state().position_m, b.state().position_m) << k;
		ASSERT_EQ(a.state().velocity_m_s, b.state().velocity_m_s) << k;
		ASSERT_EQ(a.state().attitude.coeffs(), b.state().attitude.coeffs()) << k;
		ASSERT_EQ(a.state().angular_velocity_rad_s, b.state().angular_velocity_rad_s) << k;
		ASSERT_EQ(a.acceleration_m_s2(), b.acceleration_m_s2()) << k;
		ASSERT_EQ(a.motor(3).speed_rpm(), b.motor(3).speed_rpm()) << k;
		highest_m = std::max(highest_m, a.state().position_m.z());
	}

	EXPECT_EQ(b.motor(3).rpm_max_effective(), model.vehicle.rpm_max);
	EXPECT_GT(highest_m, 0.1) << "it took off (open loop, so it tumbled)";
	EXPECT_EQ(a.contact(), b.contact());
}

TEST(UnmodelledEffects, DisabledTheHoverEquilibriumIsTheModels)
{
	// Eq. (1) at rest in the air: k_n w^2 per rotor carries m g / 4, no effect adds or takes thrust.
	PlantParams params;
	params.effects.gear_height_m = 0.0;
	QuadrotorPlant plant(params);
	plant.reset(flying(Eigen::Vector3d::Zero()), false);
	const double rpm = hover_rpm(params);
	spin(plant, {rpm, rpm, rpm, rpm});
	const QuadrotorPlant::Derivative d = plant.derivative(plant.state(), motor_thrusts(plant), Eigen::Vector3d::Zero(),
					     Eigen::Vector3d::Zero());
	EXPECT_NEAR(d.acceleration.norm(), 0.0, 1e-12);
	EXPECT_EQ(d.angular_acceleration, Eigen::Vector3d::Zero());

	// Enabled, far from any ground and at rest in still air, the effects add nothing either.
	params.effects.enabled = true;
	params.ground = false;
	QuadrotorPlant real(params);
	real.reset(flying(Eigen::Vector3d::Zero()), false);
	spin(real, {rpm, rpm, rpm, rpm});
	const QuadrotorPlant::Derivative e = real.derivative(real.state(), motor_thrusts(real), Eigen::Vector3d::Zero(),
					     Eigen::Vector3d::Zero());
	EXPECT_NEAR(e.acceleration.norm(), 0.0, 1e-12);
}

}  // namespace
