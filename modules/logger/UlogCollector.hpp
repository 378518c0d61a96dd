// SPDX-License-Identifier: MIT
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <param/ParamStore.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/parameter_update.hpp>
#include <uORB/topics/trajectory.hpp>

#include <ulog/LogWriter.hpp>
#include <ulog/UlogEncoder.hpp>

#include "px4/Px4Topics.hpp"

namespace rfa::ulog
{

/// A topic of the logging profile and its minimum interval (0: every message).
struct ProfileEntry {
	const orb_metadata *meta;
	uint32_t interval_us;
};

/// Reads "TOPIC INTERVAL_MS" lines ('#' comments). On a bad line: false and `error` names FILE:LINE.
bool read_profile(const std::string &path, std::vector<ProfileEntry> &entries, std::string &error);

/// Reads what the log holds from the bus and the parameter store and hands it to the UlogEncoder:
/// the definitions (formats of the profile's topics, every parameter), then per call of collect()
/// every new sample of the profile's topics (each instance, at its interval), logged strings and
/// changed parameters. Subscriptions are made at configure(); collect() does not allocate.
///
/// Beside our topics, the PX4 topics derived from them (px4/Px4Topics.hpp): each sample of a
/// source topic logs its views too, and a view that replaces its source is logged in its place.
///
/// A topic logged at every message (interval 0) that the bus overwrites before collect() reads it
/// loses samples: they are counted (the subscription's generation gap) and the first loss of each
/// topic in a file is written into it as a warning, so a log never misses data silently.
class UlogCollector
{
public:
	static constexpr uint8_t kMaxInstances = 4;

	void configure(const std::vector<ProfileEntry> &profile, ParamStore &params, uORB::Bus &bus = uORB::Bus::global());

	/// Starts a file: definitions with these info key/value pairs.
	void begin(LogWriter &writer, uint64_t now_us, const InfoFields &info);
	void collect(LogWriter &writer, uint64_t now_us);

	/// Samples of interval-0 topics the bus overwrote before collect() read them, since begin().
	uint64_t lost_samples() const { return _lost_samples; }
	/// collect() calls that found such a loss, since begin().
	uint32_t loss_episodes() const { return _loss_episodes; }

private:
	struct Derived {
		const logger::px4::View *view;
		int stream;
	};

	struct Logged {
		std::unique_ptr<uORB::SubscriptionBase> subscription;
		const logger::px4::View *replacing_view{nullptr};  ///< logged instead of the raw message
		std::vector<Derived> derived;                       ///< logged beside it (instance 0)
		uint32_t interval_us{0};
		uint64_t next_due_us{0};
		int stream{-1};          ///< the encoder's handle
		uint64_t lost_seen{0};   ///< the subscription's lost count already accounted for
		bool loss_logged{false};  ///< this file already says the topic lost samples
	};

	void write_parameters(LogWriter &writer, uint64_t now_us, bool changed_only);
	void log_sample(LogWriter &writer, uint64_t now_us, const Logged &topic);
	void write_view(LogWriter &writer, uint64_t now_us, const logger::px4::View &view, int stream);
	const std::string &describe(const logger::px4::View &view);
	void account_losses(LogWriter &writer, uint64_t now_us, Logged &topic);

	ParamStore *_params{nullptr};
	std::vector<Logged> _topics;
	std::vector<UlogEncoder::Format> _formats;
	std::unique_ptr<uint8_t[]> _sample;
	std::deque<std::string> _view_fields;  ///< the field strings _formats point into (a deque keeps them in place)
	std::vector<uint8_t> _view_record;
	logger::px4::ViewContext _view_context;
	trajectory_s _trajectory{};
	std::unique_ptr<uORB::Subscription<trajectory_s>> _trajectory_sub;
	UlogEncoder _encoder;
	std::unique_ptr<uORB::Subscription<log_message_s>> _log_message_sub;
	std::unique_ptr<uORB::Subscription<parameter_update_s>> _parameter_update_sub;
	uint64_t _lost_samples{0};
	uint32_t _loss_episodes{0};
};

}  // namespace rfa::ulog
