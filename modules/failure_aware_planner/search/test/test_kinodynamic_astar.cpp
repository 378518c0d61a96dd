// SPDX-License-Identifier: MIT
// Kinodynamic A*: around a wall within the limits and the clearance, a lowered a_max, an
// enclosed goal, blocked ends, the node budget, and the samples of the path.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <search/KinodynamicAstar.hpp>

namespace
{

using namespace rfa::planner;

/// An axis-aligned box obstacle and its distance function.
struct Box {
	Eigen::Vector3d lo, hi;

	double distance(const Eigen::Vector3d &p) const { return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm(); }
};

/// Obstacles as the planner sees them: blocked within the clearance C_o of any box.
struct Scene {
	std::vector<Box> boxes;
	double clearance_m{0.3};

	double distance(const Eigen::Vector3d &p) const
	{
		double d = std::numeric_limits<double>::infinity();

		for (const Box &b : boxes) {
			d = std::min(d, b.distance(p));
		}

		return d;
	}
	bool operator()(const Eigen::Vector3d &p) const { return distance(p) < clearance_m; }
};

/// A wall 3 m wide across the way, higher than the box the search may use.
const Scene kWall{{{Eigen::Vector3d(2.0, -1.5, -1.0), Eigen::Vector3d(2.2, 1.5, 4.0)}}};
const SearchBox kBox{Eigen::Vector3d(-1.0, -3.0, 0.3), Eigen::Vector3d(6.0, 3.0, 2.5)};
const Eigen::Vector3d kStart(0.0, 0.0, 1.0);
const Eigen::Vector3d kGoal(4.0, 0.3, 1.2);

/// Checks a found path: ends, continuity, limits, clearance; returns its samples.
std::vector<PathSample> check_path(const KinodynamicAstar &search, const KinodynamicLimits &limits, const Scene &scene,
				   const Eigen::Vector3d &start, const Eigen::Vector3d &goal)
{
	std::vector<PathSample> samples(search.sample_count(0.002));
	EXPECT_EQ(search.sample(0.002, samples), samples.size());
	EXPECT_GT(samples.size(), 100u);
	EXPECT_LT((samples.front().position_m - start).norm(), 1e-12);
	EXPECT_LT((samples.back().position_m - goal).norm(), 1e-6);
	EXPECT_LT(samples.back().velocity_m_s.norm(), 1e-6);
	EXPECT_DOUBLE_EQ(samples.back().time_s, search.duration_s());

	for (size_t i = 0; i < samples.size(); i++) {
		const PathSample &s = samples[i];
		EXPECT_LE(s.velocity_m_s.norm(), limits.v_max_m_s * (1.0 + 1e-6)) << "t " << s.time_s;
		EXPECT_LE(s.acceleration_m_s2.norm(), limits.a_max_m_s2 * (1.0 + 1e-6)) << "t " << s.time_s;
		EXPECT_TRUE(kBox.contains(s.position_m));
		// Checked 5 cm apart at most, the path may graze the clearance between checks, never more.
		EXPECT_GT(scene.distance(s.position_m), scene.clearance_m - 0.02) << "t " << s.time_s;

		if (i > 0) {
			const double dt = s.time_s - samples[i - 1].time_s;
			EXPECT_GT(dt, 0.0);
			// Continuous position and velocity across the segment joints.
			EXPECT_LT((s.position_m - samples[i - 1].position_m).norm(), (limits.v_max_m_s + 1e-6) * dt * 1.001);
			EXPECT_LT((s.velocity_m_s - samples[i - 1].velocity_m_s).norm(), (limits.a_max_m_s2 + 1e-6) * dt * 1.001);
		}
	}

	// Every segment ends where the next starts.
	const auto segments = search.segments();

	for (size_t i = 1; i < segments.size(); i++) {
		const CubicSegment &a = segments[i - 1];
		EXPECT_LT((a.position(a.duration_s) - segments[i].p0_m).norm(), 1e-9);
		EXPECT_LT((a.velocity(a.duration_s) - segments[i].v0_m_s).norm(), 1e-9);
	}

	return samples;
}

TEST(KinodynamicAstar, ReachesAGoalAroundAWallWithinTheLimitsAndTheClearance)
{
	KinodynamicAstar search;
	const KinodynamicLimits limits{.v_max_m_s = 2.0, .a_max_m_s2 = 3.0};
	const auto result = search.search(kStart, Eigen::Vector3d::Zero(), kGoal, Eigen::Vector3d::Zero(), limits, kBox, kWall);
	ASSERT_EQ(result, SearchResult::found) << to_string(result);
	EXPECT_LE(search.created_nodes(), search.settings().max_nodes);
	const auto samples = check_path(search, limits, kWall, kStart, kGoal);

	// Around the wall's end: the path leaves |y| < 1.5 + C_o where it passes the wall.
	double max_abs_y = 0.0;

	for (const PathSample &s : samples) {
		if (s.position_m.x() > 1.7 && s.position_m.x() < 2.5) {
			max_abs_y = std::max(max_abs_y, std::abs(s.position_m.y()));
		}
	}

	EXPECT_GT(max_abs_y, 1.8 - 0.02);
	EXPECT_GE(search.segments().size(), 3u);
	EXPECT_FALSE(search.segments().back().is_primitive()) << "ends with the analytic connection";
	// No faster than the straight line at top speed.
	EXPECT_GT(search.duration_s(), (kGoal - kStart).norm() / limits.v_max_m_s);
	EXPECT_GT(search.cost(), search.settings().time_weight * search.duration_s());
}

TEST(KinodynamicAstar, ALoweredAccelerationLimitIsRespectedAndTakesLonger)
{
	KinodynamicAstar search;
	const KinodynamicLimits nominal{.v_max_m_s = 2.0, .a_max_m_s2 = 3.0};
	ASSERT_EQ(search.search(kStart, Eigen::Vector3d::Zero(), kGoal, Eigen::Vector3d::Zero(), nominal, kBox, kWall), SearchResult::found);
	const double nominal_s = search.duration_s();

	// After a rotor failure (paper Eq. 33): a third of the acceleration.
	const KinodynamicLimits failed{.v_max_m_s = 2.0, .a_max_m_s2 = 1.0};
	ASSERT_EQ(search.search(kStart, Eigen::Vector3d::Zero(), kGoal, Eigen::Vector3d::Zero(), failed, kBox, kWall), SearchResult::found);
	const auto samples = check_path(search, failed, kWall, kStart, kGoal);
	EXPECT_GT(search.duration_s(), nominal_s);

	double peak_a = 0.0;

	for (const PathSample &s : samples) {
		peak_a = std::max(peak_a, s.acceleration_m_s2.norm());
	}

	EXPECT_LE(peak_a, 1.0 + 1e-6);
	EXPECT_GT(peak_a, 0.5) << "the limit is used";
}

TEST(KinodynamicAstar, ReportsNoPathToAnEnclosedGoalWithinTheBudget)
{
	// A closed shell of walls around the goal, inside a small box.
	Scene shell;
	const Eigen::Vector3d c(3.0, 0.0, 1.0);

	for (int axis = 0; axis < 3; axis++) {
		for (const double side : {-1.0, 1.0}) {
			Box wall{c - Eigen::Vector3d::Constant(0.8), c + Eigen::Vector3d::Constant(0.8)};
			wall.lo[axis] = c[axis] + side * 0.8 - 0.05;
			wall.hi[axis] = c[axis] + side * 0.8 + 0.05;
			shell.boxes.push_back(wall);
		}
	}

	const SearchBox box{Eigen::Vector3d(-0.5, -1.3, 0.3), Eigen::Vector3d(4.3, 1.3, 1.7)};
	KinodynamicAstar search;
	const KinodynamicLimits limits;
	ASSERT_FALSE(shell(c));
	const auto result = search.search({0.0, 0.0, 1.0}, Eigen::Vector3d::Zero(), c, Eigen::Vector3d::Zero(), limits, box, shell);
	EXPECT_EQ(result, SearchResult::no_path) << to_string(result);
	EXPECT_LE(search.created_nodes(), search.settings().max_nodes);
	EXPECT_TRUE(search.segments().empty());
	EXPECT_EQ(search.sample_count(0.1), 0u);
}

TEST(KinodynamicAstar, ReportsBlockedEndsBadInputAndTheBudget)
{
	KinodynamicAstar search;
	const KinodynamicLimits limits;
	const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
	EXPECT_EQ(search.search({2.1, 0.0, 1.0}, zero, kGoal, zero, limits, kBox, kWall), SearchResult::start_blocked);
	EXPECT_EQ(search.search(kStart, zero, {1.9, 0.0, 1.0}, zero, limits, kBox, kWall), SearchResult::goal_blocked);
	EXPECT_EQ(search.search(kStart, zero, {9.0, 0.0, 1.0}, zero, limits, kBox, kWall), SearchResult::invalid_input);
	EXPECT_EQ(search.search(kStart, zero, kGoal, zero, KinodynamicLimits{.a_max_m_s2 = -1.0}, kBox, kWall), SearchResult::invalid_input);
	EXPECT_EQ(search.search(kStart, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()), kGoal, zero, limits, kBox, kWall),
		  SearchResult::invalid_input);

