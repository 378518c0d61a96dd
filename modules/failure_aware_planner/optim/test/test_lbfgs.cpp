// SPDX-License-Identifier: MIT
// Both L-BFGS back ends on problems with known minima: smooth, badly scaled, and with the hinge
// penalties the planner's costs are made of.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <optim/LewisOvertonLbfgs.hpp>
#include <optim/NloptLbfgs.hpp>

namespace rfa::planner
{
namespace
{

/// Rosenbrock's valley in n dimensions, minimum 0 at (1, ..., 1).
class Rosenbrock final : public CostFunction
{
public:
	double evaluate(std::span<const double> x, std::span<double> g) override
	{
		double f = 0.0;
		std::fill(g.begin(), g.end(), 0.0);

		for (size_t i = 0; i + 1 < x.size(); i++) {
			const double a = x[i + 1] - x[i] * x[i];
			const double b = 1.0 - x[i];
			f += 100.0 * a * a + b * b;
			g[i] += -400.0 * a * x[i] - 2.0 * b;
			g[i + 1] += 200.0 * a;
		}

		return f;
	}
};

/// A quadratic pulled away from its minimum by a cubic hinge, as the clearance penalty pulls a
/// trajectory from a wall: min (x - 2)^2 + (y - 1)^2 + w max(x - 1, 0)^3 has a known minimum.
class HingedQuadratic final : public CostFunction
{
public:
	static constexpr double kWeight = 100.0;

	double evaluate(std::span<const double> x, std::span<double> g) override
	{
		const double over = std::max(x[0] - 1.0, 0.0);
		g[0] = 2.0 * (x[0] - 2.0) + 3.0 * kWeight * over * over;
		g[1] = 2.0 * (x[1] - 1.0);
		return (x[0] - 2.0) * (x[0] - 2.0) + (x[1] - 1.0) * (x[1] - 1.0) + kWeight * over * over * over;
	}

	/// 2 (x - 2) + 3 w (x - 1)^2 = 0 with x > 1.
	static double minimum_x()
	{
		const double a = 3.0 * kWeight;  // a u^2 + 2 u - 2 = 0, u = x - 1
		return 1.0 + (-2.0 + std::sqrt(4.0 + 8.0 * a)) / (2.0 * a);
	}
};

/// A squared-norm hinge like the velocity limit: sum (x_i - 3)^2 + w max(|x|^2 - 1, 0). Every
/// path from a start inside the unit ball to the minimum crosses the kink at |x| = 1.
class HingedNorm final : public CostFunction
{
public:
	static constexpr double kWeight = 2.0;  // minimum at x_i = 3 / (1 + w) = 1, outside the ball

