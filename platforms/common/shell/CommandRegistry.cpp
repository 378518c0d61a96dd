// SPDX-License-Identifier: MIT
#include "CommandRegistry.hpp"

#include <algorithm>

namespace rfa
{

bool CommandRegistry::add(std::string name, std::string description, CommandFunction function)
{
	auto position = std::lower_bound(_commands.begin(), _commands.end(), name,
					 [](const Command & c, const std::string & n) { return c.name < n; });

	if (position != _commands.end() && position->name == name) {
		return false;
	}

	_commands.insert(position, Command{std::move(name), std::move(description), std::move(function)});
	return true;
}

bool CommandRegistry::replace(std::string_view name, CommandFunction function)
{
	auto position = std::lower_bound(_commands.begin(), _commands.end(), name,
					 [](const Command & c, std::string_view n) { return c.name < n; });

	if (position == _commands.end() || position->name != name) {
		return false;
	}

	position->function = std::move(function);
	return true;
}

const CommandRegistry::Command *CommandRegistry::find(std::string_view name) const
{
	auto position = std::lower_bound(_commands.begin(), _commands.end(), name,
					 [](const Command & c, std::string_view n) { return c.name < n; });
	return position != _commands.end() && position->name == name ? &*position : nullptr;
}

int CommandRegistry::execute(const CommandArgs &args, Console &console) const
{
	if (args.empty()) {
		return kCommandOk;
	}

	const Command *command = find(args[0]);

	if (command == nullptr) {
		console.error("[shell] unknown command '%s' (try 'help')", args[0].c_str());
		return kCommandNotFound;
	}

	return command->function(args, console);
}

}  // namespace rfa
