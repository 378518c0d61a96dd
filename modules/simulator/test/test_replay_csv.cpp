// SPDX-License-Identifier: MIT
// The line parser of rfa_plant_replay.
#include <gtest/gtest.h>

#include <string>

#include <ReplayCsv.hpp>

namespace
{

using rfa::sim::check_setpoint;
using rfa::sim::parse_replay_line;
using rfa::sim::ReplayLimits;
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
	for (const char *line : {"0,1,2,3", "0,1,2,3,4,5", "0,1,,3,4", "0,1,2,3,x", "0,1,2,3,inf", "0,1,2,3,4,", ",0,1,2,3,4",
				 "0x10,1,2,3,4", "0,0x1F4,2,3,4", "0,1,2,3,nan", "0,+1,2,3,4", "0,1 2,2,3,4"}) {
		const ReplayLine parsed = parse_replay_line(line);
		EXPECT_EQ(parsed.kind, ReplayLine::Kind::error) << line;
		EXPECT_FALSE(parsed.error.empty()) << line;
	}

	EXPECT_EQ(parse_replay_line(std::string("0,1,2,3,4\0junk", 14)).kind, ReplayLine::Kind::error) << "an embedded NUL";
}

TEST(ReplayCsv, RpmInsideTheAirframeRangeAndTimesForward)
{
	const ReplayLimits limits{25000.0, 600.0};
	const auto setpoint = [](double t, double rpm) {
		ReplayLine line;
		line.kind = ReplayLine::Kind::setpoint;
		line.time_s = t;
		line.rpm = {rpm, rpm, rpm, rpm};
		return line;
	};

	EXPECT_EQ(check_setpoint(setpoint(0.0, 0.0), std::nullopt, limits), "");
	EXPECT_EQ(check_setpoint(setpoint(600.0, 25000.0), 599.0, limits), "") << "both bounds are allowed";
	EXPECT_EQ(check_setpoint(setpoint(1.0, -1.0), std::nullopt, limits), "rpm0 = -1 is outside [0, 25000] rpm (the airframe's VEH_RPM_MAX)");
	ReplayLine fast = setpoint(1.0, 100.0);
	fast.rpm[3] = 1e9;
	EXPECT_EQ(check_setpoint(fast, std::nullopt, limits), "rpm3 = 1e+09 is outside [0, 25000] rpm (the airframe's VEH_RPM_MAX)");
	EXPECT_EQ(check_setpoint(setpoint(1.0, 25001.0), std::nullopt, limits).substr(0, 16), "rpm0 = 25001 is ");
	EXPECT_EQ(check_setpoint(setpoint(-0.5, 0.0), std::nullopt, limits), "time -0.5 s is negative");
	EXPECT_EQ(check_setpoint(setpoint(1.0, 0.0), 1.0, limits), "times must increase (1 s after 1 s)");
	EXPECT_EQ(check_setpoint(setpoint(1e6, 0.0), std::nullopt, limits),
		  "time 1e+06 s is beyond --max-time 600 s (a longer replay needs a larger --max-time)");
}

}  // namespace
