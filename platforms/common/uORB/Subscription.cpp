// SPDX-License-Identifier: MIT
#include "Subscription.hpp"

namespace uORB
{

bool SubscriptionBase::subscribe()
{
	if (_node != nullptr) {
		return true;
	}

	_node = _bus->find(_meta, _instance);

	if (_node == nullptr) {
		return false;
	}

	_node->add_subscriber();
	const uint64_t generation = _node->generation();
	_next_generation = generation > 0 ? generation - 1 : 0;
	return true;
}

void SubscriptionBase::unsubscribe()
{
	if (_node != nullptr) {
		_node->remove_subscriber();
		_node = nullptr;
	}
}

bool SubscriptionBase::updated()
{
	return subscribe() && _node->generation() > _next_generation;
}

bool SubscriptionBase::update_raw(void *dst)
{
	if (!subscribe()) {
		return false;
	}

	for (;;) {
		const uint64_t generation = _node->generation();

		if (generation <= _next_generation) {
			return false;
		}

		const uint64_t oldest = generation > _node->queue_length() ? generation - _node->queue_length() : 0;

		if (_next_generation < oldest) {
			_lost += oldest - _next_generation;
			_node->add_lost(oldest - _next_generation);
			_next_generation = oldest;
		}

		if (_node->read(_next_generation, dst) == DeviceNode::ReadResult::ok) {
			_next_generation++;
			return true;
		}

		// Overwritten while we read it: the ring moved on, count from the new oldest.
	}
}

bool SubscriptionBase::copy_raw(void *dst)
{
	if (!subscribe()) {
		return false;
	}

	for (;;) {
		const uint64_t generation = _node->generation();

		if (generation == 0) {
			return false;
		}

		if (_node->read(generation - 1, dst) == DeviceNode::ReadResult::ok) {
			_next_generation = generation;
			return true;
		}
	}
}

}  // namespace uORB
