// SPDX-License-Identifier: MIT
#include "LoggerModule.hpp"

#include "SystemIdentity.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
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
constexpr size_t kBufferBytes = 8 * 1024 * 1024;  // ~20 s of the default profile and its PX4 topics (360 kB/s)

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
	console.print("%s %s\n  %.1f KiB written, %.1f KiB/s, %u dropouts (%u messages dropped, %u samples lost), mode: %s\n",
		      s.logging ? "logging to" : "last file", s.file, s.bytes_written / 1024.0, s.bytes_written / 1024.0 / seconds,
		      s.dropouts, s.dropped_messages, s.lost_samples, _mode == 0 ? "while armed" : "from boot");
	return kCommandOk;
}

int LoggerModule::custom_command(const CommandArgs &args, Console &console)
{
	if (args.size() == 1 && args[0] == "off") {
		_request.store(-1);  // taken by Run() on the logger queue
		return kCommandOk;
	}

	if (args.size() == 1 && args[0] == "on") {
		{
			std::lock_guard<std::mutex> lock(_file_mutex);

			if (_writing || _pending_sink) {
				console.print("already logging to %s\n", _pending_sink ? _pending_path.c_str() : _file.c_str());
				return kCommandOk;
			}
		}

		// Created here so that a file that cannot exist fails this command; Run() starts writing it.
		CreatedLog created = create_log_file(_root);

		if (!created.sink) {
			console.error("[logger] %s", created.error.c_str());
			std::lock_guard<std::mutex> lock(_file_mutex);
			_pending_path.clear();
			_error = "logger: " + created.error;  // published by Run()
			_request.store(-2);
			return kCommandFailed;
		}

		{
			std::lock_guard<std::mutex> lock(_file_mutex);
			_pending_sink = std::move(created.sink);
			_pending_path = created.path;
		}
		_request.store(1);
		return kCommandOk;
	}

	console.error("[logger] unknown command (logger start|stop|status|on|off)");
	return kCommandUsage;
}

std::unique_ptr<ulog::FileSink> LoggerModule::take_pending(std::string &path)
{
	std::lock_guard<std::mutex> lock(_file_mutex);
	path = _pending_path;
	return std::move(_pending_sink);
}

void LoggerModule::open_log(CreatedLog created, uint64_t now_us)
{
	{
		std::lock_guard<std::mutex> lock(_file_mutex);
		_error.clear();
		_file = created.path;
	}
	_sink = std::move(created.sink);
	_writer = std::make_unique<ulog::LogWriter>(*_sink, kBufferBytes);
	_writer->start(now_us);
	_opened_us = now_us;
	_writing = true;
	_collector.begin(*_writer, now_us, {
		{"sys_name", "rfa"}, {"ver_sw", build_info::kGitHash}, {"ver_sw_release", build_info::kVersionCode},
		{"ver_hw", build_info::kBoard}, {"sys_os_name", "Linux"}, {"sys_toolchain", build_info::kCompiler},
		{"sys_build_type", build_info::kBuildType}, {"sys_uuid", system_uuid(build_info::kBoard)},
		{"time_ref_utc", static_cast<int32_t>(param_get<params::ParamId::SDLOG_UTC_OFFSET>() * 60)},
	});
	_next_status_us = 0;
}

void LoggerModule::close_log()
{
	if (!_writer) {
		return;
	}

	_writer->stop();  // drains the buffer: its last bytes may be the ones that did not fit
	const uint64_t now = hrt_absolute_time();

	if (_writer->failed()) {
		std::string file;
		{
			std::lock_guard<std::mutex> lock(_file_mutex);
			file = _file;
		}
		report_error("logger: writing " + file + " failed: " + std::strerror(_writer->write_error()), now);
	}

	_writing = false;
	publish_status(now);
	_writer.reset();
	_sink.reset();
}

void LoggerModule::report_error(const std::string &text, uint64_t now_us)
{
	log_message_s message{};
	message.timestamp = now_us;
	message.severity = log_message_s::LEVEL_ERROR;
	std::snprintf(message.text, sizeof(message.text), "%s", text.c_str());
	_log_pub.publish(message);
	std::lock_guard<std::mutex> lock(_file_mutex);
	_error = text;
}

void LoggerModule::publish_status(uint64_t now_us)
{
	logger_status_s s{};
	s.timestamp = now_us;
	s.logging = _writing;

	if (_writer) {
		s.bytes_written = _writer->bytes_written();
		s.dropouts = _writer->dropouts() + _collector.loss_episodes();
		s.dropped_messages = static_cast<uint32_t>(_writer->dropped_messages());
		s.lost_samples = static_cast<uint32_t>(std::min<uint64_t>(_collector.lost_samples(), UINT32_MAX));
	}

	std::lock_guard<std::mutex> lock(_file_mutex);
	std::snprintf(s.file, sizeof(s.file), "%s", _file.c_str());
	std::snprintf(s.error, sizeof(s.error), "%s", _error.c_str());
	_logger_status_pub.publish(s);
}

void LoggerModule::Run()
{
	const uint64_t now = hrt_absolute_time();
	vehicle_status_s status{};
	_status_sub.copy(status);
	const bool armed = status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
	const int request = _request.exchange(0);

	if (request == -2) {
		// `logger on` could not create its file: said on its console, now on the bus too.
		std::string error;
		{
			std::lock_guard<std::mutex> lock(_file_mutex);
			error = _error;
		}
		report_error(error, now);
		publish_status(now);
		_manual_on = false;
		_manual_off = true;
	}

	if (request == 1 || request == -1) {
		// `logger on` holds until `logger off` (also between flights in the while-armed mode).
		_manual_on = request == 1;
		_manual_off = request == -1;
	}

	const bool wanted = _manual_on || (!_manual_off && (_mode == 1 || armed));
	std::string pending_path;
	std::unique_ptr<ulog::FileSink> pending = take_pending(pending_path);

	if (wanted && !_writer) {
		CreatedLog created = pending ? CreatedLog{std::move(pending), pending_path, ""} : create_log_file(_root);

		if (created.sink) {
			open_log(std::move(created), now);

		} else {
			// Said once, and no retry every tick: `logger on` tries again.
			report_error("logger: " + created.error, now);
			publish_status(now);
			_manual_on = false;
			_manual_off = true;
		}

	} else if (!wanted && _writer) {
		close_log();
	}

	if (pending) {
		// A file of `logger on` that came while another was open: nothing was written to it.
		pending.reset();
		std::error_code ignored;
		std::filesystem::remove(pending_path, ignored);
	}

	if (_writer) {
		_collector.collect(*_writer, now);

		if (_writer->failed()) {
			close_log();  // reports why; `logger on` starts a new file
			_manual_on = false;
			_manual_off = true;
			return;
		}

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
