// SPDX-License-Identifier: MIT
#include "LoggerModule.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include <build_info.hpp>
#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <time/hrt.hpp>

namespace rfa::logger
{

namespace
{

constexpr uint32_t kInterval_us = 5000;          // 200 Hz collection
constexpr size_t kBufferBytes = 8 * 1024 * 1024;  // ~40 s of the default profile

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

	std::vector<ulog::ProfileEntry> entries;
	std::string error;

	if (!ulog::read_profile(profile, entries, error)) {
		console.error("[logger] %s", error.c_str());
		return kCommandFailed;
	}

	_collector.configure(entries, param_store());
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

	{
		std::lock_guard<std::mutex> lock(_file_mutex);

		if (!_error.empty()) {
			console.print("%s\n", _error.c_str());
		}
	}

	if (!sub.copy(s) || s.file[0] == '\0') {
		console.print("not logging (mode: %s)\n", _mode == 0 ? "while armed" : "from boot");
		return kCommandOk;
	}

	const double seconds = std::max(1e-6, (s.timestamp - _opened_us.load()) * 1e-6);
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

	{
		std::lock_guard<std::mutex> lock(_file_mutex);
		_error.clear();
	}
	_sink = std::move(sink);
	_writer = std::make_unique<ulog::LogWriter>(*_sink, kBufferBytes);
	_writer->start(now_us);
	{
		std::lock_guard<std::mutex> lock(_file_mutex);
		_file = std::filesystem::absolute(path).lexically_normal().string();
	}
	_opened_us = now_us;
	_collector.begin(*_writer, now_us, {
		{"sys_name", "rfa"}, {"ver_sw", build_info::kGitRevision}, {"ver_sw_release", build_info::kVersion},
		{"ver_hw", build_info::kBoard}, {"sys_os_name", "Linux"}, {"sys_toolchain", build_info::kCompiler},
		{"sys_build_type", build_info::kBuildType},
	});
	_next_status_us = 0;
	return true;
}

void LoggerModule::close_log()
{
	if (_writer) {
		_writer->stop();
	}

	publish_status(hrt_absolute_time());
	_writer.reset();
	_sink.reset();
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

	if (wanted && !_writer && !open_log(now)) {
		// Said once, and no retry every tick: `logger on` tries again.
		log_message_s message{};
		message.timestamp = now;
		message.severity = log_message_s::LEVEL_ERROR;
		std::snprintf(message.text, sizeof(message.text), "logger: cannot create a log file under %s/log", _root.c_str());
		_log_pub.publish(message);
		{
			std::lock_guard<std::mutex> lock(_file_mutex);
			_error = message.text;
		}
		_manual_off = true;
	} else if (!wanted && _writer) {
		close_log();
	}

	if (_writer) {
		_collector.collect(*_writer, now);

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
