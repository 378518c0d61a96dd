// SPDX-License-Identifier: MIT
// Moving obstacles: a box of surface points walking past a wall and a pillar, the walking person
// of the shipped room through the simulated MID-360, a track that loses its object, bad input;
// and the local grid's predicted cells, which count and inflate like observed ones and leave
// nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <map/LocalOccupancyGrid.hpp>
#include <map/MovingObstacleTracker.hpp>
#include <map/test/simulated_frames.hpp>

namespace
{

using rfa::planner::CellState;
using rfa::planner::LocalOccupancyGrid;
using rfa::planner::LocalOccupancyGridSettings;
using rfa::planner::MovingObstacleSettings;
using rfa::planner::MovingObstacleTracker;
using rfa::planner::PredictedObstacle;
using rfa::planner::TrackedObstacle;

/// Surface points of an upright box (x-y footprint `size_m`, 0 to height_m), 0.05 m apart.
void add_box(std::vector<Eigen::Vector3f> &points, const Eigen::Vector2d &centre_m, const Eigen::Vector2d &size_m, double height_m)
{
	constexpr double kStep = 0.05;

	for (double z = 0.0; z <= height_m; z += kStep) {
		for (double s = -0.5; s <= 0.5; s += kStep / std::max(size_m.x(), size_m.y())) {
			for (const Eigen::Vector2d &p : {Eigen::Vector2d(centre_m.x() + s * size_m.x(), centre_m.y() - 0.5 * size_m.y()),
							 Eigen::Vector2d(centre_m.x() + s * size_m.x(), centre_m.y() + 0.5 * size_m.y()),
							 Eigen::Vector2d(centre_m.x() - 0.5 * size_m.x(), centre_m.y() + s * size_m.y()),
							 Eigen::Vector2d(centre_m.x() + 0.5 * size_m.x(), centre_m.y() + s * size_m.y())}) {
				points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(z));
			}
		}
	}
}

const TrackedObstacle *nearest_track(const MovingObstacleTracker &tracker, const Eigen::Vector2d &p)
{
	const TrackedObstacle *best = nullptr;

	for (const TrackedObstacle &t : tracker.tracks()) {
		if (best == nullptr || (t.position_m - p).norm() < (best->position_m - p).norm()) {
			best = &t;
		}
	}

	return best;
}

TEST(MovingObstacleTracker, AWalkingBoxMovesAndTheWallAndThePillarDoNot)
{
	MovingObstacleTracker tracker;
	const Eigen::Vector2d velocity(0.5, 0.2);
	Eigen::Vector2d person(-1.0, 1.0);

	for (int frame = 0; frame < 15; frame++) {
		std::vector<Eigen::Vector3f> points;
		add_box(points, person, {0.5, 0.5}, 1.7);
		add_box(points, {2.0, -1.5}, {0.3, 0.3}, 3.0);   // a pillar
		add_box(points, {0.0, 3.5}, {8.0, 0.2}, 3.0);    // a wall
		points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 0.f, 1.f);
		tracker.update(1'000'000 + 100'000 * static_cast<uint64_t>(frame), points, Eigen::Vector3d(0.0, 0.0, 1.2));
		person += 0.1 * velocity;
	}

	ASSERT_EQ(tracker.moving_count(), 1);
	const TrackedObstacle *walker = nearest_track(tracker, person - 0.1 * velocity);
	ASSERT_NE(walker, nullptr);
	EXPECT_TRUE(walker->moving);
	EXPECT_NEAR(walker->velocity_m_s.x(), velocity.x(), 0.03);
	EXPECT_NEAR(walker->velocity_m_s.y(), velocity.y(), 0.03);
	EXPECT_LT((walker->position_m - (person - 0.1 * velocity)).norm(), 0.05);
	EXPECT_NEAR(walker->radius_m, 0.35, 0.051);   // half the 0.6-0.8 m its cells cover
	// The band's part of it: from the floor's margin to 0.2 m above the vehicle at 1.2 m.
	EXPECT_NEAR(walker->z_min_m, 0.3, 0.051);
	EXPECT_NEAR(walker->z_max_m, 1.4, 0.051);
	const TrackedObstacle *pillar = nearest_track(tracker, {2.0, -1.5});
	ASSERT_NE(pillar, nullptr);
	EXPECT_LT((pillar->position_m - Eigen::Vector2d(2.0, -1.5)).norm(), 0.05);
	EXPECT_FALSE(pillar->moving);
	EXPECT_EQ(tracker.tracks().size(), 2u) << "the wall is structure, never a track";
}

