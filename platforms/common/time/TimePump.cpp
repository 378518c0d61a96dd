// SPDX-License-Identifier: MIT
#include "TimePump.hpp"

namespace rfa
{

namespace
{
TimePump g_pump;  // set and used on the one thread of a driven run
}

void set_time_pump(TimePump pump)
{
	g_pump = std::move(pump);
}

TimePump current_time_pump()
{
	return g_pump;
}

bool time_pump_installed()
{
	return static_cast<bool>(g_pump);
}

bool pump_time()
{
	if (!g_pump) {
		return false;
	}

	g_pump();
	return true;
}

bool pump_until(const std::function<bool()> &done, hrt_abstime timeout_us)
{
	const hrt_abstime deadline = hrt_absolute_time() + timeout_us;

	while (!done()) {
		if (hrt_absolute_time() >= deadline || !pump_time()) {
			return done();
		}
	}

	return true;
}

}  // namespace rfa
