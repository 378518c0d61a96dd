// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

#include <shell/Console.hpp>
#include <uORB/Publication.hpp>
#include <uORB/topics/log_message.hpp>

namespace rfa
{

/// How a module reports a parameter change its settings' valid() refused: a warning log_message
/// ("fdd: parameter change rejected: REASON; previous settings kept") from the module's thread, and
/// the reason for `<module> status` on the shell's thread (behind a short mutex, never held across
/// a callback).
class SettingsRejection
{
public:
	explicit SettingsRejection(const char *module) : _module(module) {}

	void advertise() { _log_pub.advertise(); }

	void report(const std::string &reason, uint64_t now_us)
	{
		{
			std::lock_guard<std::mutex> lock(_mutex);
			_reason = reason;
		}

		log_message_s message{};
		message.timestamp = now_us;
		message.severity = log_message_s::LEVEL_WARNING;
		std::snprintf(message.text, sizeof(message.text), "%s: parameter change rejected: %s; previous settings kept", _module,
			      reason.c_str());
		_log_pub.publish(message);
	}

	/// The last rejection, for `<module> status`; nothing before the first.
	void print(Console &console)
	{
		std::lock_guard<std::mutex> lock(_mutex);

		if (!_reason.empty()) {
			console.print("last parameter change rejected: %s\n", _reason.c_str());
		}
	}

private:
	const char *_module;
	std::mutex _mutex;
	std::string _reason;
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
};

}  // namespace rfa
