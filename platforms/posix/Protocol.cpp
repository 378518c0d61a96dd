// SPDX-License-Identifier: MIT
#include "Protocol.hpp"

#include <algorithm>
#include <cerrno>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace rfa::protocol
{

namespace
{

/// Waits until `fd` is ready for `events` or `deadline` passed; false on timeout or error.
bool wait_ready(int fd, short events, Clock::time_point deadline)
{
	for (;;) {
		const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();

		if (left <= 0) {
			return false;
		}

		pollfd entry{fd, events, 0};
		const int ready = poll(&entry, 1, static_cast<int>(std::min<long long>(left, 60000)));  // no deadline: max()

		if ((ready < 0 && errno == EINTR) || ready == 0) {
			continue;  // the next turn checks the deadline
		}

		return ready > 0;
	}
}

}  // namespace

bool write_all(int fd, const void *data, size_t length, Clock::time_point deadline)
{
	const auto *bytes = static_cast<const char *>(data);

	while (length > 0) {
		const ssize_t written = ::send(fd, bytes, length, MSG_NOSIGNAL | MSG_DONTWAIT);

		if (written < 0 && errno == EINTR) {
			continue;
		}

		if (written < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
			if (!wait_ready(fd, POLLOUT, deadline)) {
				return false;
			}

			continue;
		}

		if (written <= 0) {
			return false;
		}

		bytes += written;
		length -= static_cast<size_t>(written);
	}

	return true;
}

bool read_all(int fd, void *data, size_t length, Clock::time_point deadline)
{
	auto *bytes = static_cast<char *>(data);

	while (length > 0) {
		const ssize_t got = ::recv(fd, bytes, length, MSG_DONTWAIT);

		if (got < 0 && errno == EINTR) {
			continue;
		}

		if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
			if (!wait_ready(fd, POLLIN, deadline)) {
				return false;
			}

			continue;
		}

		if (got <= 0) {
			return false;
		}

		bytes += got;
		length -= static_cast<size_t>(got);
	}

	return true;
}

bool send_request(int fd, const std::vector<std::string> &args, Clock::time_point deadline)
{
	const uint32_t header[2] = {kMagic, static_cast<uint32_t>(args.size())};

	if (!write_all(fd, header, sizeof(header), deadline)) {
		return false;
	}

	for (const std::string &arg : args) {
		const uint32_t length = static_cast<uint32_t>(arg.size());

		if (!write_all(fd, &length, sizeof(length), deadline) || !write_all(fd, arg.data(), arg.size(), deadline)) {
			return false;
		}
	}

	return true;
}

bool send_frame(int fd, uint8_t kind, const void *payload, uint32_t length, Clock::time_point deadline)
{
	return write_all(fd, &kind, 1, deadline) && write_all(fd, &length, sizeof(length), deadline)
	       && write_all(fd, payload, length, deadline);
}

bool send_short_reply(int fd, std::string_view text, int32_t status, Clock::time_point deadline)
{
	return send_frame(fd, kOutput, text.data(), static_cast<uint32_t>(text.size()), deadline)
	       && send_frame(fd, kExit, &status, sizeof(status), deadline);
}

}  // namespace rfa::protocol
