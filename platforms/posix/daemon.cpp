// SPDX-License-Identifier: MIT
#include "daemon.hpp"

#include <csignal>
#include <pthread.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <sys/resource.h>
#include <thread>
#include <unistd.h>

#include <board_modules.hpp>
#include <build_info.hpp>
#include <param/param.hpp>
#include <shell/Environment.hpp>
#include <shell/Shell.hpp>
#include <time/hrt.hpp>
#include <work_queue/Scheduler.hpp>

#include "CommandServer.hpp"
#include "boot.hpp"
#include "ThreadedExecutor.hpp"

namespace rfa
{

namespace
{

struct Options {
	bool daemon{false};
	int instance{0};
	std::string workdir{"."};
	std::optional<std::string> script;
	bool realtime{!build_info::kLockstep};
};

void print_usage()
{
	std::printf("Usage: rfa [-d] [-i INSTANCE] [-w WORKDIR] [-s SCRIPT] [--realtime]\n"
		    "  -d           no interactive prompt (daemon); commands come from rfa-<command> clients\n"
		    "  -i INSTANCE  instance number 0..255 (default 0): several daemons side by side\n"
		    "  -w WORKDIR   working directory, created if missing (parameters, logs)\n"
		    "  -s SCRIPT    startup script (default: ROMFS init.d/rcS)\n"
		    "  --realtime   run work queues on threads and the monotonic clock instead of lockstep\n"
		    "Client: rfa-<command> [--instance N] args...\n");
}

/// 0 ok, 1 help printed, 2 bad arguments.
int parse_options(int argc, char *argv[], Options &options)
{
	for (int i = 1; i < argc; i++) {
		const std::string arg = argv[i];
		const bool has_value = i + 1 < argc;

		if (arg == "-d") {
			options.daemon = true;

		} else if (arg == "-i" && has_value) {
			char *end = nullptr;
			const long value = std::strtol(argv[++i], &end, 10);

			if (*end != '\0' || value < 0 || value > 255) {
				std::fprintf(stderr, "rfa: -i needs an instance number 0..255\n");
				return 2;
			}

			options.instance = static_cast<int>(value);

		} else if (arg == "-w" && has_value) {
			options.workdir = argv[++i];

		} else if (arg == "-s" && has_value) {
			options.script = argv[++i];

		} else if (arg == "--realtime") {
			options.realtime = true;

		} else if (arg == "-h" || arg == "--help") {
			print_usage();
			return 1;

		} else {
			std::fprintf(stderr, "rfa: unknown or incomplete option '%s'\n", arg.c_str());
			print_usage();
			return 2;
		}
	}

	return 0;
}

/// SIGINT/SIGTERM become a shutdown request on a thread of their own (sigwait), so nothing
/// runs in a signal handler. Called before any other thread exists so that all inherit the mask.
void handle_termination_signals(Shell &shell)
{
	static sigset_t signals;
	sigemptyset(&signals);
	sigaddset(&signals, SIGINT);
	sigaddset(&signals, SIGTERM);
	pthread_sigmask(SIG_BLOCK, &signals, nullptr);

	std::thread([&shell] {
		int signal_number = 0;
		sigwait(&signals, &signal_number);
		shell.request_shutdown();
	}).detach();
}

/// Up to the hard limit, which needs no privilege: every connection waiting to send its request
/// holds a descriptor, and the server admits as many as a quarter of the limit (Reception).
void raise_descriptor_limit()
{
	rlimit limit{};

	if (getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < limit.rlim_max) {
		limit.rlim_cur = limit.rlim_max;
		setrlimit(RLIMIT_NOFILE, &limit);
	}
}

void run_prompt(Shell &shell)
{
	FdConsole console(STDOUT_FILENO);
	std::string line;

	while (!shell.shutdown_requested()) {
		std::printf("rfa> ");
		std::fflush(stdout);

		if (!std::getline(std::cin, line)) {
			std::printf("\n");
			shell.request_shutdown();
			break;
		}

		const int status = shell.run_line(line, console);

		if (status != kCommandOk) {
			std::printf("(status %d)\n", status);
		}
	}
}

}  // namespace

std::filesystem::path romfs_root()
{
	std::error_code error;
	const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
	return error ? std::filesystem::path("etc") : exe.parent_path().parent_path() / "etc";
}

void boot_shell(Shell &shell, int instance, bool realtime)
{
	if (!realtime) {
		hrt::enable_lockstep(0);
	}

	publish_parameter_updates();
	register_system_commands(shell);
	register_board_modules(shell.modules());

	ScriptInterpreter &interpreter = shell.interpreter();
	interpreter.set_variable("ROMFS", std::filesystem::absolute(romfs_root()).string());
	interpreter.set_variable("BOARD", build_info::kBoard);
	interpreter.set_variable("INSTANCE", std::to_string(instance));
	interpreter.set_variable("WORKDIR", std::filesystem::current_path().string());

	// RFA_<NAME>=value in the environment becomes script variable NAME (e.g. RFA_SIM_SPEED=0), on
	// SITL only: a vehicle boots from its own ROMFS whatever the environment says.
	FdConsole warnings(STDERR_FILENO);
	import_environment(interpreter, environ, build_info::kLockstep, warnings);
}

int daemon_main(int argc, char *argv[])
{
	Options options;

	if (const int parsed = parse_options(argc, argv, options); parsed != 0) {
		return parsed == 1 ? 0 : 2;
	}

	const std::filesystem::path romfs = std::filesystem::absolute(romfs_root());
	const std::filesystem::path script = options.script ? std::filesystem::absolute(*options.script)
					     : romfs / "init.d" / "rcS";
	std::error_code error;
	std::filesystem::create_directories(options.workdir, error);

	if (error || chdir(options.workdir.c_str()) != 0) {
		std::fprintf(stderr, "ERROR [rfa] cannot use working directory '%s'\n", options.workdir.c_str());
		return 1;
	}

	Shell shell;
	handle_termination_signals(shell);
	raise_descriptor_limit();
	ThreadedExecutor executor(Scheduler::global());

	if (options.realtime) {
		executor.start();
	}

	boot_shell(shell, options.instance, options.realtime);

	CommandServer server(shell);
	std::string server_error;

	if (!server.start(options.instance, server_error)) {
		std::fprintf(stderr, "ERROR [rfa] %s\n", server_error.c_str());
		return 1;
	}

	FdConsole console(STDOUT_FILENO);
	std::printf("INFO  [rfa] %s %s, board %s, %s, instance %d\n", build_info::kVersion, build_info::kGitRevision,
		    build_info::kBoard, options.realtime ? "real time" : "lockstep", options.instance);
	std::fflush(stdout);

	if (shell.run_script(script.string(), console) != kCommandOk) {
		std::fprintf(stderr, "ERROR [rfa] startup script %s failed\n", script.c_str());
		server.stop();
		shell.modules().stop_all();
		return 1;
	}

	if (!shell.shutdown_requested()) {
		std::printf("INFO  [rfa] ready, commands on %s\n", server.path().c_str());
		std::fflush(stdout);
	}

	if (!options.daemon && isatty(STDIN_FILENO)) {
		run_prompt(shell);
	}

	shell.wait_for_shutdown();
	server.stop();
	shell.modules().stop_all();
	executor.stop();
	std::printf("INFO  [rfa] exit\n");
	return 0;
}

}  // namespace rfa
