// SPDX-License-Identifier: MIT
#include "ThreadPriority.hpp"

#include <sched.h>

namespace rfa
{

bool set_realtime_priority(pthread_t thread, int work_queue_priority)
{
	// Low in the FIFO range: above normal processes, below the kernel's own real-time threads.
	sched_param param{};
	param.sched_priority = sched_get_priority_min(SCHED_FIFO) + 1 + work_queue_priority / 4;
	return pthread_setschedparam(thread, SCHED_FIFO, &param) == 0;
}

}  // namespace rfa
