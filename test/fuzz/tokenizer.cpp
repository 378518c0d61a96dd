// SPDX-License-Identifier: MIT
// The shell tokenizer on any line: failures leave no words; words survive a round trip through
// single quotes; a line with no special characters splits on whitespace alone.
#include <cctype>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <shell/Tokenizer.hpp>

#include "fuzz_check.hpp"

namespace
{

std::optional<std::string> variables(std::string_view name)
{
	if (name == "A") { return "a"; }

	if (name == "EMPTY") { return ""; }

	if (name == "SPACED") { return " x  y "; }

	if (name == "SPECIAL") { return "'\"\\$#{}"; }

	return std::nullopt;
}

std::optional<std::string> no_variables(std::string_view)
{
	return std::nullopt;
}

/// 'word' with each ' written as '\'' : the shell's own way to quote anything.
std::string quote(const std::string &word)
{
	std::string out = "'";

	for (char c : word) {
		out += c == '\'' ? std::string("'\\''") : std::string(1, c);
	}

	return out + "'";
}

std::vector<std::string> split_on_space(std::string_view line)
{
	std::vector<std::string> words;
	std::string word;

	for (char c : line) {
		if (std::isspace(static_cast<unsigned char>(c))) {
			if (!word.empty()) {
				words.push_back(word);
			}

			word.clear();

		} else {
			word += c;
		}
	}

	if (!word.empty()) {
		words.push_back(word);
	}

	return words;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const std::string_view line(reinterpret_cast<const char *>(data), size);
	const rfa::TokenizeResult result = rfa::tokenize(line, variables);

	if (!result.ok) {
		FUZZ_CHECK(result.words.empty());
		FUZZ_CHECK(!result.error.empty());

	} else {
		std::string quoted;

		for (const std::string &word : result.words) {
			quoted += quote(word) + " ";
		}

		const rfa::TokenizeResult again = rfa::tokenize(quoted, no_variables);
		FUZZ_CHECK(again.ok);
		FUZZ_CHECK(again.words == result.words);
	}

	// A plain line (no quote, comment, escape, variable or NUL byte, which is refused) splits on blanks.
	if (line.find_first_of(std::string_view("#'\"\\$\0", 6)) == std::string_view::npos) {
		FUZZ_CHECK(result.ok);
		FUZZ_CHECK(result.words == split_on_space(line));
	}

	return 0;
}
