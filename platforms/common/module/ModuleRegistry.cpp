// SPDX-License-Identifier: MIT
#include "ModuleRegistry.hpp"

#include <algorithm>
#include <cstdio>

#include <uORB/Subscription.hpp>
#include <uORB/topics/vehicle_status.hpp>

namespace rfa
{

bool ModuleRegistry::add(const ModuleDescriptor &descriptor)
{
	auto entry = std::make_unique<Entry>();
	entry->descriptor = descriptor;
	Entry *raw = entry.get();

	if (!_commands.add(descriptor.command, descriptor.description,
	[this, raw](const CommandArgs & args, Console & console) { return dispatch(*raw, args, console); })) {
		return false;
	}

	_entries.push_back(std::move(entry));
	return true;
}

bool ModuleRegistry::running(std::string_view command) const
{
	return instance(command) != nullptr;
}

ModuleBase *ModuleRegistry::instance(std::string_view command) const
{
	for (const auto &entry : _entries) {
		if (command == entry->descriptor.command) {
			std::shared_lock<std::shared_mutex> lock(entry->lifecycle);
			return entry->instance.get();
		}
	}

	return nullptr;
}

bool ModuleRegistry::add_program(const ProgramDescriptor &program)
{
	if (find_program(program.name) != nullptr) {
		return false;
	}

	_programs.push_back(program);
	return true;
}

const ProgramDescriptor *ModuleRegistry::find_program(std::string_view name) const
{
	for (const ProgramDescriptor &program : _programs) {
		if (name == program.name) {
			return &program;
		}
	}

	return nullptr;
}

void ModuleRegistry::stop_all()
{
	std::vector<Entry *> started;

	for (auto &entry : _entries) {
		std::shared_lock<std::shared_mutex> lock(entry->lifecycle);

		if (entry->instance) {
			started.push_back(entry.get());
		}
	}

	std::sort(started.begin(), started.end(), [](const Entry * a, const Entry * b) { return a->start_order > b->start_order; });

	for (Entry *entry : started) {
		std::unique_lock<std::shared_mutex> lock(entry->lifecycle);

		if (entry->instance) {
			entry->instance->stop();
			entry->instance.reset();
		}
	}
}

void ModuleRegistry::print_usage(const ModuleDescriptor &descriptor, Console &console)
{
	console.print("%s: %s\n\nUsage: %s <command> [arguments...]\n", descriptor.command, descriptor.description,
		      descriptor.command);
	const UsageLine standard[] = {
		{"start", "", "start the module"},
		{"stop", "", "stop the module"},
		{"status", "", "print the module's state"},
		{"help", "", "print this text"},
	};

	auto print_line = [&](const UsageLine & line) {
		char left[64];
		std::snprintf(left, sizeof(left), "%s %s", line.command, line.arguments);
		console.print("  %-28s %s\n", left, line.description);
	};

	for (const UsageLine &line : standard) {
		print_line(line);
	}

	for (const UsageLine &line : descriptor.custom_commands) {
		print_line(line);
	}
}

bool ModuleRegistry::vehicle_armed()
{
	// A subscription of its own: dispatch runs on the shell's thread.
	uORB::Subscription<vehicle_status_s> status_sub{topic::vehicle_status};
	vehicle_status_s status{};
	return status_sub.copy(status) && status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;
}

int ModuleRegistry::start(Entry &entry, const CommandArgs &args, Console &console)
{
	const char *name = entry.descriptor.command;
	std::unique_lock<std::shared_mutex> lock(entry.lifecycle);

	if (entry.instance) {
		console.error("[%s] already running", name);
		return kCommandFailed;
	}

	// In flight a second controller (passive_ftc beside nmpc) or a fresh estimator would publish
	// beside the ones the vehicle flies on.
	if (entry.descriptor.flight_critical && vehicle_armed()) {
		console.error("[%s] start refused while armed: flight-critical modules start on the ground (disarm first)", name);
		return kCommandFailed;
	}

	std::unique_ptr<ModuleBase> instance = entry.descriptor.create();
	const CommandArgs start_args(args.begin() + 2, args.end());
	const int status = instance->start(start_args, console);

	if (status != kCommandOk) {
		instance->stop();
		console.error("[%s] start failed", name);
		return status;
	}

	entry.instance = std::move(instance);
	entry.start_order = ++_start_counter;
	return kCommandOk;
}

int ModuleRegistry::stop(Entry &entry, Console &console)
{
	const char *name = entry.descriptor.command;
	std::unique_lock<std::shared_mutex> lock(entry.lifecycle);

	if (!entry.instance) {
		console.error("[%s] not running", name);
		return kCommandFailed;
	}

	if (entry.descriptor.flight_critical && vehicle_armed()) {
		console.error("[%s] refused while armed: the vehicle cannot fly without it (land and disarm first)", name);
		return kCommandFailed;
	}

	entry.instance->stop();
	entry.instance.reset();
	return kCommandOk;
}

int ModuleRegistry::dispatch(Entry &entry, const CommandArgs &args, Console &console)
{
	const char *name = entry.descriptor.command;

	if (args.size() < 2 || args[1] == "help" || args[1] == "-h" || args[1] == "--help") {
		print_usage(entry.descriptor, console);
		return args.size() < 2 ? kCommandUsage : kCommandOk;
	}

	const std::string &verb = args[1];

	if (verb == "start") {
		return start(entry, args, console);
	}

	if (verb == "stop") {
		return stop(entry, console);
	}

	std::shared_lock<std::shared_mutex> lock(entry.lifecycle);

	if (!entry.instance) {
		if (verb == "status") {
			console.print("%s: not running\n", name);
			return kCommandFailed;
		}

		const bool known = std::any_of(entry.descriptor.custom_commands.begin(), entry.descriptor.custom_commands.end(),
		[&](const UsageLine & line) { return verb == line.command; });
		if (known) {
			console.error("[%s] not running", name);
			return kCommandFailed;
		}

		console.error("[%s] unknown command '%s' (try '%s help')", name, verb.c_str(), name);
		return kCommandUsage;
	}

	if (verb == "status") {
		return entry.instance->status(console);
	}

	return entry.instance->custom_command(CommandArgs(args.begin() + 1, args.end()), console);
}

}  // namespace rfa
