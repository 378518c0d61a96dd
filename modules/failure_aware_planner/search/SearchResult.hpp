// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace rfa::planner
{

/// How a search ended (GridAstar, KinodynamicAstar).
enum class SearchResult : uint8_t {
	found,
	no_path,           ///< every reachable state was expanded: the goal is walled off
	start_blocked,
	goal_blocked,
	budget_exhausted,  ///< the node budget ran out first: the goal may still be reachable
	invalid_input,     ///< non-finite or outside the box, or invalid limits
};

constexpr const char *to_string(SearchResult result)
{
	switch (result) {
	case SearchResult::found: return "found";
	case SearchResult::no_path: return "no_path";
	case SearchResult::start_blocked: return "start_blocked";
	case SearchResult::goal_blocked: return "goal_blocked";
	case SearchResult::budget_exhausted: return "budget_exhausted";
	case SearchResult::invalid_input: return "invalid_input";
	}

	return "?";
}

}  // namespace rfa::planner
