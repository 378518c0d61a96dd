// SPDX-License-Identifier: MIT
// The relaxed hover on three rotors (vehicle_model/RelaxedHover.hpp): a steady state of the NMPC's model (no angular
// acceleration, the weight carried along the spin axis) for every lost rotor and every direction of
// a torque disturbance, the opposite rotor used where it can hold the torque, the cone where it
// cannot, and "not feasible" where no cone can.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include <nmpc/QuadrotorModel.hpp>
#include <vehicle_model/RelaxedHover.hpp>
#include <vehicle_model/RotorGeometry.hpp>

namespace
{

using namespace rfa::nmpc;
using rfa::RelaxedHover;

struct SteadyState {
	Eigen::Vector3d angular_acceleration_rad_s2;
	double force_along_axis_n;
};

/// The model's derivative in the relaxed hover, the spin axis pointing up.
SteadyState steady_state(const ModelParams &m, const RelaxedHover &hover)
{
	const Eigen::Quaterniond axis_to_up = Eigen::Quaterniond::FromTwoVectors(hover.axis, Eigen::Vector3d::UnitZ());
	std::array<double, kNx> x{};
	x[idx::q] = axis_to_up.w();
	x[idx::q + 1] = axis_to_up.x();
	x[idx::q + 2] = axis_to_up.y();
	x[idx::q + 3] = axis_to_up.z();

	for (int i = 0; i < 3; i++) {
		x[idx::w + i] = hover.rate_rad_s[i];
	}

	std::array<double, 4> thrust{}, rate{};

	for (int i = 0; i < 4; i++) {
		thrust[i] = hover.thrust_n[i];
		x[idx::t + i] = thrust[i];
	}

	const std::array<double, kNx> dx = rigid_body_derivative(x, thrust, rate, m);
	return {{dx[idx::w], dx[idx::w + 1], dx[idx::w + 2]}, hover.thrust_n.sum() * hover.axis.z()};
}

ModelParams model_with_torque(const Eigen::Vector3d &torque_n_m)
{
	ModelParams m;
	m.torque_disturbance_n_m = torque_n_m;
	return m;
}

TEST(RelaxedHover, WithoutDisturbanceThePairCarriesTheWeightAndSpinsAboutBodyZ)
{
	const ModelParams m;
	const double weight = m.mass_kg * m.gravity_m_s2;

	for (int failed = 0; failed < 4; failed++) {
		const RelaxedHover hover = rfa::relaxed_hover(m, m.torque_disturbance_n_m, failed, weight);
		const int opposite = rfa::RotorGeometry::kOpposite[failed];
		EXPECT_TRUE(hover.feasible);
		EXPECT_NEAR(hover.cone_rad, 0.0, 1e-9);
		EXPECT_EQ(hover.thrust_n[failed], 0.0);
		EXPECT_NEAR(hover.thrust_n[opposite], 0.0, 1e-9);

		for (int i = 0; i < 4; i++) {
			if (i != failed && i != opposite) {
				EXPECT_NEAR(hover.thrust_n[i], weight / 2, 1e-6) << "rotor " << i;
			}
		}

		// k_dpsi w_z = kappa_t (T_a + T_b): 11 rad/s, turning against the pair's rotors.
		const double sign = rfa::RotorGeometry::kYawSign[failed < 2 ? 2 : 0];
		EXPECT_NEAR(hover.rate_rad_s.z(), sign * m.yaw_torque_coefficient_m * weight / m.yaw_damping_n_m_s, 1e-6);
		const SteadyState s = steady_state(m, hover);
		EXPECT_LT(s.angular_acceleration_rad_s2.norm(), 1e-6);
	}
}

TEST(RelaxedHover, EveryTorqueDirectionIsASteadyStateOfTheModel)
{
	// 0.015 N m: a centre of gravity 1.3 mm off at this weight, in 16 directions.
	for (int failed = 0; failed < 4; failed++) {
		for (int k = 0; k < 16; k++) {
			const double angle = k * 2.0 * M_PI / 16;
			const ModelParams m = model_with_torque({0.015 * std::cos(angle), 0.015 * std::sin(angle), 0.002});
			const double weight = m.mass_kg * m.gravity_m_s2;
			const RelaxedHover hover = rfa::relaxed_hover(m, m.torque_disturbance_n_m, failed, weight);
			ASSERT_TRUE(hover.feasible) << "rotor " << failed << " direction " << k;
			EXPECT_EQ(hover.thrust_n[failed], 0.0);
			EXPECT_GE(hover.thrust_n.minCoeff(), 0.0);
			EXPECT_LT(hover.cone_rad, 0.35) << "a cone of less than 20 deg for 1.3 mm";
			const SteadyState s = steady_state(m, hover);
			EXPECT_LT(s.angular_acceleration_rad_s2.norm(), 1e-5) << "rotor " << failed << " direction " << k;
			EXPECT_NEAR(s.force_along_axis_n, weight, 1e-6);
			// Either the opposite rotor holds the torque or the cone does, never both.
			const int opposite = rfa::RotorGeometry::kOpposite[failed];
			EXPECT_TRUE(hover.thrust_n[opposite] < 1e-9 || hover.cone_rad < 1e-9);
		}
	}
}

TEST(RelaxedHover, TheOppositeRotorHoldsATorqueOfItsOwnSignWithoutACone)
{
	// Rotor 0 lost: rotor 1 at (-a, a) lifts its side, a torque along (1, 1).
	const ModelParams m = model_with_torque({-0.01, -0.01, 0.0});
	const RelaxedHover hover = rfa::relaxed_hover(m, m.torque_disturbance_n_m, 0, m.mass_kg * m.gravity_m_s2);
	EXPECT_TRUE(hover.feasible);
	EXPECT_NEAR(hover.cone_rad, 0.0, 1e-9);
	// r_d T_1 = |tau| along the line: 0.0141 / 0.063 = 0.22 N.
	EXPECT_NEAR(hover.thrust_n[1], 0.01 * std::sqrt(2.0) / m.rotor_distance_m, 1e-9);
}

TEST(RelaxedHover, AMillimetreTowardsTheLostRotorNeedsAConeOfTenDegrees)
{
	ModelParams m;
	const double weight = m.mass_kg * m.gravity_m_s2;
	// CoG c = 1 mm towards rotor 0 (along (1, -1)): the thrust's torque about it is -c x T z.
	const Eigen::Vector3d cog = 0.001 * Eigen::Vector3d(1, -1, 0).normalized();
	m.torque_disturbance_n_m = -cog.cross(Eigen::Vector3d(0, 0, weight));
	const RelaxedHover hover = rfa::relaxed_hover(m, m.torque_disturbance_n_m, 0, weight);
	EXPECT_TRUE(hover.feasible);
	EXPECT_NEAR(hover.thrust_n[1], 0.0, 1e-12);
	// (I_zz - I_yy) w_z + h_z = 0.0183 - 0.0251 N m s at 11 rad/s: w_xy = 0.0113 / 0.0068 = 1.7 rad/s,
	// a cone of 9 deg (the rotors' momentum, 5 % more thrust and spin on the cone, I_xx != I_yy aside).
	EXPECT_GT(hover.cone_rad * 180 / M_PI, 8.0);
	EXPECT_LT(hover.cone_rad * 180 / M_PI, 11.0);
}

TEST(RelaxedHover, ATorqueNoConeHoldsIsCappedAndReported)
{
	// Rotor 1 lost: its opposite, rotor 0 at (a, -a), adds torque along (-1, -1) only. This disturbance
	// is along (-1, -1) too, 0.071 N m: a centre of gravity 6 mm towards rotor 1, twice what a cone holds.
	const ModelParams m = model_with_torque({-0.05, -0.05, 0.0});
	const RelaxedHover hover = rfa::relaxed_hover(m, m.torque_disturbance_n_m, 1, m.mass_kg * m.gravity_m_s2, 0.5);
	EXPECT_FALSE(hover.feasible);
	EXPECT_NEAR(hover.cone_rad, 0.5, 1e-6);
	EXPECT_TRUE(hover.rate_rad_s.allFinite());
	EXPECT_TRUE(hover.thrust_n.allFinite());
}

TEST(RelaxedHover, BadInputIsNotFeasibleAndChangesNothing)
{
	const ModelParams m;
	EXPECT_FALSE(rfa::relaxed_hover(m, m.torque_disturbance_n_m, -1, 10.0).feasible);
	EXPECT_FALSE(rfa::relaxed_hover(m, m.torque_disturbance_n_m, 4, 10.0).feasible);
	EXPECT_FALSE(rfa::relaxed_hover(m, m.torque_disturbance_n_m, 0, std::nan("")).feasible);
	EXPECT_FALSE(rfa::relaxed_hover(m, m.torque_disturbance_n_m, 0, -1.0).feasible);
	ModelParams no_damping;
	no_damping.yaw_damping_n_m_s = 0.0;
	const RelaxedHover hover = rfa::relaxed_hover(no_damping, no_damping.torque_disturbance_n_m, 0, 11.0);
	EXPECT_FALSE(hover.feasible);
	EXPECT_TRUE(hover.axis.isApprox(Eigen::Vector3d::UnitZ()));
}

}  // namespace
