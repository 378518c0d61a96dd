// SPDX-License-Identifier: MIT
// The filter's manifold and Jacobians against finite differences, and its behaviour on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <lio/ErrorStateKalmanFilter.hpp>
#include <lio/LidarInertialOdometry.hpp>
#include <lio/So3.hpp>

namespace
{

using namespace rfa::lio;

LioState some_state()
{
	LioState x;
	x.position_m = {1.0, -2.0, 1.5};
	x.attitude = so3_exp({0.3, -0.2, 2.0});
	x.velocity_m_s = {0.5, 1.0, -0.2};
	x.gyro_bias_rad_s = {0.01, -0.02, 0.005};
	x.accel_bias_m_s2 = {0.1, 0.05, -0.08};
	x.gravity_m_s2 = so3_exp({0.02, -0.03, 0.0}) * Eigen::Vector3d(0, 0, -9.80665);
	return x;
}

ErrorVector random_error(std::mt19937 &rng, double scale)
{
	std::normal_distribution<double> n(0.0, scale);
	ErrorVector d;

	for (int i = 0; i < index::kSize; i++) {
		d[i] = n(rng);
	}

	return d;
}

TEST(LioState, PlusThenMinusGivesTheErrorBack)
{
	std::mt19937 rng(1);
	const LioState x = some_state();

	for (int k = 0; k < 100; k++) {
		const ErrorVector d = random_error(rng, 0.3);
		const ErrorVector back = x.minus_from(x.plus(d));
		EXPECT_LT((back - d).norm(), 1e-9) << d.transpose();
	}

	const LioState y = x.plus(random_error(rng, 0.3));
	EXPECT_NEAR(y.gravity_m_s2.norm(), 9.80665, 1e-12) << "gravity stays on its sphere";
	EXPECT_LT((y.attitude.transpose() * y.attitude - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(ErrorStateKalmanFilter, PropagationJacobiansMatchFiniteDifferences)
{
	const LioState x = some_state();
	const Eigen::Vector3d gyro(1.0, -0.5, 12.0);  // spinning after a rotor failure
	const Eigen::Vector3d accel(0.8, -0.3, 9.5);
	const double dt = 0.005;
	const auto F = ErrorStateKalmanFilter::state_jacobian(x, gyro, accel, dt);
	const LioState next = ErrorStateKalmanFilter::propagate(x, gyro, accel, dt);
	const double eps = 1e-6;

	for (int k = 0; k < index::kSize; k++) {
		ErrorVector d = ErrorVector::Zero();
		d[k] = eps;
		const ErrorVector plus = next.minus_from(ErrorStateKalmanFilter::propagate(x.plus(d), gyro, accel, dt));
		const ErrorVector minus = next.minus_from(ErrorStateKalmanFilter::propagate(x.plus(-d), gyro, accel, dt));
		const ErrorVector numeric = (plus - minus) / (2 * eps);
		EXPECT_LT((numeric - F.col(k)).norm(), 1e-6 * std::max(1.0, numeric.norm())) << "column " << k << "\n"
											   << numeric.transpose() << "\n"
											   << F.col(k).transpose();
	}

	const auto G = ErrorStateKalmanFilter::noise_jacobian(x, gyro, dt);

	for (int k = 0; k < 6; k++) {
		Eigen::Vector3d dg = Eigen::Vector3d::Zero(), da = Eigen::Vector3d::Zero();
		(k < 3 ? dg : da)[k % 3] = eps;
		const ErrorVector plus = next.minus_from(ErrorStateKalmanFilter::propagate(x, gyro + dg, accel + da, dt));
		const ErrorVector minus = next.minus_from(ErrorStateKalmanFilter::propagate(x, gyro - dg, accel - da, dt));
		const ErrorVector numeric = (plus - minus) / (2 * eps);
		EXPECT_LT((numeric - G.col(k)).norm(), 1e-6) << "noise column " << k;
	}
}

TEST(ErrorStateKalmanFilter, PointToPlaneJacobianMatchesFiniteDifferences)
{
	const LioState x = some_state();
	const Eigen::Vector3d body(3.0, -1.5, 0.7);
	const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
	const double offset = -1.2;
	const auto H = point_to_plane_jacobian(x, body, normal);
	const double eps = 1e-6;

	for (int k = 0; k < 6; k++) {
		ErrorVector d = ErrorVector::Zero();
		d[k] = eps;
		const double numeric = (point_to_plane_residual(x.plus(d), body, normal, offset)
					- point_to_plane_residual(x.plus(-d), body, normal, offset)) / (2 * eps);
		EXPECT_NEAR(numeric, H(0, k), 1e-7) << "column " << k;
	}
}

TEST(ErrorStateKalmanFilter, HoveringStaysPutAndTheCovarianceGrows)
{
	ErrorStateKalmanFilter filter;
	LioState x;
	filter.initialise(x, Covariance::Identity() * 1e-6);
	const Eigen::Vector3d hover(0.0, 0.0, 9.80665);

	for (int k = 0; k < 200; k++) {
		ASSERT_TRUE(filter.predict(Eigen::Vector3d::Zero(), hover, 0.005));
	}

	EXPECT_LT(filter.state().position_m.norm(), 1e-12);
	EXPECT_GT(filter.covariance()(0, 0), 1e-6);
	EXPECT_TRUE(filter.covariance().isApprox(filter.covariance().transpose()));

	const LioState before = filter.state();
	const Covariance covariance = filter.covariance();
	EXPECT_FALSE(filter.predict(Eigen::Vector3d(NAN, 0, 0), hover, 0.005));
	EXPECT_FALSE(filter.predict(Eigen::Vector3d::Zero(), hover, 0.0));
	EXPECT_FALSE(filter.predict(Eigen::Vector3d::Zero(), hover, -0.005));
	EXPECT_EQ(filter.state().position_m, before.position_m);
	EXPECT_EQ(filter.covariance(), covariance);
}

TEST(ErrorStateKalmanFilter, AnUpdateMovesTheStateByTheMeasurementsWeight)
{
	// A direct position measurement z = p_true (H = [I 0]), iterated: the Kalman gain's answer.
	ErrorStateKalmanFilter filter;
	Covariance P = Covariance::Identity() * 0.01;
	filter.initialise(LioState{}, P);
	const Eigen::Vector3d truth(0.3, -0.2, 0.1);
	const double sigma2 = 0.01;

	filter.begin_update();

	for (int j = 0; j < 3; j++) {
		ErrorStateKalmanFilter::Matrix6d information = ErrorStateKalmanFilter::Matrix6d::Zero();
		information.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() / sigma2;
		ErrorStateKalmanFilter::Vector6d vector = ErrorStateKalmanFilter::Vector6d::Zero();
		vector.head<3>() = (truth - filter.state().position_m) / sigma2;
		filter.iterate(information, vector);
	}

	filter.end_update();
	// Equal prior and measurement variances: halfway, with half the variance.
	EXPECT_LT((filter.state().position_m - 0.5 * truth).norm(), 1e-9);
	EXPECT_NEAR(filter.covariance()(0, 0), 0.005, 1e-9);
	EXPECT_NEAR(filter.covariance()(6, 6), 0.01, 1e-9) << "velocity is not observed";
}

}  // namespace
