// SPDX-License-Identifier: MIT
#include "UlogCollector.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <file/RegularFile.hpp>
#include <uORB/topics/all_topics.hpp>

namespace rfa::ulog
{

bool read_profile(const std::string &path, std::vector<ProfileEntry> &entries, std::string &error)
{
	// A regular file of at most the shell's limit: a directory, FIFO, device or /proc file is
	// refused at once instead of blocking the logger's commands or growing without bound.
	std::string content;

	if (!read_regular_file(path, kMaxShellFileBytes, content, error)) {
		error = "cannot read profile " + error;
		return false;
	}

	std::istringstream in(content);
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

const std::string &UlogCollector::describe(const logger::px4::View &view)
{
	std::string &fields = _view_fields.emplace_back();
	logger::px4::RecordWriter record(fields);
	const trajectory_s none{};
	logger::px4::ViewContext context;
	context.trajectory = &none;
	view.write(record, _sample.get(), context);
	_view_record.resize(std::max(_view_record.size(), record.size()));
	return fields;
}

void UlogCollector::configure(const std::vector<ProfileEntry> &profile, ParamStore &params, uORB::Bus &bus)
{
	_params = &params;
	_topics.clear();
	_formats.clear();
	_view_fields.clear();
	_view_record.clear();
	_encoder = UlogEncoder{};
	size_t largest = sizeof(log_message_s);

	for (const ProfileEntry &entry : profile) {
		largest = std::max<size_t>(largest, entry.meta->o_size);
	}

	_sample = std::make_unique<uint8_t[]>(largest);
	std::fill_n(_sample.get(), largest, uint8_t{0});  // what the views are described from

	for (const logger::px4::NestedFormat &nested : logger::px4::nested_formats()) {
		std::string &fields = _view_fields.emplace_back();
		logger::px4::RecordWriter record(fields);
		nested.describe(record);
		_formats.push_back({nested.name, fields});
	}

	const auto has_format = [&](std::string_view name) {
		return std::any_of(_formats.begin(), _formats.end(), [&](const UlogEncoder::Format &f) { return f.name == name; });
	};

	for (const ProfileEntry &entry : profile) {
		const std::string_view name = entry.meta->o_name;
		const logger::px4::View *replacing = nullptr;

		for (const logger::px4::View &view : logger::px4::views()) {
			if (view.source == name && view.replaces_source) {
				replacing = &view;
			}
		}

		for (uint8_t instance = 0; instance < kMaxInstances; instance++) {
			Logged t;
			t.subscription = std::make_unique<uORB::SubscriptionBase>(entry.meta, instance, bus);
			t.interval_us = entry.interval_us;
			t.stream = _encoder.add_stream(name, instance);
			t.replacing_view = replacing;

			for (const logger::px4::View &view : logger::px4::views()) {
				if (instance == 0 && view.source == name && !view.replaces_source) {
					t.derived.push_back({&view, _encoder.add_stream(view.name, 0)});

					if (!has_format(view.name)) {
						_formats.push_back({view.name, describe(view)});
					}
				}
			}

			_topics.push_back(std::move(t));
		}

		// One format per topic name: vehicle_odometry and vehicle_odometry_groundtruth share a type and
		// are told apart by name, as in PX4's logs.
		if (!has_format(name)) {
			_formats.push_back({entry.meta->o_name, replacing != nullptr ? std::string_view(describe(*replacing)) : entry.meta->o_fields});
		}
	}

	_trajectory = trajectory_s{};
	_view_context.trajectory = &_trajectory;
	_trajectory_sub = std::make_unique<uORB::Subscription<trajectory_s>>(topic::trajectory, 0, bus);

	_encoder.set_parameter_count(params.size());
	_log_message_sub = std::make_unique<uORB::Subscription<log_message_s>>(topic::log_message, 0, bus);
	_parameter_update_sub = std::make_unique<uORB::Subscription<parameter_update_s>>(topic::parameter_update, 0, bus);
}

void UlogCollector::begin(LogWriter &writer, uint64_t now_us, const InfoFields &info)
{
	_encoder.begin(writer, now_us, info, _formats);
	write_parameters(writer, now_us, false);

	// Each file normalises actuator_motors.control by the airframe it starts with.
	const int kn = _params->find("VEH_KN");
	const int rpm_max = _params->find("VEH_RPM_MAX");

	if (kn >= 0 && rpm_max >= 0) {
		const double top_rpm = _params->get_float(rpm_max);
		_view_context.rotor_thrust_max_n = _params->get_float(kn) * top_rpm * top_rpm;
	}

	for (size_t i = 0; i < _params->size(); i++) {
		const ParamInfo &p = _params->info(i);
		_encoder.parameter_defaults(writer, now_us, p.name, p.type == ParamType::float32, _params->value(i).bits,
					    p.default_value.bits, _params->default_value(i).bits);
	}
	_lost_samples = 0;
	_loss_episodes = 0;

	// Catch up: what was published while no file was open is no loss of this file. The latest
	// sample of each topic starts the file (after the parameters: those are the definitions).
	_trajectory_sub->copy(_trajectory);

	for (Logged &t : _topics) {
		if (t.subscription->copy_raw(_sample.get())) {
			log_sample(writer, now_us, t);
		}

		t.next_due_us = t.interval_us == 0 ? 0 : now_us + t.interval_us;
		t.lost_seen = t.subscription->lost_count();
		t.loss_logged = false;
	}
}

void UlogCollector::account_losses(LogWriter &writer, uint64_t now_us, Logged &topic)
{
	const uint64_t lost = topic.subscription->lost_count();

	if (lost == topic.lost_seen) {
		return;
	}

	_lost_samples += lost - topic.lost_seen;
	_loss_episodes++;

	if (!topic.loss_logged) {
		// Once per topic and file: the count goes on in logger_status.
		char text[128];
		std::snprintf(text, sizeof(text), "logger: %s instance %u lost %llu samples (read too late; queue %u)",
			      topic.subscription->meta()->o_name, topic.subscription->instance(),
			      static_cast<unsigned long long>(lost - topic.lost_seen), topic.subscription->meta()->o_queue);
		_encoder.logged_string(writer, now_us, log_message_s::LEVEL_WARNING, now_us, text);
		topic.loss_logged = true;
	}

	topic.lost_seen = lost;
}

void UlogCollector::write_parameters(LogWriter &writer, uint64_t now_us, bool changed_only)
{
	for (size_t i = 0; i < _params->size(); i++) {
		_encoder.parameter(writer, now_us, i, _params->info(i).name, _params->info(i).type == ParamType::float32,
				   _params->value(i).bits, changed_only);
	}
}

void UlogCollector::write_view(LogWriter &writer, uint64_t now_us, const logger::px4::View &view, int stream)
{
	logger::px4::RecordWriter record(_view_record.data(), _view_record.size());

	if (view.write(record, _sample.get(), _view_context) && record.fits()) {
		_encoder.sample(writer, now_us, stream, _view_record.data(), record.size());
	}
}

void UlogCollector::log_sample(LogWriter &writer, uint64_t now_us, const Logged &topic)
{
	if (topic.replacing_view != nullptr) {
		write_view(writer, now_us, *topic.replacing_view, topic.stream);

	} else {
		_encoder.sample(writer, now_us, topic.stream, _sample.get(), topic.subscription->meta()->o_size_no_padding);
	}

	for (const Derived &d : topic.derived) {
		write_view(writer, now_us, *d.view, d.stream);
	}
}

void UlogCollector::collect(LogWriter &writer, uint64_t now_us)
{
	_trajectory_sub->update(_trajectory);  // before the NMPC ticks it was flown in

	for (Logged &t : _topics) {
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

			log_sample(writer, now_us, t);

			if (t.interval_us != 0) {
				break;
			}
		}

		if (t.interval_us == 0) {
			account_losses(writer, now_us, t);
		}
	}

	log_message_s message{};

	while (_log_message_sub->update(message)) {
		message.text[sizeof(message.text) - 1] = '\0';
		_encoder.logged_string(writer, now_us, message.severity, message.timestamp, message.text);
	}

	parameter_update_s update{};

	if (_parameter_update_sub->update(update)) {
		write_parameters(writer, now_us, true);
	}

	_encoder.sync_if_due(writer, now_us);
}

}  // namespace rfa::ulog
