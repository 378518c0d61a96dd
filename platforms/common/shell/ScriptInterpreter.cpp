// SPDX-License-Identifier: MIT
#include "ScriptInterpreter.hpp"

#include <cctype>
#include <filesystem>
#include <fstream>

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

std::optional<std::string> ScriptInterpreter::variable(std::string_view name) const
{
	auto it = _variables.find(name);

	if (it == _variables.end()) {
		return std::nullopt;
	}

	return it->second;
}

int ScriptInterpreter::run_line(std::string_view line, Console &console, const std::string &file, int line_number)
{
	const std::string where = line_number > 0 ? file + ":" + std::to_string(line_number) + ": " : "";
	const TokenizeResult tokens = tokenize(line, [this](std::string_view name) { return variable(name); });

	if (!tokens.ok) {
		console.error("[shell] %s%s", where.c_str(), tokens.error.c_str());
		return kCommandUsage;
	}

	return run_words(tokens.words, console, file, line_number);
}

int ScriptInterpreter::run_words(const CommandArgs &args, Console &console, const std::string &file, int line_number)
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

		_variables[args[1]] = value;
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

		const int status = run_file(args[1], console);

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

int ScriptInterpreter::run_file(const std::string &path, Console &console)
{
	// A script that cannot be run is a broken script (usage), not a command that failed.
	if (_depth >= kMaxSourceDepth) {
		console.error("[shell] %s: scripts nested deeper than %d (source loop?)", path.c_str(), kMaxSourceDepth);
		return kCommandUsage;
	}

	std::error_code error;

	if (std::filesystem::is_directory(path, error)) {
		console.error("[shell] cannot open script '%s': is a directory", path.c_str());
		return kCommandUsage;
	}

	std::ifstream file(path);

	if (!file) {
		console.error("[shell] cannot open script '%s'", path.c_str());
		return kCommandUsage;
	}

	_depth++;
	std::string line;
	int line_number = 0;
	int status = kCommandOk;

	while (status == kCommandOk && std::getline(file, line)) {
		status = run_line(line, console, path, ++line_number);
	}

	_depth--;
	return status;
}

}  // namespace rfa