	KinodynamicAstar small(KinodynamicAstarSettings{.max_nodes = 100});
	EXPECT_EQ(small.search(kStart, zero, kGoal, zero, limits, kBox, kWall), SearchResult::budget_exhausted);
	EXPECT_EQ(small.created_nodes(), 100u);
	EXPECT_FALSE(small.configure(KinodynamicAstarSettings{.primitive_duration_s = 0.0}));
}

TEST(KinodynamicAstar, FlyingStartsAndTheSampleGrid)
{
	// Moving sideways at 1.5 m/s towards open space: the path starts with that velocity.
	KinodynamicAstar search;
	const KinodynamicLimits limits;
	const Eigen::Vector3d v0(0.0, 1.5, 0.0);
	ASSERT_EQ(search.search(kStart, v0, kGoal, Eigen::Vector3d::Zero(), limits, kBox, kWall), SearchResult::found);
	std::vector<PathSample> samples(search.sample_count(0.1));
	ASSERT_EQ(search.sample(0.1, samples), samples.size());
	EXPECT_LT((samples.front().velocity_m_s - v0).norm(), 1e-12);

	for (size_t i = 0; i + 1 < samples.size(); i++) {
		EXPECT_NEAR(samples[i].time_s, 0.1 * static_cast<double>(i), 1e-12);
	}

	EXPECT_GT(samples.back().time_s, samples[samples.size() - 2].time_s);
	EXPECT_LE(samples.back().time_s - samples[samples.size() - 2].time_s, 0.1 + 1e-9);
	// A short buffer takes the first samples only.
	std::vector<PathSample> few(3);
	EXPECT_EQ(search.sample(0.1, few), 3u);
	EXPECT_NEAR(few[2].time_s, 0.2, 1e-12);
	check_path(search, limits, kWall, kStart, kGoal);
}

}  // namespace
