// SPDX-License-Identifier: MIT
// The local grid: a wall seen from the sensor, a moving obstacle cleared, the ring buffer moving
// under world-fixed cells, inflation against a brute force, range and window limits, bad input,
// and a frame of the simulated MID-360 in the shipped room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <map/LocalOccupancyGrid.hpp>
#include <map/VoxelTraversal.hpp>
#include <map/test/simulated_frames.hpp>

namespace
{

using rfa::planner::CellState;
using rfa::planner::FrameUpdate;
using rfa::planner::LocalOccupancyGrid;
using rfa::planner::LocalOccupancyGridSettings;
using rfa::planner::PredictedObstacle;
using rfa::planner::RayCasting;
using rfa::planner::SegmentCheck;

/// Points on the plane x = x_m over a y-z patch, `step_m` apart (the tests keep them off cell
/// boundaries, where float rounding would pick the cell).
std::vector<Eigen::Vector3f> wall(double x_m, double y0, double y1, double z0, double z1, double step_m = 0.02)
{
	std::vector<Eigen::Vector3f> points;
	const int ny = static_cast<int>(std::lround((y1 - y0) / step_m));
	const int nz = static_cast<int>(std::lround((z1 - z0) / step_m));

	for (int i = 0; i <= ny; i++) {
		for (int j = 0; j <= nz; j++) {
			points.emplace_back(static_cast<float>(x_m), static_cast<float>(y0 + i * step_m), static_cast<float>(z0 + j * step_m));
		}
	}

	return points;
}

LocalOccupancyGridSettings small_grid(RayCasting ray_casting = LocalOccupancyGridSettings{}.ray_casting)
{
	LocalOccupancyGridSettings s;
	s.size_cells = {32, 32, 16};
	s.ray_casting = ray_casting;
	return s;
}

/// The cells between the sensor and each point (its end cell left out), as the rays cross them,
/// each once.
std::vector<Eigen::Vector3i> cells_before_ends(const LocalOccupancyGrid &grid, const Eigen::Vector3d &origin,
					       const std::vector<Eigen::Vector3f> &points)
{
	std::vector<Eigen::Vector3i> cells;
	const double inv = 1.0 / grid.settings().resolution_m;

	for (const Eigen::Vector3f &p : points) {
		const Eigen::Vector3i end = grid.cell_of(p.cast<double>());
		rfa::planner::traverse_voxels(p.cast<double>() * inv, origin * inv, [&](const Eigen::Vector3i &c) {
			if (c != end) {
				cells.push_back(c);
			}

			return true;
		});
	}

	const auto less = [](const Eigen::Vector3i &a, const Eigen::Vector3i &b) {
		return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
	};
	std::sort(cells.begin(), cells.end(), less);
	cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
	return cells;
}

void expect_wall_and_free_space(const LocalOccupancyGridSettings &settings, double min_free_fraction)
{
	LocalOccupancyGrid grid(settings);
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	grid.move_to(origin);
	// The wall plane runs through the middle of the cells at x = 1.2-1.3 m.
	const auto points = wall(1.25, -0.58, 0.58, 0.02, 0.98);
	const FrameUpdate update = grid.insert_frame(origin, points);
	EXPECT_EQ(update.points, points.size());
	EXPECT_EQ(update.invalid_points, 0u);
	EXPECT_EQ(update.hit_cells, 12u * 10u);  // y: cells -6..5, z: cells 0..9

	for (const Eigen::Vector3f &p : points) {
		EXPECT_EQ(grid.state(p.cast<double>()), CellState::occupied) << p.transpose();
	}

	size_t free = 0;
	size_t crossed = 0;

	for (const Eigen::Vector3i &c : cells_before_ends(grid, origin, points)) {
		if (c.x() < 12) {  // the cells in front of the wall's
			crossed++;
			free += grid.cell_state(c) == CellState::free;
			EXPECT_NE(grid.cell_state(c), CellState::occupied);
		}
	}

	EXPECT_GE(static_cast<double>(free), min_free_fraction * static_cast<double>(crossed)) << free << " of " << crossed;
	// Behind the wall nothing was seen; beside the fan of rays neither.
	EXPECT_EQ(grid.state({1.45, 0.0, 0.5}), CellState::unknown);
	EXPECT_EQ(grid.state({0.5, -1.0, 0.5}), CellState::unknown);
	EXPECT_EQ(grid.state({0.6, 0.0, 0.55}), CellState::free);
}

TEST(LocalOccupancyGrid, AWallSeenFromTheSensorIsOccupiedAndTheSpaceBeforeItFree)
{
	expect_wall_and_free_space(small_grid(RayCasting::every_point), 1.0);
}

TEST(LocalOccupancyGrid, CastingFewerRaysStillClearsMostOfTheSpaceBeforeAWall)
{
	// One frame of 2891 points in 120 end cells: 120 rays instead of 2891 clear 90 % of the cells,
	// 36 rays (one per 2^3 block) 57 % (measured); later frames' other points clear the rest.
	LocalOccupancyGridSettings s = small_grid(RayCasting::one_per_end_block);
	s.ray_block_cells = 1;
	expect_wall_and_free_space(s, 0.85);
	s.ray_block_cells = 2;
	expect_wall_and_free_space(s, 0.5);
}

// Beyond wide_blocks_beyond_m the rays are cast per block of twice the edge: the wall 1.25 m away
// gets the rays of 4^3 blocks when the range is 1 m, those of 2^3 blocks when it is 2 m.
TEST(LocalOccupancyGrid, FarPointsShareARayPerWideBlock)
{
	const auto rays = [](int block_cells, double wide_beyond_m) {
		LocalOccupancyGridSettings s = small_grid(RayCasting::one_per_end_block);
		s.ray_block_cells = block_cells;
		s.wide_blocks_beyond_m = wide_beyond_m;
		LocalOccupancyGrid grid(s);
		const Eigen::Vector3d origin(0.0, 0.0, 0.5);
		grid.move_to(origin);
		const FrameUpdate update = grid.insert_frame(origin, wall(1.25, -0.58, 0.58, 0.02, 0.98));
		EXPECT_EQ(update.hit_cells, 120u);
		EXPECT_EQ(grid.state({0.6, 0.0, 0.55}), CellState::free);
		return update.rays_cast;
	};

	const uint32_t blocks_of_2 = rays(2, 0.0);
	const uint32_t blocks_of_4 = rays(4, 0.0);
	ASSERT_LT(blocks_of_4, blocks_of_2);
	EXPECT_EQ(rays(2, 1.0), blocks_of_4);
	EXPECT_EQ(rays(2, 2.0), blocks_of_2);
	EXPECT_FALSE(LocalOccupancyGrid().configure([] {
		LocalOccupancyGridSettings s;
		s.wide_blocks_beyond_m = -1.0;
		return s;
	}()));
}

/// A frame of the scene as the MID-360 would give it: every frame its own points (the pattern
/// never repeats), here the same surfaces with the points moved within 1 cm and shuffled.
std::vector<Eigen::Vector3f> scanned(std::vector<Eigen::Vector3f> points, std::mt19937 &rng)
{
	std::uniform_real_distribution<float> jitter(-0.01f, 0.01f);

	for (Eigen::Vector3f &p : points) {
		p += Eigen::Vector3f(0.0f, jitter(rng), jitter(rng));
	}

	std::shuffle(points.begin(), points.end(), rng);
	return points;
}

TEST(LocalOccupancyGrid, AnObstacleThatMovesAwayIsClearedByLaterRays)
{
	const LocalOccupancyGridSettings exact = small_grid(RayCasting::every_point);
	LocalOccupancyGridSettings per_cell = exact;
	per_cell.ray_casting = RayCasting::one_per_end_block;
	per_cell.ray_block_cells = 1;

	LocalOccupancyGridSettings near_stop = small_grid();
	near_stop.stop_near_sensor_m = 2.0;
	// Frames until the obstacle's cells are free (five misses for the exact casting; measured with
	// fewer rays: 5 with one ray per end cell, 9 with the defaults, 13 stopping near the sensor).
	const std::vector<std::pair<LocalOccupancyGridSettings, int>> cases{{exact, 5}, {per_cell, 6}, {small_grid(), 10}, {near_stop, 15}};

	for (const auto &[settings, max_frames] : cases) {
		SCOPED_TRACE(max_frames);
		LocalOccupancyGridSettings s = settings;
		s.log_odds_miss = -0.45f;  // 2.0 -> 0.2 after four misses, -0.25 after five
		LocalOccupancyGrid grid(s);
		std::mt19937 rng(4);
		const Eigen::Vector3d origin(0.0, 0.0, 0.5);
		grid.move_to(origin);
		// A 0.4 m person-sized face at x = 0.85 m, a wall at x = 1.45 m behind it.
		std::vector<Eigen::Vector3f> with_obstacle = wall(0.85, -0.18, 0.18, 0.32, 0.68);
		const auto background = wall(1.45, -0.68, 0.68, 0.02, 0.98);

		for (const Eigen::Vector3f &p : background) {
			if (std::abs(p.y() * 0.85 / 1.45) > 0.21 || std::abs((p.z() - 0.5) * 0.85 / 1.45) > 0.21) {
				with_obstacle.push_back(p);
			}
		}

		for (int frame = 0; frame < 4; frame++) {
			grid.insert_frame(origin, scanned(with_obstacle, rng));
		}

		const Eigen::Vector3d obstacle(0.85, 0.0, 0.5);
		ASSERT_EQ(grid.state(obstacle), CellState::occupied);
		ASSERT_FLOAT_EQ(grid.cell_log_odds(grid.cell_of(obstacle)), s.log_odds_max);
		const auto obstacle_cells = [&] {
			int n = 0;

			for (const Eigen::Vector3f &p : wall(0.85, -0.15, 0.15, 0.35, 0.65, 0.1)) {
				n += grid.occupied(p.cast<double>());
			}

			return n;
		};
		EXPECT_EQ(obstacle_cells(), 16);

		// The obstacle has left: the rays now reach the wall behind it.
		for (int frame = 0; frame < 4; frame++) {
			grid.insert_frame(origin, scanned(background, rng));
		}

		EXPECT_EQ(obstacle_cells(), 16) << "four misses leave a saturated cell occupied";
		grid.insert_frame(origin, scanned(background, rng));
		int frames = 5;

		for (; frames < max_frames && obstacle_cells() > 0; frames++) {
			grid.insert_frame(origin, scanned(background, rng));
		}

		EXPECT_EQ(obstacle_cells(), 0) << "after " << frames << " frames";

		EXPECT_EQ(grid.state(obstacle), CellState::free);
		EXPECT_FALSE(grid.occupied_inflated(obstacle));
		EXPECT_EQ(grid.state({1.45, 0.0, 0.5}), CellState::occupied) << "the wall stays";
	}
}

/// Every window cell's state and log-odds by world index.
struct Snapshot {
	Eigen::Vector3i min_cell;
	Eigen::Vector3i size;
	std::vector<CellState> states;
	std::vector<float> log_odds;

