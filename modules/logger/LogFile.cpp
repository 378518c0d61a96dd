// SPDX-License-Identifier: MIT
#include "LogFile.hpp"

#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>

namespace rfa::logger
{

CreatedLog create_log_file(const std::string &root)
{
	const std::time_t wall = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
	std::tm utc{};
	gmtime_r(&wall, &utc);
	char day[16], second[16];
	std::strftime(day, sizeof(day), "%Y-%m-%d", &utc);
	std::strftime(second, sizeof(second), "%H_%M_%S", &utc);

	CreatedLog created;
	const std::filesystem::path dir = std::filesystem::absolute(std::filesystem::path(root) / "log" / day).lexically_normal();
	std::filesystem::path path = dir / (std::string(second) + ".ulg");
	created.path = path.string();
	std::error_code error;
	std::filesystem::create_directories(dir, error);

	if (error) {
		created.error = "cannot create " + dir.string() + ": " + error.message();
		return created;
	}

	for (int n = 1; std::filesystem::exists(path, error); n++) {
		path = dir / (std::string(second) + "_" + std::to_string(n) + ".ulg");
	}

	created.path = path.string();
	auto sink = std::make_unique<ulog::FileSink>();

	if (const int failure = sink->open(created.path); failure != 0) {
		created.error = "cannot create " + created.path + ": " + std::strerror(failure);
		return created;
	}

	created.sink = std::move(sink);
	return created;
}

}  // namespace rfa::logger
