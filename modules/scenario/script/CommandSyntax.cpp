// SPDX-License-Identifier: MIT
#include "CommandSyntax.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace rfa::scenario
{

namespace
{

constexpr std::string_view kQuantities[] = {"time", "altitude", "x", "y", "z", "speed", "spin", "error", "waypoints"};
constexpr std::string_view kStates[] = {"armed", "disarmed", "landed", "flying", "crashed", "mission_complete"};

/// The whole word as a finite decimal: not strtod, which stops at an embedded NUL, skips leading
/// blanks and takes "", "nan" and "inf".
bool parse_number(const std::string &text, double &value)
{
	double parsed = 0.0;
	const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), parsed);

	if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(parsed)) {
		return false;
	}

	value = parsed;
	return true;
}

}  // namespace

bool is_wait_quantity(std::string_view name)
{
	return std::find(std::begin(kQuantities), std::end(kQuantities), name) != std::end(kQuantities);
}

bool is_wait_state(std::string_view name)
{
	return std::find(std::begin(kStates), std::end(kStates), name) != std::end(kStates);
}

bool parse_wait_until(std::span<const std::string> words, WaitUntil &out, std::string &error)
{
	WaitUntil parsed;

	if (words.size() >= 2 && words[words.size() - 2] == "--timeout") {
		if (!parse_number(words.back(), parsed.timeout_s) || !(parsed.timeout_s > 0) || parsed.timeout_s > kMaxWaitTimeout_s) {
			error = "--timeout needs seconds in (0, " + std::to_string(static_cast<int>(kMaxWaitTimeout_s)) + "]";
			return false;
		}

		words = words.first(words.size() - 2);
	}

	if (words.size() == 1 && is_wait_state(words[0])) {
		parsed.name = words[0];

	} else if (words.size() == 3 && is_wait_quantity(words[0]) && parse_comparison(words[1])) {
		if (!parse_number(words[2], parsed.value)) {
			error = "wait_until: '" + words[2] + "' is not a number";
			return false;
		}

		parsed.name = words[0];
		parsed.comparison = parse_comparison(words[1]);

	} else {
		error = "wait_until QUANTITY OP NUMBER | armed | disarmed | landed | flying | crashed [--timeout S]"
			" (quantities: time altitude x y z speed spin error)";
		return false;
	}

	out = parsed;
	return true;
}

bool parse_expect(std::span<const std::string> words, Expectation &out, std::string &error)
{
	if (words.size() == 3 && find_metric(words[0]) == nullptr) {
		error = "expect: unknown metric '" + words[0] + "' (metrics: " + metric_names() + ")";
		return false;
	}

	double value = 0.0;
	const std::optional<Comparison> comparison = words.size() == 3 ? parse_comparison(words[1]) : std::nullopt;

	if (words.size() != 3 || !comparison || !parse_number(words[2], value)) {
		error = "expect METRIC OP NUMBER (metrics: " + metric_names() + ")";
		return false;
	}

	out = {find_metric(words[0]), *comparison, value};
	return true;
}

}  // namespace rfa::scenario
