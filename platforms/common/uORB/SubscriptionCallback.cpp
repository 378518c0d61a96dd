// SPDX-License-Identifier: MIT
#include "SubscriptionCallback.hpp"

namespace uORB
{

bool SubscriptionCallback::register_callback()
{
	if (_registered) {
		return true;
	}

	DeviceNode *node = _bus->get_or_create(_meta, _instance);

	if (node == nullptr || !subscribe() || !node->register_callback(this)) {
		return false;
	}

	_registered = true;
	return true;
}

void SubscriptionCallback::unregister_callback()
{
	if (_registered && _node != nullptr) {
		_node->unregister_callback(this);
	}

	_registered = false;
}

}  // namespace uORB
