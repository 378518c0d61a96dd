// SPDX-License-Identifier: MIT
#pragma once

#include <functional>

#include "hrt.hpp"

namespace rfa
{

/// In a driven lockstep run (the scenario runner), the owner of time offers a pump that advances
/// the whole system by one step on the calling thread. Whatever waits in system time (the
/// `sleep` command, a command waiting for its acknowledgment) then steps time itself instead of
/// blocking: the run is a single thread and fully deterministic.
using TimePump = std::function<void()>;

void set_time_pump(TimePump pump);
bool time_pump_installed();
/// The installed pump (empty if none), e.g. to wrap it with an observer.
TimePump current_time_pump();

/// One step of the pump; false when no pump is installed.
bool pump_time();

/// Steps time until `done()` or until `timeout_us` of system time passed. Requires a pump.
bool pump_until(const std::function<bool()> &done, hrt_abstime timeout_us);

}  // namespace rfa