	double evaluate(std::span<const double> x, std::span<double> g) override
	{
		double norm2 = 0.0;
		double f = 0.0;

		for (size_t i = 0; i < x.size(); i++) {
			norm2 += x[i] * x[i];
			f += (x[i] - 3.0) * (x[i] - 3.0);
			g[i] = 2.0 * (x[i] - 3.0);
		}

		if (norm2 > 1.0) {
			f += kWeight * (norm2 - 1.0);

			for (size_t i = 0; i < x.size(); i++) {
				g[i] += 2.0 * kWeight * x[i];
			}
		}

		return f;
	}
};

/// NaN beyond x = 5: a cost that stops being usable in part of the space.
class NanBeyond final : public CostFunction
{
public:
	double evaluate(std::span<const double> x, std::span<double> g) override
	{
		g[0] = 2.0 * (x[0] - 4.0);
		return x[0] > 5.0 ? std::numeric_limits<double>::quiet_NaN() : (x[0] - 4.0) * (x[0] - 4.0);
	}
};

struct Backends {
	LewisOvertonLbfgs lewis_overton;
	NloptLbfgs nlopt;
	std::array<Minimizer *, 2> all() { return {&lewis_overton, &nlopt}; }
	Backends(int n, const LbfgsSettings &s = {}) : lewis_overton(n, s), nlopt(n, s) {}
};

TEST(Lbfgs, BothBackEndsFindRosenbrocksMinimum)
{
	for (int n : {2, 10}) {
		LbfgsSettings s;
		s.max_iterations = 2000;
		s.max_evaluations = 5000;
		s.gradient_tolerance = 1e-8;
		s.relative_decrease = 0.0;
		Backends backends(n, s);

		for (Minimizer *m : backends.all()) {
			SCOPED_TRACE(m == backends.all()[0] ? "Lewis-Overton" : "NLopt");
			Rosenbrock cost;
			// The classic start, (-1.2, 1) repeated: from -1.2 everywhere the 10-dimensional valley
			// has a second local minimum near x_0 = -1.
			std::vector<double> x(static_cast<size_t>(n));

			for (size_t i = 0; i < x.size(); i++) {
				x[i] = i % 2 == 0 ? -1.2 : 1.0;
			}

			const MinimizeReport r = m->minimize(cost, x);
			ASSERT_TRUE(r.usable()) << to_string(r.result);
			EXPECT_LT(r.cost, 1e-10) << "n " << n << ", " << to_string(r.result);

			for (double v : x) {
				EXPECT_NEAR(v, 1.0, 1e-4);
			}
		}
	}
}

TEST(Lbfgs, TheHingeMinimumIsFoundByBoth)
{
	Backends backends(2);

	for (Minimizer *m : backends.all()) {
		HingedQuadratic cost;
		std::vector<double> x{-3.0, 5.0};
		const MinimizeReport r = m->minimize(cost, x);
		ASSERT_TRUE(r.usable());
		EXPECT_NEAR(x[0], HingedQuadratic::minimum_x(), 1e-4) << to_string(r.result);
		EXPECT_NEAR(x[1], 1.0, 1e-4);
	}
}

TEST(Lbfgs, ASquaredNormHingeEndsAtTheSameCostWithinOnePercent)
{
	const int n = 4;
	Backends backends(n);
	std::array<double, 2> costs{};

	for (int k = 0; k < 2; k++) {
		HingedNorm cost;
		std::vector<double> x{0.1, -0.2, 0.3, 0.0};
		const MinimizeReport r = backends.all()[static_cast<size_t>(k)]->minimize(cost, x);
		ASSERT_TRUE(r.usable());
		costs[static_cast<size_t>(k)] = r.cost;

		for (double v : x) {
			EXPECT_NEAR(v, 1.0, 1e-3) << "backend " << k << ", " << to_string(r.result);
		}
	}

	// x_i = 1: 4 (1 - 3)^2 + 2 (4 - 1) = 22.
	EXPECT_NEAR(costs[0], 22.0, 1e-6);
	EXPECT_NEAR(costs[1], costs[0], 0.01 * costs[0]);
}

TEST(Lbfgs, BadStartsAndDimensionsAreRefusedAndLeaveXAlone)
{
	Backends backends(3);

	for (Minimizer *m : backends.all()) {
		Rosenbrock cost;
		std::vector<double> nan_start{std::numeric_limits<double>::quiet_NaN(), 0.0};
		EXPECT_EQ(m->minimize(cost, nan_start).result, MinimizeResult::invalid_input);
		EXPECT_TRUE(std::isnan(nan_start[0]));
		std::vector<double> too_large(4, 0.0);
		EXPECT_EQ(m->minimize(cost, too_large).result, MinimizeResult::invalid_input);
		EXPECT_EQ(too_large, std::vector<double>(4, 0.0));
		std::vector<double> empty;
		EXPECT_EQ(m->minimize(cost, empty).result, MinimizeResult::invalid_input);
	}
}

TEST(Lbfgs, ACostThatTurnsNanIsStepBackFromNotReturned)
{
	Backends backends(1);

	for (Minimizer *m : backends.all()) {
		NanBeyond cost;
		std::vector<double> x{-20.0};  // the first step overshoots into x > 5
		const MinimizeReport r = m->minimize(cost, x);
		ASSERT_TRUE(r.usable()) << to_string(r.result);
		EXPECT_TRUE(std::isfinite(r.cost));
		EXPECT_LE(x[0], 5.0);
		EXPECT_NEAR(x[0], 4.0, 1e-3) << to_string(r.result);
	}
}

TEST(Lbfgs, TheBudgetIsKeptAndTheBestPointReturned)
{
	LbfgsSettings s;
	s.max_evaluations = 15;
	Backends backends(10, s);

	for (Minimizer *m : backends.all()) {
		Rosenbrock cost;
		std::vector<double> x(10, -1.2);
		const double start = [&] {
			std::vector<double> g(10);
			return cost.evaluate(x, g);
		}();
		const MinimizeReport r = m->minimize(cost, x);
		EXPECT_EQ(r.result, MinimizeResult::max_iterations);
		EXPECT_LE(r.evaluations, 15 + 1);
		EXPECT_LT(r.cost, start);
		std::vector<double> g(10);
		EXPECT_DOUBLE_EQ(cost.evaluate(x, g), r.cost) << "x is the point of the reported cost";
	}
}

TEST(Lbfgs, SettingsValidity)
{
	LbfgsSettings s;
	EXPECT_TRUE(s.valid());
	s.memory = 0;
	EXPECT_FALSE(s.valid());
	s = {};
	s.gradient_tolerance = -1.0;
	EXPECT_FALSE(s.valid());
}

}  // namespace
}  // namespace rfa::planner
