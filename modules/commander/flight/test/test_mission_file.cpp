// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <string>

#include "flight/MissionFile.hpp"

namespace rfa::commander
{
namespace
{

TEST(MissionFile, WaypointsCommentsAndBlankLines)
{
	std::vector<Eigen::Vector3d> w;
	std::string error;
	ASSERT_TRUE(parse_mission("# room route\n1 0 1.2\n\n  2.5\t-1 1.0   # the door\r\n-3e-1 4 2\n", w, error)) << error;
	ASSERT_EQ(w.size(), 3u);
	EXPECT_EQ(w[0], Eigen::Vector3d(1.0, 0.0, 1.2));
	EXPECT_EQ(w[1], Eigen::Vector3d(2.5, -1.0, 1.0));
	EXPECT_EQ(w[2], Eigen::Vector3d(-0.3, 4.0, 2.0));
}

TEST(MissionFile, BadLinesAreNamedAndNothingIsKept)
{
	std::vector<Eigen::Vector3d> w;
	std::string error;

	for (const char *text : {"1 2 3\n1 2\n", "1 2 3\n1 2 3 4\n", "1 2 3\nx 2 3\n", "1 2 nan\n", "1 2 1e400\n", "1,2,3\n"}) {
		EXPECT_FALSE(parse_mission(text, w, error)) << text;
		EXPECT_TRUE(w.empty());
		EXPECT_NE(error.find("line "), std::string::npos) << error;
	}

	EXPECT_FALSE(parse_mission("1 2 3\n1 2\n", w, error));
	EXPECT_EQ(error, "line 2: expected X Y Z (metres), got '1 2'");
	EXPECT_FALSE(parse_mission("# nothing\n\n", w, error));
	EXPECT_EQ(error, "no waypoint (one X Y Z per line)");

	std::string many;

	for (size_t i = 0; i <= kMaxMissionWaypoints; i++) {
		many += "1 1 1\n";
	}

	EXPECT_FALSE(parse_mission(many, w, error));
	EXPECT_EQ(error, "more than 32 waypoints");
}

}  // namespace
}  // namespace rfa::commander
