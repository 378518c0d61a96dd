// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>

#include "SubscriptionCallback.hpp"

namespace uORB
{

/// A subscription a shell thread can wait on (listener, a command waiting for its ack).
/// The timeout is the operator's patience, measured on the host clock: in lockstep, time may
/// not move at all while nothing steps the simulation. Not for work items: they never block.
/// Untyped (any topic by its metadata); SubscriptionBlockingTyped<T> adds typed access.
class SubscriptionBlocking : public SubscriptionCallback
{
public:
	explicit SubscriptionBlocking(const orb_metadata *meta, uint8_t instance = 0, Bus &bus = Bus::global()) :
		SubscriptionCallback(meta, instance, bus) {}
	~SubscriptionBlocking() override { unregister_callback(); }  // before the mutex goes (SubscriptionCallback.hpp)

	void call() override
	{
		std::lock_guard<std::mutex> lock(_mutex);
		_pending = true;
		_condition.notify_one();
	}

	/// Waits until a message is published after the last wait, or the timeout. True if woken.
	bool wait(std::chrono::milliseconds timeout)
	{
		std::unique_lock<std::mutex> lock(_mutex);
		const bool woken = _condition.wait_for(lock, timeout, [this] { return _pending; });
		_pending = false;
		return woken;
	}

private:
	std::mutex _mutex;
	std::condition_variable _condition;
	bool _pending{false};
};

template<typename T>
class SubscriptionBlockingTyped final : public SubscriptionBlocking
{
public:
	explicit SubscriptionBlockingTyped(Topic<T> topic, uint8_t instance = 0, Bus &bus = Bus::global()) :
		SubscriptionBlocking(topic.meta, instance, bus) {}

	bool update(T &dst) { return update_raw(&dst); }
	bool copy(T &dst) { return copy_raw(&dst); }
};

}  // namespace uORB
