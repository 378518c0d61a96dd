// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include <shell/Shell.hpp>

#include "InstanceLock.hpp"
#include "Reception.hpp"

namespace rfa
{

/// Accepts client connections on the instance's Unix socket and runs their commands through the
/// shell, streaming output back. One thread receives the requests of all connections (Reception);
/// a fixed pool of workers runs the complete ones, so a long command (listener -n, sleep, source),
/// a slow client or a silent connection never holds up another client. Priority commands
/// (commander ..., shutdown: short, and what stops a flight) always find a worker: kPriorityReserve
/// workers run nothing else, the others take them before ordinary commands; ordinary commands
/// occupy at most kWorkers - kPriorityReserve workers and are refused as busy beyond. The threads
/// run at nice kNice, below the work queues and the simulator: shell load must not reach the
/// control loop.
class CommandServer
{
public:
	static constexpr int kWorkers = 16;
	static constexpr int kPriorityReserve = 4;
	/// Priority requests waiting for a worker beyond this are refused as busy: no unbounded queue.
	static constexpr size_t kMaxQueuedPriority = 64;
	static constexpr int kNice = 10;
	/// A client has this long from its connection to send its whole request...
	static constexpr std::chrono::seconds kRequestTimeout{2};
	/// ...and must take each frame of output within this long, or it is dropped and its command cancelled.
	static constexpr std::chrono::seconds kOutputTimeout{5};

	explicit CommandServer(Shell &shell) : _shell(shell) {}
	~CommandServer() { stop(); }

	/// Takes the instance lock, then binds the socket (mode 0600); fails if another daemon serves
	/// this instance, without touching its socket.
	bool start(int instance, std::string &error);
	/// Cancels running commands (they see Console::cancelled()) and joins the threads.
	void stop();

	const std::string &path() const { return _path; }

	/// commander ... and shutdown.
	static bool is_priority(const CommandArgs &args);

private:
	/// On the reception thread: queues `request` for a worker, or refuses it as busy.
	void dispatch(Request &&request);
	void work(bool runs_ordinary);
	void handle(const Request &request);

	Shell &_shell;
	std::string _path;
	InstanceLock _lock;
	int _listen_fd{-1};
	int _wake_pipe[2] {-1, -1};
	std::atomic<bool> _stopping{false};

	std::mutex _mutex;
	std::condition_variable _work_ready;
	std::deque<Request> _priority_queue;
	std::deque<Request> _ordinary_queue;
	int _ordinary_in_flight{0};  // queued or running; bounds _ordinary_queue too

	std::thread _reception;
	std::array<std::thread, kWorkers> _workers;
};

}  // namespace rfa
