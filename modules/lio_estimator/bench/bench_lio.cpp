// SPDX-License-Identifier: MIT
// bench_lio: time per 10 Hz sweep of the simulated MID-360 (about 20 000 points), by phase
// (de-skew, downsample, search, update, map), in the room and along the forest while hovering,
// flying and spinning at 12 rad/s. Goal: mean <= 5 ms and p99 <= 10 ms per sweep on one core.
#include <algorithm>
#include <array>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include <lio/LidarInertialOdometry.hpp>
#include <lio/test/simulated_flight.hpp>
#include <time/perf_counter.hpp>

namespace
{

using namespace rfa::lio;
using namespace rfa::lio::test;

uint64_t clock_us()
{
	return rfa::perf_counter_ns() / 1000;
}

struct Case {
	const char *name;
	const char *world;
	Motion motion;
};

struct Times {
	std::vector<double> total_ms;
	std::array<std::vector<double>, 5> phase_ms;
	std::vector<double> points;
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

Times run(const Case &c)
{
	const rfa::sim::World world = load_world(c.world);
	LidarInertialOdometry lio;
	Times times;
	FlightOptions options;
	options.duration_s = 8.0;

	simulate_flight(
		c.motion, world, options, [&](const ImuSample &sample, const Eigen::Matrix3d &, double) { lio.add_imu(sample); },
		[&](const std::vector<LidarPoint> &points, uint64_t end_us) {
			const uint64_t start = clock_us();
			const auto result = lio.process_scan(points, end_us, &clock_us);
			const double total_ms = static_cast<double>(clock_us() - start) * 1e-3;

			// The first sweeps build the map; the rest are the steady state.
			if (result == LidarInertialOdometry::ScanResult::updated && end_us > 3000000) {
				times.total_ms.push_back(total_ms);
				times.points.push_back(static_cast<double>(points.size()));

				for (size_t p = 0; p < 5; p++) {
					times.phase_ms[p].push_back(lio.last_scan().phase_us[p] * 1e-3);
				}
			}
		});
	return times;
}

}  // namespace

int main()
{
	Motion hover;
	Motion flying;
	flying.amplitude_m = {1.5, 1.0, 0.3};
	flying.omega_rad_s = {0.67, 1.33, 0.5};
	flying.tilt_rate_rad_s = 0.3;
	Motion spinning = flying;
	spinning.tilt_rate_rad_s = 0.6;
	spinning.spin_rad_s = 12.0;
	Motion forest_flying = flying;
	forest_flying.start_m = {0.0, -11.0, 1.5};
	forest_flying.amplitude_m = {4.0, 0.5, 0.2};
	forest_flying.omega_rad_s = {0.25, 0.5, 0.5};
	Motion forest_spinning = forest_flying;
	forest_spinning.spin_rad_s = 12.0;
	forest_spinning.tilt_rate_rad_s = 0.6;

	const std::vector<Case> cases{{"room, hovering", "room.world", hover},
				      {"room, flying", "room.world", flying},
				      {"room, spinning 12 rad/s", "room.world", spinning},
				      {"forest edge, flying", "forest.world", forest_flying},
				      {"forest edge, spinning 12 rad/s", "forest.world", forest_spinning}};

	std::printf("bench_lio: per 10 Hz sweep, one core [ms]; goal mean <= 5, p99 <= 10\n\n");
	std::printf("| case | points | mean | p99 | de-skew | downsample | search | update | map |\n");
	std::printf("|---|---|---|---|---|---|---|---|---|\n");

	for (const Case &c : cases) {
		const Times t = run(c);
		std::printf("| %s | %.0f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n", c.name, mean(t.points), mean(t.total_ms),
			    p99(t.total_ms), mean(t.phase_ms[0]), mean(t.phase_ms[1]), mean(t.phase_ms[2]), mean(t.phase_ms[3]),
			    mean(t.phase_ms[4]));
	}

	std::printf("\nPhases are means; FAST-LIO2 reports up to 100 Hz on a desktop i7, Faster-LIO about twice that.\n");
	return 0;
}
