// SPDX-License-Identifier: MIT
// One local plan on a grid filled from LiDAR-like frames: around a wall, with the post-failure
// limits, refused into an obstacle, and the replan trigger.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <planning/LocalPlanner.hpp>

namespace rfa::planner
{
namespace
{

const Eigen::Vector3d kSensor(0.0, 0.0, 1.0);

/// Points on the face x = x_m of a wall spanning y in [y0, y1], z in [0, 3], as a sensor at the
/// origin sees it.
void add_wall(std::vector<Eigen::Vector3f> &points, double x_m, double y0, double y1)
{
	for (double y = y0; y <= y1; y += 0.05) {
		for (double z = 0.0; z <= 3.0; z += 0.05) {
			points.emplace_back(static_cast<float>(x_m), static_cast<float>(y), static_cast<float>(z));
		}
	}
}

/// A wall 3 m ahead from y = -4 to 0.8: the way to (6, 0, 1) is round its end.
LocalOccupancyGrid grid_with_wall()
{
	LocalOccupancyGrid grid;
	grid.move_to(kSensor);
	std::vector<Eigen::Vector3f> points;
	add_wall(points, 3.0, -4.0, 0.8);
	grid.insert_frame(kSensor, points);
	return grid;
}

PlanRequest request_to(const Eigen::Vector3d &goal)
{
	PlanRequest r;
	r.start_us = 1000000;
	r.head.position_m = kSensor;
	r.goal_m = goal;
	r.limits = {1.0, 3.0, 20.0};
	return r;
}

/// The smallest distance of the trajectory to the wall's cells (x in [3, 3.1], y <= 0.85).
double wall_clearance(const trajectory::PolynomialTrajectory &t)
{
	double nearest = 1e9;
	const uint64_t end = t.start_us + static_cast<uint64_t>(t.total_duration_s() * 1e6);

	for (uint64_t at = t.start_us; at <= end; at += 10000) {
		const Eigen::Vector3d p = t.evaluate(at).position;
		const Eigen::Vector3d on_wall(std::clamp(p.x(), 3.0, 3.1), std::min(p.y(), 0.85), std::clamp(p.z(), 0.0, 3.0));
		nearest = std::min(nearest, (p - on_wall).norm());
	}

	return nearest;
}

struct Peaks {
	double speed_m_s{0.0};
	double acceleration_m_s2{0.0};
};

Peaks peaks(const trajectory::PolynomialTrajectory &t)
{
	Peaks p;
	const uint64_t end = t.start_us + static_cast<uint64_t>(t.total_duration_s() * 1e6);

	for (uint64_t at = t.start_us; at <= end; at += 10000) {
		const trajectory::FlatState s = t.evaluate(at);
		p.speed_m_s = std::max(p.speed_m_s, s.velocity.norm());
		p.acceleration_m_s2 = std::max(p.acceleration_m_s2, s.acceleration.norm());
	}

	return p;
}

TEST(LocalPlanner, FliesRoundTheWallWithItsClearanceAndLimits)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	const PlanOutcome out = planner.plan(request_to({6.0, 0.0, 1.0}), grid);
	ASSERT_EQ(out.status, PlanStatus::planned) << to_string(out.status) << ", search " << to_string(out.search);
	EXPECT_TRUE(out.reaches_goal);
	const trajectory::PolynomialTrajectory &t = out.trajectory;
	ASSERT_TRUE(t.valid());
	const uint64_t end = t.start_us + static_cast<uint64_t>(t.total_duration_s() * 1e6);
	EXPECT_LT((t.evaluate(end).position - Eigen::Vector3d(6.0, 0.0, 1.0)).norm(), 1e-3);
	EXPECT_LT(t.evaluate(end).velocity.norm(), 1e-3);
	EXPECT_LT((t.evaluate(t.start_us).position - kSensor).norm(), 1e-6);
	EXPECT_GE(wall_clearance(t), 0.15) << "the final check's minimum";
	EXPECT_GE(out.min_clearance_m, 0.15);
	const Peaks p = peaks(t);
	EXPECT_LE(p.speed_m_s, 1.15);
	EXPECT_LE(p.acceleration_m_s2, 3.0 * 1.15);
	// Round the wall's end at y = 0.8 + C_o and back: some 7.3 m, at most 1 m/s.
	EXPECT_GT(t.total_duration_s(), 7.0);
	EXPECT_LT(t.total_duration_s(), 14.0);
	EXPECT_GT(out.cost.time, 0.0);
	EXPECT_GE(planner.guide_path().size(), 3u) << "the guide path bends round the wall";
}

TEST(LocalPlanner, PostFailureLimitsGiveASlowerTrajectoryWithinThem)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	PlanRequest r = request_to({6.0, 0.0, 1.0});
	r.limits = {0.6, 0.8, 10.0};
	const PlanOutcome out = planner.plan(r, grid);
	ASSERT_EQ(out.status, PlanStatus::planned) << to_string(out.status);
	const Peaks p = peaks(out.trajectory);
	EXPECT_LE(p.speed_m_s, 0.6 * 1.15);
	EXPECT_LE(p.acceleration_m_s2, 0.8 * 1.15);
	EXPECT_GT(out.trajectory.total_duration_s(), 7.3 / 0.6);
	EXPECT_GE(wall_clearance(out.trajectory), 0.15);
}

