// SPDX-License-Identifier: MIT
#include "ThreadedExecutor.hpp"

#include <work_queue/ThreadPriority.hpp>

#include <chrono>
#include <pthread.h>
#include <sched.h>

#include <time/hrt.hpp>

namespace rfa
{

ThreadedExecutor::ThreadedExecutor(Scheduler &scheduler, uint32_t spin_us) : _scheduler(scheduler), _spin_us(spin_us) {}

ThreadedExecutor::~ThreadedExecutor()
{
	stop();
}

void ThreadedExecutor::start()
{
	_running.store(true, std::memory_order_release);
	_scheduler.set_listener(this);
	_scheduler.for_each_queue([this](WorkQueue & queue) { worker_for(queue); });
	_timer_thread = std::thread([this] { run_timers(); });
}

void ThreadedExecutor::stop()
{
	if (!_running.exchange(false, std::memory_order_acq_rel)) {
		return;
	}

	_scheduler.set_listener(nullptr);
	{
		std::lock_guard<std::mutex> lock(_timer_mutex);
		_timers_changed = true;
	}
	_timer_condition.notify_all();

	if (_timer_thread.joinable()) {
		_timer_thread.join();
	}

	const size_t count = _worker_count.load(std::memory_order_acquire);

	for (size_t i = 0; i < count; i++) {
		_workers[i]->wake.release();
	}

	for (size_t i = 0; i < count; i++) {
		if (_workers[i]->thread.joinable()) {
			_workers[i]->thread.join();
		}
	}
}

ThreadedExecutor::Worker *ThreadedExecutor::worker_for(WorkQueue &queue)
{
	const size_t count = _worker_count.load(std::memory_order_acquire);

	for (size_t i = 0; i < count; i++) {
		if (_workers[i]->queue == &queue) {
			return _workers[i].get();
		}
	}

	std::lock_guard<std::mutex> lock(_workers_mutex);
	const size_t current = _worker_count.load(std::memory_order_acquire);

	for (size_t i = count; i < current; i++) {
		if (_workers[i]->queue == &queue) {
			return _workers[i].get();
		}
	}

	if (current == kMaxWorkers) {
		return nullptr;
	}

	_workers[current] = std::make_unique<Worker>();
	Worker &worker = *_workers[current];
	worker.queue = &queue;
	worker.thread = std::thread([this, &worker] { run_worker(worker); });

	// Real-time priority where the system allows it (the Orin); otherwise the default policy.
	set_realtime_priority(worker.thread.native_handle(), queue.priority());

	_worker_count.store(current + 1, std::memory_order_release);
	return &worker;
}

void ThreadedExecutor::queue_scheduled(WorkQueue &queue)
{
	if (Worker *worker = worker_for(queue)) {
		worker->wake.release();
	}
}

void ThreadedExecutor::timers_changed()
{
	{
		std::lock_guard<std::mutex> lock(_timer_mutex);
		_timers_changed = true;
	}
	_timer_condition.notify_all();
}

void ThreadedExecutor::run_worker(Worker &worker)
{
	while (_running.load(std::memory_order_acquire)) {
		while (worker.queue->run_one()) {}

		const hrt_abstime spin_until = hrt_absolute_time() + _spin_us;
		bool woken = false;

		while (!woken && hrt_absolute_time() < spin_until) {
			woken = worker.wake.try_acquire();
		}

		if (!woken) {
			worker.wake.acquire();
		}
	}
}

void ThreadedExecutor::run_timers()
{
	while (_running.load(std::memory_order_acquire)) {
		const hrt_abstime now = hrt_absolute_time();
		_scheduler.fire_due_timers(now);
		const hrt_abstime next = _scheduler.next_deadline();
		const hrt_abstime wait_us = next == Scheduler::kNoDeadline ? 100000 : (next > now ? next - now : 0);

		std::unique_lock<std::mutex> lock(_timer_mutex);
		_timer_condition.wait_for(lock, std::chrono::microseconds(wait_us), [this] { return _timers_changed; });
		_timers_changed = false;
	}
}

}  // namespace rfa