	explicit Snapshot(const LocalOccupancyGrid &grid) : min_cell(grid.window_min_cell()), size(grid.settings().size_cells)
	{
		for_each([&](const Eigen::Vector3i &c) {
			states.push_back(grid.cell_state(c));
			log_odds.push_back(grid.cell_log_odds(c));
		});
	}

	template <class F> void for_each(F f) const
	{
		for (int x = 0; x < size.x(); x++) {
			for (int y = 0; y < size.y(); y++) {
				for (int z = 0; z < size.z(); z++) {
					f(Eigen::Vector3i(min_cell + Eigen::Vector3i(x, y, z)));
				}
			}
		}
	}
};

/// Random points around `centre`, so that both hits and clearing rays fill the window.
std::vector<Eigen::Vector3f> random_points(std::mt19937 &rng, const Eigen::Vector3d &centre, double spread_m, int count)
{
	std::uniform_real_distribution<double> u(-spread_m, spread_m);
	std::vector<Eigen::Vector3f> points;

	for (int i = 0; i < count; i++) {
		points.push_back((centre + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng))).cast<float>());
	}

	return points;
}

TEST(LocalOccupancyGrid, MovingTheWindowKeepsWorldFixedCellsAndClearsTheOnesThatLeft)
{
	LocalOccupancyGrid grid(small_grid());
	std::mt19937 rng(3);
	const Eigen::Vector3d centre(0.35, -0.25, 1.05);  // cell centres: the shifts below are whole cells
	grid.move_to(centre);

	for (int frame = 0; frame < 3; frame++) {
		grid.insert_frame(centre, random_points(rng, centre, 1.5, 600));
	}

	const Snapshot before(grid);
	size_t known_before = 0;

	for (const CellState s : before.states) {
		known_before += s != CellState::unknown;
	}

	ASSERT_GT(known_before, 2000u);

	for (const Eigen::Vector3d &shift_m : {Eigen::Vector3d(0.5, -0.3, 0.2), Eigen::Vector3d(-1.0, 0.8, -0.4), Eigen::Vector3d(0.0, 0.0, 0.9)}) {
		grid.move_to(centre + shift_m);
		const Eigen::Vector3i shift = grid.window_min_cell() - before.min_cell;
		ASSERT_EQ(shift, (shift_m * 10.0).array().round().cast<int>().matrix());
		size_t kept = 0;
		size_t i = 0;

		before.for_each([&](const Eigen::Vector3i &c) {
			if (grid.cell_in_window(c)) {
				EXPECT_EQ(grid.cell_state(c), before.states[i]) << c.transpose();
				EXPECT_EQ(grid.cell_log_odds(c), before.log_odds[i]);
				kept += before.states[i] != CellState::unknown;
			} else {
				EXPECT_EQ(grid.cell_state(c), CellState::unknown);
			}

			i++;
		});
		EXPECT_GT(kept, 0u);

		// The cells that entered reuse the storage of the ones that left: all of them unknown.
		Snapshot(grid).for_each([&](const Eigen::Vector3i &c) {
			const Eigen::Vector3i old = c - before.min_cell;

			if ((old.array() < 0).any() || (old.array() >= before.size.array()).any()) {
				EXPECT_EQ(grid.cell_state(c), CellState::unknown) << c.transpose();
				EXPECT_EQ(grid.cell_log_odds(c), 0.0f);
			}
		});

		grid.move_to(centre);  // back: what left is forgotten, what stayed is there
		i = 0;
		before.for_each([&](const Eigen::Vector3i &c) {
			const Eigen::Vector3i moved = c - (before.min_cell + shift);
			const bool stayed = (moved.array() >= 0).all() && (moved.array() < before.size.array()).all();
			EXPECT_EQ(grid.cell_state(c), stayed ? before.states[i] : CellState::unknown) << c.transpose();
			i++;
		});

		// Put the forgotten cells back for the next shift.
		grid.clear();
		rng.seed(3);

		for (int frame = 0; frame < 3; frame++) {
			grid.insert_frame(centre, random_points(rng, centre, 1.5, 600));
		}
	}

	// A jump farther than the window forgets everything.
	grid.move_to(centre + Eigen::Vector3d(10.0, 0.0, 0.0));
	EXPECT_EQ(grid.state(centre), CellState::unknown);
	grid.move_to(centre);
	EXPECT_EQ(grid.state(centre), CellState::unknown);
}

