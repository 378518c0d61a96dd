// SPDX-License-Identifier: MIT
#include "WorkQueue.hpp"

#include "WorkItem.hpp"

namespace rfa
{

bool WorkQueue::push(WorkItem *item)
{
	std::lock_guard<std::mutex> lock(_mutex);

	if (item->_queued) {
		return false;
	}

	item->_queued = true;
	item->_next = nullptr;

	if (_tail != nullptr) {
		_tail->_next = item;

	} else {
		_head = item;
	}

	_tail = item;
	return true;
}

void WorkQueue::remove(WorkItem *item)
{
	std::lock_guard<std::mutex> lock(_mutex);

	if (!item->_queued) {
		return;
	}

	WorkItem *previous = nullptr;

	for (WorkItem *it = _head; it != nullptr; previous = it, it = it->_next) {
		if (it == item) {
			(previous != nullptr ? previous->_next : _head) = it->_next;

			if (_tail == it) {
				_tail = previous;
			}

			break;
		}
	}

	item->_queued = false;
	item->_next = nullptr;
}

bool WorkQueue::run_one()
{
	WorkItem *item = nullptr;
	{
		std::lock_guard<std::mutex> lock(_mutex);
		item = _head;

		if (item == nullptr) {
			return false;
		}

		_head = item->_next;

		if (_head == nullptr) {
			_tail = nullptr;
		}

		item->_next = nullptr;
		// Cleared before Run(): a ScheduleNow() during Run() queues the item again.
		item->_queued = false;
		item->_running.store(true, std::memory_order_release);
	}

	item->run_from_queue();
	return true;
}

bool WorkQueue::empty() const
{
	std::lock_guard<std::mutex> lock(_mutex);
	return _head == nullptr;
}

}  // namespace rfa
