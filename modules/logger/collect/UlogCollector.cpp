// SPDX-License-Identifier: MIT
#include "UlogCollector.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <uORB/topics/all_topics.hpp>

namespace rfa::ulog
{

bool read_profile(const std::string &path, std::vector<ProfileEntry> &entries, std::string &error)
{
	std::ifstream in(path);

	if (!in) {
		error = "cannot read profile " + path;
		return false;
	}

	std::vector<ProfileEntry> read;
	std::string line;
	int number = 0;

	while (std::getline(in, line)) {
		number++;
		line = line.substr(0, line.find('#'));
		std::istringstream words(line);
		std::string name, extra;
		double interval_ms = 0.0;

		if (!(words >> name)) {
			continue;
		}

		const orb_metadata *meta = uORB::find_topic(name);

		if (meta == nullptr || !(words >> interval_ms) || !(interval_ms >= 0.0) || (words >> extra)) {
			error = path + ":" + std::to_string(number) + ": "
				+ (meta == nullptr ? "unknown topic '" + name + "'" : std::string("expected: TOPIC INTERVAL_MS"));
			return false;
		}

		read.push_back({meta, static_cast<uint32_t>(interval_ms * 1000.0)});
	}

	entries = std::move(read);
	return true;
}

void UlogCollector::configure(const std::vector<ProfileEntry> &profile, ParamStore &params, uORB::Bus &bus)
{
	_params = &params;
	_topics.clear();
	_formats.clear();
	size_t largest = sizeof(log_message_s);

	for (const ProfileEntry &entry : profile) {
		for (uint8_t instance = 0; instance < kMaxInstances; instance++) {
			Logged t;
			t.subscription = std::make_unique<uORB::SubscriptionBase>(entry.meta, instance, bus);
			t.interval_us = entry.interval_us;
			_topics.push_back(std::move(t));
		}

		if (std::find(_formats.begin(), _formats.end(), entry.meta) == _formats.end()) {
			_formats.push_back(entry.meta);
		}

		largest = std::max<size_t>(largest, entry.meta->o_size);
	}

	_sample = std::make_unique<uint8_t[]>(largest);
	_logged_param_bits.assign(params.size(), 0);
	_log_message_sub = std::make_unique<uORB::Subscription<log_message_s>>(topic::log_message, 0, bus);
	_parameter_update_sub = std::make_unique<uORB::Subscription<parameter_update_s>>(topic::parameter_update, 0, bus);
}

void UlogCollector::begin(LogWriter &writer, uint64_t now_us, const std::vector<std::pair<std::string, std::string>> &info)
{
	_next_msg_id = 0;
	_next_sync_us = now_us;

	for (Logged &t : _topics) {
		t.msg_id = -1;
		t.next_due_us = 0;
	}

	Message flags = flag_bits();
	writer.add(flags, now_us);

	for (const auto &[key, value] : info) {
		Message m = ulog::info(key, value);
		writer.add(m, now_us);
	}

	// One format per topic name: vehicle_odometry and vehicle_odometry_groundtruth share a type and
	// are told apart by name, as in PX4's logs.
	for (const orb_metadata *meta : _formats) {
		Message m = format(meta->o_name, meta->o_fields);
		writer.add(m, now_us);
	}

	write_parameters(writer, now_us, false);
}

void UlogCollector::write_parameters(LogWriter &writer, uint64_t now_us, bool changed_only)
{
	for (size_t i = 0; i < _params->size(); i++) {
		const uint32_t bits = _params->value(i).bits;

		if (changed_only && bits == _logged_param_bits[i]) {
			continue;
		}

		_logged_param_bits[i] = bits;
		Message m = parameter(_params->info(i).name, _params->info(i).type == ParamType::float32, bits);
		writer.add(m, now_us);
	}
}

void UlogCollector::collect(LogWriter &writer, uint64_t now_us)
{
	for (Logged &t : _topics) {
		const orb_metadata *meta = t.subscription->meta();

		for (;;) {
			bool got = false;

			if (t.interval_us == 0) {
				got = t.subscription->update_raw(_sample.get());  // every message, oldest first

			} else if (now_us >= t.next_due_us) {
				got = t.subscription->updated() && t.subscription->copy_raw(_sample.get());  // the latest

				if (got) {
					t.next_due_us = now_us + t.interval_us;
				}
			}

			if (!got) {
				break;
			}

			if (t.msg_id < 0) {
				t.msg_id = _next_msg_id++;
				Message a = subscription(t.subscription->instance(), static_cast<uint16_t>(t.msg_id), meta->o_name);
				writer.add(a, now_us);
			}

			// Without the tail padding, as PX4 writes it (readers accept both).
			Message d = data(static_cast<uint16_t>(t.msg_id), _sample.get(), meta->o_size_no_padding);
			writer.add(d, now_us);

			if (t.interval_us != 0) {
				break;
			}
		}
	}

	log_message_s message{};

	while (_log_message_sub->update(message)) {
		message.text[sizeof(message.text) - 1] = '\0';
		Message l = logged_string(message.severity, message.timestamp, message.text);
		writer.add(l, now_us);
	}

	parameter_update_s update{};

	if (_parameter_update_sub->update(update)) {
		write_parameters(writer, now_us, true);
	}

	if (now_us >= _next_sync_us) {
		Message s = sync();
		writer.add(s, now_us);
		_next_sync_us = now_us + 1000000;
	}
}

}  // namespace rfa::ulog
