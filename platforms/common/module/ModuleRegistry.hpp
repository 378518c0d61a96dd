// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <memory>
#include <shared_mutex>
#include <string_view>
#include <vector>

#include <shell/CommandRegistry.hpp>

#include "ModuleBase.hpp"
#include "Program.hpp"

namespace rfa
{

/// The modules of a board. Each becomes a shell command with start|stop|status|help and its own
/// sub-commands; at most one instance of each module runs. A module may also bring a program of
/// the `rfa` binary (e.g. `rfa scenario`), which runs in place of the daemon.
/// Commands may come from several shell threads at once. Each module has a lock of its own: start
/// and stop hold it exclusively, every other command of that module (status, commander land...)
/// shares it, so those run side by side and none of them sees its module destroyed under it.
class ModuleRegistry
{
public:
	explicit ModuleRegistry(CommandRegistry &commands) : _commands(commands) {}
	~ModuleRegistry() { stop_all(); }

	ModuleRegistry(const ModuleRegistry &) = delete;
	ModuleRegistry &operator=(const ModuleRegistry &) = delete;

	/// Registers the module and its shell command; false if the command name is taken.
	bool add(const ModuleDescriptor &descriptor);

	bool running(std::string_view command) const;

	/// For modules that bring plain commands too (e.g. `failure` with the simulator).
	CommandRegistry &commands() { return _commands; }

	/// The running instance of `command`, or nullptr.
	ModuleBase *instance(std::string_view command) const;

	/// Stops running modules in the reverse order of their start.
	void stop_all();

	/// Registers a program; false if its name is taken.
	bool add_program(const ProgramDescriptor &program);

	/// The program called `name`, or nullptr; valid until the next add_program.
	const ProgramDescriptor *find_program(std::string_view name) const;

	static void print_usage(const ModuleDescriptor &descriptor, Console &console);

private:
	struct Entry {
		ModuleDescriptor descriptor;
		std::unique_ptr<ModuleBase> instance;  ///< written only under an exclusive `lifecycle`
		uint64_t start_order{0};
		mutable std::shared_mutex lifecycle;
	};

	int dispatch(Entry &entry, const CommandArgs &args, Console &console);
	int start(Entry &entry, const CommandArgs &args, Console &console);
	int stop(Entry &entry, Console &console);
	static bool vehicle_armed();  ///< from vehicle_status; false before commander publishes it

	CommandRegistry &_commands;
	std::vector<std::unique_ptr<Entry>> _entries;
	std::vector<ProgramDescriptor> _programs;
	std::atomic<uint64_t> _start_counter{0};
};

}  // namespace rfa