TEST(LocalPlanner, AGoalInsideAnObstacleHasNoGuidePath)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	const PlanOutcome out = planner.plan(request_to({3.05, -1.0, 1.0}), grid);
	EXPECT_EQ(out.status, PlanStatus::no_guide_path);
	EXPECT_EQ(out.search, SearchResult::goal_blocked);
}

TEST(LocalPlanner, AFarGoalIsApproachedByALocalTargetAtTheHorizon)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	const PlanOutcome out = planner.plan(request_to({40.0, 0.0, 1.0}), grid);
	ASSERT_EQ(out.status, PlanStatus::planned) << to_string(out.status);
	EXPECT_FALSE(out.reaches_goal);
	EXPECT_LE((out.target_m - kSensor).norm(), planner.settings().horizon_m + 1e-9);
	EXPECT_GE(wall_clearance(out.trajectory), 0.15);
}

TEST(LocalPlanner, AnObstacleAcrossThePlanIsSeenAndTheBrakeStops)
{
	LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	const PlanOutcome out = planner.plan(request_to({6.0, 0.0, 1.0}), grid);
	ASSERT_EQ(out.status, PlanStatus::planned);
	EXPECT_FALSE(planner.violates(out.trajectory, out.trajectory.start_us, grid));

	// Someone steps into the gap round the wall's end.
	std::vector<Eigen::Vector3f> person;
	add_wall(person, 2.6, 0.9, 2.0);
	grid.insert_frame(kSensor, person);
	double clearance = 1.0;
	EXPECT_TRUE(planner.violates(out.trajectory, out.trajectory.start_us, grid, &clearance));
	EXPECT_LT(clearance, 0.15);

	PlanRequest r = request_to({6.0, 0.0, 1.0});
	r.head.velocity_m_s = Eigen::Vector3d(1.0, 0.5, 0.0);
	const trajectory::PolynomialTrajectory stop = planner.brake(r, grid);
	ASSERT_TRUE(stop.valid());
	const uint64_t end = stop.start_us + static_cast<uint64_t>(stop.total_duration_s() * 1e6);
	EXPECT_LT(stop.evaluate(end).velocity.norm(), 1e-6);
	EXPECT_LE(peaks(stop).acceleration_m_s2, 3.0);
	EXPECT_LT((stop.evaluate(stop.start_us).velocity - r.head.velocity_m_s).norm(), 1e-6);
}

TEST(LocalPlanner, TheKinodynamicFrontEndGuidesAndTheGeometricOneIsItsFallback)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner kinodynamic;
	PlanRequest r = request_to({6.0, 0.0, 1.0});
	// Flying away from the gap: the kinodynamic path starts with this velocity and turns.
	r.head.velocity_m_s = Eigen::Vector3d(0.0, -0.8, 0.0);
	const PlanOutcome out = kinodynamic.plan(r, grid);
	ASSERT_EQ(out.status, PlanStatus::planned) << to_string(out.status) << ", search " << to_string(out.search);
	EXPECT_EQ(out.front_end, FrontEnd::kinodynamic);
	EXPECT_TRUE(out.reaches_goal);
	EXPECT_GE(wall_clearance(out.trajectory), 0.15);
	EXPECT_LT((out.trajectory.evaluate(out.trajectory.start_us).velocity - r.head.velocity_m_s).norm(), 1e-6);

	LocalPlannerSettings settings;
	settings.front_end = FrontEnd::geometric;
	LocalPlanner geometric(settings);
	const PlanOutcome g = geometric.plan(r, grid);
	ASSERT_EQ(g.status, PlanStatus::planned);
	EXPECT_EQ(g.front_end, FrontEnd::geometric);

	// A node budget too small for any path: the geometric search still guides.
	settings.front_end = FrontEnd::kinodynamic;
	settings.kinodynamic.max_nodes = 2;
	LocalPlanner starved(settings);
	const PlanOutcome f = starved.plan(r, grid);
	ASSERT_EQ(f.status, PlanStatus::planned) << to_string(f.status);
	EXPECT_EQ(f.front_end, FrontEnd::geometric);
}

TEST(LocalPlanner, AFarGoalsLocalTargetFollowsTheGlobalPath)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	PlanRequest r = request_to({40.0, 4.0, 1.0});
	const Eigen::Vector3d path[] = {kSensor, {0.0, 4.0, 1.0}, {40.0, 4.0, 1.0}};
	r.global_path = path;
	const PlanOutcome out = planner.plan(r, grid);
	ASSERT_EQ(out.status, PlanStatus::planned) << to_string(out.status);
	EXPECT_FALSE(out.reaches_goal);
	// Up the first edge, then along the second to the horizon: (sqrt(6^2 - 4^2), 4, 1).
	EXPECT_NEAR(out.target_m.y(), 4.0, 0.15);
	EXPECT_NEAR(out.target_m.x(), std::sqrt(20.0), 0.2);
	EXPECT_LE((out.target_m - kSensor).norm(), planner.settings().horizon_m + 1e-9);
}