/// Whether any occupied window cell's centre lies within the radius of c's, by brute force.
bool inflated_by_brute_force(const LocalOccupancyGrid &grid, const std::vector<Eigen::Vector3i> &occupied, const Eigen::Vector3i &c)
{
	const double r = grid.settings().inflation_radius_m;

	for (const Eigen::Vector3i &o : occupied) {
		if ((grid.cell_centre(o) - grid.cell_centre(c)).norm() <= r + 1e-9) {
			return true;
		}
	}

	return false;
}

void expect_inflation_matches_brute_force(const LocalOccupancyGrid &grid)
{
	const Snapshot snapshot(grid);
	std::vector<Eigen::Vector3i> occupied;
	snapshot.for_each([&](const Eigen::Vector3i &c) {
		if (grid.cell_state(c) == CellState::occupied) {
			occupied.push_back(c);
		}
	});
	ASSERT_GT(occupied.size(), 20u);
	size_t inflated = 0;
	snapshot.for_each([&](const Eigen::Vector3i &c) {
		const bool expected = inflated_by_brute_force(grid, occupied, c);
		ASSERT_EQ(grid.cell_inflated(c), expected) << c.transpose();
		ASSERT_EQ(grid.occupied_inflated(grid.cell_centre(c)), expected);
		inflated += expected;
	});
	if (grid.settings().inflation_radius_m > 0.0) {
		EXPECT_GT(inflated, 3 * occupied.size());
	} else {
		EXPECT_EQ(inflated, occupied.size());
	}
}

