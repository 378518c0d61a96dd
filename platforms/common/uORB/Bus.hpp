// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "DeviceNode.hpp"
#include "Topic.hpp"

namespace uORB
{

/// The registry of nodes: one per (topic, instance), created on first advertise or callback
/// registration and kept for the life of the bus. Lookups are lock-free; creation takes a mutex.
/// A process normally uses Bus::global(); tests may make their own.
class Bus
{
public:
	Bus();
	~Bus();

	Bus(const Bus &) = delete;
	Bus &operator=(const Bus &) = delete;

	static Bus &global();

	/// The node, or nullptr if nobody advertised (topic, instance) yet.
	DeviceNode *find(const orb_metadata *meta, uint8_t instance) const;

	/// The node, created if needed; nullptr for an instance past kMaxInstances or a bad topic id.
	DeviceNode *get_or_create(const orb_metadata *meta, uint8_t instance);

	/// Claims the first instance without a publisher; nullptr (and a log line) past the limit.
	DeviceNode *advertise_multi(const orb_metadata *meta);

	/// Calls `visit` for every node in (topic id, instance) order.
	void for_each_node(const std::function<void(const DeviceNode &)> &visit) const;

private:
	std::array<std::array<std::atomic<DeviceNode *>, kMaxInstances>, kMaxTopics> _nodes{};
	std::mutex _create_mutex;
	std::vector<std::unique_ptr<DeviceNode>> _owned;
};

}  // namespace uORB
