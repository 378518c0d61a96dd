// SPDX-License-Identifier: MIT
#pragma once

#include <work_queue/WorkItem.hpp>

#include "SubscriptionCallback.hpp"

namespace uORB
{

/// Schedules a work item on every publish: how a module runs "when new data arrives".
/// Call register_callback() in the module's start and read the data in its Run().
template<typename T>
class SubscriptionCallbackWorkItem final : public SubscriptionCallback
{
public:
	SubscriptionCallbackWorkItem(rfa::WorkItem *item, Topic<T> topic, uint8_t instance = 0, Bus &bus = Bus::global()) :
		SubscriptionCallback(topic.meta, instance, bus), _item(item) {}
	~SubscriptionCallbackWorkItem() override { unregister_callback(); }  // see SubscriptionCallback.hpp

	void call() override { _item->ScheduleNow(); }

	bool update(T &dst) { return update_raw(&dst); }
	bool copy(T &dst) { return copy_raw(&dst); }

private:
	rfa::WorkItem *_item;
};

}  // namespace uORB
