// SPDX-License-Identifier: MIT
// Amanatides-Woo traversal: the cells of axis-aligned, diagonal and oblique rays written out by
// hand, random rays against an exact brute force, early stop, and segment clipping.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <map/VoxelTraversal.hpp>

namespace
{

using rfa::planner::clip_segment_to_box;
using rfa::planner::traverse_voxels;
using Cells = std::vector<Eigen::Vector3i>;

Cells walk(const Eigen::Vector3d &from, const Eigen::Vector3d &to)
{
	Cells cells;
	const int visited = traverse_voxels(from, to, [&](const Eigen::Vector3i &c) {
		cells.push_back(c);
		return true;
	});
	EXPECT_EQ(visited, static_cast<int>(cells.size()));
	return cells;
}

/// Every cell in which the segment runs for a positive length, ordered along it: each cell of the
/// bounding box tested with the slab method, nothing shared with the traversal.
Cells brute_force(const Eigen::Vector3d &from, const Eigen::Vector3d &to)
{
	const Eigen::Vector3d d = to - from;
	std::vector<std::pair<double, Eigen::Vector3i>> crossed;
	const Eigen::Vector3i lo = from.cwiseMin(to).array().floor().cast<int>();
	const Eigen::Vector3i hi = from.cwiseMax(to).array().floor().cast<int>();

	for (int x = lo.x(); x <= hi.x(); x++) {
		for (int y = lo.y(); y <= hi.y(); y++) {
			for (int z = lo.z(); z <= hi.z(); z++) {
				const Eigen::Vector3i cell(x, y, z);
				double t_in = 0.0;
				double t_out = 1.0;

				for (int i = 0; i < 3; i++) {
					if (d[i] == 0.0) {
						if (from[i] < cell[i] || from[i] >= cell[i] + 1) {
							t_out = -1.0;
						}

						continue;
					}

					const double ta = (cell[i] - from[i]) / d[i];
					const double tb = (cell[i] + 1 - from[i]) / d[i];
					t_in = std::max(t_in, std::min(ta, tb));
					t_out = std::min(t_out, std::max(ta, tb));
				}

				if (t_out - t_in > 1e-12) {
					crossed.emplace_back(t_in, cell);
				}
			}
		}
	}

	std::sort(crossed.begin(), crossed.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
	Cells cells;

	for (const auto &c : crossed) {
		cells.push_back(c.second);
	}

	return cells;
}

TEST(VoxelTraversal, AxisAlignedRaysVisitTheCellsOnTheirLine)
{
	EXPECT_EQ(walk({0.5, 0.5, 0.5}, {5.5, 0.5, 0.5}),
		  (Cells{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}}));
	EXPECT_EQ(walk({2.5, -0.5, 3.5}, {2.5, -4.2, 3.5}), (Cells{{2, -1, 3}, {2, -2, 3}, {2, -3, 3}, {2, -4, 3}, {2, -5, 3}}));
	EXPECT_EQ(walk({-0.3, 7.9, 2.1}, {-0.3, 7.9, -1.1}), (Cells{{-1, 7, 2}, {-1, 7, 1}, {-1, 7, 0}, {-1, 7, -1}, {-1, 7, -2}}));
	// Within one cell: that cell only.
	EXPECT_EQ(walk({0.1, 0.2, 0.3}, {0.9, 0.8, 0.7}), (Cells{{0, 0, 0}}));
}

TEST(VoxelTraversal, DiagonalRaysThroughCornersStepAllAxesTogether)
{
	EXPECT_EQ(walk({0.5, 0.5, 0.5}, {4.5, 4.5, 4.5}), (Cells{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}}));
	EXPECT_EQ(walk({0.5, 0.5, 0.2}, {-2.5, 3.5, 0.2}), (Cells{{0, 0, 0}, {-1, 1, 0}, {-2, 2, 0}, {-3, 3, 0}}));
	// Slope 1/3 in x-y: the line meets the corner (2, 1) exactly.
	EXPECT_EQ(walk({0.5, 0.5, 0.5}, {3.5, 1.5, 0.5}), (Cells{{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0}}));
}

TEST(VoxelTraversal, ObliqueRaysMatchTheCellsWrittenByHand)
{
	// y = 0.3 + 0.64 (x - 0.2): y = 1 at x = 1.294, so the ray enters (1, 1) after (1, 0).
	EXPECT_EQ(walk({0.2, 0.3, 0.5}, {2.7, 1.9, 0.5}), (Cells{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}}));
	// The same ray backwards visits the same cells in reverse.
	EXPECT_EQ(walk({2.7, 1.9, 0.5}, {0.2, 0.3, 0.5}), (Cells{{2, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}}));
	// In 3-D: x crosses 1 at t = 0.4, z crosses 1 at t = 0.6, y stays in cell 0.
	EXPECT_EQ(walk({0.6, 0.1, 0.4}, {1.6, 0.9, 1.4}), (Cells{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}}));
}

TEST(VoxelTraversal, RandomRaysEqualAnExactBruteForce)
{
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> u(-8.0, 8.0);

	for (int ray = 0; ray < 400; ray++) {
		const Eigen::Vector3d from(u(rng), u(rng), u(rng));
		Eigen::Vector3d to(u(rng), u(rng), u(rng));

		if (ray % 4 == 0) {
			to.z() = from.z();  // flat rays, as most LiDAR rays are
		}

		ASSERT_EQ(walk(from, to), brute_force(from, to)) << "ray " << ray;
	}
}

TEST(VoxelTraversal, StopsWhenTheVisitorSaysSo)
{
	Cells cells;
	const int visited = traverse_voxels(Eigen::Vector3d(0.5, 0.5, 0.5), Eigen::Vector3d(9.5, 0.5, 0.5), [&](const Eigen::Vector3i &c) {
		cells.push_back(c);
		return c.x() < 3;
	});
	EXPECT_EQ(visited, 4);
	EXPECT_EQ(cells.back(), Eigen::Vector3i(3, 0, 0));
}

TEST(VoxelTraversal, SegmentsAreClippedToTheBox)
{
	const Eigen::Vector3d lo(0, 0, 0);
	const Eigen::Vector3d hi(10, 10, 10);
	Eigen::Vector3d a(-5, 5, 5);
	Eigen::Vector3d b(15, 5, 5);
	ASSERT_TRUE(clip_segment_to_box(a, b, lo, hi));
	EXPECT_NEAR((a - Eigen::Vector3d(0, 5, 5)).norm(), 0.0, 1e-12);
	EXPECT_NEAR((b - Eigen::Vector3d(10, 5, 5)).norm(), 0.0, 1e-12);

	a = {2, 3, 4};
	b = {5, 6, 7};
	ASSERT_TRUE(clip_segment_to_box(a, b, lo, hi));
	EXPECT_EQ(a, Eigen::Vector3d(2, 3, 4));
	EXPECT_EQ(b, Eigen::Vector3d(5, 6, 7));

	a = {-5, -5, 5};
	b = {-1, 20, 5};
	EXPECT_FALSE(clip_segment_to_box(a, b, lo, hi));
	EXPECT_EQ(a, Eigen::Vector3d(-5, -5, 5));
	a = {-5, 5, 11};
	b = {15, 5, 11};
	EXPECT_FALSE(clip_segment_to_box(a, b, lo, hi));
}

}  // namespace
