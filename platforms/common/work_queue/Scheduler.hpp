// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include <time/hrt.hpp>

#include "WorkQueueConfig.hpp"

namespace rfa
{

class ScheduledWorkItem;
class WorkItem;
class WorkQueue;

/// Wakes the threads of a real-time executor (platforms/posix). Lockstep has none.
class SchedulerListener
{
public:
	virtual ~SchedulerListener() = default;
	virtual void queue_scheduled(WorkQueue &queue) = 0;
	virtual void timers_changed() = 0;
};

/// Owns the work queues and timers of a process.
///
/// Lockstep (advance_to): the owner of time calls advance_to(t). Timers due up to t fire in order of
/// deadline, ties in order of timer registration; time is set to each deadline before its items are
/// scheduled, and after each deadline every queue is drained: repeatedly the highest-priority
/// non-empty queue (ties: the queue created first) runs its oldest item, until all queues are empty,
/// including items woken by publishes during the drain. Finally time is set to t and queues drained
/// once more. Everything runs on the caller's thread, so the same inputs give the same order.
///
/// Real time: a SchedulerListener (one thread per queue plus a timer thread) does the running.
class Scheduler
{
public:
	static constexpr hrt_abstime kNoDeadline = std::numeric_limits<hrt_abstime>::max();

	Scheduler();
	~Scheduler();

	Scheduler(const Scheduler &) = delete;
	Scheduler &operator=(const Scheduler &) = delete;

	static Scheduler &global();

	/// The queue of `config`, created on first use (at init, not in a control path).
	WorkQueue &queue(const wq_config_t &config);

	/// Queues `item` on its queue and wakes that queue's thread, if any.
	void schedule(WorkItem &item, WorkQueue &queue);

	void set_timer(ScheduledWorkItem &item, hrt_abstime deadline_us, uint32_t interval_us);
	void clear_timer(ScheduledWorkItem &item);

	/// Earliest timer deadline, kNoDeadline if none.
	hrt_abstime next_deadline() const;

	/// Schedules every item whose deadline is <= now and re-arms periodic timers (real-time mode).
	void fire_due_timers(hrt_abstime now_us);

	/// Lockstep step, see the class comment. Requires hrt lockstep mode.
	void advance_to(hrt_abstime now_us);

	/// Drains all queues in priority order on the caller's thread.
	void run_pending();

	void set_listener(SchedulerListener *listener);

	void for_each_queue(const std::function<void(WorkQueue &)> &visit);

private:
	struct Timer {
		ScheduledWorkItem *item;
		hrt_abstime deadline_us;
		uint32_t interval_us;  // 0: one shot
		uint64_t order;        // registration order, breaks deadline ties
	};

	/// Pops the timers due at the earliest deadline <= limit into `due`, returns that deadline.
	hrt_abstime pop_earliest_due(hrt_abstime limit_us, std::vector<ScheduledWorkItem *> &due);

	static constexpr size_t kMaxQueues = 16;

	mutable std::mutex _mutex;  // guards queue creation and timers; never held while running an item
	std::array<std::unique_ptr<WorkQueue>, kMaxQueues> _queues{};  // append-only, creation order
	std::atomic<size_t> _queue_count{0};
	std::vector<Timer> _timers;
	uint64_t _timer_order{0};
	std::vector<ScheduledWorkItem *> _due;  // reused, so a lockstep step does not allocate
	std::atomic<SchedulerListener *> _listener{nullptr};
};

}  // namespace rfa
