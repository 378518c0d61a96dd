// SPDX-License-Identifier: MIT
#include "Bus.hpp"

#include <cstdio>

namespace uORB
{

Bus::Bus() = default;
Bus::~Bus() = default;

Bus &Bus::global()
{
	static Bus bus;
	return bus;
}

DeviceNode *Bus::find(const orb_metadata *meta, uint8_t instance) const
{
	if (meta == nullptr || meta->o_id >= kMaxTopics || instance >= kMaxInstances) {
		return nullptr;
	}

	return _nodes[meta->o_id][instance].load(std::memory_order_acquire);
}

DeviceNode *Bus::get_or_create(const orb_metadata *meta, uint8_t instance)
{
	if (meta == nullptr || meta->o_id >= kMaxTopics || instance >= kMaxInstances) {
		return nullptr;
	}

	if (DeviceNode *node = find(meta, instance)) {
		return node;
	}

	std::lock_guard<std::mutex> lock(_create_mutex);
	std::atomic<DeviceNode *> &slot = _nodes[meta->o_id][instance];

	if (DeviceNode *node = slot.load(std::memory_order_acquire)) {
		return node;  // created by another thread meanwhile
	}

	_owned.push_back(std::make_unique<DeviceNode>(meta, instance));
	slot.store(_owned.back().get(), std::memory_order_release);
	return _owned.back().get();
}

DeviceNode *Bus::advertise_multi(const orb_metadata *meta)
{
	for (uint8_t instance = 0; instance < kMaxInstances; instance++) {
		DeviceNode *node = get_or_create(meta, instance);

		if (node != nullptr && node->try_claim_exclusive_publisher()) {
			return node;
		}
	}

	std::fprintf(stderr, "ERROR [uorb] %s: all %d instances have a publisher\n",
		     meta != nullptr ? meta->o_name : "(null)", kMaxInstances);
	return nullptr;
}

void Bus::for_each_node(const std::function<void(const DeviceNode &)> &visit) const
{
	for (const auto &instances : _nodes) {
		for (const auto &slot : instances) {
			if (const DeviceNode *node = slot.load(std::memory_order_acquire)) {
				visit(*node);
			}
		}
	}
}

}  // namespace uORB
