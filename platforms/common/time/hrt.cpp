// SPDX-License-Identifier: MIT
#include "hrt.hpp"

#include <atomic>
#include <chrono>

namespace
{

std::atomic<bool> g_lockstep{false};
std::atomic<hrt_abstime> g_lockstep_time_us{0};

hrt_abstime monotonic_us()
{
	// Boot is the first call; steady_clock is CLOCK_MONOTONIC on POSIX.
	static const auto boot = std::chrono::steady_clock::now();
	const auto elapsed = std::chrono::steady_clock::now() - boot;
	return static_cast<hrt_abstime>(std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count());
}

}  // namespace

hrt_abstime hrt_absolute_time()
{
	if (g_lockstep.load(std::memory_order_acquire)) {
		return g_lockstep_time_us.load(std::memory_order_acquire);
	}

	return monotonic_us();
}

namespace hrt
{

void enable_lockstep(hrt_abstime start_us)
{
	g_lockstep_time_us.store(start_us, std::memory_order_release);
	g_lockstep.store(true, std::memory_order_release);
}

void disable_lockstep()
{
	g_lockstep.store(false, std::memory_order_release);
}

bool lockstep_enabled()
{
	return g_lockstep.load(std::memory_order_acquire);
}

bool lockstep_advance_to(hrt_abstime now_us)
{
	hrt_abstime current = g_lockstep_time_us.load(std::memory_order_acquire);

	while (now_us >= current) {
		if (g_lockstep_time_us.compare_exchange_weak(current, now_us, std::memory_order_acq_rel)) {
			return true;
		}
	}

	return false;
}

}  // namespace hrt
