// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <nmpc/BoxQp.hpp>

namespace
{

using Qp = rfa::nmpc::BoxQp<4>;

TEST(BoxQp, UnconstrainedOptimumWhenInside)
{
	Qp qp;
	Qp::Matrix H = Qp::Matrix::Identity() * 2.0;
	H(0, 1) = H(1, 0) = 0.5;
	const Qp::Vector g(-1, 2, 0.5, -0.2);
	const Qp::Vector lb = Qp::Vector::Constant(-10), ub = Qp::Vector::Constant(10);
	Qp::Vector z = Qp::Vector::Zero();
	const auto status = qp.solve(H, g, lb, ub, z);
	EXPECT_EQ(status.result, Qp::Result::optimal);
	EXPECT_TRUE((H * z + g).isZero(1e-9));
}

TEST(BoxQp, ActiveBoundsMatchTheKktConditions)
{
	Qp qp;
	Qp::Matrix H;
	H << 4, 1, 0, 0, 1, 3, 1, 0, 0, 1, 2, 0.5, 0, 0, 0.5, 1;
	const Qp::Vector g(-8, 6, -1, 3);
	const Qp::Vector lb(0, 0, 0, 0), ub(1, 1, 1, 1);
	Qp::Vector z = Qp::Vector::Constant(0.5);
	const auto status = qp.solve(H, g, lb, ub, z);
	ASSERT_EQ(status.result, Qp::Result::optimal);
	const Qp::Vector gradient = H * z + g;

	for (int i = 0; i < 4; i++) {
		ASSERT_GE(z[i], lb[i] - 1e-12);
		ASSERT_LE(z[i], ub[i] + 1e-12);

		if (z[i] > lb[i] + 1e-9 && z[i] < ub[i] - 1e-9) {
			EXPECT_NEAR(gradient[i], 0.0, 1e-8) << i;

		} else if (z[i] <= lb[i] + 1e-9) {
			EXPECT_GE(gradient[i], -1e-8) << i;

		} else {
			EXPECT_LE(gradient[i], 1e-8) << i;
		}
	}

	EXPECT_GT(status.active, 0);
}

TEST(BoxQp, BadInputIsRefused)
{
	Qp qp;
	Qp::Vector z = Qp::Vector::Zero();
	EXPECT_EQ(qp.solve(-Qp::Matrix::Identity(), Qp::Vector::Ones(), -Qp::Vector::Ones(), Qp::Vector::Ones(), z).result,
		  Qp::Result::not_convex);
	EXPECT_EQ(qp.solve(Qp::Matrix::Identity(), Qp::Vector::Constant(std::nan("")), -Qp::Vector::Ones(), Qp::Vector::Ones(), z).result,
		  Qp::Result::invalid_input);
	EXPECT_EQ(qp.solve(Qp::Matrix::Identity(), Qp::Vector::Ones(), Qp::Vector::Ones(), -Qp::Vector::Ones(), z).result,
		  Qp::Result::invalid_input);
}

}  // namespace
