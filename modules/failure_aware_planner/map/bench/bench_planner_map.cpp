// SPDX-License-Identifier: MIT
// bench_planner_map: the planner's maps and searches on frames of the simulated MID-360 (20 000
// points each) flown through the room and the forest, one core (thread CPU time).
//  - local grid: window move + insert per frame for the ray-casting choices, and how far each
//    map is from the exact one's after the flight. Goal: mean <= 2 ms per frame.
//  - OctoMap: insert_frame of the same frames (the global map, fed at a low rate) for its ray
//    choices, how far each map is from OctoMap's own insertPointCloud's, and the cost of
//    draining its changes every frame.
//  - searches on the inflated local grid (unknown space free, as EGO-Planner does): geometric A*
//    and kinodynamic A* at the nominal and the post-failure a_max.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <utility>
#include <vector>

#include <time.h>

#include <map/GlobalOctoMap.hpp>
#include <map/LocalOccupancyGrid.hpp>
#include <map/test/simulated_frames.hpp>
#include <octomap/OcTree.h>
#include <search/GridAstar.hpp>
#include <search/KinodynamicAstar.hpp>

namespace
{

using namespace rfa::planner;
using rfa::planner::test::FrameSource;
using rfa::planner::test::LidarFrame;

constexpr size_t kPointsPerFrame = 20000;
constexpr int kFrames = 60;
constexpr int kOctoMapFrames = 8;
constexpr int kSearchRepeats = 20;
constexpr double kClearance_m = 0.4;  // C_o as the planner flies it (PLN_CLEARANCE)

/// The thread's CPU time: the machine is shared, and a descheduled thread is no slower code.
double cpu_ms()
{
	timespec t{};
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double mean(const std::vector<double> &v)
{
	return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double p99(std::vector<double> v)
{
	if (v.empty()) {
		return 0.0;
	}

	std::sort(v.begin(), v.end());
	return v[static_cast<size_t>(0.99 * static_cast<double>(v.size() - 1))];
}

struct Flight {
	const char *name;
	std::vector<LidarFrame> frames;
	Eigen::Vector3d search_start_m;
	Eigen::Vector3d search_goal_m;
};

/// Frames along a path through the room: a wavy line across it, turning as it goes.
Flight room_flight(const rfa::sim::World &world)
{
	Flight flight{"room", {}, {0.0, 0.0, 1.0}, {5.0, 0.6, 1.2}};
	FrameSource lidar(world);

	for (int k = 0; k < kFrames; k++) {
		const double s = static_cast<double>(k) / (kFrames - 1);
		const Eigen::Vector3d p(0.5 + 3.5 * s, std::sin(2.0 * std::numbers::pi * s), 1.0 + 0.3 * std::sin(4.0 * std::numbers::pi * s));
		flight.frames.push_back(lidar.next(p, 0.3 * k, kPointsPerFrame));
	}

	return flight;
}

/// Frames along the forest's axis, 0.3 m apart (3 m/s at 10 Hz).
Flight forest_flight(const rfa::sim::World &world)
{
	Flight flight{"forest", {}, {2.0, 0.0, 1.5}, {8.0, 0.5, 1.5}};
	FrameSource lidar(world);

	for (int k = 0; k < kFrames; k++) {
		flight.frames.push_back(lidar.next({0.3 * k, 0.0, 1.5}, 0.0, kPointsPerFrame));
	}

	return flight;
}

struct GridRun {
	std::vector<double> update_ms;  ///< move_to + insert_frame, from the second frame on
	std::vector<double> move_ms;    ///< move_to alone
	double first_ms{0.0};
	double rays{0.0};
	double cells_walked{0.0};
	double flips{0.0};
};

GridRun fly_grid(LocalOccupancyGrid &grid, const std::vector<LidarFrame> &frames)
{
	GridRun run;

	for (size_t k = 0; k < frames.size(); k++) {
		const double t0 = cpu_ms();
		grid.move_to(frames[k].origin_m);
		const double t1 = cpu_ms();
		const FrameUpdate u = grid.insert_frame(frames[k].origin_m, frames[k].points_m);
		const double ms = cpu_ms() - t0;

		if (k == 0) {
			run.first_ms = ms;
			continue;
		}

		run.update_ms.push_back(ms);
		run.move_ms.push_back(t1 - t0);
		run.rays += u.rays_cast;
		run.cells_walked += u.cells_traversed;
		run.flips += u.flips;
	}

	const double n = static_cast<double>(run.update_ms.size());
	run.rays /= n;
	run.cells_walked /= n;
	run.flips /= n;
	return run;
}

struct Agreement {
	double known_same{1.0};      ///< share of the exact grid's known cells in the same state
	double phantom{0.0};         ///< share of the exact grid's free cells occupied in the other, away from its obstacles
	double missed{0.0};          ///< share of the exact grid's occupied cells not occupied in the other
};

/// How far `other` is from the exact grid (same window, same frames).
Agreement compare(const LocalOccupancyGrid &exact, const LocalOccupancyGrid &other)
{
	const Eigen::Vector3i lo = exact.window_min_cell();
	const Eigen::Vector3i size = exact.settings().size_cells;
	size_t known = 0, same = 0, free = 0, phantom = 0, occupied = 0, missed = 0;

	for (int x = 0; x < size.x(); x++) {
		for (int y = 0; y < size.y(); y++) {
			for (int z = 0; z < size.z(); z++) {
				const Eigen::Vector3i c = lo + Eigen::Vector3i(x, y, z);
				const CellState s = exact.cell_state(c);
				const CellState o = other.cell_state(c);
				known += s != CellState::unknown;
				same += s != CellState::unknown && o == s;
				free += s == CellState::free;
				// Phantoms next to a real obstacle only thicken it; count the others.
				bool near_obstacle = false;

				for (int i = -1; i <= 1 && s == CellState::free && o == CellState::occupied; i++) {
					for (int j = -1; j <= 1; j++) {
						for (int k = -1; k <= 1; k++) {
							near_obstacle = near_obstacle || exact.cell_state(c + Eigen::Vector3i(i, j, k)) == CellState::occupied;
						}
					}
				}

				phantom += s == CellState::free && o == CellState::occupied && !near_obstacle;
				occupied += s == CellState::occupied;
				missed += s == CellState::occupied && o != CellState::occupied;
			}
		}
	}

	const auto share = [](size_t a, size_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
	return {share(same, known), share(phantom, free), share(missed, occupied)};
}

struct SearchTimes {
	std::vector<double> ms;
	SearchResult result{SearchResult::invalid_input};
	uint32_t expanded{0};
	double length_or_duration{0.0};
};

template <class Search> SearchTimes time_search(Search search)
{
	SearchTimes t;

	for (int i = 0; i < kSearchRepeats; i++) {
		const double t0 = cpu_ms();
		search(t);
		t.ms.push_back(cpu_ms() - t0);
	}

	return t;
}

void print_search(const char *world, const char *what, const SearchTimes &t, const char *unit)
{
	std::printf("| %s | %s | %s | %.3f | %.3f | %u | %.2f %s |\n", world, what, to_string(t.result), mean(t.ms), p99(t.ms), t.expanded,
		    t.length_or_duration, unit);
}

struct GridCase {
	const char *name;
	RayCasting ray_casting;
	int block_cells;
	double stop_near_sensor_m;
	bool sort_rays;
	double wide_blocks_beyond_m{0.0};
};

void run(const Flight &flight)
{
	const std::array<GridCase, 10> cases{{{"every_point", RayCasting::every_point, 1, 0.0, false},
					     {"every_point, sorted", RayCasting::every_point, 1, 0.0, true},
					     {"one per end cell, sorted", RayCasting::one_per_end_block, 1, 0.0, true},
					     {"one per 2^3 end block", RayCasting::one_per_end_block, 2, 0.0, false},
					     {"one per 2^3 end block, sorted (default)", RayCasting::one_per_end_block, 2, 0.0, true},
					     {"one per 4^3 end block, sorted", RayCasting::one_per_end_block, 4, 0.0, true},
					     {"one per 2^3 end block, 4^3 beyond 4 m, sorted", RayCasting::one_per_end_block, 2, 0.0, true, 4.0},
					     {"every_point, sorted, stop near sensor 2 m", RayCasting::every_point, 1, 2.0, true},
					     {"one per end cell, sorted, stop near sensor 2 m", RayCasting::one_per_end_block, 1, 2.0, true},
					     {"one per 2^3 end block, sorted, stop near sensor 2 m", RayCasting::one_per_end_block, 2, 2.0, true}}};
	LocalOccupancyGrid exact;

	for (const GridCase &c : cases) {
		LocalOccupancyGridSettings s;
		s.inflation_radius_m = kClearance_m;
		s.ray_casting = c.ray_casting;
		s.ray_block_cells = c.block_cells;
		s.stop_near_sensor_m = c.stop_near_sensor_m;
		s.sort_rays = c.sort_rays;
		s.wide_blocks_beyond_m = c.wide_blocks_beyond_m;
		LocalOccupancyGrid grid(s);
		const GridRun r = fly_grid(grid, flight.frames);

		if (&c == &cases[0]) {
			exact.configure(s);
			fly_grid(exact, flight.frames);
		}

		const Agreement a = compare(exact, grid);
		std::printf("| %s | %s | %.2f | %.2f | %.2f | %.2f | %.0f | %.0f | %.0f | %.2f | %.3f | %.3f |\n", flight.name, c.name, mean(r.update_ms),
			    p99(r.update_ms), mean(r.move_ms), r.first_ms, r.rays, r.cells_walked, r.flips, 100.0 * a.known_same, 100.0 * a.phantom,
			    100.0 * a.missed);
	}
}

struct OctoMapCase {
	const char *name;
	OctoMapRays rays;
	int block_voxels;
	bool track_changes;
};

struct OctoMapRun {
	std::vector<double> ms;   ///< insert_frame (and drain_changes when tracking), per frame
	size_t changes{0};        ///< changes drained over the frames
};

OctoMapRun fly_octomap(GlobalOctoMap &octomap, const std::vector<LidarFrame> &frames)
{
	OctoMapRun run;

	for (int k = 0; k < kOctoMapFrames; k++) {
		const double t0 = cpu_ms();
		octomap.insert_frame(frames[k].origin_m, frames[k].points_m);

		if (octomap.settings().track_changes) {
			run.changes += octomap.drain_changes([](const Eigen::Vector3d &, bool) {});
		}

		run.ms.push_back(cpu_ms() - t0);
	}

	return run;
}

struct OctoMapAgreement {
	double kept{1.0};    ///< share of the exact map's occupied voxels occupied in the other
	double extra{0.0};   ///< the other's occupied voxels free or unknown in the exact map, per exact occupied voxel
	double known{1.0};   ///< share of the exact map's known voxels known in the other
};

/// Sums over the leaves of `a` that are occupied (or known) in it whether they are in `b`, each
/// leaf sampled at its centre and weighted by its volume in voxels (pruned leaves are larger).
template <class F> void for_each_leaf(const GlobalOctoMap &a, F f)
{
	for (auto it = a.tree().begin_leafs(); it != a.tree().end_leafs(); ++it) {
		const double voxels = std::ldexp(1.0, 3 * static_cast<int>(a.tree().getTreeDepth() - it.getDepth()));
		f(Eigen::Vector3d(it.getX(), it.getY(), it.getZ()), a.tree().isNodeOccupied(*it), voxels);
	}
}

OctoMapAgreement octomap_agreement(const GlobalOctoMap &exact, const GlobalOctoMap &other)
{
	double occupied = 0.0, kept = 0.0, known = 0.0, still_known = 0.0, extra = 0.0;
	for_each_leaf(exact, [&](const Eigen::Vector3d &c, bool is_occupied, double voxels) {
		const CellState s = other.state(c);
		known += voxels;
		still_known += s != CellState::unknown ? voxels : 0.0;
		occupied += is_occupied ? voxels : 0.0;
		kept += is_occupied && s == CellState::occupied ? voxels : 0.0;
	});
	for_each_leaf(other, [&](const Eigen::Vector3d &c, bool is_occupied, double voxels) {
		extra += is_occupied && !exact.occupied(c) ? voxels : 0.0;
	});
	return {occupied > 0.0 ? kept / occupied : 1.0, occupied > 0.0 ? extra / occupied : 0.0, known > 0.0 ? still_known / known : 1.0};
}

void run_octomap(const Flight &flight)
{
	const std::array<OctoMapCase, 5> cases{{{"every_point", OctoMapRays::every_point, 1, false},
						{"one per end voxel (discretize)", OctoMapRays::one_per_end_voxel, 1, false},
						{"one per 2^3 end block (default)", OctoMapRays::one_per_end_block, 2, false},
						{"one per 2^3 end block, changes drained", OctoMapRays::one_per_end_block, 2, true},
						{"one per 4^3 end block", OctoMapRays::one_per_end_block, 4, false}}};
	GlobalOctoMap exact(GlobalOctoMapSettings{.rays = OctoMapRays::every_point});
	fly_octomap(exact, flight.frames);

	for (const OctoMapCase &c : cases) {
		GlobalOctoMap octomap(GlobalOctoMapSettings{.rays = c.rays, .ray_block_voxels = c.block_voxels, .track_changes = c.track_changes});
		const OctoMapRun r = fly_octomap(octomap, flight.frames);
		const OctoMapAgreement a = octomap_agreement(exact, octomap);
		std::printf("| %s | %s | %.1f | %.1f | %zu | %.1f | %.2f | %.2f | %.2f | %zu |\n", flight.name, c.name, mean(r.ms),
			    *std::max_element(r.ms.begin(), r.ms.end()), octomap.leaf_count(), static_cast<double>(octomap.memory_bytes()) / 1e6,
			    100.0 * a.kept, 100.0 * a.extra, 100.0 * a.known, r.changes);
	}
}

void run_searches(const Flight &flight, LocalOccupancyGrid &grid)
{
	// The grid at the search start, filled from the frames of the flight near it.
	grid.clear();
	grid.move_to(flight.search_start_m);

	for (const LidarFrame &f : flight.frames) {
		if ((f.origin_m - flight.search_start_m).norm() < 3.0) {
			grid.insert_frame(f.origin_m, f.points_m);
		}
	}

	const auto blocked = [&](const Eigen::Vector3d &p) { return grid.occupied_inflated(p); };
	SearchBox box{grid.window_min_m(), grid.window_max_m()};
	box.min_m.z() = 0.3;
	box.max_m.z() = 2.5;
	Eigen::Vector3d goal = flight.search_goal_m;

	// The nominal goal may fall into a tree's clearance: take the nearest free point.
	for (double r = 0.0; r < 1.0 && blocked(goal); r += 0.1) {
		for (int a = 0; a < 8 && blocked(goal); a++) {
			goal = flight.search_goal_m + r * Eigen::Vector3d(std::cos(a * std::numbers::pi / 4), std::sin(a * std::numbers::pi / 4), 0.0);
		}
	}

	GridAstar astar;
	const SearchTimes a = time_search([&](SearchTimes &t) {
		t.result = astar.search(flight.search_start_m, goal, box, blocked);
		t.expanded = astar.expanded_nodes();
		t.length_or_duration = GridAstar::length_m(astar.path());
	});
	print_search(flight.name, "GridAstar 0.1 m", a, "m");

	KinodynamicAstar kino;
	const Eigen::Vector3d zero = Eigen::Vector3d::Zero();

	for (const KinodynamicLimits &limits : {KinodynamicLimits{2.0, 3.0}, KinodynamicLimits{2.0, 1.0}}) {
		const SearchTimes k = time_search([&](SearchTimes &t) {
			t.result = kino.search(flight.search_start_m, zero, goal, zero, limits, box, blocked);
			t.expanded = kino.expanded_nodes();
			t.length_or_duration = kino.duration_s();
		});
		print_search(flight.name, limits.a_max_m_s2 > 2.0 ? "KinodynamicAstar a_max 3" : "KinodynamicAstar a_max 1 (failure)", k, "s");
	}

	std::printf("| %s | (query: (%.1f, %.1f, %.1f) -> (%.2f, %.2f, %.2f)) | | | | | |\n", flight.name, flight.search_start_m.x(),
		    flight.search_start_m.y(), flight.search_start_m.z(), goal.x(), goal.y(), goal.z());
}

}  // namespace

int main()
{
	const rfa::sim::World room = rfa::planner::test::load_world("room.world");
	const rfa::sim::World forest = rfa::planner::test::load_world("forest.world");
	const std::array<Flight, 2> flights{room_flight(room), forest_flight(forest)};

	std::printf("bench_planner_map: per %zu-point frame of the simulated MID-360 (%d frames per world), one core [ms]; goal mean <= 2\n\n",
		    kPointsPerFrame, kFrames);
	std::printf("Local grid 12.8 x 12.8 x 6.4 m at 0.1 m, 10 m range: move_to + insert_frame (thread CPU time); the map after the flight\n");
	std::printf("against every_point's [%% of its known cells in the same state, %% of its free cells occupied away from its obstacles\n");
	std::printf("(phantoms), %% of its occupied cells missed].\n\n");
	std::printf("| world | ray casting | mean | p99 | of which move_to | first frame | rays | cells walked | flips | same | phantom | missed |\n");
	std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");

	for (const Flight &f : flights) {
		run(f);
	}

	std::printf("\nOctoMap (0.1 m, 10 m range), insert_frame of the first %d frames; against every_point's map [%% of its occupied\n", kOctoMapFrames);
	std::printf("voxels occupied, occupied voxels it has not in %% of its occupied ones, %% of its known voxels known], and the\n");
	std::printf("occupancy changes drained:\n\n");
	std::printf("| world | rays | mean | max | leaves | memory [MB] | occupied kept | extra occupied | known | changes |\n");
	std::printf("|---|---|---|---|---|---|---|---|---|---|\n");

	for (const Flight &f : flights) {
		run_octomap(f);
	}

	std::printf("\n");
	std::printf("| world | search (inflated local grid, C_o %.1f m) | result | mean | p99 | expanded | path |\n", kClearance_m);
	std::printf("|---|---|---|---|---|---|---|\n");
	LocalOccupancyGridSettings search_grid;
	search_grid.inflation_radius_m = kClearance_m;
	LocalOccupancyGrid grid(search_grid);

	for (const Flight &f : flights) {
		run_searches(f, grid);
	}

	return 0;
}
