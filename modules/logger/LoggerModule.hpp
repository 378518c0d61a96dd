// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <module/ModuleBase.hpp>
#include <uORB/Publication.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/log_message.hpp>
#include <uORB/topics/logger_status.hpp>
#include <uORB/topics/vehicle_status.hpp>
#include <work_queue/ScheduledWorkItem.hpp>

#include "LogFile.hpp"
#include "UlogCollector.hpp"
#include <ulog/LogWriter.hpp>

namespace rfa::logger
{

/// `logger`: writes the ULog file (log/YYYY-MM-DD/HH_MM_SS.ulg under the log root) from the bus.
/// A work item on the logger queue collects the profile's topics at their rates, every parameter at
/// start and on change, and log_message strings; a writer thread puts them on disk. Modes
/// (SDLOG_MODE): from boot to shutdown, or while armed.
///
/// A file that cannot be created or written (read-only or full file system, missing directory) is
/// never lost silently: `logger on` fails with the reason, and every failure is published as an
/// error log_message and in logger_status.error, and shown by `logger status`.
class LoggerModule final : public ModuleBase, public ScheduledWorkItem
{
public:
	LoggerModule();
	~LoggerModule() override;

	int start(const CommandArgs &args, Console &console) override;
	void stop() override;
	int status(Console &console) override;
	int custom_command(const CommandArgs &args, Console &console) override;

private:
	void Run() override;
	void open_log(CreatedLog created, uint64_t now_us);
	void close_log();
	void report_error(const std::string &text, uint64_t now_us);
	void publish_status(uint64_t now_us);
	std::unique_ptr<ulog::FileSink> take_pending(std::string &path);

	std::string _root{"."};
	ulog::UlogCollector _collector;
	int _mode{1};                                ///< SDLOG_MODE
	std::unique_ptr<ulog::FileSink> _sink;
	std::unique_ptr<ulog::LogWriter> _writer;
	std::atomic<uint64_t> _opened_us{0};  // read by `logger status` on the shell thread
	std::atomic<bool> _writing{false};    ///< a file is open and healthy (read by `logger on`)
	std::atomic<int> _request{0};                ///< 1 on, -1 off (from the shell)
	bool _manual_on{false};   ///< `logger on`: log whatever the mode says
	bool _manual_off{false};  ///< `logger off`, or a failure: no file until `logger on`
	mutable std::mutex _file_mutex;              ///< guards _file for the shell thread only
	std::string _file;
	std::string _error;                          ///< why the last file could not be created or written
	std::unique_ptr<ulog::FileSink> _pending_sink;  ///< made by `logger on` on the shell thread, for Run()
	std::string _pending_path;

	uORB::Subscription<vehicle_status_s> _status_sub{topic::vehicle_status};
	uORB::Publication<logger_status_s> _logger_status_pub{topic::logger_status};
	uORB::Publication<log_message_s> _log_pub{topic::log_message};
	uint64_t _next_status_us{0};
};

}  // namespace rfa::logger
