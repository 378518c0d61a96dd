// SPDX-License-Identifier: MIT
#pragma once

#include "Subscription.hpp"

namespace uORB
{

/// A subscription that is told on the publisher's thread when a new message arrives.
/// call() must be short and must not block (schedule work, post a semaphore). A class that
/// implements call() is final and unregisters in its own destructor: by this one's, call() is pure
/// again and its members are gone, while a publisher may be calling it (unregister_callback() waits
/// for that); a class derived from it would change the vtable pointer before that wait.
class SubscriptionCallback : public SubscriptionBase
{
public:
	using SubscriptionBase::SubscriptionBase;
	~SubscriptionCallback() override { unregister_callback(); }

	/// Creates the node if nobody advertised it yet, so the callback is in place before the first publish.
	bool register_callback();
	void unregister_callback();
	bool registered() const { return _registered; }

	virtual void call() = 0;

private:
	bool _registered{false};
};

}  // namespace uORB
