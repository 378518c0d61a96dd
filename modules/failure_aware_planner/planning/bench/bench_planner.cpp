// SPDX-License-Identifier: MIT
// bench_planner: one replan (front end + back end + final check) on local grids mapped from the
// simulated MID-360 in the room (between the mission's waypoints) and the forest (along its axis
// to the far end), one core (thread CPU time), for each front end and each L-BFGS back end, with
// the limits on four rotors and after a failure (Eq. 33 at the default vehicle: 2.26 m/s^2).
// Goal: mean replan <= 2 ms. Both optimisers solve the same problems; their final costs are
// compared problem by problem.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include <time.h>

#include <map/LocalOccupancyGrid.hpp>
#include <map/test/simulated_frames.hpp>
#include <planning/LocalPlanner.hpp>

namespace
{

using namespace rfa::planner;
using rfa::planner::test::FrameSource;

constexpr size_t kPointsPerFrame = 20000;
constexpr int kFramesPerPlace = 8;  // turning on the spot: the map a vehicle has after a few sweeps
constexpr int kRepeats = 5;
// The clearances the planner flies with (PLN_CLEARANCE, PLN_CHECK_CLR, PLN_TUBE_CLR).
constexpr double kClearance_m = 0.4;
constexpr double kCheckClearance_m = 0.2;
constexpr double kTubeClearance_m = 0.3;

uint64_t thread_cpu_ns()
{
	timespec t{};
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return static_cast<uint64_t>(t.tv_sec) * 1000000000ull + static_cast<uint64_t>(t.tv_nsec);
}

LocalOccupancyGridSettings grid_settings()
{
	LocalOccupancyGridSettings s;
	s.inflation_radius_m = kClearance_m;
	return s;
}

struct Problem {
	LocalOccupancyGrid grid{grid_settings()};
	PlanRequest request;
};

void map_place(LocalOccupancyGrid &grid, FrameSource &lidar, const Eigen::Vector3d &position)
{
	grid.move_to(position);

	for (int k = 0; k < kFramesPerPlace; k++) {
		const test::LidarFrame f = lidar.next(position, 0.8 * k, kPointsPerFrame);
		grid.insert_frame(f.origin_m, f.points_m);
	}
}

/// Plans from `from` to `to`, at rest and already flying towards it.
void add_problems(std::vector<Problem> &problems, const rfa::sim::World &world, const Eigen::Vector3d &from, const Eigen::Vector3d &to)
{
	FrameSource lidar(world, 7);
	Problem base;
	map_place(base.grid, lidar, from);

	for (const double speed : {0.0, 0.8}) {
		Problem p = base;
		p.request.start_us = 1000000;
		p.request.head.position_m = from;
		p.request.head.velocity_m_s = (to - from).normalized() * speed;
		p.request.goal_m = to;
		p.request.z_min_m = 0.3;
		p.request.z_max_m = 3.0;
		problems.push_back(std::move(p));
	}
}

struct Row {
	int plans{0};
	int planned{0};
	std::vector<double> front_us, back_us, check_us, total_us;
	double evaluations{0.0};  ///< cost evaluations (NLopt reports no iterations)
	int kinodynamic_guides{0};
	std::vector<double> costs;  ///< per problem, NaN where none was planned
};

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

Row run(std::vector<Problem> &problems, FrontEnd front_end, OptimiserBackend backend, const DynamicLimits &limits)
{
	LocalPlannerSettings settings;
	settings.cost.clearance_m = kClearance_m;
	settings.min_clearance_m = kCheckClearance_m;
	settings.tube_clearance_m = kTubeClearance_m;
	settings.front_end = front_end;
	settings.backend = backend;
	LocalPlanner planner(settings, &thread_cpu_ns);
	Row row;

	for (Problem &p : problems) {
		p.request.limits = limits;
		double cost = std::nan("");

		for (int r = 0; r < kRepeats; r++) {
			const PlanOutcome out = planner.plan(p.request, p.grid);
			row.plans++;
			row.front_us.push_back(out.time_front_end_us);
			row.back_us.push_back(out.time_back_end_us);
			row.check_us.push_back(out.time_check_us);
			row.total_us.push_back(out.time_front_end_us + out.time_back_end_us + out.time_check_us);
			row.evaluations += out.optimisation.evaluations;
			row.kinodynamic_guides += out.front_end == FrontEnd::kinodynamic ? 1 : 0;

			if (out.status == PlanStatus::planned) {
				row.planned++;
				cost = out.cost.total;
			}
		}

		row.costs.push_back(cost);
	}

	row.evaluations /= std::max(1, row.plans);
	return row;
}

}  // namespace

