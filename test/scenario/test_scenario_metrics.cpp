// SPDX-License-Identifier: MIT
// The scenario metrics of DESIGN.md section 11 on synthetic samples.
#include <gtest/gtest.h>

#include <cmath>

#include <metrics/ScenarioMetrics.hpp>

namespace
{

using rfa::scenario::ScenarioMetrics;

TEST(ScenarioMetrics, RmseIsTheStandardOneOverTheWindowOnly)
{
	ScenarioMetrics m;
	m.sample(0.0, {0, 0, 1}, {0, 0, 2}, 0.0);  // outside the window: ignored
	m.start_window("w");
	m.sample(1.0, {0.3, 0, 1}, {0, 0, 1}, 0.0);
	m.sample(2.0, {0, 0.4, 1}, {0, 0, 1}, 0.0);
	m.stop_window();
	m.sample(3.0, {5, 0, 1}, {0, 0, 1}, 0.0);  // after the window: ignored
	EXPECT_NEAR(m.rmse_m(), std::sqrt((0.09 + 0.16) / 2), 1e-12);
	EXPECT_NEAR(m.max_error_m(), 0.4, 1e-12);
	ASSERT_EQ(m.windows().size(), 1u);
	EXPECT_EQ(m.windows()[0].name, "w");
	EXPECT_NEAR(m.windows()[0].rmse_m, m.rmse_m(), 1e-12);
}

TEST(ScenarioMetrics, EstimateRmseYawAndDriftCountValidEstimatesOnly)
{
	ScenarioMetrics m;

	// 10 m flown along x; the estimate 3 cm off in y and 1 deg off in heading, one invalid sample.
	for (int k = 0; k <= 100; k++) {
		const Eigen::Vector3d truth(0.1 * k, 0, 1);
		m.sample(0.01 * k, truth, truth, 0.0);
		m.estimate(truth + Eigen::Vector3d(0, 0.03, 0), M_PI - 0.5 * M_PI / 180.0, truth, -M_PI + 0.5 * M_PI / 180.0, true);
	}

	m.estimate({50, 50, 50}, 0.0, {0, 0, 1}, 0.0, false);
	EXPECT_EQ(m.estimate_invalid_samples(), 1u);
	EXPECT_NEAR(m.estimate_rmse_m(), 0.03, 1e-12);
	EXPECT_NEAR(m.estimate_yaw_rmse_deg(), 1.0, 1e-9) << "across +-180 deg";
	EXPECT_NEAR(m.distance_flown_m(), 10.0, 1e-9);
	EXPECT_NEAR(m.drift_percent(), 0.3, 1e-9);
}

TEST(ScenarioMetrics, AfterTheFailureAltitudeSpinAndSuccess)
{
	ScenarioMetrics m;
	m.sample(9.0, {0, 0, 0.2}, {0, 0, 0.2}, 0.0);  // before the failure: not the post-failure minimum
	m.failure({10.0, "propeller", "off", 0});
	m.sample(10.5, {0, 0, 0.6}, {0, 0, 1}, -11.5);
	m.sample(14.0, {2.0, 0, 1}, {0, 0, 1}, 10.0);  // large error, but within the 5 s settling
	m.sample(16.0, {0.5, 0, 1}, {0, 0, 1}, 11.0);
	m.sample(20.0, {0, 0, 0.0}, {0, 0, 0.0}, 0.0, true);  // landing: not a minimum
	EXPECT_NEAR(m.min_altitude_m(), 0.6, 1e-12);
	EXPECT_NEAR(m.altitude_drop_m(), 0.4, 1e-12) << "1.0 m reference, 0.6 m reached; the landing does not count";
	EXPECT_NEAR(m.max_spin_rad_s(), 11.5, 1e-12);
	EXPECT_NEAR(m.max_error_after_settle_m(), 0.5, 1e-12);
	EXPECT_TRUE(m.success());

	m.sample(21.0, {1.5, 0, 1}, {0, 0, 1}, 0.0);
	EXPECT_FALSE(m.success()) << "more than 1 m off after settling";
}

TEST(ScenarioMetrics, AltitudeDropIsMeasuredAgainstTheReference)
{
	ScenarioMetrics m;
	m.sample(1.0, {0, 0, 0.5}, {0, 0, 1.0}, 0.0);  // before any failure: no drop
	EXPECT_EQ(m.altitude_drop_m(), 0.0);
	m.failure({2.0, "motor", "off", 1});
	m.sample(2.5, {0, 0, 1.2}, {0, 0, 1.5}, 0.0);  // a descending reference is no loss: 0.3 below it
	m.sample(3.0, {0, 0, 1.4}, {0, 0, 1.0}, 0.0);  // above the reference: nothing
	EXPECT_NEAR(m.altitude_drop_m(), 0.3, 1e-12);
}

TEST(ScenarioMetrics, ACrashIsNoSuccess)
{
	ScenarioMetrics m;
	m.crash(true);
	EXPECT_TRUE(m.crashed());
	EXPECT_TRUE(m.collided());
	EXPECT_FALSE(m.success());
}

}  // namespace
