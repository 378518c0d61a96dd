// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <semaphore>
#include <thread>
#include <vector>

#include <work_queue/Scheduler.hpp>
#include <work_queue/WorkQueue.hpp>

namespace rfa
{

/// Real-time mode: one thread per work queue and one timer thread, on the monotonic clock.
///
/// A queue thread that ran out of work spins for `spin_us` before it sleeps on its semaphore:
/// a wake-up within that window costs a cache miss instead of a futex round trip (the 200 Hz
/// chain sensors -> estimator -> controller hands over well within it). Spinning costs CPU only
/// for that window after each burst of work.
class ThreadedExecutor final : public SchedulerListener
{
public:
	explicit ThreadedExecutor(Scheduler &scheduler, uint32_t spin_us = 50);
	~ThreadedExecutor() override;

	/// Starts a thread for every queue that exists now and for any created later.
	void start();
	void stop();

	void queue_scheduled(WorkQueue &queue) override;
	void timers_changed() override;

private:
	struct Worker {
		WorkQueue *queue;
		std::counting_semaphore<> wake{0};
		std::thread thread;
	};

	Worker *worker_for(WorkQueue &queue);
	void run_worker(Worker &worker);
	void run_timers();

	Scheduler &_scheduler;
	const uint32_t _spin_us;
	std::atomic<bool> _running{false};

	std::mutex _workers_mutex;  // guards creation only; lookups read the published count
	static constexpr size_t kMaxWorkers = 16;
	std::unique_ptr<Worker> _workers[kMaxWorkers];
	std::atomic<size_t> _worker_count{0};

	std::mutex _timer_mutex;
	std::condition_variable _timer_condition;
	bool _timers_changed{false};
	std::thread _timer_thread;
};

}  // namespace rfa
