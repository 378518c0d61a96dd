// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <string>

#include <vehicle_model/RigidBodyParams.hpp>
#include <vehicle_model/RotorGeometry.hpp>

namespace
{

TEST(RotorGeometry, EffectivenessMatrixMatchesThePaper)
{
	rfa::RotorGeometry geometry;
	const double a = 0.063 * std::sqrt(2.0) / 2.0;
	const double k = 0.0107;
	Eigen::Matrix4d expected;
	// Written out from the paper's Eq. (4).
	expected << 1, 1, 1, 1,
		 -a, a, a, -a,
		 -a, a, -a, a,
		 -k, -k, k, k;
	EXPECT_TRUE(rfa::effectiveness_matrix(geometry).isApprox(expected, 1e-12)) << rfa::effectiveness_matrix(geometry);
}

TEST(RotorGeometry, OppositeRotorsMirror)
{
	rfa::RotorGeometry geometry;

	for (int i = 0; i < 4; i++) {
		const int j = rfa::RotorGeometry::kOpposite[i];
		EXPECT_TRUE((geometry.position(i) + geometry.position(j)).isZero(1e-15));
		EXPECT_EQ(rfa::RotorGeometry::kYawSign[i], rfa::RotorGeometry::kYawSign[j]);
	}
}

}  // namespace

TEST(RigidBodyParams, EveryFieldComesFromTheVehicleModel)
{
	rfa::VehicleModel v;
	v.mass_kg = 2.0f;
	v.inertia_xx_kg_m2 = 0.01f;
	v.inertia_yy_kg_m2 = 0.02f;
	v.inertia_zz_kg_m2 = 0.025f;
	v.rotor_distance_m = 0.2f;
	v.yaw_torque_coefficient_m = 0.02f;
	v.yaw_damping_n_m_s = 0.03f;
	v.drag_x_kg_s = 0.1f;
	v.drag_y_kg_s = 0.2f;
	v.drag_z_kg_s = 0.3f;
	v.motor_time_constant_s = 0.05f;
	v.rotor_inertia_kg_m2 = 1e-5;
	v.thrust_coefficient_n_rpm2 = 2e-8f;
	v.rpm_max = 20000.f;
	ASSERT_TRUE(v.valid());

	const rfa::RigidBodyParams p = rfa::rigid_body_params(v);
	EXPECT_TRUE(p.valid());
	EXPECT_DOUBLE_EQ(p.mass_kg, 2.0);
	EXPECT_DOUBLE_EQ(p.inertia_kg_m2.x(), 0.01f);
	EXPECT_DOUBLE_EQ(p.inertia_kg_m2.y(), 0.02f);
	EXPECT_DOUBLE_EQ(p.inertia_kg_m2.z(), 0.025f);
	EXPECT_DOUBLE_EQ(p.rotor_distance_m, 0.2f);
	EXPECT_DOUBLE_EQ(p.yaw_torque_coefficient_m, 0.02f);
	EXPECT_DOUBLE_EQ(p.yaw_damping_n_m_s, 0.03f);
	EXPECT_DOUBLE_EQ(p.drag_kg_s.x(), 0.1f);
	EXPECT_DOUBLE_EQ(p.drag_kg_s.y(), 0.2f);
	EXPECT_DOUBLE_EQ(p.drag_kg_s.z(), 0.3f);
	EXPECT_DOUBLE_EQ(p.motor_time_constant_s, 0.05f);
	EXPECT_DOUBLE_EQ(p.rotor_inertia_kg_m2, 1e-5);
	EXPECT_DOUBLE_EQ(p.thrust_coefficient_n_rpm2, 2e-8f);
	EXPECT_NEAR(p.rotor_thrust_max_n, 2e-8 * 20000.0 * 20000.0, 1e-5) << "k_n rpm_max^2 = 8 N";
	EXPECT_DOUBLE_EQ(p.gravity_m_s2, 9.80665);
}

TEST(VehicleModel, NegativeRotorInertiaIsRefusedWithItsReason)
{
	rfa::VehicleModel v;
	v.rotor_inertia_kg_m2 = -1e-6;
	std::string reason;
	EXPECT_FALSE(v.valid(&reason));
	EXPECT_NE(reason.find("rotor inertia"), std::string::npos) << reason;
}
