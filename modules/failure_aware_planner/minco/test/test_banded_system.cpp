// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include <minco/BandedSystem.hpp>

namespace rfa::planner
{
namespace
{

/// A random diagonally dominant banded matrix, as a BandedSystem and as a dense matrix.
Eigen::MatrixXd fill_random(BandedSystem &system, int n, std::mt19937 &rng)
{
	std::uniform_real_distribution<double> u(-1.0, 1.0);
	system.reset(n);
	Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);

	for (int i = 0; i < n; i++) {
		for (int j = std::max(0, i - system.lower()); j <= std::min(n - 1, i + system.upper()); j++) {
			const double v = i == j ? 20.0 + u(rng) : u(rng);
			system(i, j) = v;
			dense(i, j) = v;
		}
	}

	return dense;
}

TEST(BandedSystem, SolvesAndAdjointSolvesEqualADenseSolve)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-1.0, 1.0);

	for (int n : {1, 6, 13, 48}) {
		BandedSystem system(64, 6, 6);
		const Eigen::MatrixXd dense = fill_random(system, n, rng);
		Eigen::MatrixX3d b = Eigen::MatrixX3d::NullaryExpr(n, 3, [&] { return u(rng); });
		ASSERT_TRUE(system.factorise());

		Eigen::MatrixX3d x = b;
		system.solve(x);
		const Eigen::MatrixX3d expected = dense.fullPivLu().solve(b);
		EXPECT_LT((x - expected).cwiseAbs().maxCoeff(), 1e-12) << "n " << n;

		Eigen::MatrixX3d y = b;
		system.solve_transposed(y);
		const Eigen::MatrixX3d expected_t = dense.transpose().fullPivLu().solve(b);
		EXPECT_LT((y - expected_t).cwiseAbs().maxCoeff(), 1e-12) << "n " << n;
	}
}

TEST(BandedSystem, AZeroPivotIsReported)
{
	BandedSystem system(4, 1, 1);
	system.reset(3);
	system(0, 0) = 1.0;
	system(1, 1) = 0.0;
	system(2, 2) = 1.0;
	EXPECT_FALSE(system.factorise());
}

}  // namespace
}  // namespace rfa::planner
