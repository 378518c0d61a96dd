// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <cstdint>

namespace rfa
{

/// Host time in nanoseconds, for measuring how long computations take (solve times, loop
/// load). Never an input to control: in lockstep, hrt_absolute_time() does not move while a
/// module computes, so profiling needs the host's clock.
inline uint64_t perf_counter_ns()
{
	return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
					     std::chrono::steady_clock::now().time_since_epoch()).count());
}

}  // namespace rfa