TEST(MovingObstacleTracker, AStaticObjectSeenInPartsDoesNotMove)
{
	// A 1 m crate of which each frame sees another part: its centroid jumps by up to 0.15 m.
	MovingObstacleTracker tracker;
	std::mt19937 random(7);
	std::uniform_real_distribution<double> part(-0.15, 0.15);

	for (int frame = 0; frame < 40; frame++) {
		std::vector<Eigen::Vector3f> points;
		add_box(points, {2.0 + part(random), 1.0 + part(random)}, {0.7, 0.7}, 1.0);
		tracker.update(1'000'000 + 100'000 * static_cast<uint64_t>(frame), points, Eigen::Vector3d(0.0, 0.0, 1.2));
		ASSERT_EQ(tracker.moving_count(), 0) << "frame " << frame;
	}

	EXPECT_EQ(tracker.tracks().size(), 1u);
}

TEST(MovingObstacleTracker, ATrackCoastsWhileItsObjectIsHiddenAndThenGoes)
{
	MovingObstacleSettings settings;
	MovingObstacleTracker tracker(settings);
	Eigen::Vector2d person(0.0, 0.0);
	uint64_t time_us = 1'000'000;

	for (int frame = 0; frame < 10; frame++, time_us += 100'000, person.x() += 0.06) {
		std::vector<Eigen::Vector3f> points;
		add_box(points, person, {0.4, 0.4}, 1.8);
		tracker.update(time_us, points, Eigen::Vector3d(0.0, 0.0, 1.0));
	}

	ASSERT_EQ(tracker.moving_count(), 1);
	const Eigen::Vector2d last_seen = tracker.tracks()[0].position_m;

	for (int frame = 0; frame <= settings.max_coast_frames; frame++, time_us += 100'000) {
		tracker.update(time_us, {}, Eigen::Vector3d(0.0, 0.0, 1.0));

		if (frame < settings.max_coast_frames) {
			ASSERT_EQ(tracker.tracks().size(), 1u);
			EXPECT_NEAR(tracker.tracks()[0].position_m.x(), last_seen.x() + 0.06 * (frame + 1), 0.02) << "coasting on its velocity";
		}
	}

	EXPECT_TRUE(tracker.tracks().empty());
}

TEST(MovingObstacleTracker, ACoastingTrackDoesNotTakeAPillarFromItsOwnTrack)
{
	// A person walks towards a pillar and is hidden: its track coasts with a growing gate, which
	// reaches the pillar's cluster; the pillar's own track, nearer to it, keeps it.
	MovingObstacleTracker tracker;
	const Eigen::Vector2d pillar(2.0, 0.6);
	Eigen::Vector2d person(0.0, 0.0);
	uint64_t time_us = 1'000'000;
	uint32_t pillar_id = 0;

	for (int frame = 0; frame < 40; frame++, time_us += 100'000) {
		std::vector<Eigen::Vector3f> points;
		add_box(points, pillar, {0.3, 0.3}, 2.5);

		if (frame < 12) {
			add_box(points, person, {0.5, 0.5}, 1.7);
			person.x() += 0.05;
		}

		tracker.update(time_us, points, Eigen::Vector3d(-2.0, 0.0, 1.2));
		const TrackedObstacle *p = nearest_track(tracker, pillar);
		ASSERT_NE(p, nullptr);

		if (frame == 0) {
			pillar_id = p->id;
		}

		EXPECT_EQ(p->id, pillar_id) << "frame " << frame;
		EXPECT_LT((p->position_m - pillar).norm(), 0.2) << "frame " << frame;
		EXPECT_FALSE(p->moving) << "frame " << frame;
	}
}

TEST(MovingObstacleTracker, TheWalkingPersonOfTheRoomThroughTheSimulatedLidar)
{
	const rfa::sim::World world = rfa::planner::test::load_world("room.world");
	ASSERT_EQ(world.moving_boxes().size(), 1u);
	rfa::planner::test::FrameSource source(world);
	MovingObstacleTracker tracker;
	const Eigen::Vector3d vehicle(2.0, 0.5, 1.2);
	double time_s = 0.0;

	for (int frame = 0; frame < 30; frame++) {
		const rfa::planner::test::LidarFrame f = source.next(vehicle, 0.3 * frame, 20'000);
		time_s = f.time_s;
		tracker.update(static_cast<uint64_t>(f.time_s * 1e6), f.points_m, vehicle);
	}

	const Eigen::Vector3d truth = world.moving_boxes()[0].centre_at(time_s);
	EXPECT_EQ(tracker.moving_count(), 1) << "only the person moves";
	const TrackedObstacle *person = nearest_track(tracker, truth.head<2>());
	ASSERT_NE(person, nullptr);
	EXPECT_TRUE(person->moving);
	// The centroid of the faces the sensor sees lies up to half the box towards it.
	EXPECT_LT((person->position_m - truth.head<2>()).norm(), 0.3);
	EXPECT_NEAR(person->velocity_m_s.norm(), 0.5, 0.15);
}

TEST(MovingObstacleTracker, APatchOfAWallInViewIsStructureWhenTheMapKnowsTheWall)
{
	// The frame shows 0.6 m of a wall (the rest hidden) sliding along it as the vehicle moves: in
	// the frame alone a small object walking at 0.5 m/s.
	const auto wall_in_map = [](double x_m, double y_m) { return std::abs(y_m - 3.0) < 0.1 && std::abs(x_m) < 4.0; };
	// The map holds the walker's wake from where it started: hidden behind it, never cleared.
	double walked_m = 0.0;
	const auto wake_in_map = [&](double x_m, double y_m) { return std::abs(y_m - 3.0) < 0.1 && x_m > -0.3 && x_m < walked_m + 0.3; };
	MovingObstacleTracker with_map;
	MovingObstacleTracker without_map;
	MovingObstacleTracker walker;

	for (int frame = 0; frame < 40; frame++) {
		walked_m = 0.05 * frame;
		std::vector<Eigen::Vector3f> points;
		add_box(points, {walked_m, 3.0}, {0.6, 0.1}, 3.0);
		const uint64_t time_us = 1'000'000 + 100'000 * static_cast<uint64_t>(frame);
		with_map.update(time_us, points, Eigen::Vector3d(0.0, 0.0, 1.2), wall_in_map);
		without_map.update(time_us, points, Eigen::Vector3d(0.0, 0.0, 1.2));
		walker.update(time_us, points, Eigen::Vector3d(0.0, 0.0, 1.2), wake_in_map);
	}

	EXPECT_TRUE(with_map.tracks().empty());
	EXPECT_EQ(without_map.moving_count(), 1);
	ASSERT_EQ(walker.moving_count(), 1) << "a track's own wake (2 m of it here) does not make it structure";
	EXPECT_NEAR(walker.tracks()[0].velocity_m_s.x(), 0.5, 0.03);
}

TEST(MovingObstacleTracker, BadSettingsAndTimeGoingBackChangeNothing)
{
	MovingObstacleTracker tracker;
	MovingObstacleSettings bad;
	bad.cell_m = std::numeric_limits<double>::quiet_NaN();
	EXPECT_FALSE(tracker.configure(bad));
	bad = {};
	bad.min_frames = 1;
	EXPECT_FALSE(tracker.configure(bad));
	EXPECT_EQ(tracker.settings().cell_m, MovingObstacleSettings{}.cell_m);

	std::vector<Eigen::Vector3f> points;
	add_box(points, {1.0, 1.0}, {0.4, 0.4}, 1.8);
	tracker.update(2'000'000, points, Eigen::Vector3d(0.0, 0.0, 1.0));
	ASSERT_EQ(tracker.tracks().size(), 1u);
	points.clear();
	add_box(points, {3.0, 1.0}, {0.4, 0.4}, 1.8);
	tracker.update(1'000'000, points, Eigen::Vector3d(0.0, 0.0, 1.0));   // earlier: ignored
	tracker.update(3'000'000, points, Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0.0, 0.0));
	ASSERT_EQ(tracker.tracks().size(), 1u);
	EXPECT_LT((tracker.tracks()[0].position_m - Eigen::Vector2d(1.0, 1.0)).norm(), 0.05);
}

LocalOccupancyGridSettings small_grid()
{
	LocalOccupancyGridSettings s;
	s.size_cells = {64, 64, 32};
	return s;
}

TEST(LocalOccupancyGridPredicted, PredictedCellsCountAsOccupiedAndLeaveNothingBehind)
{
	LocalOccupancyGrid grid(small_grid());
	std::vector<Eigen::Vector3f> wall;

	for (double y = -1.0; y <= 1.0; y += 0.02) {
		for (double z = 0.5; z <= 1.5; z += 0.02) {
			wall.emplace_back(2.03f, static_cast<float>(y), static_cast<float>(z));
		}
	}

	grid.insert_frame(Eigen::Vector3d(0.0, 0.0, 1.0), wall);
	const auto snapshot = [&] {
		std::vector<int> view;

		for (int x = -32; x < 32; x++) {
			for (int y = -32; y < 32; y++) {
				for (int z = -16; z < 16; z++) {
					const Eigen::Vector3i c(x, y, z);
					view.push_back(static_cast<int>(grid.cell_state(c)) * 2 + (grid.cell_inflated(c) ? 1 : 0));
				}
			}
		}

		return view;
	};
	const std::vector<int> before = snapshot();
	// A person at (0.5, -1) walking 1 m towards +y, in the free space in front of the wall.
	PredictedObstacle sweep;
	sweep.from_m = {0.5, -1.0};
	sweep.to_m = {0.5, 0.0};
	sweep.radius_m = 0.25;
	sweep.z_min_m = 0.3;
	sweep.z_max_m = 1.7;
	const PredictedObstacle nan{{std::numeric_limits<double>::quiet_NaN(), 0.0}, {0.0, 0.0}, 0.2, 0.0, 1.0};
	const PredictedObstacle sweeps[] = {nan, sweep};
	const uint32_t marked = grid.set_predicted(sweeps);
	// About (0.5 x 1.0 + pi 0.25^2) m^2 of 0.01 m^2 cells, 15 layers.
	EXPECT_NEAR(marked, 15 * (50 + 20), 15 * 12);
	EXPECT_EQ(grid.state({0.52, -0.5, 1.0}), CellState::occupied);
	EXPECT_EQ(grid.state({0.52, 0.15, 1.0}), CellState::occupied);
	EXPECT_NE(grid.state({0.52, 0.4, 1.0}), CellState::occupied);
	EXPECT_NE(grid.state({0.52, -0.5, 1.85}), CellState::occupied) << "above its height";
	EXPECT_TRUE(grid.occupied_inflated({0.95, -0.5, 1.0})) << "inflated by C_o";
	EXPECT_FALSE(grid.occupied_inflated({1.17, -0.5, 1.0}));
	EXPECT_NEAR(grid.nearest_occupied_distance({1.1, -0.5, 1.05}, 1.0), 1.1 - 0.8, 0.1);
	EXPECT_TRUE(grid.segment_collides({0.5, -2.0, 1.0}, {0.5, 1.0, 1.0}, {.inflated = false}));
	std::vector<Eigen::Vector3f> centres;
	grid.occupied_cell_centres(centres);
	EXPECT_TRUE(std::all_of(centres.begin(), centres.end(), [](const Eigen::Vector3f &c) { return c.x() > 1.9f; }))
		<< "the report's map holds what was observed";

	grid.set_predicted({});
	EXPECT_EQ(grid.predicted_cell_count(), 0u);
	EXPECT_EQ(snapshot(), before) << "no predicted cell and no inflation count left";

	grid.set_predicted(sweeps);
	grid.move_to(Eigen::Vector3d(0.3, 0.0, 0.0));
	EXPECT_EQ(grid.predicted_cell_count(), 0u) << "a window that moves forgets the predictions";
	EXPECT_NE(grid.state({0.52, -0.5, 1.0}), CellState::occupied);
	EXPECT_FALSE(grid.occupied_inflated({0.52, -0.5, 1.0}));
}

TEST(LocalOccupancyGridPredicted, AWideDiscIsInflatedFromItsSurfaceAsIfEveryCellWere)
{
	// A disc 1.5 m wide and 1.8 m high: its inner cells count themselves only; the inflated view
	// must still be the disc grown by C_o.
	LocalOccupancyGrid grid(small_grid());
	PredictedObstacle disc;
	disc.from_m = disc.to_m = {0.3, -0.2};
	disc.radius_m = 1.5;
	disc.z_min_m = -1.2;   // the window spans -1.6 to 1.6 m
	disc.z_max_m = 0.6;
	const uint32_t marked = grid.set_predicted({&disc, 1});
	EXPECT_NEAR(marked, 19 * 707, 19 * 30);   // pi 1.5^2 m^2 of 0.01 m^2 cells, 19 layers
	const double c_o = grid.settings().inflation_radius_m;

	for (double angle = 0.0; angle < 6.28; angle += 0.3) {
		const Eigen::Vector2d direction(std::cos(angle), std::sin(angle));

		for (const double z : {-1.15, -0.3, 0.55}) {
			for (const double r : {0.0, 0.7, 1.3, 1.5 + c_o - 0.12}) {
				const Eigen::Vector2d at = disc.from_m + r * direction;
				EXPECT_TRUE(grid.occupied_inflated({at.x(), at.y(), z})) << "r " << r << " z " << z;
			}

			const Eigen::Vector2d beyond = disc.from_m + (1.5 + c_o + 0.12) * direction;
			EXPECT_FALSE(grid.occupied_inflated({beyond.x(), beyond.y(), -0.3}));
		}
	}

	EXPECT_TRUE(grid.occupied_inflated({0.3, -0.2, 0.6 + c_o - 0.12}));
	EXPECT_FALSE(grid.occupied_inflated({0.3, -0.2, 0.7 + c_o + 0.12}));
	grid.set_predicted({});

	for (double x = -1.5; x <= 2.1; x += 0.1) {
		for (double y = -2.0; y <= 1.6; y += 0.1) {
			ASSERT_FALSE(grid.occupied_inflated({x, y, -0.3})) << "nothing left at " << x << " " << y;
		}
	}
}

TEST(LocalOccupancyGridPredicted, TheMarkedCellsAreBounded)
{
	LocalOccupancyGrid grid(small_grid());
	PredictedObstacle huge;
	huge.from_m = {-0.5, -0.5};
	huge.to_m = {0.5, 0.5};
	huge.radius_m = 3.0;   // most of the 6.4 x 6.4 x 3.2 m window: 100 000 cells
	huge.z_min_m = -1.6;
	huge.z_max_m = 1.6;
	EXPECT_EQ(grid.set_predicted({&huge, 1}), LocalOccupancyGrid::kMaxPredictedCells);
	// Farther than a quarter of the window (1.6 m): cut there.
	PredictedObstacle fast;
	fast.from_m = {-0.55, -0.45};
	fast.to_m = {100.0, -0.45};
	fast.radius_m = 0.1;
	fast.z_min_m = 0.4;
	fast.z_max_m = 0.6;
	EXPECT_GT(grid.set_predicted({&fast, 1}), 0u);
	EXPECT_EQ(grid.state({0.95, -0.45, 0.55}), CellState::occupied);
	EXPECT_NE(grid.state({1.25, -0.45, 0.55}), CellState::occupied);
}

}  // namespace
