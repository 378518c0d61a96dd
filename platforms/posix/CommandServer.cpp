// SPDX-License-Identifier: MIT
#include "CommandServer.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/un.h>
#include <unistd.h>

#include "Protocol.hpp"
#include "SocketPath.hpp"

namespace rfa
{

namespace
{

/// Streams a command's output to the client as 'o' frames.
class SocketConsole final : public Console
{
public:
	explicit SocketConsole(int fd) : _fd(fd) {}

	void write(std::string_view text) override
	{
		if (_connected && !text.empty()) {
			_connected = protocol::send_frame(_fd, protocol::kOutput, text.data(), static_cast<uint32_t>(text.size()));
		}
	}

private:
	int _fd;
	bool _connected{true};
};

sockaddr_un address_of(const std::string &path)
{
	sockaddr_un address{};
	address.sun_family = AF_UNIX;
	std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
	return address;
}

}  // namespace

bool CommandServer::start(int instance, std::string &error)
{
	if (!socket_path(instance, _path, error)) {
		return false;
	}

	const sockaddr_un address = address_of(_path);
	const int probe = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);

	if (probe >= 0 && connect(probe, reinterpret_cast<const sockaddr *>(&address), sizeof(address)) == 0) {
		close(probe);
		error = "another rfa daemon already serves instance " + std::to_string(instance) + " (" + _path + ")";
		_path.clear();
		return false;
	}

	if (probe >= 0) {
		close(probe);
	}

	unlink(_path.c_str());  // stale socket of a daemon that did not exit cleanly
	_listen_fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);

	if (_listen_fd < 0 || bind(_listen_fd, reinterpret_cast<const sockaddr *>(&address), sizeof(address)) != 0
	    || listen(_listen_fd, 8) != 0 || pipe2(_wake_pipe, O_CLOEXEC) != 0) {
		error = "cannot listen on " + _path + ": " + std::strerror(errno);
		stop();
		return false;
	}

	_thread = std::thread([this] { serve(); });
	return true;
}

void CommandServer::stop()
{
	if (_wake_pipe[1] >= 0) {
		const char byte = 0;
		[[maybe_unused]] const ssize_t ignored = write(_wake_pipe[1], &byte, 1);
	}

	if (_thread.joinable()) {
		_thread.join();
	}

	for (int *fd : {&_listen_fd, &_wake_pipe[0], &_wake_pipe[1]}) {
		if (*fd >= 0) {
			close(*fd);
			*fd = -1;
		}
	}

	if (!_path.empty()) {
		unlink(_path.c_str());
		_path.clear();
	}
}

void CommandServer::serve()
{
	for (;;) {
		pollfd fds[2] = {{_listen_fd, POLLIN, 0}, {_wake_pipe[0], POLLIN, 0}};

		if (poll(fds, 2, -1) < 0) {
			if (errno == EINTR) {
				continue;
			}

			return;
		}

		if (fds[1].revents != 0) {
			return;
		}

		if (fds[0].revents & POLLIN) {
			const int client = accept4(_listen_fd, nullptr, nullptr, SOCK_CLOEXEC);

			if (client >= 0) {
				handle(client);
				close(client);
			}
		}
	}
}

void CommandServer::handle(int client_fd)
{
	// A client that connects and says nothing must not block the others for long.
	const timeval timeout{5, 0};
	setsockopt(client_fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));

	std::vector<std::string> args;
	int32_t status = kCommandUsage;
	SocketConsole console(client_fd);

	if (protocol::receive_request(client_fd, args)) {
		status = _shell.run_args(args, console);

	} else {
		console.error("[rfa] malformed request");
	}

	protocol::send_frame(client_fd, protocol::kExit, &status, sizeof(status));
}

}  // namespace rfa
