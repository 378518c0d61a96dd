// SPDX-License-Identifier: MIT
#pragma once

#include <pthread.h>

namespace rfa
{

/// Puts `thread` on the real-time FIFO policy at a priority ordered like the work queues'
/// (wq_config_t::priority, higher first), above every normal process: the control path then
/// is not preempted by shell clients, logging or other programs. False where the system does
/// not allow it (no CAP_SYS_NICE); the thread keeps its policy.
bool set_realtime_priority(pthread_t thread, int work_queue_priority);

}  // namespace rfa
