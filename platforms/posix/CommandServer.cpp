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

sockaddr_un address_of(const std::string &path)
{
	sockaddr_un address{};
	address.sun_family = AF_UNIX;
	std::strncpy(address.sun_path, path.c_str(), sizeof(address.sun_path) - 1);
	return address;
}

/// Below the work queues and the simulator (nice 0), per thread on Linux; raising it back needs
/// privileges, so a command cannot undo it. Not SCHED_IDLE: any busy process on the machine would
/// then starve the shell, `commander land` included.
void lower_this_thread()
{
	setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), CommandServer::kNice);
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
	_reception = std::thread([this] {
		lower_this_thread();
		Reception reception(_listen_fd, _wake_pipe[0], kRequestTimeout,
				    [this](Request &&request) { dispatch(std::move(request)); });
		reception.run();
	});

	for (int i = 0; i < kWorkers; i++) {
		_workers[static_cast<size_t>(i)] = std::thread([this, i] { work(i >= kPriorityReserve); });
	}

	return true;
}

void CommandServer::stop()
{
	{
		const std::lock_guard lock(_mutex);  // a worker between its check and its wait sees it
		_stopping.store(true);
	}

	_work_ready.notify_all();

	if (_wake_pipe[1] >= 0) {
		const char byte = 0;  // wakes the reception thread out of its poll()
		[[maybe_unused]] const ssize_t ignored = write(_wake_pipe[1], &byte, 1);
	}

	if (_reception.joinable()) {
		_reception.join();
	}

	for (std::thread &thread : _workers) {
		if (thread.joinable()) {
			thread.join();
		}
	}

	// Taken but never run: their clients see the connection close.
	for (std::deque<Request> *queue : {&_priority_queue, &_ordinary_queue}) {
		for (const Request &request : *queue) {
			close(request.fd);
		}

		queue->clear();
	}

	_ordinary_in_flight = 0;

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

void CommandServer::dispatch(Request &&request)
{
	const bool priority = is_priority(request.args);
	bool queued = false;

	{
		const std::lock_guard lock(_mutex);

		if (priority) {
			queued = _priority_queue.size() < kMaxQueuedPriority;
		} else {
			queued = _ordinary_in_flight < kWorkers - kPriorityReserve;
			_ordinary_in_flight += queued ? 1 : 0;
		}

		if (queued) {
			(priority ? _priority_queue : _ordinary_queue).push_back(std::move(request));
		}
	}

	if (queued) {
		_work_ready.notify_all();  // the wait predicates tell reserved and ordinary workers apart
		return;
	}

	// One try without waiting: the reception thread must not block, and the buffer is still empty.
	protocol::send_short_reply(request.fd, "ERROR [rfa] busy: too many commands running, try again\n", kCommandFailed,
				   Clock::now());
	close(request.fd);
}

void CommandServer::work(bool runs_ordinary)
{
	lower_this_thread();

	for (;;) {
		Request request;
		bool ordinary = false;

		{
			std::unique_lock lock(_mutex);
			_work_ready.wait(lock, [&] {
				return _stopping.load() || !_priority_queue.empty() || (runs_ordinary && !_ordinary_queue.empty());
			});

			if (_stopping.load()) {
				return;
			}

			// Priority first: an ordinary worker that comes free takes a waiting `commander land`.
			ordinary = _priority_queue.empty();
			std::deque<Request> &queue = ordinary ? _ordinary_queue : _priority_queue;
			request = std::move(queue.front());
			queue.pop_front();
		}

		handle(request);
		close(request.fd);

		if (ordinary) {
			const std::lock_guard lock(_mutex);
			_ordinary_in_flight--;
		}
	}
}

void CommandServer::handle(const Request &request)
{
	// Tells the client the daemon took the command: from here on it may run as long as it needs.
	if (!protocol::send_frame(request.fd, protocol::kAccepted, nullptr, 0, Clock::now() + kOutputTimeout)) {
		return;
	}

	SocketConsole console(request.fd, _stopping);
	const int32_t status = _shell.run_args(request.args, console);
	protocol::send_frame(request.fd, protocol::kExit, &status, sizeof(status), Clock::now() + kOutputTimeout);
}

}  // namespace rfa
