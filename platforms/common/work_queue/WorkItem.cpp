// SPDX-License-Identifier: MIT
#include "WorkItem.hpp"

#include <thread>

#include "Scheduler.hpp"
#include "WorkQueue.hpp"

namespace rfa
{

WorkItem::WorkItem(const char *name, const wq_config_t &config, Scheduler &scheduler) :
	_scheduler(scheduler), _name(name), _queue(&scheduler.queue(config))
{
	_queue->attach();
}

WorkItem::WorkItem(const char *name, const wq_config_t &config) : WorkItem(name, config, Scheduler::global()) {}

WorkItem::~WorkItem()
{
	deinit();
	_queue->detach();
}

void WorkItem::ScheduleNow()
{
	_scheduler.schedule(*this, *_queue);
}

void WorkItem::deinit()
{
	_queue->remove(this);

	while (_running.load(std::memory_order_acquire)) {
		std::this_thread::yield();
	}
}

void WorkItem::run_from_queue()
{
	_last_run_us.store(hrt_absolute_time(), std::memory_order_relaxed);
	Run();
	_run_count.fetch_add(1, std::memory_order_relaxed);
	_running.store(false, std::memory_order_release);
}

}  // namespace rfa
