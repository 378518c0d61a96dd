// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <thread>

#include <shell/Shell.hpp>

namespace rfa
{

/// Accepts client connections on the instance's Unix socket and runs their commands through the
/// shell, streaming output back. One connection at a time: commands are serialised anyway.
class CommandServer
{
public:
	explicit CommandServer(Shell &shell) : _shell(shell) {}
	~CommandServer() { stop(); }

	/// Binds the socket; fails if another daemon serves this instance.
	bool start(int instance, std::string &error);
	void stop();

	const std::string &path() const { return _path; }

private:
	void serve();
	void handle(int client_fd);

	Shell &_shell;
	std::string _path;
	int _listen_fd{-1};
	int _wake_pipe[2] {-1, -1};
	std::thread _thread;
};

}  // namespace rfa
