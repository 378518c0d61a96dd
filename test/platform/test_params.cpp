// SPDX-License-Identifier: MIT
// The build's generated parameter table, typed access, parameter_update, and the vehicle model.
#include <gtest/gtest.h>

#include <type_traits>

#include <vehicle_model/params/VehicleParams.hpp>
#include <param/param.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/parameter_update.hpp>

namespace
{

using params::ParamId;

TEST(Params, GeneratedTableIsSortedAndTyped)
{
	for (size_t i = 1; i < params::kParamCount; i++) {
		EXPECT_LT(std::string(params::kParamTable[i - 1].name), std::string(params::kParamTable[i].name));
	}

	static_assert(std::is_same_v<decltype(rfa::param_get<ParamId::VEH_MASS>()), float>);
	static_assert(std::is_same_v<decltype(rfa::param_get<ParamId::VEH_MOT_POLES>()), int32_t>);
	EXPECT_STREQ(params::info(ParamId::VEH_KN).unit, "N/rpm^2");
	EXPECT_EQ(rfa::param_store().find("VEH_MASS"), static_cast<int>(ParamId::VEH_MASS));
}

TEST(Params, ChangesArePublishedAsParameterUpdate)
{
	rfa::publish_parameter_updates();
	uORB::Subscription<parameter_update_s> sub{topic::parameter_update};
	parameter_update_s update{};
	sub.copy(update);
	const uint32_t before = update.instance;

	ASSERT_TRUE(rfa::param_store().set("VEH_MASS", "1.3").ok);
	ASSERT_TRUE(sub.update(update));
	EXPECT_EQ(update.instance, before + 1);
	EXPECT_EQ(update.changed_count, 1u);
	EXPECT_EQ(update.custom_count, 1u);
	EXPECT_FLOAT_EQ(rfa::param_get<ParamId::VEH_MASS>(), 1.3f);

	EXPECT_FALSE(rfa::param_store().set("VEH_MASS", "abc").ok);
	EXPECT_FALSE(sub.updated()) << "a rejected set publishes nothing";
	rfa::param_store().reset("");
	ASSERT_TRUE(sub.update(update));
	EXPECT_EQ(update.custom_count, 0u);
}

TEST(VehicleModel, DefaultAirframeIsValidAndMatchesTheDesign)
{
	const rfa::VehicleModel model = rfa::vehicle_model_from_params();
	std::string reason;
	EXPECT_TRUE(model.valid(&reason)) << reason;
	EXPECT_NEAR(model.max_rotor_thrust_n(), 8.81f, 0.01f) << "DESIGN.md: 25 000 rpm -> 8.81 N";
	// The steady post-failure spin kappa_t m0 g / k_dpsi is the paper's 11 rad/s.
	EXPECT_NEAR(model.yaw_torque_coefficient_m * model.mass_kg * 9.81f / model.yaw_damping_n_m_s, 11.0f, 0.05f);
}

TEST(VehicleModel, InvalidModelsSayWhy)
{
	rfa::VehicleModel model;
	std::string reason;
	model.rpm_idle = model.rpm_max;
	EXPECT_FALSE(model.valid(&reason));
	EXPECT_NE(reason.find("idle"), std::string::npos);

	model = {};
	model.inertia_zz_kg_m2 = 1.f;
	EXPECT_FALSE(model.valid(&reason));
	EXPECT_NE(reason.find("triangle"), std::string::npos);

	model = {};
	model.mass_kg = std::numeric_limits<float>::quiet_NaN();
	EXPECT_FALSE(model.valid(&reason));

	model = {};
	model.mass_kg = 4.f;  // 4 x 8.81 N < 39 N
	EXPECT_FALSE(model.valid(&reason));
}

}  // namespace
