// SPDX-License-Identifier: MIT
// The estimator's map: nearest neighbours equal a brute-force search, downsampling on insert,
// the recency and distance bounds, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <lio/VoxelMap.hpp>

namespace
{

using rfa::lio::VoxelMap;
using rfa::lio::VoxelMapSettings;

/// Points on a few planes and a cloud, as a room scan gives them, spread over many voxels.
std::vector<Eigen::Vector3f> scene(int count, uint32_t seed)
{
	std::mt19937 rng(seed);
	std::uniform_real_distribution<float> u(-3.0f, 3.0f);
	std::vector<Eigen::Vector3f> points;

	for (int i = 0; i < count; i++) {
		switch (i % 4) {
		case 0: points.emplace_back(u(rng), u(rng), 0.0f); break;           // floor
		case 1: points.emplace_back(2.5f, u(rng), u(rng) * 0.5f + 1.5f); break;  // wall
		case 2: points.emplace_back(u(rng), u(rng) * 0.3f, 0.7f * u(rng)); break;
		default: points.emplace_back(u(rng), u(rng), u(rng)); break;
		}
	}

	return points;
}

TEST(VoxelMap, NearestNeighboursEqualABruteForceSearch)
{
	VoxelMap map;
	const auto points = scene(20000, 1);
	map.insert(points);
	const std::vector<Eigen::Vector3f> kept = map.points();
	ASSERT_EQ(kept.size(), map.point_count());
	ASSERT_GT(kept.size(), 3000u);

	std::mt19937 rng(2);
	std::uniform_real_distribution<float> u(-3.2f, 3.2f);
	int compared = 0;

	for (int q = 0; q < 2000; q++) {
		// Half the queries on voxel corners, where the 27-voxel search is tightest.
		Eigen::Vector3f query(u(rng), u(rng), u(rng));

		if (q % 2 == 0) {
			query = (query * 2.0f).array().round().matrix() * 0.5f;
		}

		for (const float radius : {0.1f, 0.3f, 0.5f}) {
			std::array<Eigen::Vector3f, VoxelMap::kMaxNeighbours> found;
			std::array<float, VoxelMap::kMaxNeighbours> found_d2;
			const int n = map.nearest(query, 5, radius, found, found_d2);

			std::vector<float> brute;

			for (const Eigen::Vector3f &p : kept) {
				const float d2 = (p - query).squaredNorm();

				if (d2 <= radius * radius) {
					brute.push_back(d2);
				}
			}

			std::sort(brute.begin(), brute.end());
			ASSERT_EQ(n, static_cast<int>(std::min<size_t>(5, brute.size()))) << "query " << q << " radius " << radius;

			for (int i = 0; i < n; i++) {
				EXPECT_FLOAT_EQ(found_d2[i], brute[i]);
				EXPECT_FLOAT_EQ((found[i] - query).squaredNorm(), found_d2[i]);
			}

			compared += n;
		}
	}

	EXPECT_GT(compared, 5000) << "the queries met the map";
}

TEST(VoxelMap, InsertKeepsOnePointPerCellAndTheSameFrameTwiceAddsNothing)
{
	VoxelMap map;
	std::vector<Eigen::Vector3f> cluster;

	for (int i = 0; i < 1000; i++) {
		cluster.emplace_back(0.01f + 0.00008f * i, 0.02f, 0.03f);  // all inside one 0.1 m cell
	}

	EXPECT_EQ(map.insert(cluster), 1u);
	EXPECT_EQ(map.point_count(), 1u);

	const auto points = scene(5000, 3);
	const size_t first = map.insert(points);
	EXPECT_GT(first, 1000u);
	EXPECT_EQ(map.insert(points), 0u);
	EXPECT_EQ(map.point_count(), first + 1);

	// No two kept points share a cell.
	const auto kept = map.points();
	std::vector<std::array<int, 3>> cells;

	for (const Eigen::Vector3f &p : kept) {
		cells.push_back({static_cast<int>(std::floor(p.x() / 0.1f + 1e-4f)), static_cast<int>(std::floor(p.y() / 0.1f + 1e-4f)),
				 static_cast<int>(std::floor(p.z() / 0.1f + 1e-4f))});
	}

	std::sort(cells.begin(), cells.end());
	const size_t distinct = std::unique(cells.begin(), cells.end()) - cells.begin();
	EXPECT_GE(distinct, kept.size() * 99 / 100) << "cells are the voxel's subdivision (rounding at edges aside)";
}

TEST(VoxelMap, TheLeastRecentlyExtendedVoxelsAreDroppedBeyondTheCapacity)
{
	VoxelMapSettings settings;
	settings.max_voxels = 10;
	VoxelMap map(settings);

	for (int i = 0; i < 20; i++) {
		const Eigen::Vector3f p(0.25f + 0.5f * i, 0.25f, 0.25f);  // one voxel each
		map.insert(std::span(&p, 1));
	}

	EXPECT_EQ(map.voxel_count(), 10u);
	EXPECT_EQ(map.point_count(), 10u);
	std::array<Eigen::Vector3f, VoxelMap::kMaxNeighbours> found;
	std::array<float, VoxelMap::kMaxNeighbours> d2;
	EXPECT_EQ(map.nearest({0.25f, 0.25f, 0.25f}, 1, 0.1f, found, d2), 0) << "the first voxel is gone";
	EXPECT_EQ(map.nearest({9.75f, 0.25f, 0.25f}, 1, 0.1f, found, d2), 1) << "the newest is kept";

	// Extending an old voxel makes it the newest: the next insert drops another one.
	const Eigen::Vector3f again(5.05f, 0.25f, 0.25f);
	map.insert(std::span(&again, 1));
	const Eigen::Vector3f newer(20.25f, 0.25f, 0.25f);
	map.insert(std::span(&newer, 1));
	EXPECT_EQ(map.nearest({5.25f, 0.25f, 0.25f}, 1, 0.1f, found, d2), 1);
	EXPECT_EQ(map.nearest({5.75f, 0.25f, 0.25f}, 1, 0.1f, found, d2), 0);
	EXPECT_EQ(map.voxel_count(), 10u);
}

TEST(VoxelMap, VoxelsFarFromTheVehicleAreDropped)
{
	VoxelMapSettings settings;
	settings.radius_m = 10.0;
	VoxelMap map(settings);
	std::vector<Eigen::Vector3f> line;

	for (int i = 0; i < 60; i++) {
		line.emplace_back(0.5f * i + 0.25f, 0.25f, 0.25f);
	}

	map.insert(line);
	EXPECT_EQ(map.voxel_count(), 60u);
	const size_t dropped = map.drop_far_voxels({0.0f, 0.0f, 0.0f});
	EXPECT_EQ(dropped, 40u);
	EXPECT_EQ(map.voxel_count(), 20u);

	for (const Eigen::Vector3f &p : map.points()) {
		EXPECT_LE(p.norm(), 10.5f);
	}

	// The freed voxels are reused, and the map still answers.
	map.insert(line);
	EXPECT_EQ(map.voxel_count(), 60u);
	std::array<Eigen::Vector3f, VoxelMap::kMaxNeighbours> found;
	std::array<float, VoxelMap::kMaxNeighbours> d2;
	EXPECT_EQ(map.nearest({29.75f, 0.25f, 0.25f}, 1, 0.2f, found, d2), 1);
}

TEST(VoxelMap, BadPointsAndQueriesChangeNothing)
{
	VoxelMap map;
	const float nan = std::numeric_limits<float>::quiet_NaN();
	const float inf = std::numeric_limits<float>::infinity();
	const std::vector<Eigen::Vector3f> bad{{nan, 0, 0}, {0, inf, 0}, {0, 0, -inf}, {3e9f, 0, 0}};
	EXPECT_EQ(map.insert(bad), 0u);
	EXPECT_EQ(map.voxel_count(), 0u);

	const auto points = scene(1000, 4);
	map.insert(points);
	const size_t count = map.point_count();
	std::array<Eigen::Vector3f, VoxelMap::kMaxNeighbours> found;
	std::array<float, VoxelMap::kMaxNeighbours> d2;

	for (const Eigen::Vector3f &q : bad) {
		EXPECT_EQ(map.nearest(q, 5, 0.5f, found, d2), 0);
	}

	EXPECT_EQ(map.nearest({0, 0, 0}, 5, nan, found, d2), 0);
	EXPECT_EQ(map.point_count(), count);

	VoxelMapSettings invalid;
	invalid.resolution_m = 0.01;  // 50 cells per axis
	EXPECT_FALSE(map.configure(invalid));
	EXPECT_EQ(map.point_count(), count) << "a refused configuration keeps the map";
}

}  // namespace
