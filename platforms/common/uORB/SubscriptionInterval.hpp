// SPDX-License-Identifier: MIT
#pragma once

#include <time/hrt.hpp>

#include "Subscription.hpp"

namespace uORB
{

/// A subscription that reports an update at most once per interval (lockstep or real time):
/// for consumers that want the latest value at a lower rate, e.g. a 10 Hz status printer.
template<typename T>
class SubscriptionInterval
{
public:
	SubscriptionInterval(Topic<T> topic, uint32_t interval_us, uint8_t instance = 0, Bus &bus = Bus::global()) :
		_subscription(topic, instance, bus), _interval_us(interval_us) {}

	bool updated()
	{
		return _subscription.updated() && (!_delivered || hrt_absolute_time() >= _last_update_us + _interval_us);
	}

	/// The latest message if the interval has passed since the last delivered one.
	bool update(T &dst)
	{
		if (!updated() || !_subscription.copy(dst)) {
			return false;
		}

		_last_update_us = hrt_absolute_time();
		_delivered = true;
		return true;
	}

	bool copy(T &dst) { return _subscription.copy(dst); }
	void set_interval_us(uint32_t interval_us) { _interval_us = interval_us; }
	uint32_t interval_us() const { return _interval_us; }

private:
	Subscription<T> _subscription;
	uint32_t _interval_us;
	hrt_abstime _last_update_us{0};
	bool _delivered{false};
};

}  // namespace uORB
