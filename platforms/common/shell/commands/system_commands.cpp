// SPDX-License-Identifier: MIT
// `help`, `ver`, `shutdown`, and the registration of every system command.
#include <build_info.hpp>
#include <shell/Shell.hpp>

namespace rfa
{

void register_uorb_command(Shell &shell);
void register_listener_command(Shell &shell);
void register_param_command(Shell &shell);
void register_sleep_command(Shell &shell);

namespace
{

int ver(const CommandArgs &args, Console &console)
{
	if (args.size() > 1) {
		console.print("Usage: ver\n  prints version, git revision, board and compiler\n");
		return kCommandUsage;
	}

	console.print("rfa %s\ngit revision: %s\nboard: %s\nbuild: %s, %s\n", build_info::kVersion, build_info::kGitRevision,
		      build_info::kBoard, build_info::kBuildType, build_info::kCompiler);
	return kCommandOk;
}

}  // namespace

void register_system_commands(Shell &shell)
{
	register_uorb_command(shell);
	register_listener_command(shell);
	register_param_command(shell);
	register_sleep_command(shell);
	shell.commands().add("ver", "print version information", ver);

	shell.commands().add("shutdown", "stop all modules and exit the daemon", [&shell](const CommandArgs &, Console & console) {
		console.print("shutting down\n");
		shell.request_shutdown();
		return kCommandOk;
	});

	shell.commands().add("help", "list the commands", [&shell](const CommandArgs &, Console & console) {
		console.print("Builtins: set VAR value, source FILE, echo TEXT\nCommands:\n");

		for (const auto &command : shell.commands().commands()) {
			console.print("  %-12s %s\n", command.name.c_str(), command.description.c_str());
		}

		return kCommandOk;
	});
}

}  // namespace rfa
