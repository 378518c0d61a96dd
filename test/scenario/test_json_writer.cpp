// SPDX-License-Identifier: MIT
// JsonWriter: RFC 8259 escaping, round-trip numbers, non-finite numbers as null, nesting and commas.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include <report/JsonWriter.hpp>

#include "json_validator.hpp"

namespace
{

using rfa::scenario::JsonWriter;
using rfa::test::JsonValidator;

std::string escaped(std::string_view text)
{
	JsonWriter json;
	json.string(text);
	return json.text();
}

TEST(JsonWriter, EscapesQuoteBackslashAndControlCharacters)
{
	EXPECT_EQ(escaped("a\"b"), R"("a\"b")");
	EXPECT_EQ(escaped("C:\\dir"), R"("C:\\dir")");
	EXPECT_EQ(escaped("line\nnext\ttab\rcr"), R"("line\u000anext\u0009tab\u000dcr")");
	EXPECT_EQ(escaped(std::string("nul\0bell\x07unit\x1f", 14)), R"("nul\u0000bell\u0007unit\u001f")");
	EXPECT_EQ(escaped("/ DEL\x7f é"), "\"/ DEL\x7f é\"") << "only what RFC 8259 requires is escaped";

	for (int c = 0; c < 0x20; c++) {
		const std::string text = escaped(std::string(1, static_cast<char>(c)));
		EXPECT_TRUE(JsonValidator::valid(text)) << "control character " << c << ": " << text;
	}
}

TEST(JsonWriter, KeysAreEscapedToo)
{
	JsonWriter json;
	json.begin_object().key("a\"\n").integer(1).end_object();
	EXPECT_EQ(json.text(), R"({"a\"\u000a":1})");
}

TEST(JsonWriter, NonFiniteNumbersAreNull)
{
	const double nan = std::numeric_limits<double>::quiet_NaN();
	const double inf = std::numeric_limits<double>::infinity();
	JsonWriter json;
	json.begin_array().number(nan).number(inf).number(-inf).fixed(nan, 3).fixed(-inf, 4).end_array();
	EXPECT_EQ(json.text(), "[null,null,null,null,null]");
}

TEST(JsonWriter, NumbersReadBackAsTheSameDouble)
{
	const double values[] = {0.1, 1.0 / 3.0, -2.5e-300, 1.7976931348623157e308, 4.9e-324, 123456789.125, -0.0, 1e21};

	for (const double value : values) {
		JsonWriter json;
		json.number(value);
		EXPECT_TRUE(JsonValidator::valid(json.text())) << json.text();
		EXPECT_EQ(std::strtod(json.text().c_str(), nullptr), value) << json.text();
	}
}

TEST(JsonWriter, FixedIsPrintfsFixedWithoutALengthLimit)
{
	JsonWriter json;
	json.begin_array().fixed(0.00161, 4).fixed(10.9951, 3).fixed(2.26, 1).fixed(1e300, 2).end_array();
	const std::string &text = json.text();
	EXPECT_EQ(text.substr(0, 27), "[0.0016,10.995,2.3,10000000");
	EXPECT_EQ(text.substr(text.size() - 4), ".00]");
	EXPECT_GT(text.size(), 300u) << "%.2f of 1e300 has 301 digits before the point";
	EXPECT_TRUE(JsonValidator::valid(text));
}

TEST(JsonWriter, NestingAndCommas)
{
	JsonWriter json;
	json.begin_object();
	json.key("a").begin_array().integer(1).boolean(true).null().begin_object().end_object().begin_array().end_array().end_array();
	json.key("b").begin_object().key("c").string("d").key("e").integer(-7).end_object();
	json.key("f").boolean(false);
	json.end_object();
	EXPECT_EQ(json.text(), R"({"a":[1,true,null,{},[]],"b":{"c":"d","e":-7},"f":false})");
	EXPECT_TRUE(JsonValidator::valid(json.text()));
}

TEST(JsonValidator, RejectsWhatIsNotJson)
{
	for (const char *text : {"{\"a\":1,}", "[1 2]", "\"a\nb\"", "nan", "01", "1.", "{\"a\"}", "\"\\x\"", "[1]x", ""}) {
		EXPECT_FALSE(JsonValidator::valid(text)) << text;
	}

	EXPECT_TRUE(JsonValidator::valid(R"( {"a":[-0.5e+3,"\u00e9\"",null]} )"));
}

}  // namespace
