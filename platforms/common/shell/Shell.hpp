// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>

#include <module/ModuleRegistry.hpp>

#include "CommandRegistry.hpp"
#include "Console.hpp"
#include "ScriptInterpreter.hpp"

namespace rfa
{

/// The daemon's command interpreter: system commands, module commands, scripts. Commands from the
/// prompt, client sockets and scripts run concurrently, each on its caller's thread, so that a long
/// one (listener -n, sleep, source) never holds up `commander land`. There is no global command
/// lock: what commands share guards itself, briefly. The interpreter's variables have their own
/// lock; each module's start/stop excludes its other commands (ModuleRegistry); parameter changes
/// are serialised by the param command; the bus is thread-safe. None of these locks is taken by a
/// work item or a bus callback.
class Shell
{
public:
	Shell();
	~Shell();

	CommandRegistry &commands() { return _commands; }
	ModuleRegistry &modules() { return _modules; }
	ScriptInterpreter &interpreter() { return _interpreter; }

	int run_line(const std::string &line, Console &console);
	int run_args(const CommandArgs &args, Console &console);
	int run_script(const std::string &path, Console &console);

	void request_shutdown();
	bool shutdown_requested() const { return _shutdown_requested.load(std::memory_order_acquire); }

	/// Blocks until request_shutdown() (the `shutdown` command or a signal handler thread).
	void wait_for_shutdown();

private:
	CommandRegistry _commands;
	ModuleRegistry _modules;
	ScriptInterpreter _interpreter;
	std::atomic<bool> _shutdown_requested{false};
	std::mutex _shutdown_mutex;
	std::condition_variable _shutdown_condition;
};

/// `help`, `uorb`, `listener`, `param`, `ver`, `shutdown`.
void register_system_commands(Shell &shell);

}  // namespace rfa
