// SPDX-License-Identifier: MIT
// The global OctoMap: a wall seen from the sensor, the range cut, bad input, a .bt round trip
// through a temporary folder, and saving or loading where that cannot work.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

#include <map/GlobalOctoMap.hpp>
#include <octomap/OcTree.h>

namespace
{

using rfa::planner::CellState;
using rfa::planner::GlobalOctoMap;
using rfa::planner::GlobalOctoMapSettings;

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

TEST(GlobalOctoMap, SavedMapsReloadWithTheSameCells)
{
	const TempDir dir;
	GlobalOctoMap map;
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
