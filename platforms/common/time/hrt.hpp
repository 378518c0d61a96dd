// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

/// Microseconds since boot. The only clock in rfa.
using hrt_abstime = uint64_t;

/// Now, in microseconds since boot: the lockstep time in lockstep mode, the monotonic clock otherwise.
hrt_abstime hrt_absolute_time();

/// Microseconds elapsed since `then`.
inline hrt_abstime hrt_elapsed_time(hrt_abstime then)
{
	return hrt_absolute_time() - then;
}

namespace hrt
{

/// Switches the process to lockstep time at `start_us`: from now on time moves only through
/// lockstep_advance_to(). Called once at boot by the owner of time (the simulator) or by a test.
void enable_lockstep(hrt_abstime start_us = 0);

/// Back to the monotonic clock (real-time mode).
void disable_lockstep();

bool lockstep_enabled();

/// Sets lockstep time. Time never goes backwards: an earlier value is ignored and false returned.
bool lockstep_advance_to(hrt_abstime now_us);

}  // namespace hrt
