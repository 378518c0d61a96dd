// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>

#include <time/hrt.hpp>

#include "WorkQueueConfig.hpp"

namespace rfa
{

class Scheduler;
class WorkQueue;

/// A unit of work that runs on its queue when scheduled (on demand, by a topic, or by a timer).
/// Run() must not block; it is never run twice at once. The destructor waits for a running Run()
/// to return, so an item must not be destroyed from its own Run().
class WorkItem
{
public:
	WorkItem(const char *name, const wq_config_t &config, Scheduler &scheduler);
	WorkItem(const char *name, const wq_config_t &config);
	virtual ~WorkItem();

	WorkItem(const WorkItem &) = delete;
	WorkItem &operator=(const WorkItem &) = delete;

	/// Queues the item unless it is queued already. Safe from any thread and from callbacks.
	void ScheduleNow();

	const char *ItemName() const { return _name; }
	uint64_t run_count() const { return _run_count.load(std::memory_order_relaxed); }
	hrt_abstime last_run_us() const { return _last_run_us.load(std::memory_order_relaxed); }
	WorkQueue &queue() { return *_queue; }

protected:
	virtual void Run() = 0;

	/// Removes the item from its queue and waits for a Run() in progress. Subclasses whose Run()
	/// uses their own members call this first in their destructor.
	void deinit();

	Scheduler &_scheduler;

private:
	friend class WorkQueue;

	void run_from_queue();

	const char *_name;
	WorkQueue *_queue;
	WorkItem *_next{nullptr};               // intrusive FIFO link, guarded by the queue's mutex
	bool _queued{false};                    // guarded by the queue's mutex
	std::atomic<bool> _running{false};
	std::atomic<uint64_t> _run_count{0};
	std::atomic<hrt_abstime> _last_run_us{0};
};

}  // namespace rfa