TEST(LocalOccupancyGrid, InflationMarksEveryCellWithinTheClearanceAndNoneBeyond)
{
	for (const double radius_m : {0.3, 0.15, 0.0}) {
		LocalOccupancyGridSettings s = small_grid();
		s.inflation_radius_m = radius_m;
		s.log_odds_miss = -1.0f;  // cells flip both ways within a few frames
		LocalOccupancyGrid grid(s);
		std::mt19937 rng(7);
		Eigen::Vector3d centre(0.0, 0.0, 0.8);
		grid.move_to(centre);

		for (int frame = 0; frame < 6; frame++) {
			grid.insert_frame(centre, random_points(rng, centre, 1.4, 150));

			if (frame % 2 == 1) {
				expect_inflation_matches_brute_force(grid);
			}
		}

		// The counts follow the window: occupied cells leave, new neighbours enter.
		for (const Eigen::Vector3d &step : {Eigen::Vector3d(0.35, 0.0, 0.0), Eigen::Vector3d(0.0, -0.42, 0.1),
						    Eigen::Vector3d(-0.61, 0.27, -0.33)}) {
			centre += step;
			grid.move_to(centre);
			expect_inflation_matches_brute_force(grid);
			grid.insert_frame(centre, random_points(rng, centre, 1.4, 150));
			expect_inflation_matches_brute_force(grid);
		}
	}
}

