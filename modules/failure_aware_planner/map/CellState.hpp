// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

namespace rfa::planner
{

/// What a map knows about a cell. Unknown is neither free nor blocked: the caller decides.
enum class CellState : uint8_t { unknown, free, occupied };

constexpr const char *to_string(CellState state)
{
	switch (state) {
	case CellState::unknown: return "unknown";
	case CellState::free: return "free";
	case CellState::occupied: return "occupied";
	}

	return "?";
}

}  // namespace rfa::planner
