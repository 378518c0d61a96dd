// SPDX-License-Identifier: MIT
#include "LoggerModule.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <build_info.hpp>
#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>
#include <uORB/topics/all_topics.hpp>

namespace rfa::logger
{

namespace
{

constexpr uint32_t kInterval_us = 5000;          // 200 Hz collection
constexpr size_t kBufferBytes = 8 * 1024 * 1024;  // ~10 s of every profile topic
constexpr uint8_t kMaxInstances = 4;

}  // namespace

LoggerModule::LoggerModule() : ScheduledWorkItem("logger", wq_configurations::logger) {}

LoggerModule::~LoggerModule()
{
	stop();
}

int LoggerModule::start(const CommandArgs &args, Console &console)
{
	std::string profile;

	for (size_t i = 0; i < args.size(); i++) {
		if (args[i] == "-d" && i + 1 < args.size()) {
			_root = args[++i];

		} else if (args[i] == "-p" && i + 1 < args.size()) {
			profile = args[++i];

		} else {
			console.error("[logger] usage: logger start [-d LOG_ROOT] -p PROFILE");
			return kCommandUsage;
		}
	}

	if (profile.empty()) {
		console.error("[logger] usage: logger start [-d LOG_ROOT] -p PROFILE");
		return kCommandUsage;
	}

	// The profile: "topic interval_ms" per line, '#' comments; every instance of a topic is logged.
	std::ifstream in(profile);

	if (!in) {
		console.error("[logger] cannot read profile %s", profile.c_str());
		return kCommandFailed;
	}

	std::string line;
	int number = 0;
	size_t largest = 0;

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

		if (meta == nullptr || !(words >> interval_ms) || interval_ms < 0.0 || (words >> extra)) {
			console.error("[logger] %s:%d: %s", profile.c_str(), number,
				      meta == nullptr ? ("unknown topic '" + name + "'").c_str() : "expected: TOPIC INTERVAL_MS");
			_topics.clear();
			_formats.clear();
			return kCommandFailed;
		}

		for (uint8_t instance = 0; instance < kMaxInstances; instance++) {
			LoggedTopic t;
			t.subscription = std::make_unique<uORB::SubscriptionBase>(meta, instance);
			t.interval_us = static_cast<uint32_t>(interval_ms * 1000.0);
			_topics.push_back(std::move(t));
		}

		if (std::find(_formats.begin(), _formats.end(), meta) == _formats.end()) {
			_formats.push_back(meta);
		}

		largest = std::max<size_t>(largest, meta->o_size);
	}

	// Logged strings and the logger's own status are always in.
	_sample = std::make_unique<uint8_t[]>(std::max<size_t>(largest, sizeof(log_message_s)));
	_logged_param_bits.assign(param_store().size(), 0);
	_mode = param_get<params::ParamId::SDLOG_MODE>();
	_logger_status_pub.advertise();
	ScheduleOnInterval(kInterval_us);
	return kCommandOk;
}

void LoggerModule::stop()
{
	ScheduleClear();
	deinit();
	close_log();
}

int LoggerModule::status(Console &console)
{
	logger_status_s s{};
	uORB::Subscription<logger_status_s> sub{topic::logger_status};

	if (!sub.copy(s) || s.file[0] == '\0') {
		console.print("not logging (mode: %s)\n", _mode == 0 ? "while armed" : "from boot");
		return kCommandOk;
	}

	const double seconds = std::max(1e-6, (s.timestamp - _opened_us) * 1e-6);
	console.print("%s %s\n  %.1f KiB written, %.1f KiB/s, %u dropouts (%u messages dropped), mode: %s\n",
		      s.logging ? "logging to" : "last file", s.file, s.bytes_written / 1024.0, s.bytes_written / 1024.0 / seconds,
		      s.dropouts, s.dropped_messages, _mode == 0 ? "while armed" : "from boot");
	return kCommandOk;
}

int LoggerModule::custom_command(const CommandArgs &args, Console &console)
{
	if (args.size() == 1 && (args[0] == "on" || args[0] == "off")) {
		_request.store(args[0] == "on" ? 1 : -1);  // taken by Run() on the logger queue
		return kCommandOk;
	}

	console.error("[logger] unknown command (logger start|stop|status|on|off)");
	return kCommandUsage;
}

bool LoggerModule::open_log(uint64_t now_us)
{
	// log/YYYY-MM-DD/HH_MM_SS.ulg from the wall clock (UTC); a second file in the same second gets _N.
	const std::time_t wall = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
	std::tm utc{};
	gmtime_r(&wall, &utc);
	char day[16], second[16];
	std::strftime(day, sizeof(day), "%Y-%m-%d", &utc);
	std::strftime(second, sizeof(second), "%H_%M_%S", &utc);
	std::error_code error;
	const std::filesystem::path dir = std::filesystem::path(_root) / "log" / day;
	std::filesystem::create_directories(dir, error);
	std::filesystem::path path = dir / (std::string(second) + ".ulg");

	for (int n = 1; std::filesystem::exists(path); n++) {
		path = dir / (std::string(second) + "_" + std::to_string(n) + ".ulg");
	}

	auto sink = std::make_unique<ulog::FileSink>();

	if (!sink->open(path.string())) {
		return false;
	}

	_sink = std::move(sink);
	_writer = std::make_unique<ulog::LogWriter>(*_sink, kBufferBytes);
	_writer->start(now_us);
	{
		std::lock_guard<std::mutex> lock(_file_mutex);
		_file = std::filesystem::absolute(path).lexically_normal().string();
	}
	_opened_us = now_us;
	_next_msg_id = 0;

	for (LoggedTopic &t : _topics) {
		t.msg_id = -1;
		t.next_due_us = 0;
	}

	write_definitions(now_us);
	_next_sync_us = now_us;
	_next_status_us = 0;
	return true;
}

