// SPDX-License-Identifier: MIT
#pragma once

// World-frame LiDAR frames for the planner's map tests and benchmark: the simulated MID-360 held
// still at a pose in a shipped world until a frame has the number of points asked for.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <test_helpers/SimulatedLidar.hpp>

namespace rfa::planner::test
{

inline rfa::sim::World load_world(const char *name)
{
	rfa::sim::World world;

	if (rfa::sim::load_world_file(std::string(RFA_TEST_WORLDS_DIR) + "/" + name, world).ok) {
		world.build();
	}

	return world;
}

struct LidarFrame {
	Eigen::Vector3d origin_m{Eigen::Vector3d::Zero()};   ///< sensor origin, world frame
	std::vector<Eigen::Vector3f> points_m;               ///< world frame
	double time_s{0.0};                                  ///< end of the frame
};

/// Successive frames of one sensor: each continues the non-repetitive pattern where the last
/// stopped, so the frames cover different directions as the real sensor's do.
class FrameSource
{
public:
	explicit FrameSource(const rfa::sim::World &world, uint64_t seed = 3) : _world(world), _lidar(rfa::sim::LidarParams{}, seed) {}

	/// `points` returns from the body at `position_m` turned by `yaw_rad` (scanning for at most 1 s:
	/// rays into the sky return nothing).
	LidarFrame next(const Eigen::Vector3d &position_m, double yaw_rad, size_t points)
	{
		rfa::sim::RigidBodyState body;
		body.position_m = position_m;
		body.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
		const Eigen::Matrix3d rotation = body.attitude.toRotationMatrix();
		const rfa::sim::LidarParams &params = _lidar.params();
		LidarFrame frame;
		frame.origin_m = position_m + rotation * params.mount_position_m;
		frame.points_m.reserve(points);
		constexpr uint64_t kChunk_ns = 10'000'000;

		for (int chunk = 0; chunk < 100 && frame.points_m.size() < points; chunk++, _time_ns += kChunk_ns) {
			_lidar.scan(_time_ns, _time_ns + kChunk_ns, body, body, _world);

			for (const rfa::sim::LidarReturn &r : _lidar.returns()) {
				if (frame.points_m.size() < points) {
					const Eigen::Vector3d sensor = params.mount_rotation * r.point_m.cast<double>() + params.mount_position_m;
					frame.points_m.push_back((rotation * sensor + position_m).cast<float>());
				}
			}
		}

		frame.time_s = static_cast<double>(_time_ns) * 1e-9;
		return frame;
	}

private:
	const rfa::sim::World &_world;
	rfa::sim::LidarModel _lidar;
	uint64_t _time_ns{0};
};

}  // namespace rfa::planner::test
