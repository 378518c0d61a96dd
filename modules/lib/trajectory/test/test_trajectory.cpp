// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <trajectory/ReferenceCurves.hpp>

namespace
{

using namespace rfa::trajectory;

TEST(Trajectory, WindowFitsTheCurveWithItsDerivatives)
{
	const LemniscateCurve curve({0, 0, 1}, 3.0, 1.5, 0.5, 2.0, 0.0);
	const PolynomialTrajectory window = fit_window(curve, 5.0, 1000000);
	ASSERT_TRUE(window.valid());

	for (double t = 0.0; t < 4.0; t += 0.013) {
		const FlatState expected = curve.at(5.0 + t);
		const FlatState got = window.evaluate(1000000 + static_cast<uint64_t>(t * 1e6));
		ASSERT_LT((got.position - expected.position).norm(), 1e-5) << t;
		ASSERT_LT((got.velocity - expected.velocity).norm(), 1e-4) << t;
		ASSERT_LT((got.acceleration - expected.acceleration).norm(), 1e-3) << t;
	}
}

TEST(Trajectory, LemniscateHasThePaperSizeAndSpeed)
{
	const LemniscateCurve curve({0, 0, 1}, 3.0, 1.5, 0.5, 1.0, 0.0, 1.0);
	Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = -low;
	double peak_speed = 0.0;

	for (double t = 0.0; t <= curve.duration_s(); t += 0.01) {
		const FlatState s = curve.at(t);
		low = low.cwiseMin(s.position);
		high = high.cwiseMax(s.position);
		peak_speed = std::max(peak_speed, s.velocity.norm());
	}

	EXPECT_NEAR(high.x() - low.x(), 6.0, 0.01);
	EXPECT_NEAR(high.y() - low.y(), 3.0, 0.01);
	EXPECT_NEAR(high.z() - low.z(), 1.0, 0.01);
	EXPECT_NEAR(peak_speed, 1.0, 0.01);
	EXPECT_LT(curve.at(0).velocity.norm(), 1e-3) << "starts from rest";
	EXPECT_LT((curve.at(curve.duration_s()).position - Eigen::Vector3d(0, 0, 1)).norm(), 1e-6) << "ends at the centre";
}

TEST(Trajectory, RestToRestReachesTheTargetAtTheSpeedLimit)
{
	const RestToRestCurve curve({0, 0, 0}, {0, 0, 2}, 0.5, 0.0);
	EXPECT_NEAR(curve.duration_s(), 2.1875 * 2 / 0.5, 1e-9);
	double peak = 0.0;

	for (double t = 0; t <= curve.duration_s(); t += 0.001) {
		peak = std::max(peak, curve.at(t).velocity.norm());
	}

	EXPECT_NEAR(peak, 0.5, 1e-3);
	EXPECT_LT((curve.at(curve.duration_s()).position - Eigen::Vector3d(0, 0, 2)).norm(), 1e-12);
}

TEST(Trajectory, EvaluationOutsideTheWindowHolds)
{
	const HoldCurve hold({1, 2, 3}, 0.5);
	const PolynomialTrajectory window = fit_window(hold, 0.0, 5000000, 2, 1.0);
	EXPECT_TRUE(window.evaluate(0).position.isApprox(Eigen::Vector3d(1, 2, 3)));
	EXPECT_TRUE(window.evaluate(99000000).position.isApprox(Eigen::Vector3d(1, 2, 3)));
	EXPECT_EQ(window.evaluate(99000000).velocity, Eigen::Vector3d::Zero());
	PolynomialTrajectory broken = window;
	broken.duration_s[0] = -1.0;
	EXPECT_FALSE(broken.valid());
}

}  // namespace