void LoggerModule::close_log()
{
	if (_writer) {
		_writer->stop();
		_dropped_total.fetch_add(_writer->dropped_messages());
	}

	publish_status(hrt_absolute_time());
	_writer.reset();
	_sink.reset();
}

void LoggerModule::write_definitions(uint64_t now_us)
{
	ulog::Message flags = ulog::flag_bits();
	_writer->add(flags, now_us);
	const std::pair<const char *, std::string> infos[] = {
		{"sys_name", "rfa"}, {"ver_sw", build_info::kGitRevision}, {"ver_sw_release", build_info::kVersion},
		{"ver_hw", build_info::kBoard}, {"sys_os_name", "Linux"}, {"sys_toolchain", build_info::kCompiler},
		{"sys_build_type", build_info::kBuildType},
	};

	for (const auto &[key, value] : infos) {
		ulog::Message m = ulog::info(key, value);
		_writer->add(m, now_us);
	}

	for (const orb_metadata *meta : _formats) {
		// One format per topic name (vehicle_odometry and vehicle_odometry_groundtruth share a type
		// but are told apart by name, as in PX4's logs).
		ulog::Message m = ulog::format(meta->o_name, meta->o_fields);
		_writer->add(m, now_us);
	}

	write_parameters(now_us, false);
}

void LoggerModule::write_parameters(uint64_t now_us, bool changed_only)
{
	ParamStore &store = param_store();

	for (size_t i = 0; i < store.size(); i++) {
		const uint32_t bits = store.value(i).bits;

		if (changed_only && bits == _logged_param_bits[i]) {
			continue;
		}

		_logged_param_bits[i] = bits;
		ulog::Message m = ulog::parameter(store.info(i).name, store.info(i).type == ParamType::float32, bits);
		_writer->add(m, now_us);
	}
}

void LoggerModule::collect(uint64_t now_us)
{
	for (LoggedTopic &t : _topics) {
		const orb_metadata *meta = t.subscription->meta();

		for (;;) {
			bool got = false;

			if (t.interval_us == 0) {
				got = t.subscription->update_raw(_sample.get());

			} else if (now_us >= t.next_due_us) {
				got = t.subscription->updated() && t.subscription->copy_raw(_sample.get());  // the latest
				t.next_due_us = got ? now_us + t.interval_us : t.next_due_us;
			}

			if (!got) {
				break;
			}

			if (t.msg_id < 0) {
				t.msg_id = _next_msg_id++;
				ulog::Message a = ulog::subscription(t.subscription->instance(), static_cast<uint16_t>(t.msg_id), meta->o_name);
				_writer->add(a, now_us);
			}

			// Without the tail padding, as PX4 writes it (readers accept both).
			ulog::Message d = ulog::data(static_cast<uint16_t>(t.msg_id), _sample.get(), meta->o_size_no_padding);
			_writer->add(d, now_us);

			if (t.interval_us != 0) {
				break;
			}
		}
	}

	log_message_s message{};

	while (_log_message_sub.update(message)) {
		message.text[sizeof(message.text) - 1] = '\0';
		ulog::Message l = ulog::logged_string(message.severity, message.timestamp, message.text);
		_writer->add(l, now_us);
	}

	parameter_update_s update{};

	if (_parameter_update_sub.update(update)) {
		write_parameters(now_us, true);
	}

	if (now_us >= _next_sync_us) {
		ulog::Message s = ulog::sync();
		_writer->add(s, now_us);
		_next_sync_us = now_us + 1000000;
	}
}

void LoggerModule::publish_status(uint64_t now_us)
{
	logger_status_s s{};
	s.timestamp = now_us;
	s.logging = _writer != nullptr;

	if (_writer) {
		s.bytes_written = _writer->bytes_written();
		s.dropouts = _writer->dropouts();
		s.dropped_messages = static_cast<uint32_t>(_writer->dropped_messages());
	}

	std::lock_guard<std::mutex> lock(_file_mutex);
	std::snprintf(s.file, sizeof(s.file), "%s", _file.c_str());
	_logger_status_pub.publish(s);
}

void LoggerModule::Run()
{
	const uint64_t now = hrt_absolute_time();
	vehicle_status_s status{};
	_status_sub.copy(status);
	const bool armed = status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
	const int request = _request.exchange(0);
	_manual_off = request == -1 ? true : (request == 1 ? false : _manual_off);
	const bool wanted = request == 1 || (!_manual_off && (_mode == 1 || armed));

	if (wanted && !_writer) {
		open_log(now);
	} else if (!wanted && _writer) {
		close_log();
	}

	if (_writer) {
		collect(now);

		if (now >= _next_status_us) {
			publish_status(now);
			_next_status_us = now + 1000000;
		}
	}
}

}  // namespace rfa::logger

namespace rfa
{

void rfa_register_logger(ModuleRegistry &registry)
{
	static constexpr UsageLine kUsage[] = {
		{"on", "", "start a log file now"},
		{"off", "", "close the log file"},
	};
	registry.add(ModuleDescriptor{"logger", "ULog flight logs (log/YYYY-MM-DD/HH_MM_SS.ulg)", kUsage,
		[]() -> std::unique_ptr<ModuleBase> { return std::make_unique<logger::LoggerModule>(); }});
}

}  // namespace rfa
