// SPDX-License-Identifier: MIT
// The global OctoMap: a wall seen from the sensor, the range cut, bad input, the cheaper ray
// choices against OctoMap's own, the change reports, a .bt round trip through a temporary folder,
// and saving or loading where that cannot work.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <map/GlobalOctoMap.hpp>
#include <map/test/simulated_frames.hpp>
#include <octomap/OcTree.h>

namespace
{

using rfa::planner::CellState;
using rfa::planner::GlobalOctoMap;
using rfa::planner::GlobalOctoMapSettings;
using rfa::planner::OctoMapRays;

std::vector<Eigen::Vector3f> wall(double x_m)
{
	std::vector<Eigen::Vector3f> points;

	for (int i = 0; i <= 60; i++) {
		for (int j = 0; j <= 50; j++) {
			points.emplace_back(static_cast<float>(x_m), static_cast<float>(-0.59 + 0.02 * i), static_cast<float>(0.01 + 0.02 * j));
		}
	}

	return points;
}

/// A folder of its own under the system's temporary one, removed at the end.
class TempDir
{
public:
	TempDir()
	{
		const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
		_path = std::filesystem::temp_directory_path() / ("rfa_octomap_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
		std::filesystem::create_directories(_path);
	}
	~TempDir() { std::filesystem::remove_all(_path); }
	std::filesystem::path operator/(const std::string &name) const { return _path / name; }

private:
	std::filesystem::path _path;
};

TEST(GlobalOctoMap, AWallSeenFromTheSensorIsOccupiedAndTheSpaceBeforeItFree)
{
	GlobalOctoMap map;
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	const auto points = wall(2.05);
	const auto insert = map.insert_frame(origin, points);
	EXPECT_TRUE(insert.origin_valid);
	EXPECT_EQ(insert.points, points.size());
	EXPECT_EQ(insert.invalid_points, 0u);

	for (const Eigen::Vector3f &p : points) {
		ASSERT_TRUE(map.occupied(p.cast<double>())) << p.transpose();
	}

	for (double x = 0.05; x < 1.9; x += 0.1) {
		EXPECT_EQ(map.state({x, 0.05 * x, 0.5}), CellState::free) << x;
	}

	EXPECT_EQ(map.state({2.45, 0.0, 0.5}), CellState::unknown);
	EXPECT_GT(map.leaf_count(), 200u);
	EXPECT_GT(map.memory_bytes(), map.node_count() * 8);
}

TEST(GlobalOctoMap, BeamsAreCutAtTheMaximumRange)
{
	GlobalOctoMap map(GlobalOctoMapSettings{.max_range_m = 1.0});
	const Eigen::Vector3d origin(0.02, 0.05, 0.55);
	map.insert_frame(origin, std::vector<Eigen::Vector3f>{{3.0f, 0.05f, 0.55f}});
	EXPECT_EQ(map.state({0.85, 0.05, 0.55}), CellState::free);
	EXPECT_EQ(map.state({1.35, 0.05, 0.55}), CellState::unknown);
	EXPECT_EQ(map.state({3.0, 0.05, 0.55}), CellState::unknown);
}

TEST(GlobalOctoMap, BadInputIsSkippedAndCounted)
{
	GlobalOctoMap map;
	constexpr float nan = std::numeric_limits<float>::quiet_NaN();
	const std::vector<Eigen::Vector3f> points{{1.05f, 0.05f, 0.55f}, {nan, 0.0f, 0.0f}, {0.0f, std::numeric_limits<float>::infinity(), 0.0f}};
	auto insert = map.insert_frame({0.0, 0.0, 0.5}, points);
	EXPECT_EQ(insert.invalid_points, 2u);
	EXPECT_TRUE(map.occupied({1.05, 0.05, 0.55}));
	insert = map.insert_frame({nan, 0.0, 0.5}, points);
	EXPECT_FALSE(insert.origin_valid);
	EXPECT_EQ(insert.invalid_points, 3u);
	EXPECT_EQ(map.state({nan, 0.0, 0.0}), CellState::unknown);
	EXPECT_EQ(map.state({1e9, 0.0, 0.0}), CellState::unknown);
	EXPECT_FALSE(map.configure(GlobalOctoMapSettings{.prob_hit = 0.3}));
	EXPECT_TRUE(map.occupied({1.05, 0.05, 0.55})) << "a refused configuration changes nothing";
}

/// The centres of the occupied leaves, in the units of their indices (floor(p / resolution)).
std::vector<Eigen::Vector3d> occupied_leaves(const GlobalOctoMap &map)
{
	std::vector<Eigen::Vector3d> centres;

	for (auto it = map.tree().begin_leafs(); it != map.tree().end_leafs(); ++it) {
		if (map.tree().isNodeOccupied(*it)) {
			centres.emplace_back(it.getX(), it.getY(), it.getZ());
		}
	}

	return centres;
}

TEST(GlobalOctoMap, CastingFewerRaysKeepsTheWallsOccupied)
{
	const rfa::sim::World room = rfa::planner::test::load_world("room.world");
	rfa::planner::test::FrameSource lidar(room);
	std::vector<rfa::planner::test::LidarFrame> frames;

	for (int k = 0; k < 3; k++) {
		frames.push_back(lidar.next({1.0 + 0.3 * k, 0.2, 1.0}, 0.4 * k, 20000));
	}

	GlobalOctoMap exact(GlobalOctoMapSettings{.rays = OctoMapRays::every_point});

	for (const auto &f : frames) {
		exact.insert_frame(f.origin_m, f.points_m);
	}

	const std::vector<Eigen::Vector3d> walls = occupied_leaves(exact);
	ASSERT_GT(walls.size(), 5000u);

	for (const OctoMapRays rays : {OctoMapRays::one_per_end_voxel, OctoMapRays::one_per_end_block}) {
		SCOPED_TRACE(static_cast<int>(rays));
		GlobalOctoMap cheap(GlobalOctoMapSettings{.rays = rays});

		for (const auto &f : frames) {
			cheap.insert_frame(f.origin_m, f.points_m);
		}

		// Every point still hits its voxel: the walls are the same but for the few voxels that
		// the one map's extra rays cleared after a hit.
		size_t kept = 0;

		for (const Eigen::Vector3d &c : walls) {
			kept += cheap.occupied(c);
		}

		EXPECT_GE(static_cast<double>(kept), 0.99 * static_cast<double>(walls.size())) << kept << " of " << walls.size();
		const std::vector<Eigen::Vector3d> cheap_walls = occupied_leaves(cheap);
		size_t extra = 0;

		for (const Eigen::Vector3d &c : cheap_walls) {
			extra += !exact.occupied(c);
		}

		EXPECT_LE(static_cast<double>(extra), 0.01 * static_cast<double>(walls.size())) << extra;
		// Free space in front of the wall as before.
		GlobalOctoMap wall_map(GlobalOctoMapSettings{.rays = rays});
		const auto points = wall(2.05);
		wall_map.insert_frame({0.0, 0.0, 0.5}, points);

		for (const Eigen::Vector3f &p : points) {
			ASSERT_TRUE(wall_map.occupied(p.cast<double>())) << p.transpose();
		}

		for (double x = 0.05; x < 1.9; x += 0.1) {
			EXPECT_EQ(wall_map.state({x, 0.05 * x, 0.5}), CellState::free) << x;
		}
	}
}

TEST(GlobalOctoMap, ChangesReportNewlyOccupiedAndFreedVoxels)
{
	GlobalOctoMap map(GlobalOctoMapSettings{.rays = OctoMapRays::every_point, .track_changes = true});
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	const auto key = [](const Eigen::Vector3d &p) {
		return std::make_tuple(std::lround(std::floor(p.x() / 0.1)), std::lround(std::floor(p.y() / 0.1)), std::lround(std::floor(p.z() / 0.1)));
	};
	std::map<std::tuple<long, long, long>, bool> reported;
	const auto drain = [&] {
		reported.clear();
		size_t calls = 0;
		const size_t n = map.drain_changes([&](const Eigen::Vector3d &centre_m, bool occupied) {
			EXPECT_TRUE(reported.emplace(key(centre_m), occupied).second) << "reported twice: " << centre_m.transpose();
			calls++;
		});
		EXPECT_EQ(n, calls);
		return n;
	};

	const auto near_wall = wall(1.25);
	map.insert_frame(origin, near_wall);
	drain();
	EXPECT_EQ(reported.size(), occupied_leaves(map).size()) << "new free voxels are no change of occupancy";

	for (const Eigen::Vector3f &p : near_wall) {
		const auto it = reported.find(key(p.cast<double>()));
		ASSERT_NE(it, reported.end()) << p.transpose();
		EXPECT_TRUE(it->second);
	}

	EXPECT_EQ(drain(), 0u) << "a drain forgets what it reported";

	// A farther wall: its rays cross the middle of the near one, which is free after 3 misses
	// (log-odds 0.85 - 3 x 0.41), while its rim stays occupied.
	for (int frame = 0; frame < 3; frame++) {
		map.insert_frame(origin, wall(2.05));
	}

	drain();
	ASSERT_TRUE(reported.contains(key({1.25, 0.01, 0.51})));
	EXPECT_FALSE(reported.at(key({1.25, 0.01, 0.51})));
	EXPECT_FALSE(map.occupied({1.25, 0.01, 0.51}));
	EXPECT_TRUE(map.occupied({1.25, 0.59, 0.03}));
	EXPECT_FALSE(reported.contains(key({1.25, 0.59, 0.03})));
	ASSERT_TRUE(reported.contains(key({2.05, 0.01, 0.51})));
	EXPECT_TRUE(reported.at(key({2.05, 0.01, 0.51})));
	size_t freed = 0;

	for (const auto &[cell, occupied] : reported) {
		const Eigen::Vector3d centre = (Eigen::Vector3d(std::get<0>(cell), std::get<1>(cell), std::get<2>(cell)) + Eigen::Vector3d::Constant(0.5)) * 0.1;
		EXPECT_EQ(map.occupied(centre), occupied) << centre.transpose();
		freed += !occupied;
	}

	EXPECT_GT(freed, 40u);
}

TEST(GlobalOctoMap, SavedMapsReloadWithTheSameCells)
{
	const TempDir dir;
	GlobalOctoMap map(GlobalOctoMapSettings{.rays = OctoMapRays::every_point});  // the most known cells to compare
	const Eigen::Vector3d origin(0.0, 0.0, 0.5);
	map.insert_frame(origin, wall(2.05));
	map.insert_frame({0.3, 0.2, 0.6}, wall(-1.25));
	const std::string path = (dir / "global.bt").string();
	const auto saved = map.save(path);
	ASSERT_TRUE(saved.ok) << saved.error;
	EXPECT_GT(std::filesystem::file_size(path), 500u);

	// Saving keeps the probabilities: mapping goes on with the same log-odds as before.
	const octomap::OcTreeNode *node = map.tree().search(2.05, 0.01, 0.51);
	ASSERT_NE(node, nullptr);
	EXPECT_NEAR(node->getLogOdds(), std::log(0.7 / 0.3), 1e-5);

	GlobalOctoMap reloaded(GlobalOctoMapSettings{.resolution_m = 0.5});
	const auto loaded = reloaded.load(path);
	ASSERT_TRUE(loaded.ok) << loaded.error;
	EXPECT_DOUBLE_EQ(reloaded.resolution_m(), 0.1);
	EXPECT_EQ(reloaded.leaf_count(), map.leaf_count());
	int compared = 0;

	for (double x = -1.5; x <= 2.5; x += 0.1) {
		for (double y = -0.7; y <= 0.7; y += 0.1) {
			for (double z = 0.0; z <= 1.1; z += 0.1) {
				const Eigen::Vector3d p(x + 0.013, y + 0.017, z + 0.019);
				ASSERT_EQ(reloaded.state(p), map.state(p)) << p.transpose();
				compared += map.state(p) != CellState::unknown;
			}
		}
	}

	EXPECT_GT(compared, 2000);
}

TEST(GlobalOctoMap, SavingWhereNoFileCanBeWrittenFailsWithAMessage)
{
	const TempDir dir;
	GlobalOctoMap map;
	map.insert_frame({0.0, 0.0, 0.5}, wall(2.05));
	const std::string missing = (dir / "no_such_folder" / "global.bt").string();
	const auto result = map.save(missing);
	EXPECT_FALSE(result.ok);
	EXPECT_NE(result.error.find(missing), std::string::npos) << result.error;
	EXPECT_NE(result.error.find("No such file or directory"), std::string::npos) << result.error;
	EXPECT_FALSE(std::filesystem::exists(missing));
	EXPECT_FALSE(map.save((dir / "").string()).ok) << "a folder is no file";

	const auto not_loaded = map.load(missing);
	EXPECT_FALSE(not_loaded.ok);
	EXPECT_NE(not_loaded.error.find(missing), std::string::npos);
	const std::string text = (dir / "notes.bt").string();
	std::ofstream(text) << "not an octree\n";
	const auto garbage = map.load(text);
	EXPECT_FALSE(garbage.ok);
	EXPECT_NE(garbage.error.find("not an OctoMap"), std::string::npos) << garbage.error;
	EXPECT_TRUE(map.occupied({2.05, 0.01, 0.51})) << "a failed load keeps the map";
}

}  // namespace
