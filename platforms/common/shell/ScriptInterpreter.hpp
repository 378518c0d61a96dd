// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "CommandRegistry.hpp"
#include "Console.hpp"

namespace rfa
{

/// Runs startup scripts and single lines: one command per line, '#' comments, `set VAR value`,
/// $VAR, `source FILE`, `echo ...`. The first unknown command, failing command or syntax error
/// stops the script with "FILE:LINE:" in the message and returns non-zero. Safe to use from several
/// threads at once (one per client): the variables have a lock of their own, held only to read or
/// write one of them, and the nesting depth belongs to each call.
class ScriptInterpreter
{
public:
	explicit ScriptInterpreter(const CommandRegistry &commands) : _commands(commands) {}

	void set_variable(const std::string &name, const std::string &value);
	std::optional<std::string> variable(std::string_view name) const;

	/// One line; `file` and `line_number` only label errors.
	int run_line(std::string_view line, Console &console, const std::string &file = "<command>", int line_number = 0);

	/// One command already split into words (from a client socket): no expansion.
	int run_words(const CommandArgs &args, Console &console, const std::string &file = "<command>", int line_number = 0);

	/// A whole script file: a regular file of at most kMaxShellFileBytes (no directory, FIFO or device).
	int run_file(const std::string &path, Console &console) { return run_file(path, console, 0); }

private:
	static constexpr int kMaxSourceDepth = 8;

	int run_line(std::string_view line, Console &console, const std::string &file, int line_number, int depth);
	int run_words(const CommandArgs &args, Console &console, const std::string &file, int line_number, int depth);
	int run_file(const std::string &path, Console &console, int depth);

	const CommandRegistry &_commands;
	mutable std::mutex _variables_mutex;
	std::map<std::string, std::string, std::less<>> _variables;
};

}  // namespace rfa
