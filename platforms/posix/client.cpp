// SPDX-License-Identifier: MIT
#include "client.hpp"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "Protocol.hpp"
#include "SocketPath.hpp"

namespace rfa
{

namespace
{

using protocol::Clock;

/// How long the daemon has to take the command (its 'a' frame). After that the command runs as
/// long as it needs (`sleep 40` is fine); a daemon that dies closes the socket.
constexpr std::chrono::seconds kAnswerTimeout{10};

/// Connects before `deadline`; a full accept backlog (EAGAIN) is retried, not waited on forever.
int connect_by(const sockaddr_un &address, Clock::time_point deadline)
{
	for (;;) {
		const int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);

		if (fd < 0) {
			return -1;
		}

		if (connect(fd, reinterpret_cast<const sockaddr *>(&address), sizeof(address)) == 0) {
			return fd;
		}

		const int error = errno;
		close(fd);

		if (error != EAGAIN || Clock::now() >= deadline) {
			errno = error;
			return -1;
		}

		poll(nullptr, 0, 20);
	}
}

}  // namespace

int client_main(const std::string &command, int argc, char *argv[])
{
	std::vector<std::string> args{command};
	int instance = 0;

	for (int i = 1; i < argc; i++) {
		if (std::strcmp(argv[i], "--instance") == 0) {
			char *end = nullptr;
			const long value = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : -1;

			if (i + 1 >= argc || *end != '\0' || value < 0 || value > 255) {
				std::fprintf(stderr, "rfa-%s: --instance needs a number 0..255\n", command.c_str());
				return 2;
			}

			instance = static_cast<int>(value);
			i++;

		} else {
			args.emplace_back(argv[i]);
		}
	}

	std::string path;
	std::string error;

	if (!socket_path(instance, path, error)) {
		std::fprintf(stderr, "rfa-%s: %s\n", command.c_str(), error.c_str());
		return 1;
	}

	sockaddr_un address{};
	address.sun_family = AF_UNIX;
	std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
	const Clock::time_point answer_deadline = Clock::now() + kAnswerTimeout;
	const int fd = connect_by(address, answer_deadline);

	if (fd < 0) {
		const bool busy = errno == EAGAIN;
		std::fprintf(stderr, busy ? "rfa-%s: the rfa daemon of instance %d does not answer (%s: %s)\n"
			     : "rfa-%s: no rfa daemon is running for instance %d (%s: %s)\n", command.c_str(), instance,
			     path.c_str(), std::strerror(errno));
		return 1;
	}

	if (!protocol::send_request(fd, args, answer_deadline)) {
		std::fprintf(stderr, "rfa-%s: cannot send the command to the daemon\n", command.c_str());
		close(fd);
		return 1;
	}

	std::string payload;
	bool answered = false;

	for (;;) {
		uint8_t kind = 0;
		uint32_t length = 0;
		const Clock::time_point deadline = answered ? Clock::time_point::max() : answer_deadline;

		if (!protocol::read_all(fd, &kind, 1, deadline)) {
			if (answered) {
				std::fprintf(stderr, "rfa-%s: the daemon closed the connection without an exit status\n", command.c_str());

			} else {
				std::fprintf(stderr, "rfa-%s: the daemon of instance %d did not answer within %lld s\n", command.c_str(),
					     instance, static_cast<long long>(kAnswerTimeout.count()));
			}

			close(fd);
			return 1;
		}

		answered = true;

		if (!protocol::read_all(fd, &length, sizeof(length), deadline) || length > (1u << 24)) {
			std::fprintf(stderr, "rfa-%s: the daemon closed the connection without an exit status\n", command.c_str());
			close(fd);
			return 1;
		}

		payload.resize(length);

		if (length > 0 && !protocol::read_all(fd, payload.data(), length, Clock::time_point::max())) {
			std::fprintf(stderr, "rfa-%s: truncated reply from the daemon\n", command.c_str());
			close(fd);
			return 1;
		}

		if (kind == protocol::kOutput) {
			std::fwrite(payload.data(), 1, payload.size(), stdout);
			std::fflush(stdout);

		} else if (kind == protocol::kExit && length == sizeof(int32_t)) {
			int32_t status = 0;
			std::memcpy(&status, payload.data(), sizeof(status));
			close(fd);
			return status;
		}
	}
}

}  // namespace rfa