TEST(LocalOccupancyGrid, PointsBeyondTheRangeClearUpToTheRangeOnly)
{
	LocalOccupancyGridSettings s = small_grid();
	s.max_ray_range_m = 1.0;
	LocalOccupancyGrid grid(s);
	const Eigen::Vector3d origin(0.02, 0.05, 0.55);
	grid.move_to(origin);
	const std::vector<Eigen::Vector3f> points{{1.45f, 0.05f, 0.55f}};
	const FrameUpdate update = grid.insert_frame(origin, points);
	EXPECT_EQ(update.beyond_range, 1u);
	EXPECT_EQ(update.hit_cells, 0u);
	EXPECT_EQ(update.cells_cleared, 11u);  // cells x = 0 .. 10: the ray ends at x = 1.02 m

	for (double x = 0.05; x < 1.0; x += 0.1) {
		EXPECT_EQ(grid.state({x, 0.05, 0.55}), CellState::free) << x;
	}

	EXPECT_EQ(grid.state({1.15, 0.05, 0.55}), CellState::unknown);
	EXPECT_EQ(grid.state({1.45, 0.05, 0.55}), CellState::unknown);
}

TEST(LocalOccupancyGrid, EachRayUpdatesTheCellsOfItsTraversal)
{
	// Against traverse_voxels() over the ray clipped to the window: the same cells, but where the
	// sensor lies on a cell corner. There the crossings are ties, which the grid's fixed point
	// takes as ties and traverse_voxels()'s rounding may not: the two may differ in the cells
	// the ray only touches next to the sensor.
	LocalOccupancyGridSettings s = small_grid(RayCasting::every_point);
	s.sort_rays = false;
	LocalOccupancyGrid grid(s);
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> u(-1.0, 1.0);
	const auto key = [](const Eigen::Vector3i &c) { return std::make_tuple(c.x(), c.y(), c.z()); };

	for (int ray = 0; ray < 600; ray++) {
		SCOPED_TRACE(ray);
		grid.clear();
		grid.move_to(Eigen::Vector3d::Zero());
		Eigen::Vector3d origin(0.6 * u(rng), 0.6 * u(rng), 0.3 * u(rng));
		const bool on_corner = ray % 4 == 0;

		if (on_corner) {
			origin = (origin * 10.0).array().round() / 10.0;   // as near to cell corners as 0.1 m allows
		}

		Eigen::Vector3f point(static_cast<float>(3.0 * u(rng)), static_cast<float>(3.0 * u(rng)), static_cast<float>(1.5 * u(rng)));

		if (ray % 3 == 0) {
			point.z() = static_cast<float>(origin.z());   // level rays
		}

		const FrameUpdate update = grid.insert_frame(origin, std::vector<Eigen::Vector3f>{point});
		Eigen::Vector3d from = point.cast<double>() * 10.0;
		Eigen::Vector3d to = origin * 10.0;
		const Eigen::Vector3d lo = grid.window_min_cell().cast<double>() + Eigen::Vector3d::Constant(1e-6);
		const Eigen::Vector3d hi = (grid.window_min_cell() + s.size_cells).cast<double>() - Eigen::Vector3d::Constant(1e-6);
		ASSERT_TRUE(rfa::planner::clip_segment_to_box(from, to, lo, hi));
		std::set<std::tuple<int, int, int>> expected;
		rfa::planner::traverse_voxels(from, to, [&](const Eigen::Vector3i &c) {
			expected.insert(key(c));
			return true;
		});
		std::set<std::tuple<int, int, int>> updated;

		for (int x = -16; x < 16; x++) {
			for (int y = -16; y < 16; y++) {
				for (int z = -8; z < 8; z++) {
					if (grid.cell_state({x, y, z}) != CellState::unknown) {
						updated.insert({x, y, z});
					}
				}
			}
		}

		EXPECT_EQ(update.cells_traversed, updated.size());

		if (!on_corner) {
			EXPECT_EQ(updated, expected);
			continue;
		}

		const Eigen::Vector3i sensor = grid.cell_of(origin);
		std::vector<std::tuple<int, int, int>> differing;
		std::set_symmetric_difference(updated.begin(), updated.end(), expected.begin(), expected.end(), std::back_inserter(differing));

		for (const auto &[x, y, z] : differing) {
			EXPECT_LE((Eigen::Vector3i(x, y, z) - sensor).cwiseAbs().maxCoeff(), 1) << x << " " << y << " " << z;
		}

		EXPECT_LE(differing.size(), 3u);
	}
}

