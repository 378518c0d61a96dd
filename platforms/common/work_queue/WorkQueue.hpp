// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <mutex>

#include "WorkQueueConfig.hpp"

namespace rfa
{

class WorkItem;

/// FIFO of scheduled work items of one queue. Pushing is thread-safe and allocation-free
/// (intrusive list); the mutex only guards the links, never a Run().
class WorkQueue
{
public:
	explicit WorkQueue(const wq_config_t &config) : _config(config) {}

	const char *name() const { return _config.name; }
	int8_t priority() const { return _config.priority; }

	/// Appends `item` unless it is already queued. True if it was appended.
	bool push(WorkItem *item);

	/// Removes `item` if it is queued.
	void remove(WorkItem *item);

	/// Pops and runs the oldest item; false if the queue was empty.
	bool run_one();

	bool empty() const;

	void attach() { _item_count.fetch_add(1, std::memory_order_relaxed); }
	void detach() { _item_count.fetch_sub(1, std::memory_order_relaxed); }
	int item_count() const { return _item_count.load(std::memory_order_relaxed); }

private:
	const wq_config_t _config;
	mutable std::mutex _mutex;
	WorkItem *_head{nullptr};
	WorkItem *_tail{nullptr};
	std::atomic<int> _item_count{0};
};

}  // namespace rfa
