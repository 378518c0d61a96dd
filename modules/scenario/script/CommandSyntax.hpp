// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <metrics/Expectation.hpp>

namespace rfa::scenario
{

/// The longest `--timeout`: it becomes microseconds of the 64-bit clock, and longer than days of
/// simulated time is a typing error.
inline constexpr double kMaxWaitTimeout_s = 1e6;

/// `wait_until QUANTITY OP NUMBER [--timeout S]` or `wait_until STATE [--timeout S]`.
struct WaitUntil {
	std::string name;                      ///< a quantity, or a state when there is no comparison
	std::optional<Comparison> comparison;  ///< empty: `name` is a state
	double value{0.0};
	double timeout_s{60.0};
};

/// The quantities and states the Observer answers.
bool is_wait_quantity(std::string_view name);
bool is_wait_state(std::string_view name);

/// The arguments after `wait_until`. Numbers are whole words, finite and plain decimal (no
/// leading blanks, '+' or hex). False on bad input, with `error` saying why.
bool parse_wait_until(std::span<const std::string> words, WaitUntil &out, std::string &error);

/// The arguments after `expect`: METRIC OP NUMBER.
bool parse_expect(std::span<const std::string> words, Expectation &out, std::string &error);

}  // namespace rfa::scenario