TEST(LocalOccupancyGrid, RaysLeavingTheWindowClearItsPartAndHitNothing)
{
	LocalOccupancyGrid grid(small_grid());  // 3.2 m: x from -1.6 to 1.6 m
	const Eigen::Vector3d origin(0.0, 0.05, 0.55);
	grid.move_to(origin);
	const std::vector<Eigen::Vector3f> points{{2.5f, 0.05f, 0.55f}};
	const FrameUpdate update = grid.insert_frame(origin, points);
	EXPECT_EQ(update.end_outside, 1u);
	EXPECT_EQ(update.hit_cells, 0u);
	EXPECT_EQ(update.cells_cleared, 16u);
	EXPECT_EQ(grid.state({1.55, 0.05, 0.55}), CellState::free);
	EXPECT_EQ(grid.state({2.5, 0.05, 0.55}), CellState::unknown);
	EXPECT_FALSE(grid.occupied_inflated({2.5, 0.05, 0.55}));
	EXPECT_FALSE(grid.known({100.0, 0.0, 0.0}));
}

TEST(LocalOccupancyGrid, BadInputIsSkippedAndCounted)
{
	LocalOccupancyGrid grid(small_grid());
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	grid.move_to(origin);
	constexpr float nan = std::numeric_limits<float>::quiet_NaN();
	constexpr float inf = std::numeric_limits<float>::infinity();
	const std::vector<Eigen::Vector3f> points{{1.05f, 0.05f, 0.55f}, {nan, 0.0f, 0.0f}, {0.0f, inf, 0.0f}, {0.0f, 0.0f, -inf}, {-1.05f, 0.05f, 0.55f}};
	const FrameUpdate update = grid.insert_frame(origin, points);
	EXPECT_TRUE(update.origin_valid);
	EXPECT_EQ(update.invalid_points, 3u);
	EXPECT_EQ(update.hit_cells, 2u);
	EXPECT_EQ(grid.invalid_points_total(), 3u);
	EXPECT_TRUE(grid.occupied({1.05, 0.05, 0.55}));

	const FrameUpdate rejected = grid.insert_frame(Eigen::Vector3d(nan, 0.0, 0.5), points);
	EXPECT_FALSE(rejected.origin_valid);
	EXPECT_EQ(rejected.invalid_points, points.size());
	EXPECT_EQ(rejected.cells_traversed, 0u);
	EXPECT_EQ(grid.rejected_frames(), 1u);
	EXPECT_EQ(grid.invalid_points_total(), 3u + points.size());
	grid.insert_frame(Eigen::Vector3d(1e30, 0.0, 0.0), points);
	EXPECT_EQ(grid.rejected_frames(), 2u);

	const Eigen::Vector3d bad(nan, 0.0, 0.0);
	EXPECT_EQ(grid.state(bad), CellState::unknown);
	EXPECT_FALSE(grid.occupied_inflated(bad));
	EXPECT_FALSE(grid.occupied_inflated({1e300, -1e300, 0.0}));
	EXPECT_TRUE(grid.segment_collides(bad, origin));
	EXPECT_EQ(grid.nearest_occupied_distance(bad, 1.0), 0.0);
	grid.move_to(bad);  // ignored
	EXPECT_TRUE(grid.occupied({1.05, 0.05, 0.55}));
	EXPECT_FALSE(LocalOccupancyGrid().configure(LocalOccupancyGridSettings{.size_cells = {100, 128, 64}}));
}