TEST(LocalPlanner, TheBrakeTurnsAwayFromAnObstacleOnItsStraightStop)
{
	// Flying at 1 m/s straight at the wall 3 m ahead, 0.6 m from it: the straight stop (0.67 m
	// on at half of a_max) would end within C_o of it.
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	PlanRequest r = request_to({6.0, 0.0, 1.0});
	r.head.position_m = Eigen::Vector3d(2.4, -2.0, 1.0);
	r.head.velocity_m_s = Eigen::Vector3d(1.0, 0.0, 0.0);
	StopQuality quality;
	const trajectory::PolynomialTrajectory stop = planner.brake(r, grid, &quality);
	ASSERT_TRUE(stop.valid());
	const uint64_t end = stop.start_us + static_cast<uint64_t>(stop.total_duration_s() * 1e6);
	EXPECT_LT(stop.evaluate(end).velocity.norm(), 1e-6);
	EXPECT_GE(quality.clearance_m, planner.settings().tube_clearance_m);
	EXPECT_LT(quality.shortfall_m2s, 1e-4) << "within C_o of the wall for a moment at most";
	EXPECT_GE(wall_clearance(stop), planner.settings().tube_clearance_m - 0.01);
	EXPECT_LT(stop.evaluate(end).position.x(), 2.75) << "stopped short of the wall, not pressed into it";

	// Nothing near: the straight stop.
	r.head.position_m = Eigen::Vector3d(0.0, -2.0, 1.0);
	const trajectory::PolynomialTrajectory free = planner.brake(r, grid);
	const uint64_t free_end = free.start_us + static_cast<uint64_t>(free.total_duration_s() * 1e6);
	EXPECT_LT(std::abs(free.evaluate(free_end).position.y() + 2.0), 1e-9);
}

TEST(LocalPlanner, AStopStepsAsideFromAPersonWalkingUpAndNotIntoItsWay)
{
	// Hovering in the open, a person 1.5 m away walks at 0.5 m/s straight at the vehicle.
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	PlanRequest r = request_to({6.0, 0.0, 1.0});
	r.head.position_m = Eigen::Vector3d(0.0, -2.0, 1.0);
	MovingObstacle person;
	person.position_m = {0.0, -0.5};
	person.velocity_m_s = {0.0, -0.5};
	person.radius_m = 0.35;
	person.z_min_m = 0.0;
	person.z_max_m = 1.8;
	r.moving = {&person, 1};
	StopQuality quality;
	const trajectory::PolynomialTrajectory stop = planner.brake(r, grid, &quality);
	ASSERT_TRUE(stop.valid());
	const uint64_t end = stop.start_us + static_cast<uint64_t>(stop.total_duration_s() * 1e6);
	const Eigen::Vector3d at = stop.evaluate(end).position;
	EXPECT_GT(std::abs(at.x()), 0.5) << "aside, off the person's line";
	EXPECT_GE(quality.clearance_m, 0.2);

	// The hover in force is measured the same way: staying put is worse than the stop found.
	trajectory::PolynomialTrajectory hover = stop;
	hover.piece_count = 1;
	hover.duration_s[0] = 0.5;
	for (auto &axis : hover.coefficients[0]) {
		axis.fill(0.0);
	}
	for (int i = 0; i < 3; i++) {
		hover.coefficients[0][static_cast<size_t>(i)][0] = r.head.position_m[i];
	}
	const StopQuality staying = planner.stop_quality(hover, r.start_us, r, grid);
	EXPECT_TRUE(quality.better_than(staying));
	EXPECT_EQ(staying.clearance_m, 0.0) << "the person walks into the hover point";

	// Walking away: the straight stop.
	person.velocity_m_s = {0.0, 0.5};
	const trajectory::PolynomialTrajectory straight = planner.brake(r, grid, &quality);
	ASSERT_TRUE(straight.valid());
	const uint64_t straight_end = straight.start_us + static_cast<uint64_t>(straight.total_duration_s() * 1e6);
	EXPECT_LT((straight.evaluate(straight_end).position - r.head.position_m).norm(), 1e-9);
}

TEST(LocalPlanner, BadRequestsAreRefused)
{
	const LocalOccupancyGrid grid = grid_with_wall();
	LocalPlanner planner;
	PlanRequest r = request_to({6.0, 0.0, 1.0});
	r.head.velocity_m_s.x() = std::nan("");
	EXPECT_EQ(planner.plan(r, grid).status, PlanStatus::invalid_request);
	r = request_to({std::nan(""), 0.0, 1.0});
	EXPECT_EQ(planner.plan(r, grid).status, PlanStatus::invalid_request);
	r = request_to({6.0, 0.0, 1.0});
	r.limits.v_max_m_s = -1.0;
	EXPECT_EQ(planner.plan(r, grid).status, PlanStatus::invalid_request);
}

}  // namespace
}  // namespace rfa::planner
