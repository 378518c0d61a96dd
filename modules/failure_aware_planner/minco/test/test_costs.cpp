// SPDX-License-Identifier: MIT
// The planner's costs against finite differences, Eq. (33), and both optimisers on fixed problems.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <minco/DynamicLimits.hpp>
#include <optim/LewisOvertonLbfgs.hpp>
#include <optim/NloptLbfgs.hpp>
#include <minco/SampledPenalties.hpp>
#include <minco/TrajectoryObjective.hpp>

namespace rfa::planner
{
namespace
{

struct Problem {
	BoundaryState head, tail;
	Eigen::Matrix3Xd waypoints;
	std::vector<double> durations_s;
};

/// Fast enough to break every limit somewhere, past a wall at y = 0.2 (free side y < 0.2).
Problem aggressive_problem()
{
	Problem p;
	p.head.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
	p.head.velocity_m_s = Eigen::Vector3d(1.5, 0.3, 0.0);
	p.tail.position_m = Eigen::Vector3d(6.0, 0.1, 1.2);
	p.waypoints.resize(3, 3);
	p.waypoints << 1.4, 3.1, 4.4, 0.15, 0.05, 0.22, 1.1, 0.9, 1.3;
	p.durations_s = {0.9, 1.1, 0.8, 1.2};
	return p;
}

ObstaclePlane wall()
{
	ObstaclePlane plane;
	plane.point_m = Eigen::Vector3d(3.0, 0.2, 1.0);
	plane.normal = Eigen::Vector3d(0.0, -1.0, 0.0);
	return plane;
}

ObstaclePlanes wall_for_every_piece(int pieces)
{
	ObstaclePlanes planes(pieces);

	for (int i = 0; i < pieces; i++) {
		EXPECT_TRUE(planes.add(i, wall()));
	}

	return planes;
}

TEST(PlannerCosts, EverySampledPenaltyMatchesFiniteDifferences)
{
	Problem p = aggressive_problem();
	const int pieces = static_cast<int>(p.durations_s.size());
	MincoJerk minco(pieces);
	const ObstaclePlanes planes = wall_for_every_piece(pieces);
	DynamicLimits limits{1.0, 1.5, 4.0};
	const double clearance_m = 0.3;

	struct Term {
		const char *name;
		PenaltyWeights weights;
		double PenaltyValues::*value;
	};

	const Term terms[] = {
		{"velocity", {1.0, 0.0}, &PenaltyValues::velocity},
		{"acceleration", {1.0, 0.0}, &PenaltyValues::acceleration},
		{"jerk", {1.0, 0.0}, &PenaltyValues::jerk},
		{"collision", {0.0, 1.0}, &PenaltyValues::collision},
	};

	for (const Term &term : terms) {
		SCOPED_TRACE(term.name);
		// One term at a time: the others' limits so large that they never act.
		DynamicLimits only = limits;

		if (term.value != &PenaltyValues::velocity) {
			only.v_max_m_s = 1e3;
		}

		if (term.value != &PenaltyValues::acceleration) {
			only.a_max_m_s2 = 1e3;
		}

		if (term.value != &PenaltyValues::jerk) {
			only.j_max_m_s3 = 1e3;
		}

		auto cost = [&](const Problem &q) {
			EXPECT_TRUE(minco.generate(q.head, q.tail, q.waypoints, q.durations_s));
			MincoJerk::Coefficients unused = MincoJerk::Coefficients::Zero(6 * pieces, 3);
			std::vector<double> unused_t(pieces, 0.0);
			return add_sampled_penalties(minco, 16, only, planes, clearance_m, term.weights, unused, unused_t).*term.value;
		};

		ASSERT_TRUE(minco.generate(p.head, p.tail, p.waypoints, p.durations_s));
		MincoJerk::Coefficients grad_c = MincoJerk::Coefficients::Zero(6 * pieces, 3);
		std::vector<double> grad_t(pieces, 0.0);
		const PenaltyValues values = add_sampled_penalties(minco, 16, only, planes, clearance_m, term.weights, grad_c, grad_t);
		ASSERT_GT(values.*term.value, 1e-3) << "the term is active somewhere";
		Eigen::Matrix3Xd grad_q(3, pieces - 1);
		minco.propagate_gradient(grad_c, grad_t, grad_q);
		const double h = 1e-7;

		for (int i = 0; i < pieces - 1; i++) {
			for (int k = 0; k < 3; k++) {
				Problem plus = p, minus = p;
				plus.waypoints(k, i) += h;
				minus.waypoints(k, i) -= h;
				const double fd = (cost(plus) - cost(minus)) / (2.0 * h);
				EXPECT_NEAR(grad_q(k, i), fd, 1e-4 * std::max(1.0, std::abs(fd))) << "q " << i << " axis " << k;
			}
		}

		for (int i = 0; i < pieces; i++) {
			Problem plus = p, minus = p;
			plus.durations_s[static_cast<size_t>(i)] += h;
			minus.durations_s[static_cast<size_t>(i)] -= h;
			const double fd = (cost(plus) - cost(minus)) / (2.0 * h);
			EXPECT_NEAR(grad_t[static_cast<size_t>(i)], fd, 1e-4 * std::max(1.0, std::abs(fd))) << "T " << i;
		}
	}
}

TrajectoryCostSettings test_settings()
{
	TrajectoryCostSettings s;
	s.limits = {1.0, 2.0, 10.0};
	s.clearance_m = 0.3;
	return s;
}

TEST(PlannerCosts, TheWholeObjectiveMatchesFiniteDifferencesInItsVariables)
{
	const Problem p = aggressive_problem();
	const int pieces = static_cast<int>(p.durations_s.size());
	TrajectoryObjective objective(8);
	ASSERT_TRUE(objective.set_problem(p.head, p.tail, pieces, test_settings()));

	for (int i = 0; i < pieces; i++) {
		ASSERT_TRUE(objective.planes().add(i, wall()));
	}

	std::vector<double> x(static_cast<size_t>(objective.dimension()));
	objective.pack(p.waypoints, p.durations_s, x);
	std::vector<double> gradient(x.size(), std::nan(""));
	const double f = objective.evaluate(x, gradient);
	ASSERT_TRUE(std::isfinite(f));
	const CostBreakdown b = objective.last_breakdown();
	EXPECT_GT(b.time, 0.0);
	EXPECT_GT(b.smoothness, 0.0);
	EXPECT_GT(b.dynamics, 0.0);
	EXPECT_GT(b.collision, 0.0);
	EXPECT_NEAR(b.total, b.time + b.smoothness + b.dynamics + b.collision, 1e-9 * f);
	EXPECT_NEAR(b.time, 10.0 * (0.9 + 1.1 + 0.8 + 1.2), 1e-9);
	std::vector<double> unused(x.size());

	for (size_t i = 0; i < x.size(); i++) {
		const double h = 1e-7;
		std::vector<double> plus = x, minus = x;
		plus[i] += h;
		minus[i] -= h;
		const double fd = (objective.evaluate(plus, unused) - objective.evaluate(minus, unused)) / (2.0 * h);
		EXPECT_NEAR(gradient[i], fd, 1e-4 * std::max(1.0, std::abs(fd))) << "x[" << i << "]";
	}
}

TEST(PlannerCosts, PostFailureAccelerationLimitOfEquation33)
{
	FailureAccelerationModel m;
	m.mass_kg = 1.15;
	m.rotor_max_thrust_n = 8.0;
	m.drag_max_kg_s = 0.65;
	m.v_max_m_s = 1.0;
	m.safety_factor = 0.8;
	// 2 T-bar = 16 N against a weight of 11.28 N: sqrt(16^2 - 11.28^2) = 11.346 N, less 0.65 N of drag.
	EXPECT_NEAR(post_failure_acceleration_limit(m), 0.8 * (11.3461 - 0.65) / 1.15, 1e-3);
	m.v_max_m_s = 2.0;
	EXPECT_NEAR(post_failure_acceleration_limit(m), 0.8 * (11.3461 - 1.30) / 1.15, 1e-3) << "faster: more drag, less to spare";
	m.rotor_max_thrust_n = 5.0;  // two rotors cannot hold the weight
	EXPECT_EQ(post_failure_acceleration_limit(m), 0.0);
	m.rotor_max_thrust_n = 5.7;
	m.drag_max_kg_s = 10.0;  // drag eats what is left: no limit but zero
	EXPECT_EQ(post_failure_acceleration_limit(m), 0.0);
}

struct Solved {
	double cost;
	double max_speed_m_s;
	double min_wall_distance_m;
	MinimizeReport report;
};

/// A rest-to-rest flight of 6 m past the wall, from a straight-line guess: the fixed problem both
/// optimisers are compared on.
Solved solve_past_the_wall(Minimizer &minimizer, int pieces)
{
	BoundaryState head, tail;
	head.position_m = Eigen::Vector3d(0.0, 0.0, 1.0);
	tail.position_m = Eigen::Vector3d(6.0, 0.0, 1.0);
	TrajectoryObjective objective(8);
	EXPECT_TRUE(objective.set_problem(head, tail, pieces, test_settings()));

	// The wall stands beside the middle of the route only: the ends are 0.2 m from its plane.
	const auto beside_the_wall = [&](int i) { return i > 0 && i < pieces - 1; };

	for (int i = 0; i < pieces; i++) {
		if (beside_the_wall(i)) {
			objective.planes().add(i, wall());
		}
	}

	Eigen::Matrix3Xd waypoints(3, pieces - 1);

	for (int i = 0; i < pieces - 1; i++) {
		waypoints.col(i) = head.position_m + (tail.position_m - head.position_m) * (i + 1.0) / pieces;
	}

	std::vector<double> durations(static_cast<size_t>(pieces), 6.0 / pieces / 0.8);
	std::vector<double> x(static_cast<size_t>(objective.dimension()));
	objective.pack(waypoints, durations, x);
	Solved s{};
	s.report = minimizer.minimize(objective, x);
	std::vector<double> g(x.size());
	s.cost = objective.evaluate(x, g);
	const MincoJerk &t = objective.trajectory();
	s.min_wall_distance_m = 1e9;

	for (int i = 0; i < t.piece_count(); i++) {
		for (int j = 0; j <= 100; j++) {
			const double at = t.duration_s(i) * j / 100.0;
			s.max_speed_m_s = std::max(s.max_speed_m_s, t.derivative(i, at, 1).norm());
			if (beside_the_wall(i)) {
				s.min_wall_distance_m = std::min(s.min_wall_distance_m, (t.derivative(i, at, 0) - wall().point_m).dot(wall().normal));
			}
		}
	}

	return s;
}

TEST(PlannerCosts, BothOptimisersReachTheSameCostWithinOnePercent)
{
	LbfgsSettings settings;
	settings.max_iterations = 500;
	settings.max_evaluations = 4000;

	for (int pieces : {3, 5, 8}) {
		SCOPED_TRACE(pieces);
		const int n = 4 * pieces - 3;
		LewisOvertonLbfgs lewis_overton(n, settings);
		NloptLbfgs nlopt(n, settings);
		const Solved a = solve_past_the_wall(lewis_overton, pieces);
		const Solved b = solve_past_the_wall(nlopt, pieces);
		std::printf("%d pieces: Lewis-Overton %.4f (%s, %d evaluations), NLopt %.4f (%s, %d evaluations)\n", pieces, a.cost,
			    to_string(a.report.result), a.report.evaluations, b.cost, to_string(b.report.result), b.report.evaluations);
		ASSERT_TRUE(a.report.usable());
		ASSERT_TRUE(b.report.usable());
		EXPECT_NEAR(a.cost, b.cost, 0.01 * std::min(a.cost, b.cost));

		for (const Solved *s : {&a, &b}) {
			EXPECT_LT(s->max_speed_m_s, 1.05) << "v_max 1 m/s, held to a few %";
			EXPECT_GT(s->min_wall_distance_m, 0.25) << "C_o 0.3 m, held to a few cm";
		}
	}
}

TEST(PlannerCosts, BadProblemsAreRefused)
{
	TrajectoryObjective objective(4);
	BoundaryState head, tail;
	TrajectoryCostSettings s = test_settings();
	EXPECT_FALSE(objective.set_problem(head, tail, 5, s));
	EXPECT_FALSE(objective.set_problem(head, tail, 0, s));
	s.limits.v_max_m_s = 0.0;
	EXPECT_FALSE(objective.set_problem(head, tail, 2, s));
	head.velocity_m_s.x() = std::nan("");
	EXPECT_FALSE(objective.set_problem(head, tail, 2, test_settings()));
	ObstaclePlane tilted;
	tilted.normal = Eigen::Vector3d(1.0, 1.0, 0.0);
	EXPECT_FALSE(objective.planes().add(0, tilted)) << "not a unit normal";
}

}  // namespace
}  // namespace rfa::planner
