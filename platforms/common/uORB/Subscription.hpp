// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>

#include "Bus.hpp"
#include "DeviceNode.hpp"
#include "Topic.hpp"

namespace uORB
{

/// Untyped core of every subscription: which messages of a node it has consumed and lost.
///
/// A new subscription starts at the latest message, so a late subscriber sees the current state.
/// update() then delivers every message in publish order; when the subscriber falls more than the
/// queue behind, the oldest still in the ring comes next and the skipped ones are counted as lost.
class SubscriptionBase
{
public:
	SubscriptionBase(const orb_metadata *meta, uint8_t instance = 0, Bus &bus = Bus::global()) :
		_bus(&bus), _meta(meta), _instance(instance) {}
	virtual ~SubscriptionBase() { unsubscribe(); }

	SubscriptionBase(const SubscriptionBase &) = delete;
	SubscriptionBase &operator=(const SubscriptionBase &) = delete;

	/// Attaches to the node if it exists by now. Called implicitly by every accessor.
	bool subscribe();
	void unsubscribe();

	/// A published message not consumed yet.
	bool updated();

	/// Oldest unconsumed message still in the ring, into `dst`; false if none.
	bool update_raw(void *dst);

	/// Latest message into `dst`, consuming everything up to it (not counted as lost); false if none yet.
	bool copy_raw(void *dst);

	bool advertised() { return subscribe(); }
	uint64_t lost_count() const { return _lost; }
	const orb_metadata *meta() const { return _meta; }
	uint8_t instance() const { return _instance; }

protected:
	DeviceNode *node() { return subscribe() ? _node : nullptr; }

	Bus *_bus;
	const orb_metadata *_meta;
	uint8_t _instance;
	DeviceNode *_node{nullptr};
	uint64_t _next_generation{0};
	uint64_t _lost{0};
};

/// Subscription to one (topic, instance), typed by the message struct.
template<typename T>
class Subscription : public SubscriptionBase
{
public:
	explicit Subscription(Topic<T> topic, uint8_t instance = 0, Bus &bus = Bus::global()) :
		SubscriptionBase(topic.meta, instance, bus) {}

	bool update(T &dst) { return update_raw(&dst); }
	bool copy(T &dst) { return copy_raw(&dst); }
};

}  // namespace uORB
