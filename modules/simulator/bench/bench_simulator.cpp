// SPDX-License-Identifier: MIT
// Simulator costs. Goals: ray casting in `forest` >= 4 million rays/s on one core; plant + sensors
// for 60 simulated seconds >= 50x real time without the LiDAR and >= 10x with it.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

#include <plant/Random.hpp>
#include <plant/Simulation.hpp>
#include <world/WorldFile.hpp>

namespace
{

using namespace rfa::sim;

World forest()
{
	World world;
	const WorldLoad load = load_world_file(std::string(RFA_ROMFS_DIR) + "/worlds/forest.world", world);

	if (!load.ok) {
		std::fprintf(stderr, "%s\n", load.error.c_str());
		std::abort();
	}

	return world;
}

void BM_RaycastForest(benchmark::State &state)
{
	const World world = forest();
	LidarModel lidar;
	Random random(1);
	std::vector<Eigen::Vector3d> origins(1024);
	std::vector<Eigen::Vector3d> directions(4096);  // the LiDAR's pattern, computed outside the timing

	for (auto &o : origins) {
		o = {random.uniform(2, 32), random.uniform(-10, 10), 1.0};  // flight level inside the forest
	}

	for (size_t i = 0; i < directions.size(); i++) {
		directions[i] = lidar.direction(i * 7919);
	}

	uint64_t k = 0;
	size_t hits = 0;

	for (auto _ : state) {
		RayHit hit{};
		hits += world.raycast(origins[k & 1023], directions[(k * 13) & 4095], 40.0, 0.0, hit);
		k++;
	}

	state.SetItemsProcessed(static_cast<int64_t>(k));
	state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(k);
}

/// 60 s of hover at 1 m inside the forest: plant, IMU, ESC telemetry, odometry, optionally LiDAR.
void BM_Simulate60s(benchmark::State &state)
{
	const bool lidar = state.range(0) != 0;
	SimulatorConfig config;
	config.lidar_enabled = lidar;
	double realtime_factor = 0.0;
	size_t points = 0;

	for (auto _ : state) {
		Simulation sim(config);
		sim.set_world(forest());
		RigidBodyState start;
		start.position_m = {15.5, 0.3, 1.0};
		sim.reset(start, false);
		const double rpm = std::sqrt(config.plant.vehicle.mass_kg * config.plant.gravity_m_s2 / 4.0
					     / config.plant.vehicle.thrust_coefficient_n_rpm2);

		for (int i = 0; i < 4; i++) {
			sim.plant().motor(i).set_speed_rpm(rpm);
		}

		const auto begin = std::chrono::steady_clock::now();

		while (sim.time_us() < 60000000) {
			points += sim.sensors().lidar.size();
			sim.step({rpm, rpm, rpm, rpm});
		}

		const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
		realtime_factor = 60.0 / wall_s;
		benchmark::DoNotOptimize(sim.plant().state());
	}

	state.counters["realtime_factor"] = realtime_factor;
	state.counters["lidar_points_per_sim_s"] = static_cast<double>(points) / 60.0 / static_cast<double>(state.iterations());
}

BENCHMARK(BM_RaycastForest)->Name("raycast/forest");
BENCHMARK(BM_Simulate60s)->Name("simulate_60s/lidar")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
