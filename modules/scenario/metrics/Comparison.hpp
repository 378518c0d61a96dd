// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string_view>

namespace rfa::scenario
{

/// The operators of `wait_until` and `expect`.
enum class Comparison {
	kLess,
	kLessEqual,
	kGreater,
	kGreaterEqual,
	kEqual,
	kNotEqual,
};

/// `<`, `<=`, `>`, `>=`, `==` or `!=`; nothing for any other text.
std::optional<Comparison> parse_comparison(std::string_view text);

const char *to_string(Comparison comparison);

/// `a OP b` with the C++ meaning, also for NaN (only != holds).
bool holds(double a, Comparison comparison, double b);

}  // namespace rfa::scenario
