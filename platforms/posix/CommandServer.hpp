// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include <shell/Shell.hpp>

#include "InstanceLock.hpp"

namespace rfa
{

/// Accepts client connections on the instance's Unix socket and runs their commands through the
/// shell, streaming output back. A fixed pool of threads serves clients concurrently, so a long
/// command (listener -n, sleep, source) or a slow client never holds up another client. Priority
/// commands (commander ..., shutdown: short, and what stops a flight) always find a thread: the
/// others may occupy at most kWorkers - kPriorityReserve threads and are refused as busy beyond.
/// The threads run at nice kNice, below the work queues and the simulator: shell load must not
/// reach the control loop.
class CommandServer
{
public:
	static constexpr int kWorkers = 16;
	static constexpr int kPriorityReserve = 4;
	static constexpr int kNice = 10;
	/// A client has this long to send its whole request...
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
	void serve();
	void handle(int client_fd);

	Shell &_shell;
	std::string _path;
	InstanceLock _lock;
	int _listen_fd{-1};
	int _wake_pipe[2] {-1, -1};
	std::atomic<bool> _stopping{false};
	std::atomic<int> _ordinary_running{0};
	std::array<std::thread, kWorkers> _threads;
};

}  // namespace rfa
