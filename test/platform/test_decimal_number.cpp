// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <string>

#include <text/DecimalNumber.hpp>

using rfa::parse_decimal;

TEST(DecimalNumber, PlainDecimalsParse)
{
	const std::pair<const char *, double> good[] = {
		{"0", 0.0}, {"-0", -0.0}, {"1.5", 1.5}, {"-2", -2.0}, {"+2", 2.0}, {".5", 0.5}, {"5.", 5.0},
		{"1e3", 1000.0}, {"1E-3", 0.001}, {"-2.5e+2", -250.0}, {"1e308", 1e308},
	};

	for (const auto &[text, value] : good) {
		double out = 99.0;
		EXPECT_TRUE(parse_decimal(text, out)) << text;
		EXPECT_DOUBLE_EQ(out, value) << text;
	}
}

TEST(DecimalNumber, EverythingElseIsRefusedAndLeavesTheOutput)
{
	const std::string bad[] = {
		"", " ", "1 ", " 1", "0x10", "0X1p3", "0x1.8p1", "inf", "-inf", "nan", "NaN", "infinity", "1e", "1e+",
		".", "-", "+", "+-1", "--1", "1.2.3", "1,5", "1e400", "-1e400", "12abc", "e5", std::string("1\0" "2", 3),
		std::string("\0", 1), "\xff", "1_000",
	};

	for (const std::string &text : bad) {
		double out = 42.0;
		EXPECT_FALSE(parse_decimal(text, out)) << "'" << text << "'";
		EXPECT_EQ(out, 42.0) << "'" << text << "'";
	}
}
