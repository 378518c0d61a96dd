// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>

#include "LogBuffer.hpp"
#include "UlogMessages.hpp"

namespace rfa::ulog
{

/// Where the bytes go: a file, or a test's slow or full disk.
class LogSink
{
public:
	virtual ~LogSink() = default;
	/// All `size` bytes, or the errno value of the failure (ENOSPC, EIO, ...); 0 on success.
	virtual int write(const uint8_t *data, size_t size) = 0;
};

/// An append-only file: everything written is on disk up to the last complete write, whatever
/// happens to the process afterwards.
class FileSink final : public LogSink
{
public:
	~FileSink() override;
	/// 0, or the errno value of open(2) (EACCES, EROFS, ENOENT, ...).
	int open(const std::string &path);
	int write(const uint8_t *data, size_t size) override;

private:
	int _fd{-1};
};

/// The ULog stream: the caller (one thread, the collection loop) adds messages, a writer thread
/// drains them to the sink. Adding never blocks on the sink: when the buffer is full the message is
/// dropped, and the next message that fits is preceded by a dropout ('O') with the time lost.
/// The first failed write (a full disk) ends the file: nothing more reaches the sink, later
/// messages are counted as dropped, and write_error() says why until the caller closes it.
class LogWriter
{
public:
	LogWriter(LogSink &sink, size_t buffer_bytes);
	~LogWriter();

	/// Header; the caller then adds the definitions ('B' first) and the data.
	void start(uint64_t start_us);
	/// Adds a finished message; `now_us` dates a dropout. False if it was dropped.
	bool add(Message &message, uint64_t now_us);
	/// Drains everything added so far and stops the thread.
	void stop();

	/// Bytes the sink took.
	uint64_t bytes_written() const { return _written.load(std::memory_order_relaxed); }
	uint64_t dropped_messages() const { return _dropped; }
	uint32_t dropouts() const { return _dropouts; }
	/// The errno value of the first failed write, 0 while every write succeeded.
	int write_error() const { return _write_error.load(); }
	bool failed() const { return write_error() != 0; }

private:
	void run();

	LogSink &_sink;
	LogBuffer _buffer;
	std::thread _thread;
	std::mutex _wake_mutex;        ///< held by the writer thread only while it waits
	std::condition_variable _wake;
	std::atomic<bool> _stopping{false};
	std::atomic<int> _write_error{0};
	std::atomic<uint64_t> _written{0};
	uint64_t _dropped{0};
	uint32_t _dropouts{0};
	bool _dropping{false};
	uint64_t _drop_start_us{0};
};

}  // namespace rfa::ulog