TEST(LocalOccupancyGrid, SegmentsCollideWithTheInflatedWallOnlyWithinTheClearance)
{
	LocalOccupancyGrid grid(small_grid());
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	grid.move_to(origin);
	grid.insert_frame(origin, wall(1.05, -0.58, 0.58, 0.02, 0.98));

	EXPECT_TRUE(grid.segment_collides({0.5, 0.0, 0.5}, {1.4, 0.0, 0.5}, {.inflated = false}));
	EXPECT_FALSE(grid.segment_collides({0.5, 0.0, 0.5}, {0.95, 0.3, 0.5}, {.inflated = false}));
	// Wall cells span x 1.0-1.1 m: a segment reaching x = 0.8 m enters the cell whose centre is
	// 0.3 m from theirs (within C_o); one stopping at 0.6 m stays 0.4 m away.
	EXPECT_TRUE(grid.segment_collides({0.2, 0.0, 0.5}, {0.8, 0.0, 0.5}, {.inflated = true}));
	EXPECT_FALSE(grid.segment_collides({0.2, 0.0, 0.5}, {0.8, 0.0, 0.5}, {.inflated = false}));
	EXPECT_FALSE(grid.segment_collides({0.2, 0.0, 0.5}, {0.6, 0.0, 0.5}, {.inflated = true}));
	// Unknown space (behind the wall, outside the window) blocks only when asked to.
	EXPECT_FALSE(grid.segment_collides({1.5, 1.2, 0.5}, {1.5, -1.2, 0.5}, {.inflated = false}));
	EXPECT_TRUE(grid.segment_collides({1.5, 1.2, 0.5}, {1.5, -1.2, 0.5}, {.inflated = false, .unknown_blocks = true}));
	EXPECT_FALSE(grid.segment_collides({0.3, 0.0, 0.5}, {5.0, 5.0, 0.5}, {.inflated = false}));
	EXPECT_TRUE(grid.segment_collides({0.3, 0.0, 0.5}, {5.0, 5.0, 0.5}, {.inflated = false, .unknown_blocks = true}));
}

TEST(LocalOccupancyGrid, NearestOccupiedDistanceAndCellListEqualABruteForce)
{
	LocalOccupancyGrid grid(small_grid());
	std::mt19937 rng(9);
	const Eigen::Vector3d centre(0.0, 0.0, 0.8);
	grid.move_to(centre);
	grid.insert_frame(centre, random_points(rng, centre, 1.4, 300));

	std::vector<Eigen::Vector3f> centres;
	const size_t n = grid.occupied_cell_centres(centres);
	ASSERT_EQ(n, centres.size());
	size_t brute = 0;
	Snapshot(grid).for_each([&](const Eigen::Vector3i &c) { brute += grid.cell_state(c) == CellState::occupied; });
	ASSERT_EQ(n, brute);

	std::uniform_real_distribution<double> u(-1.2, 1.2);

	for (int q = 0; q < 200; q++) {
		const Eigen::Vector3d p = centre + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng));
		double expected = std::numeric_limits<double>::infinity();

		for (const Eigen::Vector3f &c : centres) {
			const Eigen::Vector3d outside = ((c.cast<double>() - p).cwiseAbs() - Eigen::Vector3d::Constant(0.05)).cwiseMax(0.0);
			expected = std::min(expected, outside.norm());
		}

		const double radius_m = 0.4;
		const double found = grid.nearest_occupied_distance(p, radius_m);

		if (expected <= radius_m) {
			EXPECT_NEAR(found, expected, 1e-6);
		} else {
			EXPECT_TRUE(std::isinf(found)) << expected;
		}
	}
}

