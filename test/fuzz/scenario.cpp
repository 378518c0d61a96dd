// SPDX-License-Identifier: MIT
// The scenario command line and the arguments of `wait_until` and `expect`. Input lines:
//   args ARG...            a command line of `rfa scenario`, split on whitespace
//   wait_until ... | expect ...   a line of a scenario file
// Accepted options print back to a command line that parses to the same options; an accepted
// number is finite and written as a plain decimal or exponent number (the whole word), and the
// command prints back to one that parses to the same values.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <options/ScenarioOptions.hpp>
#include <script/CommandSyntax.hpp>
#include <shell/Tokenizer.hpp>

#include "fuzz_check.hpp"

namespace
{

using namespace rfa::scenario;

bool plain_number(const std::string &text, double value)
{
	double parsed = 0;
	const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);
	return error == std::errc() && end == text.data() + text.size() && parsed == value;
}

std::string number(double value)
{
	char text[64];
	std::snprintf(text, sizeof(text), "%.17g", value);
	return text;
}

bool parse_args(const std::vector<std::string> &words, ScenarioOptions &options, std::string &error)
{
	std::vector<const char *> argv{"scenario"};

	for (const std::string &word : words) {
		argv.push_back(word.c_str());
	}

	return parse_scenario_options(static_cast<int>(argv.size()), argv.data(), options, error);
}

void check_options(const std::vector<std::string> &words)
{
	ScenarioOptions options;
	std::string error;

	if (!parse_args(words, options, error)) {
		return;
	}

	FUZZ_CHECK(!options.file.empty() && options.file[0] != '-');
	FUZZ_CHECK(options.seed >= 0 && options.seed <= 2147483647);
	std::vector<std::string> again{options.file, "--seed", std::to_string(options.seed)};

	for (const auto &[name, value] : options.settings) {
		FUZZ_CHECK(!name.empty() && name.find('=') == std::string::npos);
		again.insert(again.end(), {"--set", name + "=" + value});
	}

	if (!options.json_path.empty()) {
		again.insert(again.end(), {"--json", options.json_path});
	}

	if (!options.log_dir.empty()) {
		again.insert(again.end(), {"--log-dir", options.log_dir});
	}

	ScenarioOptions reparsed;
	FUZZ_CHECK(parse_args(again, reparsed, error));
	FUZZ_CHECK(reparsed.file == options.file && reparsed.seed == options.seed && reparsed.settings == options.settings
		   && reparsed.json_path == options.json_path && reparsed.log_dir == options.log_dir);
}

void check_wait_until(const std::vector<std::string> &words)
{
	WaitUntil wait;
	std::string error;

	if (!parse_wait_until(words, wait, error)) {
		FUZZ_CHECK(!error.empty());
		return;
	}

	FUZZ_CHECK(std::isfinite(wait.value) && std::isfinite(wait.timeout_s) && wait.timeout_s > 0);
	FUZZ_CHECK(wait.timeout_s * 1e6 < 18446744073709551615.0);  // the builtin's microseconds of the 64-bit clock
	std::vector<std::string> again{wait.name};

	if (wait.comparison) {
		FUZZ_CHECK(is_wait_quantity(wait.name) && plain_number(words[2], wait.value));
		again.insert(again.end(), {to_string(*wait.comparison), number(wait.value)});

	} else {
		FUZZ_CHECK(is_wait_state(wait.name));
	}

	if (words.size() >= 2 && words[words.size() - 2] == "--timeout") {
		FUZZ_CHECK(plain_number(words.back(), wait.timeout_s));
	}

	again.insert(again.end(), {"--timeout", number(wait.timeout_s)});
	WaitUntil reparsed;
	FUZZ_CHECK(parse_wait_until(again, reparsed, error));
	FUZZ_CHECK(reparsed.name == wait.name && reparsed.comparison == wait.comparison && reparsed.value == wait.value
		   && reparsed.timeout_s == wait.timeout_s);
}

void check_expect(const std::vector<std::string> &words)
{
	Expectation expectation{};
	std::string error;

	if (!parse_expect(words, expectation, error)) {
		FUZZ_CHECK(!error.empty());
		return;
	}

	FUZZ_CHECK(expectation.metric != nullptr && std::isfinite(expectation.value) && plain_number(words[2], expectation.value));
	const std::vector<std::string> again{std::string(expectation.metric->name), to_string(expectation.comparison),
					     number(expectation.value)};
	Expectation reparsed{};
	FUZZ_CHECK(parse_expect(again, reparsed, error));
	FUZZ_CHECK(reparsed.metric == expectation.metric && reparsed.comparison == expectation.comparison
		   && reparsed.value == expectation.value);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	std::istringstream lines(std::string(reinterpret_cast<const char *>(data), size));
	std::string line;

	while (std::getline(lines, line)) {
		if (line.rfind("args", 0) == 0) {
			std::istringstream split(line.substr(4));
			std::vector<std::string> words;
			std::string word;

			while (split >> word) {
				words.push_back(word);
			}

			check_options(words);
			continue;
		}

		const rfa::TokenizeResult tokens = rfa::tokenize(line, [](std::string_view) { return std::nullopt; });

		if (!tokens.ok || tokens.words.empty()) {
			continue;
		}

		const std::vector<std::string> args(tokens.words.begin() + 1, tokens.words.end());

		if (tokens.words[0] == "wait_until") {
			check_wait_until(args);

		} else if (tokens.words[0] == "expect") {
			check_expect(args);
		}
	}

	return 0;
}
