// SPDX-License-Identifier: MIT
#include "Shell.hpp"

namespace rfa
{

Shell::Shell() : _modules(_commands), _interpreter(_commands) {}

Shell::~Shell()
{
	_modules.stop_all();
}

int Shell::run_line(const std::string &line, Console &console)
{
	return _interpreter.run_line(line, console);
}

int Shell::run_args(const CommandArgs &args, Console &console)
{
	return _interpreter.run_words(args, console);
}

void Shell::request_shutdown()
{
	std::lock_guard<std::mutex> lock(_shutdown_mutex);
	_shutdown_requested.store(true, std::memory_order_release);
	_shutdown_condition.notify_all();
}

void Shell::wait_for_shutdown()
{
	std::unique_lock<std::mutex> lock(_shutdown_mutex);
	_shutdown_condition.wait(lock, [this] { return shutdown_requested(); });
}

int Shell::run_script(const std::string &path, Console &console)
{
	return _interpreter.run_file(path, console);
}

}  // namespace rfa
