// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <param/ParamStore.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>

#include <ulog/LogWriter.hpp>

namespace rfa::ulog
{

/// A topic of the logging profile and its minimum interval (0: every message).
struct ProfileEntry {
	const orb_metadata *meta;
	uint32_t interval_us;
};

/// Reads "TOPIC INTERVAL_MS" lines ('#' comments). On a bad line: false and `error` names FILE:LINE.
bool read_profile(const std::string &path, std::vector<ProfileEntry> &entries, std::string &error);

/// Turns what is on the bus into ULog messages for a LogWriter: the definitions (flag bits, info,
/// one format per topic name, every parameter), then per call of collect() every new sample of the
/// profile's topics (each instance, at its interval), logged strings, changed parameters and a
/// sync message a second. Subscriptions are made at configure(); collect() does not allocate.
class UlogCollector
{
public:
	static constexpr uint8_t kMaxInstances = 4;

	void configure(const std::vector<ProfileEntry> &profile, ParamStore &params, uORB::Bus &bus = uORB::Bus::global());

	/// Starts a file: definitions with these info key/value pairs.
	void begin(LogWriter &writer, uint64_t now_us, const std::vector<std::pair<std::string, std::string>> &info);
	void collect(LogWriter &writer, uint64_t now_us);

private:
	struct Logged {
		std::unique_ptr<uORB::SubscriptionBase> subscription;
		uint32_t interval_us{0};
		uint64_t next_due_us{0};
		int msg_id{-1};  ///< assigned with its 'A' when the first sample comes
	};

	void write_parameters(LogWriter &writer, uint64_t now_us, bool changed_only);

	ParamStore *_params{nullptr};
	std::vector<Logged> _topics;
	std::vector<const orb_metadata *> _formats;
	std::vector<uint32_t> _logged_param_bits;
	std::unique_ptr<uint8_t[]> _sample;
	int _next_msg_id{0};
	uint64_t _next_sync_us{0};
	std::unique_ptr<uORB::Subscription<log_message_s>> _log_message_sub;
	std::unique_ptr<uORB::Subscription<parameter_update_s>> _parameter_update_sub;
};

}  // namespace rfa::ulog
