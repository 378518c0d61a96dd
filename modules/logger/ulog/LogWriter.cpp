// SPDX-License-Identifier: MIT
#include "LogWriter.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <memory>

namespace rfa::ulog
{

FileSink::~FileSink()
{
	if (_fd >= 0) {
		::close(_fd);
	}
}

int FileSink::open(const std::string &path)
{
	_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
	return _fd >= 0 ? 0 : errno;
}

int FileSink::write(const uint8_t *data, size_t size)
{
	if (_fd < 0) {
		return EBADF;
	}

	while (size > 0) {
		const ssize_t n = ::write(_fd, data, size);

		if (n < 0 && errno == EINTR) {
			continue;
		}

		if (n < 0) {
			return errno;
		}

		if (n == 0) {
			return ENOSPC;  // write(2) takes nothing only when the device has no room
		}

		data += n;
		size -= static_cast<size_t>(n);
	}

	return 0;
}

LogWriter::LogWriter(LogSink &sink, size_t buffer_bytes) : _sink(sink), _buffer(buffer_bytes) {}

LogWriter::~LogWriter()
{
	stop();
}

void LogWriter::start(uint64_t start_us)
{
	uint8_t header[16];
	file_header(header, start_us);
	_buffer.push(header, sizeof(header));
	_thread = std::thread([this] { run(); });
}

bool LogWriter::add(Message &message, uint64_t now_us)
{
	if (!message.valid()) {
		return false;
	}

	if (failed()) {
		_dropped++;  // the file ended at its failed write
		return false;
	}

	if (_dropping) {
		const uint64_t lost_ms = (now_us - _drop_start_us) / 1000;
		Message gap = dropout(static_cast<uint16_t>(std::min<uint64_t>(std::max<uint64_t>(lost_ms, 1), 65535)));

		if (_buffer.capacity() - _buffer.used() < gap.size() + message.size()) {
			_dropped++;
			return false;
		}

		_buffer.push(gap.data(), gap.size());
		_dropping = false;
	}

	if (!_buffer.push(message.data(), message.size())) {
		_dropped++;
		_dropouts++;
		_dropping = true;
		_drop_start_us = now_us;
		return false;
	}

	if (_buffer.used() > _buffer.capacity() / 8) {
		_wake.notify_one();  // no lock taken: the collection loop never waits on the writer
	}

	return true;
}

void LogWriter::run()
{
	auto chunk = std::make_unique<uint8_t[]>(64 * 1024);

	for (;;) {
		const size_t n = _buffer.pop(chunk.get(), 64 * 1024);

		if (n > 0) {
			// After a failed write nothing more goes to the sink: the file keeps what was complete.
			if (!failed()) {
				const int error = _sink.write(chunk.get(), n);

				if (error != 0) {
					_write_error.store(error);

				} else {
					_written.fetch_add(n, std::memory_order_relaxed);
				}
			}

			continue;
		}

		if (_stopping.load()) {
			return;
		}

		std::unique_lock<std::mutex> lock(_wake_mutex);
		_wake.wait_for(lock, std::chrono::milliseconds(20));
	}
}

void LogWriter::stop()
{
	if (!_thread.joinable()) {
		return;
	}

	_stopping.store(true);
	_wake.notify_one();
	_thread.join();
}

}  // namespace rfa::ulog
