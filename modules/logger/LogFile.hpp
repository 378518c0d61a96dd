// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>

#include <ulog/LogWriter.hpp>

namespace rfa::logger
{

/// A new log file, opened, or why it could not be.
struct CreatedLog {
	std::unique_ptr<ulog::FileSink> sink;  ///< null on failure
	std::string path;                      ///< absolute; on failure the path that was tried
	std::string error;                     ///< empty on success
};

/// Creates ROOT/log/YYYY-MM-DD/HH_MM_SS.ulg (UTC wall clock; a second file in the same second gets
/// _N), making the directories. Fails with the path and the system's reason (read-only file
/// system, permission denied, a file where a directory should be, ...).
CreatedLog create_log_file(const std::string &root);

}  // namespace rfa::logger
