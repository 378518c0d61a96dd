// SPDX-License-Identifier: MIT
// Geometric A*: a hand-built maze with a known route, random mazes against Dijkstra, walled-off
// and blocked ends, the node budget, line-of-sight shortening, a hole in a 3-D wall, bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <string>
#include <vector>

#include <search/GridAstar.hpp>

namespace
{

using namespace rfa::planner;

/// A maze drawn in text, one character per cell of `cell_m` in a single layer: '#' is blocked,
/// and so is everything outside the drawing. Row 0 is y = 0.
struct Maze {
	std::vector<std::string> rows;
	double cell_m{1.0};

	int width() const { return static_cast<int>(rows[0].size()); }
	int height() const { return static_cast<int>(rows.size()); }
	bool blocked_cell(int x, int y) const { return x < 0 || y < 0 || x >= width() || y >= height() || rows[y][x] == '#'; }
	bool operator()(const Eigen::Vector3d &p) const
	{
		return blocked_cell(static_cast<int>(std::floor(p.x() / cell_m)), static_cast<int>(std::floor(p.y() / cell_m)));
	}
	SearchBox box() const { return {Eigen::Vector3d::Zero(), Eigen::Vector3d(width() * cell_m, height() * cell_m, cell_m)}; }
	Eigen::Vector3d centre(int x, int y) const { return {(x + 0.5) * cell_m, (y + 0.5) * cell_m, 0.5 * cell_m}; }
};

/// Shortest 8-connected path length in cells without corner cutting; infinity if unreachable.
double dijkstra(const Maze &maze, int sx, int sy, int gx, int gy)
{
	const int w = maze.width();
	std::vector<double> dist(static_cast<size_t>(w * maze.height()), std::numeric_limits<double>::infinity());
	using Item = std::pair<double, int>;
	std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
	dist[sy * w + sx] = 0.0;
	queue.push({0.0, sy * w + sx});

	while (!queue.empty()) {
		const auto [d, i] = queue.top();
		queue.pop();

		if (d > dist[i]) {
			continue;
		}

		const int x = i % w;
		const int y = i / w;

		for (int dx = -1; dx <= 1; dx++) {
			for (int dy = -1; dy <= 1; dy++) {
				if ((dx == 0 && dy == 0) || maze.blocked_cell(x + dx, y + dy)
				    || (dx != 0 && dy != 0 && (maze.blocked_cell(x + dx, y) || maze.blocked_cell(x, y + dy)))) {
					continue;
				}

				const double nd = d + std::sqrt(static_cast<double>(dx * dx + dy * dy));
				const int j = (y + dy) * w + x + dx;

				if (nd < dist[j]) {
					dist[j] = nd;
					queue.push({nd, j});
				}
			}
		}
	}

	return dist[gy * w + gx];
}

const Maze kSerpentine{{
	"SOOOOOO#",
	"######O#",
	"#OOOOOO#",
	"#O######",
	"#OOOOOG#",
}};

TEST(GridAstar, FindsTheKnownRouteThroughAHandBuiltMaze)
{
	GridAstar astar(GridAstarSettings{.resolution_m = 1.0, .shorten_path = false});
	const Maze &maze = kSerpentine;
	const auto result = astar.search(maze.centre(0, 0), maze.centre(6, 4), maze.box(), maze);
	ASSERT_EQ(result, SearchResult::found) << to_string(result);
	// 6 east, 2 north, 5 west, 2 north, 5 east: 20 cells, no diagonal fits in a 1-cell corridor.
	EXPECT_NEAR(GridAstar::length_m(astar.path()), 20.0, 1e-9);
	ASSERT_EQ(astar.path().size(), 21u);

	for (size_t i = 1; i < astar.path().size(); i++) {
		EXPECT_NEAR((astar.path()[i] - astar.path()[i - 1]).norm(), 1.0, 1e-12);
		EXPECT_FALSE(maze(astar.path()[i]));
	}

	// Shortened, the path keeps only its corners: straight runs are in sight of each other.
	GridAstar shortening(GridAstarSettings{.resolution_m = 1.0});
	ASSERT_EQ(shortening.search(maze.centre(0, 0), maze.centre(6, 4), maze.box(), maze), SearchResult::found);
	EXPECT_EQ(shortening.path().size(), 6u);
	EXPECT_NEAR(GridAstar::length_m(shortening.path()), 20.0, 1e-9);
}

TEST(GridAstar, RandomMazesGiveTheShortestPathsOfDijkstra)
{
	std::mt19937 rng(8);
	std::bernoulli_distribution wall(0.3);
	int found = 0;
	int unreachable = 0;
	GridAstar astar(GridAstarSettings{.shorten_path = false});

	for (int m = 0; m < 40; m++) {
		Maze maze;
		maze.cell_m = 0.1;
		maze.rows.assign(25, std::string(30, 'O'));

		for (auto &row : maze.rows) {
			for (char &c : row) {
				c = wall(rng) ? '#' : 'O';
			}
		}

		maze.rows[1][1] = 'O';
		maze.rows[23][28] = 'O';
		const double expected = dijkstra(maze, 1, 1, 28, 23) * maze.cell_m;
		const auto result = astar.search(maze.centre(1, 1), maze.centre(28, 23), maze.box(), maze);

		if (std::isinf(expected)) {
			EXPECT_EQ(result, SearchResult::no_path) << "maze " << m;
			unreachable++;
		} else {
			ASSERT_EQ(result, SearchResult::found) << "maze " << m;
			EXPECT_NEAR(GridAstar::length_m(astar.cell_path()), expected, 1e-9) << "maze " << m;
			found++;
		}
	}

	EXPECT_GT(found, 5);
	EXPECT_GT(unreachable, 5);
}

TEST(GridAstar, ReportsNoPathBlockedEndsAndTheBudget)
{
	const Maze walled{{
		"OOOOOOOO",
		"OOOO###O",
		"OOOO#G#O",
		"OOOO###O",
		"OOOOOOOO",
	}};
	GridAstar astar(GridAstarSettings{.resolution_m = 1.0});
	EXPECT_EQ(astar.search(walled.centre(0, 0), walled.centre(5, 2), walled.box(), walled), SearchResult::no_path);
	EXPECT_TRUE(astar.path().empty());
	EXPECT_EQ(astar.search(walled.centre(4, 1), walled.centre(0, 0), walled.box(), walled), SearchResult::start_blocked);
	EXPECT_EQ(astar.search(walled.centre(0, 0), walled.centre(6, 2), walled.box(), walled), SearchResult::goal_blocked);

	// A corner touching a corner is no passage: (5, 2) can be reached only diagonally.
	const Maze corners{{
		"OOOOOOOO",
		"OOOOO#OO",
		"OOOO#G#O",
		"OOOOO#OO",
		"OOOOOOOO",
	}};
	EXPECT_EQ(astar.search(corners.centre(0, 0), corners.centre(5, 2), corners.box(), corners), SearchResult::no_path);
	GridAstar cutting(GridAstarSettings{.resolution_m = 1.0, .allow_corner_cutting = true});
	EXPECT_EQ(cutting.search(corners.centre(0, 0), corners.centre(5, 2), corners.box(), corners), SearchResult::found);

	// 200 m x 200 m at 0.1 m in open space with a tiny budget.
	const auto open = [](const Eigen::Vector3d &) { return false; };
	const SearchBox big{Eigen::Vector3d(-100, -100, 0), Eigen::Vector3d(100, 100, 3)};
	GridAstar small(GridAstarSettings{.max_nodes = 500});
	const Eigen::Vector3d start(0, 0, 1);
	EXPECT_EQ(small.search(start, {50, 30, 2}, big, open), SearchResult::budget_exhausted);
	EXPECT_LE(small.created_nodes(), 500u);
	// Nearby, in open space: found, and shortened to the straight line.
	GridAstar astar_open;
	EXPECT_EQ(astar_open.search(start, {1.0, 0.3, 1.1}, big, open), SearchResult::found);
	EXPECT_LT(astar_open.created_nodes(), 5000u);
	EXPECT_EQ(astar_open.path().size(), 2u);
	EXPECT_NEAR(GridAstar::length_m(astar_open.path()), (Eigen::Vector3d(1.0, 0.3, 1.1) - start).norm(), 1e-9);
}

TEST(GridAstar, ShortenedPathsThroughAHoleInAWallStayFree)
{
	// A wall at x = 2.0-2.3 m with a 0.46 m square hole centred at (y, z) = (1.0, 2.0): 4 x 4
	// search cells fully free, their neighbours' centres blocked.
	const auto blocked = [](const Eigen::Vector3d &p) {
		const bool in_wall = p.x() >= 2.0 && p.x() < 2.3;
		const bool in_hole = std::abs(p.y() - 1.0) < 0.23 && std::abs(p.z() - 2.0) < 0.23;
		return in_wall && !in_hole;
	};
	const SearchBox box{Eigen::Vector3d(0, -2, 0), Eigen::Vector3d(4, 2, 3)};
	const Eigen::Vector3d start(0.55, -1.05, 0.55);
	const Eigen::Vector3d goal(3.55, 0.05, 0.55);
	GridAstar astar;
	ASSERT_EQ(astar.search(start, goal, box, blocked), SearchResult::found);
	const double cell_length = GridAstar::length_m(astar.cell_path());
	const double length = GridAstar::length_m(astar.path());
	// Through the hole: at least start -> hole -> goal.
	const Eigen::Vector3d hole(2.15, 1.0, 2.0);
	EXPECT_GE(length, (hole - start).norm() + (goal - hole).norm() - 0.4);
	EXPECT_LE(length, cell_length + 1e-9);
	EXPECT_LT(astar.path().size(), astar.cell_path().size() / 4);

	for (size_t i = 1; i < astar.path().size(); i++) {
		const Eigen::Vector3d a = astar.path()[i - 1];
		const Eigen::Vector3d b = astar.path()[i];

		for (double s = 0.0; s <= 1.0; s += 0.001) {
			ASSERT_FALSE(blocked(a + s * (b - a))) << "segment " << i << " at " << s;
		}
	}

	// Weighted A* expands fewer nodes for a path no shorter.
	GridAstar weighted(GridAstarSettings{.heuristic_weight = 2.0});
	ASSERT_EQ(weighted.search(start, goal, box, blocked), SearchResult::found);
	EXPECT_LT(weighted.expanded_nodes(), astar.expanded_nodes());
	EXPECT_GE(GridAstar::length_m(weighted.cell_path()), cell_length - 1e-9);
}

TEST(GridAstar, BadInputIsRefused)
{
	GridAstar astar;
	const auto open = [](const Eigen::Vector3d &) { return false; };
	const SearchBox box{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(2, 2, 2)};
	const double nan = std::numeric_limits<double>::quiet_NaN();
	EXPECT_EQ(astar.search({nan, 1, 1}, {1, 1, 1}, box, open), SearchResult::invalid_input);
	EXPECT_EQ(astar.search({1, 1, 1}, {3, 1, 1}, box, open), SearchResult::invalid_input);
	EXPECT_EQ(astar.search({1, 1, 1}, {1, 1, 1}, SearchBox{}, open), SearchResult::invalid_input);
	EXPECT_EQ(astar.search({1, 1, 1}, {1.02, 1.01, 1}, box, open), SearchResult::found);
	EXPECT_EQ(astar.path().size(), 2u);
	EXPECT_FALSE(astar.configure(GridAstarSettings{.heuristic_weight = 0.5}));
	EXPECT_STREQ(to_string(SearchResult::budget_exhausted), "budget_exhausted");
	EXPECT_STREQ(to_string(SearchResult::goal_blocked), "goal_blocked");
}

}  // namespace
