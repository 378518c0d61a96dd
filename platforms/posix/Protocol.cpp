// SPDX-License-Identifier: MIT
#include "Protocol.hpp"

#include <cerrno>
#include <sys/socket.h>
#include <unistd.h>

namespace rfa::protocol
{

bool write_all(int fd, const void *data, size_t length)
{
	const auto *bytes = static_cast<const char *>(data);

	while (length > 0) {
		const ssize_t written = ::send(fd, bytes, length, MSG_NOSIGNAL);

		if (written < 0 && errno == EINTR) {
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

bool read_all(int fd, void *data, size_t length)
{
	auto *bytes = static_cast<char *>(data);

	while (length > 0) {
		const ssize_t got = ::recv(fd, bytes, length, 0);

		if (got < 0 && errno == EINTR) {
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

bool send_request(int fd, const std::vector<std::string> &args)
{
	const uint32_t header[2] = {kMagic, static_cast<uint32_t>(args.size())};

	if (!write_all(fd, header, sizeof(header))) {
		return false;
	}

	for (const std::string &arg : args) {
		const uint32_t length = static_cast<uint32_t>(arg.size());

		if (!write_all(fd, &length, sizeof(length)) || !write_all(fd, arg.data(), arg.size())) {
			return false;
		}
	}

	return true;
}

bool receive_request(int fd, std::vector<std::string> &args)
{
	uint32_t header[2];

	if (!read_all(fd, header, sizeof(header)) || header[0] != kMagic || header[1] == 0 || header[1] > kMaxArgs) {
		return false;
	}

	args.clear();

	for (uint32_t i = 0; i < header[1]; i++) {
		uint32_t length = 0;

		if (!read_all(fd, &length, sizeof(length)) || length > kMaxArgLength) {
			return false;
		}

		std::string arg(length, '\0');

		if (!read_all(fd, arg.data(), length)) {
			return false;
		}

		args.push_back(std::move(arg));
	}

	return true;
}

bool send_frame(int fd, uint8_t kind, const void *payload, uint32_t length)
{
	return write_all(fd, &kind, 1) && write_all(fd, &length, sizeof(length)) && write_all(fd, payload, length);
}

}  // namespace rfa::protocol
