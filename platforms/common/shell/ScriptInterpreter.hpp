// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "CommandRegistry.hpp"
#include "Console.hpp"

namespace rfa
{

/// Runs startup scripts and single lines: one command per line, '#' comments, `set VAR value`,
/// $VAR, `source FILE`, `echo ...`. The first unknown command, failing command or syntax error
/// stops the script with "FILE:LINE:" in the message and returns non-zero.
class ScriptInterpreter
{
public:
	explicit ScriptInterpreter(const CommandRegistry &commands) : _commands(commands) {}

	void set_variable(const std::string &name, const std::string &value) { _variables[name] = value; }
	std::optional<std::string> variable(std::string_view name) const;

	/// One line; `file` and `line_number` only label errors.
	int run_line(std::string_view line, Console &console, const std::string &file = "<command>", int line_number = 0);

	/// One command already split into words (from a client socket): no expansion.
	int run_words(const CommandArgs &args, Console &console, const std::string &file = "<command>", int line_number = 0);

	/// A whole script file.
	int run_file(const std::string &path, Console &console);

private:
	static constexpr int kMaxSourceDepth = 8;

	const CommandRegistry &_commands;
	std::map<std::string, std::string, std::less<>> _variables;
	int _depth{0};
};

}  // namespace rfa
