// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <planning/MissionProgress.hpp>
#include <planning/PoseHistory.hpp>

namespace rfa::planner
{
namespace
{

TEST(MissionProgress, WaypointsInTurnTheLastOneAtRestAndTheMissionTime)
{
	MissionProgress m;
	const std::vector<Eigen::Vector3d> w{{1, 0, 1}, {2, 0, 1}, {2, 2, 1}};
	m.start(7, w, 1000000);
	EXPECT_TRUE(m.active());
	EXPECT_EQ(m.index(), 0u);
	EXPECT_FALSE(m.update({0.5, 0, 1}, {1, 0, 0}, 1500000));
	EXPECT_TRUE(m.update({0.8, 0.1, 1}, {1, 0, 0}, 2000000)) << "within 0.3 m of the first";
	EXPECT_EQ(m.index(), 1u);
	EXPECT_TRUE(m.update({2.1, 0.1, 1}, {0, 1, 0}, 3000000));
	EXPECT_TRUE(m.on_last());
	EXPECT_FALSE(m.update({2.0, 1.9, 1}, {0, 0.8, 0}, 4000000)) << "the last one: still moving";
	EXPECT_FALSE(m.complete());
	EXPECT_EQ(m.mission_time_s(), 0.0);
	m.update({2.0, 1.95, 1}, {0, 0.1, 0}, 4500000);
	EXPECT_TRUE(m.complete());
	EXPECT_FALSE(m.active());
	EXPECT_DOUBLE_EQ(m.mission_time_s(), 3.5);
	EXPECT_EQ(m.mission_id(), 7u);
}

TEST(PoseHistory, InterpolatesBetweenPosesAndRefusesTheOutOfRange)
{
	PoseHistory h;
	PoseHistory::Pose p;
	EXPECT_FALSE(h.at(0, p)) << "empty";

	for (int i = 0; i <= 10; i++) {
		PoseHistory::Pose q;
		q.time_us = 1000000 + 10000 * static_cast<uint64_t>(i);
		q.position_m = Eigen::Vector3d(0.01 * i, 0, 1);
		q.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.11 * i, Eigen::Vector3d::UnitZ()));  // 11 rad/s
		ASSERT_TRUE(h.add(q));
	}

	ASSERT_TRUE(h.at(1025000, p));
	EXPECT_NEAR(p.position_m.x(), 0.025, 1e-12);
	EXPECT_NEAR(Eigen::AngleAxisd(p.attitude).angle(), 0.275, 1e-9);
	EXPECT_TRUE(h.at(1100000 + 40000, p)) << "the newest, a little later";
	EXPECT_NEAR(p.position_m.x(), 0.1, 1e-12);
	EXPECT_FALSE(h.at(1100000 + 60000, p));
	EXPECT_FALSE(h.at(900000, p));

	PoseHistory::Pose bad;
	bad.time_us = 1200000;
	bad.position_m.x() = std::nan("");
	EXPECT_FALSE(h.add(bad));
	PoseHistory::Pose old;
	old.time_us = 1050000;
	EXPECT_FALSE(h.add(old)) << "time going backwards";
	EXPECT_EQ(h.size(), 11u);
}

}  // namespace
}  // namespace rfa::planner
