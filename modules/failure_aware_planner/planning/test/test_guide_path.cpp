// SPDX-License-Identifier: MIT
// Shortening a dense path to free chords.
#include <gtest/gtest.h>

#include <vector>

#include <planning/GuidePath.hpp>

namespace rfa::planner
{
namespace
{

/// A box obstacle x in [1, 2], y in [-1, 1].
const auto in_box = [](const Eigen::Vector3d &p) { return p.x() >= 1.0 && p.x() <= 2.0 && p.y() >= -1.0 && p.y() <= 1.0; };

std::vector<Eigen::Vector3d> line(const Eigen::Vector3d &a, const Eigen::Vector3d &b, int n)
{
	std::vector<Eigen::Vector3d> v;

	for (int i = 0; i <= n; i++) {
		v.push_back(a + (b - a) * (static_cast<double>(i) / n));
	}

	return v;
}

TEST(GuidePath, AFreeStraightPathIsOneEdgeOrEdgesOfTheMaximumLength)
{
	const auto free = [](const Eigen::Vector3d &) { return false; };
	const std::vector<Eigen::Vector3d> samples = line({0, 0, 1}, {5, 0, 1}, 100);
	std::vector<size_t> out(16);
	ASSERT_EQ(shorten_to_edges(samples, 0.05, 10.0, free, out), 2u);
	EXPECT_EQ(out[0], 0u);
	EXPECT_EQ(out[1], samples.size() - 1);
	// At most 2 m per edge: 0, 2, 4, 5 m.
	ASSERT_EQ(shorten_to_edges(samples, 0.05, 2.0, free, out), 4u);
	EXPECT_NEAR(samples[out[1]].x(), 2.0, 1e-9);
	EXPECT_NEAR(samples[out[2]].x(), 4.0, 1e-9);
}

TEST(GuidePath, ThePathRoundAnObstacleKeepsItsCorners)
{
	std::vector<Eigen::Vector3d> samples = line({0, 0, 1}, {0.5, 1.5, 1}, 30);
	const std::vector<Eigen::Vector3d> over = line({0.5, 1.5, 1}, {2.5, 1.5, 1}, 40);
	const std::vector<Eigen::Vector3d> down = line({2.5, 1.5, 1}, {3, 0, 1}, 30);
	samples.insert(samples.end(), over.begin() + 1, over.end());
	samples.insert(samples.end(), down.begin() + 1, down.end());
	std::vector<size_t> out(64);
	const size_t n = shorten_to_edges(samples, 0.02, 10.0, in_box, out);
	ASSERT_GE(n, 3u);
	EXPECT_LT(n, samples.size() / 4);
	EXPECT_EQ(out[n - 1], samples.size() - 1);

	for (size_t i = 0; i + 1 < n; i++) {
		EXPECT_LT(out[i], out[i + 1]);
		EXPECT_TRUE(segment_free(samples[out[i]], samples[out[i + 1]], 0.02, in_box)) << "edge " << i;
	}
}

TEST(GuidePath, EmptyInputsGiveNothingAndTheOutputIsBounded)
{
	const auto free = [](const Eigen::Vector3d &) { return false; };
	std::vector<size_t> out(2);
	EXPECT_EQ(shorten_to_edges({}, 0.05, 1.0, free, out), 0u);
	const std::vector<Eigen::Vector3d> samples = line({0, 0, 1}, {5, 0, 1}, 100);
	EXPECT_EQ(shorten_to_edges(samples, 0.05, 1.0, free, out), 2u) << "no more than out holds";
}

}  // namespace
}  // namespace rfa::planner
