// SPDX-License-Identifier: MIT
// MINCO (s = 3): the trajectory it makes, and its gradients against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <minco/MincoJerk.hpp>
#include <minco/TimeMap.hpp>

namespace rfa::planner
{
namespace
{

struct Problem {
	BoundaryState head, tail;
	Eigen::Matrix3Xd waypoints;
	std::vector<double> durations_s;
};

Problem random_problem(int pieces, unsigned seed)
{
	std::mt19937 rng(seed);
	std::uniform_real_distribution<double> u(-1.0, 1.0);
	std::uniform_real_distribution<double> t(0.4, 1.6);
	Problem p;
	p.head.position_m = Eigen::Vector3d(u(rng), u(rng), 1.0);
	p.head.velocity_m_s = Eigen::Vector3d(u(rng), u(rng), 0.2 * u(rng));
	p.head.acceleration_m_s2 = Eigen::Vector3d(u(rng), u(rng), u(rng));
	p.tail.position_m = Eigen::Vector3d(5.0 + u(rng), u(rng), 1.5);
	p.waypoints.resize(3, pieces - 1);

	for (int i = 0; i < pieces - 1; i++) {
		p.waypoints.col(i) = Eigen::Vector3d(5.0 * (i + 1) / pieces + 0.3 * u(rng), u(rng), 1.0 + 0.3 * u(rng));
	}

	for (int i = 0; i < pieces; i++) {
		p.durations_s.push_back(t(rng));
	}

	return p;
}

TEST(Minco, OnePieceRestToRestIsTheMinimumJerkPolynomial)
{
	MincoJerk minco(4);
	BoundaryState head, tail;
	head.position_m = Eigen::Vector3d(1.0, -2.0, 0.5);
	tail.position_m = Eigen::Vector3d(4.0, 2.0, 1.5);
	const double duration = 2.5;
	ASSERT_TRUE(minco.generate(head, tail, Eigen::Matrix3Xd(3, 0), std::vector<double>{duration}));
	const Eigen::Vector3d delta = tail.position_m - head.position_m;

	for (double t = 0.0; t <= duration; t += 0.25) {
		const double s = t / duration;
		const Eigen::Vector3d expected = head.position_m + delta * (10.0 * std::pow(s, 3) - 15.0 * std::pow(s, 4) + 6.0 * std::pow(s, 5));
		EXPECT_LT((minco.derivative(0, t, 0) - expected).norm(), 1e-12);
	}

	// The integral of |jerk|^2 of that polynomial: 720 |delta|^2 / T^5.
	EXPECT_NEAR(minco.jerk_energy(), 720.0 * delta.squaredNorm() / std::pow(duration, 5), 1e-10);
}

TEST(Minco, PassesItsWaypointsKeepsItsEndsAndIsContinuousUpToSnap)
{
	const int pieces = 6;
	const Problem p = random_problem(pieces, 3);
	MincoJerk minco(8);
	ASSERT_TRUE(minco.generate(p.head, p.tail, p.waypoints, p.durations_s));
	ASSERT_EQ(minco.piece_count(), pieces);

	EXPECT_LT((minco.derivative(0, 0.0, 0) - p.head.position_m).norm(), 1e-10);
	EXPECT_LT((minco.derivative(0, 0.0, 1) - p.head.velocity_m_s).norm(), 1e-10);
	EXPECT_LT((minco.derivative(0, 0.0, 2) - p.head.acceleration_m_s2).norm(), 1e-10);
	const double last = p.durations_s.back();
	EXPECT_LT((minco.derivative(pieces - 1, last, 0) - p.tail.position_m).norm(), 1e-9);
	EXPECT_LT((minco.derivative(pieces - 1, last, 1) - p.tail.velocity_m_s).norm(), 1e-9);
	EXPECT_LT((minco.derivative(pieces - 1, last, 2) - p.tail.acceleration_m_s2).norm(), 1e-9);

	for (int i = 0; i < pieces - 1; i++) {
		const double t = p.durations_s[static_cast<size_t>(i)];
		EXPECT_LT((minco.derivative(i, t, 0) - p.waypoints.col(i)).norm(), 1e-9) << "waypoint " << i;

		for (int order = 0; order <= 4; order++) {
			const double scale = std::max(1.0, minco.derivative(i, t, order).norm());
			EXPECT_LT((minco.derivative(i, t, order) - minco.derivative(i + 1, 0.0, order)).norm(), 1e-9 * scale)
				<< "junction " << i << ", derivative " << order;
		}
	}
}

/// A cost linear in the coefficients, with random weights: its gradient in c is the weights, so
/// the propagation alone is tested.
double linear_cost(const MincoJerk &minco, const Eigen::MatrixX3d &weights)
{
	return minco.coefficients().cwiseProduct(weights).sum();
}

TEST(Minco, PropagatedGradientsMatchFiniteDifferences)
{
	const int pieces = 5;
	Problem p = random_problem(pieces, 11);
	MincoJerk minco(pieces);
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> u(-1.0, 1.0);
	const Eigen::MatrixX3d weights = Eigen::MatrixX3d::NullaryExpr(6 * pieces, 3, [&] { return u(rng); });

	for (bool energy : {false, true}) {
		SCOPED_TRACE(energy ? "jerk energy" : "linear cost");
		auto cost = [&](const Problem &q) {
			EXPECT_TRUE(minco.generate(q.head, q.tail, q.waypoints, q.durations_s));
			return energy ? minco.jerk_energy() : linear_cost(minco, weights);
		};

		ASSERT_TRUE(minco.generate(p.head, p.tail, p.waypoints, p.durations_s));
		MincoJerk::Coefficients grad_c = energy ? MincoJerk::Coefficients::Zero(6 * pieces, 3) : MincoJerk::Coefficients(weights);
		std::vector<double> grad_t(pieces, 0.0);

		if (energy) {
			minco.add_jerk_energy_gradient(grad_c, grad_t);
		}

		Eigen::Matrix3Xd grad_q = Eigen::Matrix3Xd::Constant(3, pieces - 1, std::nan(""));
		minco.propagate_gradient(grad_c, grad_t, grad_q);
		const double h = 1e-6;

		for (int i = 0; i < pieces - 1; i++) {
			for (int k = 0; k < 3; k++) {
				Problem plus = p, minus = p;
				plus.waypoints(k, i) += h;
				minus.waypoints(k, i) -= h;
				const double fd = (cost(plus) - cost(minus)) / (2.0 * h);
				EXPECT_NEAR(grad_q(k, i), fd, 1e-5 * std::max(1.0, std::abs(fd))) << "q " << i << " axis " << k;
			}
		}

		for (int i = 0; i < pieces; i++) {
			Problem plus = p, minus = p;
			plus.durations_s[static_cast<size_t>(i)] += h;
			minus.durations_s[static_cast<size_t>(i)] -= h;
			const double fd = (cost(plus) - cost(minus)) / (2.0 * h);
			EXPECT_NEAR(grad_t[static_cast<size_t>(i)], fd, 1e-5 * std::max(1.0, std::abs(fd))) << "T " << i;
		}
	}
}

TEST(Minco, BadInputsAreRefused)
{
	MincoJerk minco(3);
	const Problem p = random_problem(3, 1);
	EXPECT_TRUE(minco.generate(p.head, p.tail, p.waypoints, p.durations_s));
	EXPECT_FALSE(minco.generate(p.head, p.tail, p.waypoints, std::vector<double>{1.0, 0.0, 1.0}));
	EXPECT_FALSE(minco.generate(p.head, p.tail, p.waypoints, std::vector<double>{1.0, -1.0, 1.0}));
	EXPECT_FALSE(minco.generate(p.head, p.tail, p.waypoints, std::vector<double>{1.0, std::nan(""), 1.0}));
	EXPECT_FALSE(minco.generate(p.head, p.tail, p.waypoints, std::vector<double>{1.0, 1.0}));  // sizes
	const Problem four = random_problem(4, 1);
	EXPECT_FALSE(minco.generate(four.head, four.tail, four.waypoints, four.durations_s));  // beyond capacity
	Problem nan = p;
	nan.waypoints(1, 0) = std::nan("");
	EXPECT_FALSE(minco.generate(nan.head, nan.tail, nan.waypoints, nan.durations_s));
	EXPECT_EQ(minco.piece_count(), 0);
}

TEST(TimeMap, PositiveInvertibleAndItsDerivativeIsRight)
{
	for (double tau = -6.0; tau <= 6.0; tau += 0.37) {
		const double t = duration_from_real(tau);
		EXPECT_GT(t, 0.0);
		EXPECT_NEAR(real_from_duration(t), tau, 1e-9);
		const double h = 1e-6;
		EXPECT_NEAR(duration_derivative(tau), (duration_from_real(tau + h) - duration_from_real(tau - h)) / (2.0 * h), 1e-6);
	}

	EXPECT_DOUBLE_EQ(duration_from_real(0.0), 1.0);
	EXPECT_DOUBLE_EQ(duration_derivative(0.0), 1.0);
}

}  // namespace
}  // namespace rfa::planner
