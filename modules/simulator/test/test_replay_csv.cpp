// SPDX-License-Identifier: MIT
// The line parser of rfa_plant_replay.
#include <gtest/gtest.h>

#include <string>

#include <ReplayCsv.hpp>

namespace
{

using rfa::sim::parse_replay_line;
using rfa::sim::ReplayLine;

TEST(ReplayCsv, SetpointHeaderCommentAndFailure)
{
	const ReplayLine row = parse_replay_line("1.5, 100 ,200,300,400\r # hover");
	ASSERT_EQ(row.kind, ReplayLine::Kind::setpoint) << row.error;
	EXPECT_EQ(row.time_s, 1.5);
	EXPECT_EQ(row.rpm, (std::array<double, 4> {100, 200, 300, 400}));
	EXPECT_EQ(parse_replay_line("t,rpm0,rpm1,rpm2,rpm3").kind, ReplayLine::Kind::skip);
	EXPECT_EQ(parse_replay_line("  # only a comment").kind, ReplayLine::Kind::skip);
	const ReplayLine failure = parse_replay_line("failure motor jam -i 2 -d 0.3 -t 1");
	ASSERT_EQ(failure.kind, ReplayLine::Kind::failure) << failure.error;
	EXPECT_EQ(failure.failure.rotor, 2);
}

TEST(ReplayCsv, EveryFieldIsANumber)
{
	for (const char *line : {"0,1,2,3", "0,1,2,3,4,5", "0,1,,3,4", "0,1,2,3,x", "0,1,2,3,inf", "0,1,2,3,4,", ",0,1,2,3,4"}) {
		const ReplayLine parsed = parse_replay_line(line);
		EXPECT_EQ(parsed.kind, ReplayLine::Kind::error) << line;
		EXPECT_FALSE(parsed.error.empty()) << line;
	}

	EXPECT_EQ(parse_replay_line(std::string("0,1,2,3,4\0junk", 14)).kind, ReplayLine::Kind::error) << "an embedded NUL";
}

}  // namespace