// LocalPlanner::check() skips the search where a sample is not inflated: every occupied cell,
// observed or predicted (a wide disc, interior cells included), is then farther than the inflation
// radius less a cell diagonal.
TEST(LocalOccupancyGrid, APointOutsideTheInflatedViewIsTheRadiusLessADiagonalClear)
{
	LocalOccupancyGridSettings settings = small_grid();
	settings.inflation_radius_m = 0.4;
	LocalOccupancyGrid grid(settings);
	std::mt19937 rng(17);
	const Eigen::Vector3d centre(0.0, 0.0, 0.8);
	grid.move_to(centre);
	grid.insert_frame(centre, random_points(rng, centre, 1.4, 120));
	PredictedObstacle disc;
	disc.from_m = {0.6, -0.4};
	disc.to_m = {0.9, -0.1};
	disc.radius_m = 0.35;
	disc.z_min_m = 0.0;
	disc.z_max_m = 1.6;
	ASSERT_GT(grid.set_predicted(std::span<const PredictedObstacle>(&disc, 1)), 0u);

	const double bound_m = settings.inflation_radius_m - std::sqrt(3.0) * settings.resolution_m;
	std::uniform_real_distribution<double> u(-1.5, 1.5);
	int outside = 0;

	for (int q = 0; q < 3000; q++) {
		const Eigen::Vector3d p = centre + Eigen::Vector3d(u(rng), u(rng), 0.5 * u(rng));

		if (!grid.occupied_inflated(p)) {
			outside++;
			EXPECT_GT(grid.nearest_occupied_distance(p, 1.0), bound_m) << p.transpose();
		}
	}

	EXPECT_GT(outside, 300);
}

TEST(LocalOccupancyGrid, AFrameOfTheSimulatedLidarInTheRoom)
{
	const rfa::sim::World world = rfa::planner::test::load_world("room.world");
	ASSERT_GT(world.obstacle_count(), 0u);
	rfa::planner::test::FrameSource lidar(world);
	const auto frame = lidar.next({0.0, 0.0, 1.0}, 0.0, 20000);
	ASSERT_EQ(frame.points_m.size(), 20000u);
	LocalOccupancyGrid grid;
	grid.move_to(frame.origin_m);
	const FrameUpdate update = grid.insert_frame(frame.origin_m, frame.points_m);
	EXPECT_EQ(update.invalid_points, 0u);
	EXPECT_GT(update.hit_cells, 5000u);

	// The west wall's face is at x = -1.9 m, the crate (0-1 m, 2.5-3.5 m) stands in the north-west.
	EXPECT_TRUE(grid.occupied({-1.95, 0.5, 1.5}));
	EXPECT_EQ(grid.state({1.0, 0.0, 1.0}), CellState::free);
	EXPECT_EQ(grid.state({-1.0, 1.0, 2.0}), CellState::free);
	EXPECT_TRUE(grid.occupied_inflated({-1.7, 0.5, 1.5}));
	EXPECT_FALSE(grid.occupied_inflated({-1.4, 0.5, 1.5}));
	EXPECT_TRUE(grid.segment_collides({0.5, 0.0, 1.0}, {0.5, 3.0, 0.5}));
	EXPECT_FALSE(grid.segment_collides({0.0, 0.0, 1.0}, {1.5, 0.5, 1.2}));

	// Every hit cell lies on a surface of the room: within a cell and the noise of a ray's end.
	std::vector<Eigen::Vector3f> centres;
	grid.occupied_cell_centres(centres);
	size_t near_surface = 0;

	for (const Eigen::Vector3f &c : centres) {
		near_surface += world.touches_obstacle(c.cast<double>(), 0.12, frame.time_s) || c.z() < 0.12;
	}

	EXPECT_GE(static_cast<double>(near_surface), 0.99 * static_cast<double>(centres.size()));
}

}  // namespace
