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
/// Untyped (any topic by its metadata); SubscriptionBlockingTyped<T> adds typed access around one.
/// Final, like every class that implements call(): a derived class's destructor would rewrite the
/// vtable pointer while a publisher still calls through it, before this destructor unregisters.
class SubscriptionBlocking final : public SubscriptionCallback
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
class SubscriptionBlockingTyped
{
public:
	explicit SubscriptionBlockingTyped(Topic<T> topic, uint8_t instance = 0, Bus &bus = Bus::global()) :
		_subscription(topic.meta, instance, bus) {}

	bool register_callback() { return _subscription.register_callback(); }
	bool wait(std::chrono::milliseconds timeout) { return _subscription.wait(timeout); }
	bool update(T &dst) { return _subscription.update_raw(&dst); }
	bool copy(T &dst) { return _subscription.copy_raw(&dst); }

private:
	SubscriptionBlocking _subscription;
};

}  // namespace uORB
