// SPDX-License-Identifier: MIT
// The world file parser on any text: a rejected file leaves the world empty and names FILE:LINE;
// an accepted one holds only finite shapes with positive sizes, and rays cast into it report
// finite distances inside their range with unit normals.
#include <cmath>
#include <cstdint>
#include <string>

#include <world/WorldFile.hpp>

#include "fuzz_check.hpp"

namespace
{

bool finite(const Eigen::MatrixXd &m)
{
	return m.allFinite();
}

void check_shapes(const rfa::sim::World &world)
{
	for (const rfa::sim::Box &b : world.boxes()) {
		FUZZ_CHECK(finite(b.centre_m) && finite(b.size_m) && std::isfinite(b.yaw_rad));
		FUZZ_CHECK((b.size_m.array() > 0).all());
	}

	for (const rfa::sim::Cylinder &c : world.cylinders()) {
		FUZZ_CHECK(finite(c.centre_m) && std::isfinite(c.radius_m) && std::isfinite(c.z_min_m) && std::isfinite(c.z_max_m));
		FUZZ_CHECK(c.radius_m > 0 && c.z_max_m > c.z_min_m);
	}

	for (const rfa::sim::Sphere &s : world.spheres()) {
		FUZZ_CHECK(finite(s.centre_m) && std::isfinite(s.radius_m) && s.radius_m > 0);
	}

	for (const rfa::sim::MovingBox &m : world.moving_boxes()) {
		FUZZ_CHECK(finite(m.size_m) && (m.size_m.array() > 0).all() && std::isfinite(m.speed_m_s) && m.speed_m_s > 0);
		FUZZ_CHECK(m.waypoints_m.size() >= 2);

		for (double t : {0.0, 1.0, 1e3}) {
			FUZZ_CHECK(finite(m.centre_at(t)));
		}
	}
}

void check_rays(const rfa::sim::World &world)
{
	const Eigen::Vector3d origins[] = {{0, 0, 1}, {-20, 3, 2}, {5, -5, 0.5}};
	const Eigen::Vector3d directions[] = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, -0.2).normalized()};
	constexpr double kRange_m = 100.0;

	for (const Eigen::Vector3d &origin : origins) {
		for (const Eigen::Vector3d &direction : directions) {
			rfa::sim::RayHit hit{};

			if (world.raycast(origin, direction, kRange_m, 0.5, hit)) {
				FUZZ_CHECK(std::isfinite(hit.distance_m) && hit.distance_m >= 0 && hit.distance_m < kRange_m);
				FUZZ_CHECK(finite(hit.normal) && std::abs(hit.normal.norm() - 1.0) < 1e-6);
			}
		}

		world.touches_obstacle(origin, 0.3, 0.5);
	}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const std::string text(reinterpret_cast<const char *>(data), size);
	rfa::sim::World world;
	world.add(rfa::sim::Sphere{{1, 2, 3}, 1.0});  // a failed load must also clear what was there
	const rfa::sim::WorldLoad load = rfa::sim::load_world_text(text, "fuzz.world", world);

	if (!load.ok) {
		FUZZ_CHECK(load.error.rfind("fuzz.world:", 0) == 0);
		FUZZ_CHECK(world.obstacle_count() == 0);
		return 0;
	}

	check_shapes(world);
	check_rays(world);
	return 0;
}
