// SPDX-License-Identifier: MIT
// The UnifP baseline flying the simulated plant: it holds a hover, and it keeps flying (spinning)
// after a propeller loss it is never told about.
#include <gtest/gtest.h>

#include <cmath>

#include <ftc/PassiveController.hpp>
#include <test_helpers/SimulatedPlant.hpp>

namespace
{

using namespace rfa::ftc;

constexpr double kKn = 1.41e-8;

struct Flight {
	Flight()
	{
		rfa::sim::PlantParams params;
		params.ground = false;
		plant.set_params(params);
		rfa::sim::RigidBodyState start;
		start.position_m = {0, 0, 2};
		plant.reset(start, false);

		for (int i = 0; i < 4; i++) {
			plant.motor(i).set_speed_rpm(14142.0);
		}

		EXPECT_TRUE(controller.configure(PassiveParams{}, 200.0));
		alpha_filter.configure(200.0, 30.0);
		force_filter.configure(200.0, 30.0);
		alpha_filter.reset(Eigen::Vector3d::Zero());
		force_filter.reset(Eigen::Vector3d(0, 0, 9.80665));
	}

	/// Flies `seconds`; returns the largest distance from the hover point.
	double fly(double seconds)
	{
		double worst = 0.0;

		for (int tick = 0; tick < seconds * 200; tick++) {
			const auto &s = plant.state();
			PassiveInput in;
			in.position_m = s.position_m;
			in.velocity_m_s = s.velocity_m_s;
			in.attitude << s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z();
			in.angular_velocity_rad_s = s.angular_velocity_rad_s;
			in.angular_acceleration_rad_s2 = alpha_filter.apply(plant.angular_acceleration_rad_s2());
			const Eigen::Matrix3d R = s.attitude.toRotationMatrix();
			in.specific_force_m_s2 = force_filter.apply(R.transpose() * (plant.acceleration_m_s2() + Eigen::Vector3d(0, 0, 9.80665)));

			for (int i = 0; i < 4; i++) {
				in.measured_thrust_n[i] = kKn * plant.motor(i).speed_rpm() * plant.motor(i).speed_rpm();
			}

			in.reference_position_m = {0, 0, 2};
			const Eigen::Vector4d thrust = controller.update(in);
			std::array<double, 4> rpm;

			for (int i = 0; i < 4; i++) {
				rpm[i] = std::clamp(std::sqrt(thrust[i] / kKn), 1500.0, 25000.0);
			}

			for (int k = 0; k < 5; k++) {
				plant.step(0.001, rpm);
			}

			worst = std::max(worst, (plant.state().position_m - Eigen::Vector3d(0, 0, 2)).norm());
		}

		return worst;
	}

	rfa::sim::QuadrotorPlant plant;
	PassiveController controller;
	rfa::filters::LowPassFilter2p alpha_filter, force_filter;
};

TEST(PassiveController, HoldsAHover)
{
	Flight flight;
	EXPECT_LT(flight.fly(5.0), 0.05);
	EXPECT_LT(std::abs(flight.plant.state().angular_velocity_rad_s.z()), 0.5) << "no spin with four rotors";
}

TEST(PassiveController, KeepsFlyingAfterAnUnannouncedPropellerLoss)
{
	for (int rotor = 0; rotor < 4; rotor++) {
		Flight flight;
		flight.fly(1.0);
		flight.plant.motor(rotor).remove_propeller();
		// Passive: a large transient while the incremental loops take up the lost torque, then
		// back on the spot.
		EXPECT_LT(flight.fly(3.0), 2.0) << "rotor " << rotor;
		const double settled = flight.fly(3.0);
		EXPECT_LT(settled, 0.5) << "rotor " << rotor;
		EXPECT_GT(std::abs(flight.plant.state().angular_velocity_rad_s.z()), 5.0) << "yaw is left to spin";
	}
}

}  // namespace
