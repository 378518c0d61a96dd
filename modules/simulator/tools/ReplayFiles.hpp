// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>

namespace rfa::sim
{

/// A longer CSV line is no setpoint: five numbers fit in far less.
inline constexpr size_t kMaxReplayLineBytes = 4096;

/// The largest input for a replay up to `max_time_s`: a setpoint every millisecond (the plant's
/// step) at up to 96 bytes a line, and at least 1 MiB. The longest --max-time allows ~8 GB.
uint64_t max_replay_csv_bytes(double max_time_s);

/// An input file read line by line, so a large replay is streamed and not held in memory. Only a
/// regular file of at most `max_bytes` opens (a FIFO or device is refused without blocking, checked
/// on the open descriptor); lines longer than kMaxReplayLineBytes are refused.
class ReplayInput
{
public:
	~ReplayInput();

	bool open(const std::string &path, uint64_t max_bytes, std::string &error);

	/// False at the end or on an error (then `error` is set, "PATH:LINE: ...").
	bool next(std::string &line, std::string &error);

	/// Back to the first line, for the second pass.
	bool rewind(std::string &error);

	int line_number() const { return _line_number; }

private:
	bool fill(std::string &error);

	std::string _path;
	int _fd{-1};
	std::string _buffer;
	size_t _start{0};
	bool _end{false};
	int _line_number{0};
};

/// The output: "-" is stdout, anything else a regular file (created, or truncated once it is known
/// to be one; a device, directory or FIFO is refused). Every write and the final close are checked:
/// the first failure is kept and reported by finish().
class ReplayOutput
{
public:
	~ReplayOutput();

	bool open(const std::string &path, std::string &error);

	void write(const char *text, size_t length);

	bool failed() const { return _errno != 0; }

	/// Flushes and closes; false with "writing PATH: strerror" if any write or the close failed.
	bool finish(std::string &error);

private:
	void flush();

	std::string _path;
	int _fd{-1};
	bool _owned{false};
	std::string _buffer;
	int _errno{0};
};

}  // namespace rfa::sim
