// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rfa
{

struct TokenizeResult {
	bool ok{true};
	std::vector<std::string> words{};
	std::string error{};
};

/// Splits one command line into words. Whitespace separates words; "double quotes" group and
/// expand variables; 'single quotes' group literally; a backslash escapes the next character;
/// a word starting with '#' starts a comment. $NAME and ${NAME} expand through `lookup`, and
/// ${NAME:-fallback} to the fallback when NAME is unset; any other unknown variable is an error,
/// so a typo never turns into an empty argument. A NUL byte anywhere is an error. A line whose words grow beyond
/// kMaxExpandedLineBytes through expansion is an error (`set A $A$A` repeated doubles each time).
inline constexpr size_t kMaxExpandedLineBytes = 64 * 1024;

TokenizeResult tokenize(std::string_view line,
			const std::function<std::optional<std::string>(std::string_view name)> &lookup);

}  // namespace rfa
