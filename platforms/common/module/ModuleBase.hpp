// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <span>

#include <shell/CommandRegistry.hpp>
#include <shell/Console.hpp>

namespace rfa
{

/// One line of a module's usage text: `<command> <arguments>  <description>`.
struct UsageLine {
	const char *command;
	const char *arguments;
	const char *description;
};

/// A running module. The registry constructs it on `start`, destroys it on `stop`; the shell
/// thread is the only caller of these methods (commands are serialised).
class ModuleBase
{
public:
	virtual ~ModuleBase() = default;

	/// Subscribes, advertises, schedules. Non-zero: the module is destroyed again.
	/// `args` are the words after `start`.
	virtual int start(const CommandArgs &args, Console &console) = 0;

	/// Stops scheduling; called before destruction.
	virtual void stop() = 0;

	virtual int status(Console &console) = 0;

	/// Commands other than start/stop/status/help; `args[0]` is the sub-command.
	/// The default rejects every command.
	virtual int custom_command(const CommandArgs &args, Console &console);
};

/// What the registry needs to know of a module before it runs.
struct ModuleDescriptor {
	const char *command;       ///< shell command name, e.g. "fdd"
	const char *description;   ///< one sentence for `help` and `<command> help`
	std::span<const UsageLine> custom_commands;
	std::unique_ptr<ModuleBase> (*create)();
	/// The vehicle cannot fly without it: `stop` is refused while armed (land and disarm first).
	bool flight_critical{false};
};

}  // namespace rfa