int main()
{
	const rfa::sim::World room = test::load_world("room.world");
	const rfa::sim::World forest = test::load_world("forest.world");
	struct World {
		const char *name;
		std::vector<Problem> problems;
	};
	std::vector<World> worlds(2);
	worlds[0].name = "room";
	worlds[1].name = "forest";
	const Eigen::Vector3d waypoints[] = {{0.0, 0.0, 1.2}, {2.5, -1.8, 1.2}, {7.0, -1.9, 1.2}, {7.0, 1.2, 1.2},
					     {3.0, 0.8, 1.2}, {0.5, 1.8, 1.2}, {0.0, -1.5, 1.2}};

	for (size_t i = 0; i + 1 < std::size(waypoints); i++) {
		add_problems(worlds[0].problems, room, waypoints[i], waypoints[i + 1]);
	}

	for (double x = 2.0; x <= 29.0; x += 3.0) {
		add_problems(worlds[1].problems, forest, {x, 0.0, 1.5}, {33.0, 0.0, 1.5});
	}

	std::printf("bench_planner: one replan on local grids from %d sweeps of %zu points, one core [us]; goal mean total <= 2000\n\n",
		    kFramesPerPlace, kPointsPerFrame);
	std::printf("| world | limits | front end | optimiser | plans | planned | front end | back end | check | total mean | total p99 | "
		    "evaluations | kinodynamic guides | cost vs Lewis-Overton: median | within 1 %% |\n");
	std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");

	struct Limits {
		const char *name;
		DynamicLimits limits;
	};
	const Limits limit_sets[] = {{"four rotors", {1.0, 3.0, 20.0}}, {"after a failure", {0.8, 2.26, 20.0}}};

	for (World &w : worlds) {
		for (const Limits &l : limit_sets) {
			for (const FrontEnd front : {FrontEnd::kinodynamic, FrontEnd::geometric}) {
				const Row lo = run(w.problems, front, OptimiserBackend::lewis_overton, l.limits);
				const Row nl = run(w.problems, front, OptimiserBackend::nlopt, l.limits);

				for (const Row *row : {&lo, &nl}) {
					// The final cost relative to Lewis-Overton's on the problems both planned.
					std::vector<double> ratio;

					for (size_t i = 0; i < row->costs.size(); i++) {
						if (std::isfinite(row->costs[i]) && std::isfinite(lo.costs[i]) && lo.costs[i] > 0.0) {
							ratio.push_back(row->costs[i] / lo.costs[i]);
						}
					}

					// The median: a problem that one optimiser leaves to the second attempt (ten times
					// the penalties) ends at a cost several times the other's and would sway a mean.
					std::sort(ratio.begin(), ratio.end());
					const double median = ratio.empty() ? std::nan("") : ratio[ratio.size() / 2];
					const double within = ratio.empty() ? 0.0
									     : 100.0 * static_cast<double>(std::count_if(ratio.begin(), ratio.end(),
									     [](double r) { return std::abs(r - 1.0) <= 0.01; })) / static_cast<double>(ratio.size());
					std::printf("| %s | %s | %s | %s | %d | %.0f %% | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f %% | %.3f | %.0f %% |\n", w.name,
						    l.name, front == FrontEnd::kinodynamic ? "kinodynamic A*" : "geometric A*",
						    row == &lo ? "Lewis-Overton" : "NLopt LD_LBFGS", row->plans,
						    100.0 * row->planned / std::max(1, row->plans), mean(row->front_us), mean(row->back_us), mean(row->check_us),
						    mean(row->total_us), p99(row->total_us), row->evaluations,
						    100.0 * row->kinodynamic_guides / std::max(1, row->plans), median, within);
				}
			}
		}
	}

	return 0;
}
