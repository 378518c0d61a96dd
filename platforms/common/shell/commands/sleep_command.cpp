// SPDX-License-Identifier: MIT
// `sleep SECONDS`: waits until hrt time (sim time in lockstep) has advanced by SECONDS.
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>

#include <shell/Shell.hpp>
#include <time/TimePump.hpp>
#include <text/DecimalNumber.hpp>
#include <time/hrt.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

namespace rfa
{

namespace
{

/// A one-shot timer on lp_default that wakes the shell thread: in lockstep it fires when the
/// simulation reaches the deadline, however fast or slow that is in host time.
class Alarm final : public ScheduledWorkItem
{
public:
	Alarm() : ScheduledWorkItem("shell_sleep", wq_configurations::lp_default) {}
	~Alarm() override { deinit(); }

	enum class Result { fired, stalled, cancelled };

	/// `stalled` if time stood still for a whole `patience` on the host clock, `cancelled` as soon as
	/// nobody reads `console` any more (checked every slice, outside the lock Run() takes).
	Result wait(hrt_abstime delay_us, std::chrono::milliseconds patience, Console &console)
	{
		constexpr std::chrono::milliseconds kSlice{100};
		ScheduleDelayed(static_cast<uint32_t>(delay_us));
		hrt_abstime last_time = hrt_absolute_time();
		std::chrono::milliseconds still{0};

		for (;;) {
			{
				std::unique_lock<std::mutex> lock(_mutex);

				if (_condition.wait_for(lock, kSlice, [this] { return _fired; })) {
					return Result::fired;
				}
			}

			const hrt_abstime now = hrt_absolute_time();
			still = now == last_time ? still + kSlice : std::chrono::milliseconds{0};
			last_time = now;

			if (console.cancelled() || still >= patience) {
				ScheduleClear();
				return console.cancelled() ? Result::cancelled : Result::stalled;
			}
		}
	}

private:
	void Run() override
	{
		std::lock_guard<std::mutex> lock(_mutex);
		_fired = true;
		_condition.notify_one();
	}

	std::mutex _mutex;
	std::condition_variable _condition;
	bool _fired{false};
};

int sleep_command(const CommandArgs &args, Console &console)
{
	double seconds = -1.0;

	if (args.size() != 2 || !parse_decimal(args[1], seconds) || !(seconds >= 0.0) || seconds > 3600.0) {
		console.print("Usage: sleep SECONDS\n  waits SECONDS of system time (simulation time in SITL), 0..3600\n");
		return kCommandUsage;
	}

	const hrt_abstime delay_us = static_cast<hrt_abstime>(seconds * 1e6);

	if (time_pump_installed()) {
		const hrt_abstime until = hrt_absolute_time() + delay_us;
		pump_until([until] { return hrt_absolute_time() >= until; }, delay_us);
		return kCommandOk;
	}

	Alarm alarm;

	switch (alarm.wait(delay_us, std::chrono::seconds(5), console)) {
	case Alarm::Result::fired:
		return kCommandOk;

	case Alarm::Result::stalled:
		console.error("[sleep] time does not advance (in SITL: is 'sim' running?)");
		return kCommandFailed;

	case Alarm::Result::cancelled:
		break;
	}

	return kCommandFailed;
}

}  // namespace

void register_sleep_command(Shell &shell)
{
	shell.commands().add("sleep", "wait in system time (simulation time in SITL)", sleep_command);
}

}  // namespace rfa
