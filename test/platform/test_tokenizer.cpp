// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <shell/Tokenizer.hpp>

namespace
{

using Words = std::vector<std::string>;

std::optional<std::string> lookup(std::string_view name)
{
	if (name == "R") {
		return std::string("/etc/rfa");
	}

	if (name == "EMPTY") {
		return std::string();
	}

	return std::nullopt;
}

Words words(std::string_view line)
{
	const rfa::TokenizeResult result = rfa::tokenize(line, lookup);
	EXPECT_TRUE(result.ok) << line << ": " << result.error;
	return result.words;
}

std::string error(std::string_view line)
{
	const rfa::TokenizeResult result = rfa::tokenize(line, lookup);
	EXPECT_FALSE(result.ok) << line;
	EXPECT_TRUE(result.words.empty());
	return result.error;
}

TEST(Tokenizer, WhitespaceAndComments)
{
	EXPECT_EQ(words("  param   set VEH_MASS\t1.2 "), (Words{"param", "set", "VEH_MASS", "1.2"}));
	EXPECT_EQ(words("# only a comment"), Words{});
	EXPECT_EQ(words("uorb status # trailing comment"), (Words{"uorb", "status"}));
	EXPECT_EQ(words("echo a#b"), (Words{"echo", "a#b"})) << "'#' inside a word is a character";
	EXPECT_EQ(words(""), Words{});
}

TEST(Tokenizer, QuotesAndEscapes)
{
	EXPECT_EQ(words("echo \"two words\" 'lit $R' a\\ b"), (Words{"echo", "two words", "lit $R", "a b"}));
	EXPECT_EQ(words("echo \"\""), (Words{"echo", ""}));
	EXPECT_EQ(words("echo \"say \\\"hi\\\"\""), (Words{"echo", "say \"hi\""}));
}

TEST(Tokenizer, Variables)
{
	EXPECT_EQ(words("source $R/init.d/rcS"), (Words{"source", "/etc/rfa/init.d/rcS"}));
	EXPECT_EQ(words("echo ${R}x \"in $R quotes\""), (Words{"echo", "/etc/rfax", "in /etc/rfa quotes"}));
	EXPECT_EQ(words("echo $EMPTY"), (Words{"echo"})) << "a bare empty expansion is no word";
	EXPECT_EQ(words("echo \"$EMPTY\" x"), (Words{"echo", "", "x"})) << "a quoted one is";
	EXPECT_EQ(words("sim start --speed ${SPEED:-1} ${R:-unused}"), (Words{"sim", "start", "--speed", "1", "/etc/rfa"}));
}

TEST(Tokenizer, ErrorsAreExplained)
{
	EXPECT_NE(error("echo $NOPE").find("undefined variable 'NOPE'"), std::string::npos);
	EXPECT_NE(error("echo \"open").find("unterminated double quote"), std::string::npos);
	EXPECT_NE(error("echo 'open").find("unterminated single quote"), std::string::npos);
	EXPECT_NE(error("echo ${R").find("unterminated"), std::string::npos);
	EXPECT_NE(error("echo $ x").find("without a variable name"), std::string::npos);
	EXPECT_NE(error("echo x\\").find("trailing backslash"), std::string::npos);
}

}  // namespace
