// SPDX-License-Identifier: MIT
#include "Scheduler.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "ScheduledWorkItem.hpp"
#include "WorkItem.hpp"
#include "WorkQueue.hpp"

namespace rfa
{

Scheduler::Scheduler()
{
	_due.reserve(64);
}

Scheduler::~Scheduler() = default;

Scheduler &Scheduler::global()
{
	static Scheduler scheduler;
	return scheduler;
}

WorkQueue &Scheduler::queue(const wq_config_t &config)
{
	std::lock_guard<std::mutex> lock(_mutex);
	const size_t count = _queue_count.load(std::memory_order_relaxed);

	for (size_t i = 0; i < count; i++) {
		if (std::strcmp(_queues[i]->name(), config.name) == 0) {
			return *_queues[i];
		}
	}

	if (count == kMaxQueues) {
		std::fprintf(stderr, "ERROR [scheduler] more than %zu work queues, %s shares the last one\n", kMaxQueues, config.name);
		return *_queues[count - 1];
	}

	_queues[count] = std::make_unique<WorkQueue>(config);
	_queue_count.store(count + 1, std::memory_order_release);
	return *_queues[count];
}

void Scheduler::schedule(WorkItem &item, WorkQueue &queue)
{
	if (queue.push(&item)) {
		if (SchedulerListener *listener = _listener.load(std::memory_order_acquire)) {
			listener->queue_scheduled(queue);
		}
	}
}

void Scheduler::set_timer(ScheduledWorkItem &item, hrt_abstime deadline_us, uint32_t interval_us)
{
	{
		std::lock_guard<std::mutex> lock(_mutex);
		auto existing = std::find_if(_timers.begin(), _timers.end(), [&](const Timer & t) { return t.item == &item; });

		if (existing != _timers.end()) {
			existing->deadline_us = deadline_us;
			existing->interval_us = interval_us;

		} else {
			_timers.push_back(Timer{&item, deadline_us, interval_us, _timer_order++});
		}
	}

	if (SchedulerListener *listener = _listener.load(std::memory_order_acquire)) {
		listener->timers_changed();
	}
}

void Scheduler::clear_timer(ScheduledWorkItem &item)
{
	std::lock_guard<std::mutex> lock(_mutex);
	std::erase_if(_timers, [&](const Timer & t) { return t.item == &item; });
}

hrt_abstime Scheduler::next_deadline() const
{
	std::lock_guard<std::mutex> lock(_mutex);
	hrt_abstime next = kNoDeadline;

	for (const Timer &timer : _timers) {
		next = std::min(next, timer.deadline_us);
	}

	return next;
}

hrt_abstime Scheduler::pop_earliest_due(hrt_abstime limit_us, std::vector<ScheduledWorkItem *> &due)
{
	std::lock_guard<std::mutex> lock(_mutex);
	hrt_abstime earliest = kNoDeadline;

	for (const Timer &timer : _timers) {
		earliest = std::min(earliest, timer.deadline_us);
	}

	due.clear();

	if (earliest > limit_us) {
		return kNoDeadline;
	}

	// _timers stays in registration order, so `due` is too.
	for (Timer &timer : _timers) {
		if (timer.deadline_us == earliest) {
			due.push_back(timer.item);
			timer.deadline_us = timer.interval_us > 0 ? timer.deadline_us + timer.interval_us : kNoDeadline;
		}
	}

	std::erase_if(_timers, [](const Timer & t) { return t.deadline_us == kNoDeadline; });
	return earliest;
}

void Scheduler::fire_due_timers(hrt_abstime now_us)
{
	while (pop_earliest_due(now_us, _due) != kNoDeadline) {
		for (ScheduledWorkItem *item : _due) {
			item->ScheduleNow();
		}
	}
}

void Scheduler::advance_to(hrt_abstime now_us)
{
	for (;;) {
		const hrt_abstime deadline = pop_earliest_due(now_us, _due);

		if (deadline == kNoDeadline) {
			break;
		}

		hrt::lockstep_advance_to(deadline);

		for (ScheduledWorkItem *item : _due) {
			item->ScheduleNow();
		}

		run_pending();
	}

	hrt::lockstep_advance_to(now_us);
	run_pending();
}

void Scheduler::run_pending()
{
	for (;;) {
		// Queues are append-only, so reading them without _mutex is safe up to the published count.
		const size_t count = _queue_count.load(std::memory_order_acquire);
		WorkQueue *best = nullptr;

		for (size_t i = 0; i < count; i++) {
			WorkQueue *queue = _queues[i].get();

			if ((best == nullptr || queue->priority() > best->priority()) && !queue->empty()) {
				best = queue;
			}
		}

		if (best == nullptr) {
			return;
		}

		best->run_one();
	}
}

void Scheduler::set_listener(SchedulerListener *listener)
{
	_listener.store(listener, std::memory_order_release);
}

void Scheduler::for_each_queue(const std::function<void(WorkQueue &)> &visit)
{
	const size_t count = _queue_count.load(std::memory_order_acquire);

	for (size_t i = 0; i < count; i++) {
		visit(*_queues[i]);
	}
}

}  // namespace rfa
