// SPDX-License-Identifier: MIT
#include "Minimizer.hpp"

namespace rfa::planner
{

const char *to_string(MinimizeResult result)
{
	switch (result) {
	case MinimizeResult::converged: return "converged";
	case MinimizeResult::stopped_decreasing: return "stopped decreasing";
	case MinimizeResult::max_iterations: return "iteration budget used";
	case MinimizeResult::line_search_failed: return "line search failed";
	case MinimizeResult::invalid_input: return "invalid input";
	}

	return "?";
}

}  // namespace rfa::planner
