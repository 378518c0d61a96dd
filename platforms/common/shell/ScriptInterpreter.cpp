// SPDX-License-Identifier: MIT
#include "ScriptInterpreter.hpp"

#include <cctype>
#include <sstream>

#include <file/RegularFile.hpp>

#include "Tokenizer.hpp"

namespace rfa
{

namespace
{

bool valid_variable_name(const std::string &name)
{
	if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) {
		return false;
	}

	for (char c : name) {
		if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
			return false;
		}
	}

	return true;
}

}  // namespace

void ScriptInterpreter::set_variable(const std::string &name, const std::string &value)
{
	std::lock_guard<std::mutex> lock(_variables_mutex);
	_variables[name] = value;
}

std::optional<std::string> ScriptInterpreter::variable(std::string_view name) const
{
	std::lock_guard<std::mutex> lock(_variables_mutex);
	auto it = _variables.find(name);

	if (it == _variables.end()) {
		return std::nullopt;
	}

	return it->second;
}

int ScriptInterpreter::run_line(std::string_view line, Console &console, const std::string &file, int line_number)
{
	return run_line(line, console, file, line_number, 0);
}

int ScriptInterpreter::run_words(const CommandArgs &args, Console &console, const std::string &file, int line_number)
{
	return run_words(args, console, file, line_number, 0);
}

int ScriptInterpreter::run_line(std::string_view line, Console &console, const std::string &file, int line_number,
				int depth)
{
	const std::string where = line_number > 0 ? file + ":" + std::to_string(line_number) + ": " : "";
	const TokenizeResult tokens = tokenize(line, [this](std::string_view name) { return variable(name); });

	if (!tokens.ok) {
		console.error("[shell] %s%s", where.c_str(), tokens.error.c_str());
		return kCommandUsage;
	}

	return run_words(tokens.words, console, file, line_number, depth);
}

int ScriptInterpreter::run_words(const CommandArgs &args, Console &console, const std::string &file, int line_number,
				 int depth)
{
	const std::string where = line_number > 0 ? file + ":" + std::to_string(line_number) + ": " : "";

	if (args.empty()) {
		return kCommandOk;
	}

	if (args[0] == "set") {
		if (args.size() < 2 || !valid_variable_name(args[1])) {
			console.error("[shell] %susage: set VAR [value...]", where.c_str());
			return kCommandUsage;
		}

		std::string value;

		for (size_t i = 2; i < args.size(); i++) {
			value += (i > 2 ? " " : "") + args[i];
		}

		set_variable(args[1], value);
		return kCommandOk;
	}

	if (args[0] == "echo") {
		std::string text;

		for (size_t i = 1; i < args.size(); i++) {
			text += (i > 1 ? " " : "") + args[i];
		}

		console.write(text + "\n");
		return kCommandOk;
	}

	if (args[0] == "source") {
		if (args.size() != 2) {
			console.error("[shell] %susage: source FILE", where.c_str());
			return kCommandUsage;
		}

		const int status = run_file(args[1], console, depth);

		if (status != kCommandOk && line_number > 0) {
			console.error("[shell] %sin 'source %s'", where.c_str(), args[1].c_str());
		}

		return status;
	}

	if (_commands.find(args[0]) == nullptr) {
		console.error("[shell] %sunknown command '%s' (try 'help')", where.c_str(), args[0].c_str());
		return kCommandNotFound;
	}

	const int status = _commands.execute(args, console);

	if (status != kCommandOk && line_number > 0) {
		console.error("[shell] %s'%s' failed (status %d)", where.c_str(), args[0].c_str(), status);
	}

	return status;
}

int ScriptInterpreter::run_file(const std::string &path, Console &console, int depth)
{
	// A script that cannot be run is a broken script (usage), not a command that failed.
	if (depth >= kMaxSourceDepth) {
		console.error("[shell] %s: scripts nested deeper than %d (source loop?)", path.c_str(), kMaxSourceDepth);
		return kCommandUsage;
	}

	std::string content;
	std::string error;

	if (!read_regular_file(path, kMaxShellFileBytes, content, error)) {
		console.error("[shell] cannot open script %s", error.c_str());
		return kCommandUsage;
	}

	// Checked before the first line runs: a broken script changes nothing.
	if (const size_t nul_line = nul_byte_line(content); nul_line > 0) {
		console.error("[shell] %s:%zu: contains a NUL byte", path.c_str(), nul_line);
		return kCommandUsage;
	}

	std::istringstream file(content);
	std::string line;
	int line_number = 0;
	int status = kCommandOk;

	while (status == kCommandOk && std::getline(file, line)) {
		if (console.cancelled()) {
			return kCommandFailed;  // the client that asked for the script is gone
		}

		status = run_line(line, console, path, ++line_number, depth + 1);
	}

	return status;
}

}  // namespace rfa
