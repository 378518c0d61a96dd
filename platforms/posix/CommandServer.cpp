// SPDX-License-Identifier: MIT
#include "CommandServer.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "Protocol.hpp"
#include "SocketPath.hpp"

namespace rfa
{

namespace
{

using protocol::Clock;

/// Streams a command's output to the client as 'o' frames. Cancelled once the client hung up, a
/// frame could not be delivered within kOutputTimeout, or the server stops.
class SocketConsole final : public Console
{
public:
	SocketConsole(int fd, const std::atomic<bool> &stopping) : _fd(fd), _stopping(stopping) {}

	void write(std::string_view text) override
	{
		if (_connected && !text.empty()) {
			_connected = protocol::send_frame(_fd, protocol::kOutput, text.data(), static_cast<uint32_t>(text.size()),
							  Clock::now() + CommandServer::kOutputTimeout);
		}
	}

	bool cancelled() override
	{
		if (_connected) {
			// The client sends nothing after its request: a hang-up is the only event to expect.
			pollfd entry{_fd, POLLRDHUP, 0};
			_connected = !(poll(&entry, 1, 0) > 0 && (entry.revents & (POLLRDHUP | POLLHUP | POLLERR)) != 0);
		}

		return !_connected || _stopping.load(std::memory_order_relaxed);
	}

private:
	int _fd;
	const std::atomic<bool> &_stopping;
	bool _connected{true};
};

/// Counts a running ordinary (not priority) command for as long as it lives.
class OrdinarySlot
{
public:
	explicit OrdinarySlot(std::atomic<int> &running) : _running(running) {}
	~OrdinarySlot()
	{
		if (_counted) {
			_running.fetch_sub(1, std::memory_order_relaxed);
		}
	}

	/// False when the ordinary commands already fill their share of the threads.
	bool take(int limit)
	{
		_counted = true;
		return _running.fetch_add(1, std::memory_order_relaxed) < limit;
	}

private:
	std::atomic<int> &_running;
	bool _counted{false};
};

sockaddr_un address_of(const std::string &path)
{
	sockaddr_un address{};
	address.sun_family = AF_UNIX;
	std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
	return address;
}

void reply_error(int fd, const char *text, int32_t status)
{
	const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(200);
	protocol::send_frame(fd, protocol::kOutput, text, static_cast<uint32_t>(std::strlen(text)), deadline);
	protocol::send_frame(fd, protocol::kExit, &status, sizeof(status), deadline);
}

}  // namespace

bool CommandServer::is_priority(const CommandArgs &args)
{
	return !args.empty() && (args[0] == "commander" || args[0] == "shutdown");
}

bool CommandServer::start(int instance, std::string &error)
{
	std::string path;

	if (!socket_path(instance, path, error)) {
		return false;
	}

	std::string lock_error;

	if (!_lock.acquire(lock_path(path), lock_error)) {
		error = "another rfa daemon already serves instance " + std::to_string(instance) + " (" + path + ", lock "
			+ lock_path(path) + ": " + lock_error + ")";
		return false;
	}

	_path = path;  // ours from here on: stop() may unlink it
	const sockaddr_un address = address_of(_path);
	unlink(_path.c_str());  // a stale socket: its daemon died (we hold the lock)
	_listen_fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);

	// 0600 before listen(): nobody can connect in between, and the 0700 directory guards it anyway.
	if (_listen_fd < 0 || bind(_listen_fd, reinterpret_cast<const sockaddr *>(&address), sizeof(address)) != 0
	    || chmod(_path.c_str(), 0600) != 0 || listen(_listen_fd, 64) != 0 || pipe2(_wake_pipe, O_CLOEXEC) != 0) {
		error = "cannot listen on " + _path + ": " + std::strerror(errno);
		stop();
		return false;
	}

	_stopping.store(false);

	for (std::thread &thread : _threads) {
		thread = std::thread([this] { serve(); });
	}

	return true;
}

void CommandServer::stop()
{
	_stopping.store(true);

	if (_wake_pipe[1] >= 0) {
		const char byte = 0;  // never read: the pipe stays readable and wakes every thread
		[[maybe_unused]] const ssize_t ignored = write(_wake_pipe[1], &byte, 1);
	}

	for (std::thread &thread : _threads) {
		if (thread.joinable()) {
			thread.join();
		}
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

	_lock.release();  // after the unlink: the next daemon finds no socket of ours
}

void CommandServer::serve()
{
	// Below the work queues and the simulator (nice 0), per thread on Linux; raising it back needs
	// privileges, so a command cannot undo it. Not SCHED_IDLE: any busy process on the machine would
	// then starve the shell, `commander land` included.
	setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kNice);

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

		// Every idle thread wakes on a connection; the non-blocking accept gives it to one of them.
		const int client = accept4(_listen_fd, nullptr, nullptr, SOCK_CLOEXEC);

		if (client >= 0) {
			handle(client);
			close(client);
		}
	}
}

void CommandServer::handle(int client_fd)
{
	std::vector<std::string> args;

	if (!protocol::receive_request(client_fd, args, Clock::now() + kRequestTimeout)) {
		reply_error(client_fd, "ERROR [rfa] malformed or incomplete request\n", kCommandUsage);
		return;
	}

	OrdinarySlot slot(_ordinary_running);

	if (!is_priority(args) && !slot.take(kWorkers - kPriorityReserve)) {
		reply_error(client_fd, "ERROR [rfa] busy: too many commands running, try again\n", kCommandFailed);
		return;
	}

	// Tells the client the daemon took the command: from here on it may run as long as it needs.
	if (!protocol::send_frame(client_fd, protocol::kAccepted, nullptr, 0, Clock::now() + kOutputTimeout)) {
		return;
	}

	SocketConsole console(client_fd, _stopping);
	const int32_t status = _shell.run_args(args, console);
	protocol::send_frame(client_fd, protocol::kExit, &status, sizeof(status), Clock::now() + kOutputTimeout);
}

}  // namespace rfa
