// SPDX-License-Identifier: MIT
#include "ReplayFiles.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rfa::sim
{

namespace
{

constexpr size_t kChunkBytes = 64 * 1024;

/// Blocking again once the file is known to be regular (O_NONBLOCK only kept a FIFO from blocking the open).
void make_blocking(int fd)
{
	const int flags = fcntl(fd, F_GETFL);

	if (flags >= 0) {
		fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
	}
}

}  // namespace

uint64_t max_replay_csv_bytes(double max_time_s)
{
	const double bytes = max_time_s * 1000.0 * 96.0;
	return std::max<uint64_t>(1u << 20, static_cast<uint64_t>(bytes));
}

ReplayInput::~ReplayInput()
{
	if (_fd >= 0) {
		close(_fd);
	}
}

bool ReplayInput::open(const std::string &path, uint64_t max_bytes, std::string &error)
{
	_path = path;
	_fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);

	if (_fd < 0) {
		error = path + ": " + std::strerror(errno);
		return false;
	}

	struct stat info {};

	if (fstat(_fd, &info) != 0 || !S_ISREG(info.st_mode)) {
		error = path + ": not a regular file";
		return false;
	}

	if (static_cast<uint64_t>(info.st_size) > max_bytes) {
		error = path + ": larger than " + std::to_string(max_bytes) + " bytes";
		return false;
	}

	make_blocking(_fd);
	return true;
}

bool ReplayInput::fill(std::string &error)
{
	_buffer.erase(0, _start);
	_start = 0;
	char chunk[kChunkBytes];

	for (;;) {
		const ssize_t got = read(_fd, chunk, sizeof(chunk));

		if (got < 0 && errno == EINTR) {
			continue;
		}

		if (got < 0) {
			error = _path + ": " + std::strerror(errno);
			return false;
		}

		_end = got == 0;
		_buffer.append(chunk, static_cast<size_t>(got));
		return true;
	}
}

bool ReplayInput::next(std::string &line, std::string &error)
{
	for (;;) {
		const size_t newline = _buffer.find('\n', _start);
		const size_t length = (newline == std::string::npos ? _buffer.size() : newline) - _start;

		if (length > kMaxReplayLineBytes) {
			error = _path + ":" + std::to_string(_line_number + 1) + ": line longer than "
				+ std::to_string(kMaxReplayLineBytes) + " bytes";
			return false;
		}

		if (newline != std::string::npos || (_end && length > 0)) {
			line.assign(_buffer, _start, length);
			_start += length + (newline != std::string::npos ? 1 : 0);
			_line_number++;
			return true;
		}

		if (_end || !fill(error)) {
			return false;
		}
	}
}

bool ReplayInput::rewind(std::string &error)
{
	if (lseek(_fd, 0, SEEK_SET) != 0) {
		error = _path + ": " + std::strerror(errno);
		return false;
	}

	_buffer.clear();
	_start = 0;
	_end = false;
	_line_number = 0;
	return true;
}

ReplayOutput::~ReplayOutput()
{
	if (_owned && _fd >= 0) {
		close(_fd);
	}
}

bool ReplayOutput::open(const std::string &path, std::string &error)
{
	_path = path == "-" ? "stdout" : path;

	if (path == "-") {
		_fd = STDOUT_FILENO;
		return true;
	}

	// Refused before the open: opening a FIFO for writing blocks (or fails with an unrelated errno).
	struct stat info {};

	if (stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
		error = path + ": not a regular file";
		return false;
	}

	// No O_TRUNC: a path swapped for a device in between is checked on the descriptor before anything is cut.
	_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_NONBLOCK | O_CLOEXEC | O_NOCTTY, 0644);

	if (_fd < 0) {
		error = path + ": " + std::strerror(errno);
		return false;
	}

	_owned = true;

	if (fstat(_fd, &info) != 0 || !S_ISREG(info.st_mode)) {
		error = path + ": not a regular file";
		return false;
	}

	if (ftruncate(_fd, 0) != 0) {
		error = path + ": " + std::strerror(errno);
		return false;
	}

	make_blocking(_fd);
	return true;
}

void ReplayOutput::write(const char *text, size_t length)
{
	_buffer.append(text, length);

	if (_buffer.size() >= kChunkBytes) {
		flush();
	}
}

void ReplayOutput::flush()
{
	size_t done = 0;

	while (_errno == 0 && done < _buffer.size()) {
		const ssize_t wrote = ::write(_fd, _buffer.data() + done, _buffer.size() - done);

		if (wrote < 0 && errno == EINTR) {
			continue;
		}

		if (wrote < 0) {
			_errno = errno;
			break;
		}

		done += static_cast<size_t>(wrote);
	}

	_buffer.clear();  // after a failure the rest is lost anyway; finish() reports it
}

bool ReplayOutput::finish(std::string &error)
{
	flush();

	if (_owned) {
		if (close(_fd) != 0 && _errno == 0) {
			_errno = errno;  // e.g. a network file system reports a full disk only here
		}

		_fd = -1;
	}

	if (_errno != 0) {
		error = "writing " + _path + ": " + std::strerror(_errno);
		return false;
	}

	return true;
}

}  // namespace rfa::sim
