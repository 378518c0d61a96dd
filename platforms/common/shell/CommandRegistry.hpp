// SPDX-License-Identifier: MIT
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "Console.hpp"

namespace rfa
{

using CommandArgs = std::vector<std::string>;  // args[0] is the command name

/// Exit status of a command: 0 success, anything else failure (as in a POSIX shell).
inline constexpr int kCommandOk = 0;
inline constexpr int kCommandFailed = 1;
inline constexpr int kCommandUsage = 2;        // malformed arguments
inline constexpr int kCommandNotFound = 127;   // no such command

using CommandFunction = std::function<int(const CommandArgs &args, Console &console)>;

/// Named shell commands. Filled at boot, read-only afterwards.
class CommandRegistry
{
public:
	struct Command {
		std::string name;
		std::string description;
		CommandFunction function;
	};

	/// False if `name` is taken.
	bool add(std::string name, std::string description, CommandFunction function);

	/// Swaps the function of an existing command (a program wrapping a shell command with a check
	/// of its own); false, and nothing changed, if there is no such command.
	bool replace(std::string_view name, CommandFunction function);

	const Command *find(std::string_view name) const;

	/// Runs args[0] with `args`; an unknown name prints an error and returns kCommandNotFound.
	int execute(const CommandArgs &args, Console &console) const;

	const std::vector<Command> &commands() const { return _commands; }

private:
	std::vector<Command> _commands;  // sorted by name
};

}  // namespace rfa
