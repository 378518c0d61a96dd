// SPDX-License-Identifier: MIT
// `failure` argument checking: bad input is refused with a reason and injects nothing.
#include <gtest/gtest.h>

#include <limits>

#include <plant/FailureInjection.hpp>

namespace
{

using rfa::sim::FailureRequest;
using rfa::sim::parse_failure_args;

TEST(FailureInjection, PX4SyntaxParses)
{
	auto r = parse_failure_args({"motor", "off", "-i", "0"});
	ASSERT_TRUE(r.ok) << r.error;
	EXPECT_EQ(r.request.unit, FailureRequest::Unit::motor);
	EXPECT_EQ(r.request.type, FailureRequest::Type::off);
	EXPECT_EQ(r.request.rotor, 0);
	EXPECT_LT(r.request.at_time_s, 0.0);

	r = parse_failure_args({"motor", "jam", "-i", "0", "-d", "0.3", "-t", "7.5"});
	ASSERT_TRUE(r.ok) << r.error;
	EXPECT_DOUBLE_EQ(r.request.duration_s, 0.3);
	EXPECT_DOUBLE_EQ(r.request.at_time_s, 7.5);

	r = parse_failure_args({"propeller", "partial", "-i", "1", "-p", "0.4"});
	ASSERT_TRUE(r.ok) << r.error;
	EXPECT_DOUBLE_EQ(r.request.thrust_loss, 0.4);

	EXPECT_TRUE(parse_failure_args({"motor", "freewheel", "-i", "3"}).ok);
	EXPECT_TRUE(parse_failure_args({"propeller", "off", "-i", "2"}).ok);
	EXPECT_TRUE(parse_failure_args({"motor", "ok", "-i", "2"}).ok);
}

TEST(FailureInjection, BadInputIsRefusedWithAReason)
{
	const std::vector<std::vector<std::string>> bad = {
		{"gps", "off", "-i", "0"},
		{"motor", "explode", "-i", "0"},
		{"motor", "off"},
		{"motor", "off", "-i", "4"},
		{"motor", "off", "-i", "-1"},
		{"motor", "off", "-i", "1.5"},
		{"motor", "off", "-i"},
		{"motor", "off", "-i", "x"},
		{"motor", "jam", "-i", "0"},
		{"motor", "jam", "-i", "0", "-d", "0"},
		{"motor", "partial", "-i", "0", "-p", "0.5"},
		{"propeller", "partial", "-i", "1"},
		{"propeller", "partial", "-i", "1", "-p", "1.0"},
		{"propeller", "partial", "-i", "1", "-p", "nan"},
		{"propeller", "jam", "-i", "1", "-d", "1"},
		{"motor", "off", "-i", "0", "-t", "-3"},
		{"motor", "off", "-i", "0", "-x", "1"},
		{"motor"},
	};

	for (const auto &args : bad) {
		const auto r = parse_failure_args(args);
		std::string joined;

		for (const auto &a : args) {
			joined += a + " ";
		}

		EXPECT_FALSE(r.ok) << joined;
		EXPECT_FALSE(r.error.empty()) << joined;
	}
}

TEST(FailureInjection, AScheduledTimeOutsideTheRangeIsRefusedWithTheRange)
{
	for (const char *time : {"-3", "1e308", "1000000.5"}) {
		const rfa::sim::FailureParse r = parse_failure_args({"propeller", "off", "-i", "0", "-t", time});
		EXPECT_FALSE(r.ok) << time;
		EXPECT_NE(r.error.find("[0, 1e6] s"), std::string::npos) << time << ": " << r.error;
	}

	EXPECT_TRUE(parse_failure_args({"propeller", "off", "-i", "0", "-t", "1000000"}).ok);
	rfa::sim::FailureRequest request;
	request.unit = rfa::sim::FailureRequest::Unit::propeller;
	request.type = rfa::sim::FailureRequest::Type::off;
	request.rotor = 0;
	request.at_time_s = std::numeric_limits<double>::quiet_NaN();  // what a command could carry
	EXPECT_FALSE(request.check().empty());
}

TEST(FailureInjection, AHugeRotorIndexIsRefusedNotConverted)
{
	// 1e104 is an integer as a double, but no int: converting it was undefined behaviour.
	const rfa::sim::FailureParse r = parse_failure_args({"motor", "off", "-i", "6.5e104"});
	EXPECT_FALSE(r.ok);
	EXPECT_NE(r.error.find("rotor index"), std::string::npos) << r.error;
	EXPECT_FALSE(parse_failure_args({"motor", "off", "-i", "-3e9"}).ok);
}

}  // namespace
