// SPDX-License-Identifier: MIT
// The arguments of the scenario builtins `wait_until` and `expect`.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <script/CommandSyntax.hpp>

namespace
{

using namespace rfa::scenario;

TEST(CommandSyntax, WaitUntilQuantityOrState)
{
	WaitUntil wait;
	std::string error;
	ASSERT_TRUE(parse_wait_until(std::vector<std::string> {"altitude", ">=", "1.5", "--timeout", "10"}, wait, error)) << error;
	EXPECT_EQ(wait.name, "altitude");
	EXPECT_EQ(wait.comparison, Comparison::kGreaterEqual);
	EXPECT_EQ(wait.value, 1.5);
	EXPECT_EQ(wait.timeout_s, 10.0);
	ASSERT_TRUE(parse_wait_until(std::vector<std::string> {"landed"}, wait, error)) << error;
	EXPECT_EQ(wait.name, "landed");
	EXPECT_FALSE(wait.comparison);
	EXPECT_EQ(wait.timeout_s, 60.0);

	for (const std::vector<std::string> &words : std::vector<std::vector<std::string>> {
		     {"altitude", "~", "1"}, {"height", ">", "1"}, {"armed", "--timeout", "0"}, {"armed", "--timeout", "x"}, {}}) {
		EXPECT_FALSE(parse_wait_until(words, wait, error));
		EXPECT_FALSE(error.empty());
	}
}

TEST(CommandSyntax, ExpectNamesAMetric)
{
	Expectation expectation{};
	std::string error;
	ASSERT_TRUE(parse_expect(std::vector<std::string> {"rmse_m", "<", "0.05"}, expectation, error)) << error;
	EXPECT_EQ(expectation.metric, find_metric("rmse_m"));
	EXPECT_EQ(expectation.comparison, Comparison::kLess);
	EXPECT_EQ(expectation.value, 0.05);
	EXPECT_FALSE(parse_expect(std::vector<std::string> {"nope", "<", "1"}, expectation, error));
	EXPECT_NE(error.find("unknown metric 'nope'"), std::string::npos) << error;
}

TEST(CommandSyntax, ANumberIsTheWholeWordAndFinite)
{
	// strtod stops at an embedded NUL and accepts "", " 5", "nan" and "inf": each would become a
	// condition nobody wrote.
	const std::vector<std::string> bad{std::string("0\0.05", 5), "", " 5", "5 ", "nan", "inf", "-inf", "1e999", "0x10", "+1"};
	Expectation expectation{};
	WaitUntil wait;
	std::string error;

	for (const std::string &number : bad) {
		EXPECT_FALSE(parse_expect(std::vector<std::string> {"rmse_m", "<", number}, expectation, error)) << "'" << number << "'";
		EXPECT_FALSE(parse_wait_until(std::vector<std::string> {"altitude", ">", number}, wait, error)) << "'" << number << "'";
		EXPECT_FALSE(parse_wait_until(std::vector<std::string> {"armed", "--timeout", number}, wait, error)) << "'" << number << "'";
	}

	EXPECT_TRUE(parse_expect(std::vector<std::string> {"rmse_m", "<", "-2.5e-3"}, expectation, error)) << error;
	EXPECT_EQ(expectation.value, -2.5e-3);
}

TEST(CommandSyntax, TheTimeoutFitsTheClock)
{
	// The timeout becomes microseconds of a 64-bit clock.
	WaitUntil wait;
	std::string error;
	EXPECT_FALSE(parse_wait_until(std::vector<std::string> {"armed", "--timeout", "1e300"}, wait, error));
	EXPECT_TRUE(parse_wait_until(std::vector<std::string> {"armed", "--timeout", "86400"}, wait, error)) << error;
}

}  // namespace
