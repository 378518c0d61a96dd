// SPDX-License-Identifier: MIT
#pragma once

// What a module checks at its boundary before a sample reaches its algorithm: is the input fresh
// enough, and how long was the step since the previous run. Integer microseconds in, so a stamp of
// any size gives a defined answer (no overflow, no NaN).

#include <algorithm>
#include <cstdint>

namespace rfa::timing
{

/// True when a sample stamped `stamp_us` is at most `max_age_us` old at `now_us`. A stamp of 0 means
/// "never published" and is never fresh; a stamp ahead of `now_us` (published by another thread
/// after this run read the clock) is fresh.
constexpr bool fresh(uint64_t stamp_us, uint64_t now_us, uint64_t max_age_us)
{
	return stamp_us > 0 && (stamp_us >= now_us || now_us - stamp_us <= max_age_us);
}

/// Bounds of a run's time step: the nominal one (used when there is no previous run, or time did
/// not advance) and the range a measured step is clamped to.
struct DtLimits {
	double nominal_s{0.005};
	double min_s{0.0005};
	double max_s{0.02};

	constexpr bool valid() const { return min_s > 0 && min_s <= nominal_s && nominal_s <= max_s; }
};

/// Seconds from `previous_us` to `now_us`, clamped to the limits; the nominal step when there is
/// no previous run (`previous_us` 0) or `now_us` is not after it.
constexpr double clamped_dt_s(uint64_t previous_us, uint64_t now_us, const DtLimits &limits)
{
	if (previous_us == 0 || now_us <= previous_us) {
		return limits.nominal_s;
	}

	return std::clamp(static_cast<double>(now_us - previous_us) * 1e-6, limits.min_s, limits.max_s);
}

}  // namespace rfa::timing
