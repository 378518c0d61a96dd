// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

#include "Topic.hpp"

namespace uORB
{

class SubscriptionCallback;

/// Storage of one (topic, instance): a ring of `o_queue` messages and a generation counter.
///
/// Message number g (0-based, in publish order) lives in slot g % queue. Each slot is a seqlock:
/// its sequence is 2g+1 while message g is written and 2g+2 once complete. Readers never block
/// writers and retry or report "overwritten" instead of returning a torn message. Data words are
/// atomics (release stores, acquire loads), so the protocol is race-free in the C++ memory model
/// and checkable by ThreadSanitizer.
/// Writers of the same node serialise on a mutex that is never held across callbacks.
class DeviceNode
{
public:
	enum class ReadResult { ok, not_published, overwritten };

	static constexpr int kMaxCallbacks = 16;

	DeviceNode(const orb_metadata *meta, uint8_t instance);
	~DeviceNode() = default;

	DeviceNode(const DeviceNode &) = delete;
	DeviceNode &operator=(const DeviceNode &) = delete;

	/// Copies `o_size` bytes of `data` into the ring, then wakes the registered callbacks.
	void publish(const void *data);

	/// Copies message `generation` (0-based) into `dst` (o_size bytes) if it is still in the ring.
	ReadResult read(uint64_t generation, void *dst) const;

	/// Number of messages published so far.
	uint64_t generation() const { return _generation.load(std::memory_order_acquire); }

	const orb_metadata *meta() const { return _meta; }
	uint8_t instance() const { return _instance; }
	uint8_t queue_length() const { return _meta->o_queue; }

	/// Publishers: a PublicationMulti claims a free instance, a Publication just counts.
	bool try_claim_exclusive_publisher();
	void add_publisher() { _publisher_count.fetch_add(1, std::memory_order_relaxed); }
	void remove_publisher() { _publisher_count.fetch_sub(1, std::memory_order_relaxed); }
	int publisher_count() const { return _publisher_count.load(std::memory_order_relaxed); }

	void add_subscriber() { _subscriber_count.fetch_add(1, std::memory_order_relaxed); }
	void remove_subscriber() { _subscriber_count.fetch_sub(1, std::memory_order_relaxed); }
	int subscriber_count() const { return _subscriber_count.load(std::memory_order_relaxed); }

	/// Lost samples of all subscribers together (each subscriber also keeps its own count).
	void add_lost(uint64_t count) { _lost_total.fetch_add(count, std::memory_order_relaxed); }
	uint64_t lost_total() const { return _lost_total.load(std::memory_order_relaxed); }

	/// Callbacks are called on the publisher's thread after the message is complete.
	bool register_callback(SubscriptionCallback *callback);
	/// Returns once no publisher can still be calling `callback`.
	void unregister_callback(SubscriptionCallback *callback);

private:
	const orb_metadata *const _meta;
	const uint8_t _instance;
	const uint32_t _words_per_message;
	const uint64_t _queue_mask;

	std::unique_ptr<std::atomic<uint64_t>[]> _sequence;  // per slot
	std::unique_ptr<std::atomic<uint64_t>[]> _words;     // queue * words_per_message

	std::atomic<uint64_t> _generation{0};
	std::mutex _writer_mutex;

	std::atomic<int> _publisher_count{0};
	std::atomic<int> _subscriber_count{0};
	std::atomic<uint64_t> _lost_total{0};

	std::atomic<SubscriptionCallback *> _callbacks[kMaxCallbacks] {};
	std::atomic<int> _dispatching{0};
};

}  // namespace uORB
