// SPDX-License-Identifier: MIT
// The double-integrator pieces of kinodynamic A*: the quartic solver on known roots, the
// connection's ends, its effort against numerical integration, and the closed-form minimum of
// the time-weighted cost against a brute-force scan over durations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <search/DoubleIntegratorCost.hpp>

namespace
{

using namespace rfa::planner;

std::vector<double> real_roots(double p, double q, double r)
{
	double roots[4];
	const int n = solve_depressed_quartic(p, q, r, roots);
	std::vector<double> v(roots, roots + n);
	std::sort(v.begin(), v.end());
	return v;
}

TEST(DoubleIntegratorCost, QuarticRootsAreFound)
{
	// (t - 1)(t + 2)(t - 3)(t + 2): the roots sum to zero, so there is no cubic term.
	// = t^4 - 9 t^2 - 4 t + 12
	auto roots = real_roots(-9.0, -4.0, 12.0);
	ASSERT_EQ(roots.size(), 4u);
	EXPECT_NEAR(roots[0], -2.0, 1e-6);
	EXPECT_NEAR(roots[1], -2.0, 1e-6);
	EXPECT_NEAR(roots[2], 1.0, 1e-9);
	EXPECT_NEAR(roots[3], 3.0, 1e-9);

	// (t^2 + 1)(t - 0.5)(t + 0.5) = t^4 + 0.75 t^2 - 0.25: biquadratic, two real roots.
	roots = real_roots(0.75, 0.0, -0.25);
	ASSERT_EQ(roots.size(), 2u);
	EXPECT_NEAR(roots[0], -0.5, 1e-12);
	EXPECT_NEAR(roots[1], 0.5, 1e-12);

	// Random quartics with two chosen real roots a, b and a complex pair: every chosen root found.
	std::mt19937 rng(2);
	std::uniform_real_distribution<double> u(-5.0, 5.0);

	for (int i = 0; i < 200; i++) {
		const double a = u(rng);
		const double b = u(rng);
		const double im = 0.1 + std::abs(u(rng));
		const double re = -0.5 * (a + b);  // roots sum to zero
		// (t - a)(t - b)(t^2 - 2 re t + re^2 + im^2)
		const double s = -(a + b);
		const double pr = a * b;
		const double c1 = -2.0 * re;
		const double c0 = re * re + im * im;
		const double p = c0 + s * c1 + pr;
		const double q = s * c0 + pr * c1;
		const double r = pr * c0;
		const auto found = real_roots(p, q, r);

		for (const double root : {a, b}) {
			double nearest = 1e9;

			for (const double f : found) {
				nearest = std::min(nearest, std::abs(f - root));
			}

			EXPECT_LT(nearest, 1e-6 * (1.0 + std::abs(root))) << "quartic " << i << " root " << root;
		}
	}
}

TEST(DoubleIntegratorCost, TheConnectionJoinsTheStatesWithTheEffortOfItsIntegral)
{
	std::mt19937 rng(4);
	std::uniform_real_distribution<double> u(-2.0, 2.0);

	for (int i = 0; i < 50; i++) {
		const Eigen::Vector3d p0(u(rng), u(rng), u(rng));
		const Eigen::Vector3d v0(u(rng), u(rng), u(rng));
		const Eigen::Vector3d p1(u(rng), u(rng), u(rng));
		const Eigen::Vector3d v1(u(rng), u(rng), u(rng));
		const double t = 0.5 + std::abs(u(rng));
		const CubicSegment s = connect_states(p0, v0, p1, v1, t);
		EXPECT_LT((s.position(0.0) - p0).norm(), 1e-12);
		EXPECT_LT((s.velocity(0.0) - v0).norm(), 1e-12);
		EXPECT_LT((s.position(t) - p1).norm(), 1e-9);
		EXPECT_LT((s.velocity(t) - v1).norm(), 1e-9);

		// Simpson's rule is exact for the square of a linear acceleration.
		const double effort = t / 6.0 * (s.acceleration(0.0).squaredNorm() + 4.0 * s.acceleration(0.5 * t).squaredNorm()
						  + s.acceleration(t).squaredNorm());
		EXPECT_NEAR(connection_effort(p0, v0, p1, v1, t), effort, 1e-9 * (1.0 + effort));
	}
}

TEST(DoubleIntegratorCost, TheClosedFormMinimumEqualsABruteForceScan)
{
	std::mt19937 rng(6);
	std::uniform_real_distribution<double> u(-3.0, 3.0);

	for (int i = 0; i < 100; i++) {
		const Eigen::Vector3d p0(u(rng), u(rng), u(rng));
		const Eigen::Vector3d v0 = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5;
		const Eigen::Vector3d p1(u(rng), u(rng), u(rng));
		const Eigen::Vector3d v1 = i % 2 ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5);
		const double rho = i % 3 == 0 ? 1.0 : 10.0;
		const double min_duration_s = (p1 - p0).norm() / 2.0;
		const TimedCost closed = min_time_weighted_cost(p0, v0, p1, v1, rho, min_duration_s);

		double best = 1e300;
		double best_t = 0.0;

		for (double t = std::max(min_duration_s, 1e-3); t < 30.0; t += 1e-3) {
			const double cost = connection_effort(p0, v0, p1, v1, t) + rho * t;

			if (cost < best) {
				best = cost;
				best_t = t;
			}
		}

		EXPECT_LE(closed.cost, best + 1e-9 * best) << "case " << i;
		EXPECT_GE(closed.cost, best - 1e-4 * best) << "case " << i;
		EXPECT_NEAR(closed.duration_s, best_t, 0.05 * best_t + 2e-3) << "case " << i;
		EXPECT_GE(closed.duration_s, min_duration_s);
		EXPECT_NEAR(closed.cost, connection_effort(p0, v0, p1, v1, closed.duration_s) + rho * closed.duration_s, 1e-9 * closed.cost);
	}

	// At rest at the goal: nothing to pay.
	const TimedCost zero = min_time_weighted_cost(Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(),
						      Eigen::Vector3d::Zero(), 10.0, 0.0);
	EXPECT_EQ(zero.cost, 0.0);
	EXPECT_EQ(zero.duration_s, 0.0);
}

}  // namespace
