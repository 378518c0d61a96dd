// SPDX-License-Identifier: MIT
// `param show|get|set|set-default|save|load|reset`: the shell face of rfa::param_store().
#include <fstream>
#include <mutex>
#include <string_view>

#include <param/param.hpp>
#include <shell/Shell.hpp>

namespace rfa
{

namespace
{

constexpr const char *kDefaultFile = "parameters.txt";  // in the daemon's working directory

/// ParamStore takes changes from one thread at a time; clients run on several. Reads need no lock.
std::mutex change_mutex;

/// Glob match with '*' (any run) and '?' (one character).
bool glob_match(std::string_view pattern, std::string_view text)
{
	size_t p = 0;
	size_t t = 0;
	size_t star = std::string_view::npos;
	size_t resume = 0;

	while (t < text.size()) {
		if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
			p++;
			t++;

		} else if (p < pattern.size() && pattern[p] == '*') {
			star = p++;
			resume = t;

		} else if (star != std::string_view::npos) {
			p = star + 1;
			t = ++resume;

		} else {
			return false;
		}
	}

	while (p < pattern.size() && pattern[p] == '*') {
		p++;
	}

	return p == pattern.size();
}

int usage(Console &console, int status)
{
	console.print("Usage: param <command> [arguments...]\n"
		      "  show [PATTERN]              list parameters ('*' and '?' wildcards); '*' marks a changed value\n"
		      "  get NAME                    print the value\n"
		      "  set NAME VALUE              set a value (checked against type and range)\n"
		      "  set-default NAME VALUE      set the default (a value at its default follows)\n"
		      "  save [FILE]                 write changed values (default %s)\n"
		      "  load [FILE]                 read values; a bad line rejects the whole file\n"
		      "  reset [NAME]                back to the default (all without NAME)\n", kDefaultFile);
	return status;
}

int show(const CommandArgs &args, Console &console)
{
	if (args.size() > 3) {
		return usage(console, kCommandUsage);
	}

	const std::string pattern = args.size() == 3 ? args[2] : "*";
	const ParamStore &store = param_store();
	size_t shown = 0;

	for (size_t i = 0; i < store.size(); i++) {
		const ParamInfo &p = store.info(i);

		if (!glob_match(pattern, p.name)) {
			continue;
		}

		const std::string range = "[" + store.format(i, p.min) + ", " + store.format(i, p.max) + "]";
		console.print("%c %-16s %-6s %14s  default %-12s %-22s %s\n", store.is_default(i) ? ' ' : '*', p.name,
			      p.type == ParamType::int32 ? "int32" : "float", store.format(i, store.value(i)).c_str(),
			      store.format(i, store.default_value(i)).c_str(), range.c_str(), p.unit);
		shown++;
	}

	console.print("%zu/%zu parameters shown\n", shown, store.size());
	return shown > 0 ? kCommandOk : kCommandFailed;
}

int report(const ParamResult &result, Console &console)
{
	if (!result.ok) {
		console.error("[param] %s", result.message.c_str());
		return kCommandFailed;
	}

	return kCommandOk;
}

int set(const CommandArgs &args, Console &console, bool as_default)
{
	if (args.size() != 4) {
		return usage(console, kCommandUsage);
	}

	ParamStore &store = param_store();
	const int index = store.find(args[2]);

	// A name or value the table refuses is a malformed argument (usage), as a script typo is.
	if (index < 0) {
		console.error("[param] unknown parameter '%s'", args[2].c_str());
		return kCommandUsage;
	}

	const std::string before = store.format(index, as_default ? store.default_value(index) : store.value(index));
	const ParamResult result = as_default ? store.set_default(args[2], args[3]) : store.set(args[2], args[3]);

	if (!result.ok) {
		console.error("[param] %s", result.message.c_str());
		return kCommandUsage;
	}

	const std::string after = store.format(index, as_default ? store.default_value(index) : store.value(index));

	if (!as_default) {
		console.print("%s: %s -> %s%s\n", args[2].c_str(), before.c_str(), after.c_str(),
			      store.info(index).reboot_required ? " (takes effect after a restart)" : "");
	}

	return kCommandOk;
}

int param_command(const CommandArgs &args, Console &console)
{
	if (args.size() < 2) {
		return usage(console, kCommandUsage);
	}

	const std::string &verb = args[1];
	ParamStore &store = param_store();

	if (verb == "show") {
		return show(args, console);
	}

	if (verb == "get" && args.size() == 3) {
		const int index = store.find(args[2]);

		if (index < 0) {
			console.error("[param] unknown parameter '%s'", args[2].c_str());
			return kCommandFailed;
		}

		console.print("%s\n", store.format(index, store.value(index)).c_str());
		return kCommandOk;
	}

	std::unique_lock<std::mutex> changing(change_mutex, std::defer_lock);

	if (verb == "set" || verb == "set-default" || verb == "save" || verb == "load" || verb == "reset") {
		changing.lock();
	}

	if (verb == "set") {
		return set(args, console, false);
	}

	if (verb == "set-default") {
		return set(args, console, true);
	}

	if (verb == "save" && args.size() <= 3) {
		const std::string file = args.size() == 3 ? args[2] : kDefaultFile;
		const int status = report(store.save(file), console);

		if (status == kCommandOk) {
			console.print("saved %u changed parameters to %s\n", store.custom_count(), file.c_str());
		}

		return status;
	}

	if (verb == "load" && args.size() <= 3) {
		if (args.size() == 2 && !std::ifstream(kDefaultFile)) {
			console.print("param: no saved parameters (%s), defaults in use\n", kDefaultFile);
			return kCommandOk;
		}

		return report(store.load(args.size() == 3 ? args[2] : kDefaultFile), console);
	}

	if (verb == "reset" && args.size() <= 3) {
		return report(store.reset(args.size() == 3 ? args[2] : ""), console);
	}

	if (verb == "help" || verb == "-h") {
		return usage(console, kCommandOk);
	}

	console.error("[param] bad arguments for '%s'", verb.c_str());
	return usage(console, kCommandUsage);
}

}  // namespace

void register_param_command(Shell &shell)
{
	shell.commands().add("param", "show and change parameters", param_command);
}

}  // namespace rfa
