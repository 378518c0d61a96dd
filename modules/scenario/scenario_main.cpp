// SPDX-License-Identifier: MIT
// `rfa scenario FILE [--seed N] [--set NAME=VALUE]... [--json OUT] [--log-dir DIR]`: the SITL test scripts.
//
// Boots the SITL board headless with the simulator driven by this thread (lockstep, as fast as the
// CPU allows, no other thread touching the vehicle: the same file and seed give the same run),
// runs FILE, prints a one-line JSON summary and exits 0 (success), 1 (failure) or 2 (bad scenario).
// FILE holds shell commands plus the builtins of ScenarioBuiltins (see test/sitl/scenarios/README.md).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <file/RegularFile.hpp>
#include <module/ModuleRegistry.hpp>
#include <param/param.hpp>
#include <shell/Shell.hpp>
#include <time/TimePump.hpp>
#include <time/perf_counter.hpp>

#include <options/ScenarioOptions.hpp>
#include <report/ScenarioSummary.hpp>

#include "ScenarioBuiltins.hpp"

namespace rfa::scenario
{

namespace
{

constexpr int kBadScenario = 2;

/// A scenario file is a regular file of at most kMaxShellFileBytes (not /dev/zero, a FIFO or a
/// directory: those would never end or block) with at least one command, not only comments.
bool check_scenario_file(const std::string &file, std::string &error)
{
	std::error_code code;

	if (std::filesystem::is_directory(file, code)) {
		error = file + " is a directory, not a scenario file";
		return false;
	}

	std::string content;

	if (!read_regular_file(file, kMaxShellFileBytes, content, error)) {
		error = "cannot read scenario " + error;
		return false;
	}

	std::istringstream in(content);

	for (std::string line; std::getline(in, line);) {
		const size_t first = line.find_first_not_of(" \t\r");

		if (first != std::string::npos && line[first] != '#') {
			return true;
		}
	}

	error = file + " has no commands";
	return false;
}

int scenario_main(int argc, char **argv, const ProgramServices &services)
{
	ScenarioOptions options;
	std::string error;

	if (!parse_scenario_options(argc, argv, options, error)) {
		std::fputs(error.empty() ? kScenarioUsage : error.c_str(), stderr);
		return kBadScenario;
	}

	const std::string file = std::filesystem::absolute(options.file).string();

	if (!check_scenario_file(file, error)) {
		std::fprintf(stderr, "rfa scenario: %s\n", error.c_str());
		return kBadScenario;
	}

	const std::string json_path = options.json_path.empty() ? "" : std::filesystem::absolute(options.json_path).string();
	// Opened now: a summary that cannot be written is found before the flight, not after it.
	std::ofstream json_file;

	if (!json_path.empty()) {
		json_file.open(json_path);

		if (!json_file) {
			std::fprintf(stderr, "rfa scenario: cannot write --json %s: %s\n", json_path.c_str(), std::strerror(errno));
			return kBadScenario;
		}
	}

	// The ULog goes there, not into the private directory.
	const std::string log_dir = options.log_dir.empty() ? "" : std::filesystem::absolute(options.log_dir).string();

	// A private working directory: nothing of an earlier run (saved parameters, logs) leaks in.
	char workdir[] = "/tmp/rfa-scenario-XXXXXX";

	if (mkdtemp(workdir) == nullptr || chdir(workdir) != 0) {
		std::fprintf(stderr, "rfa scenario: cannot make a working directory\n");
		return kBadScenario;
	}

	const uint64_t wall_start_ns = perf_counter_ns();
	Shell shell;
	services.boot_shell(shell, 0, false);
	FdConsole console(STDERR_FILENO);
	ScriptInterpreter &interpreter = shell.interpreter();
	interpreter.set_variable("SIM_OPTIONS", "--driven");
	interpreter.set_variable("SIM_SPEED", "0");
	// Files a scenario brings along (a mission's waypoints) are named from its own folder.
	interpreter.set_variable("SCENARIO_DIR", std::filesystem::path(file).parent_path().string());

	if (!log_dir.empty()) {
		interpreter.set_variable("LOG_ROOT", log_dir);
	}

	ParamResult seeded = param_store().set("SIM_SEED", std::to_string(options.seed));

	for (const auto &[name, value] : options.settings) {
		const ParamResult result = param_store().set(name, value);

		if (!result.ok || !seeded.ok) {
			std::fprintf(stderr, "rfa scenario: --set %s=%s: %s\n", name.c_str(), value.c_str(), result.message.c_str());
			std::filesystem::remove_all(workdir);
			return kBadScenario;
		}
	}

	ScenarioRun run;
	add_scenario_builtins(shell, run, services.romfs_root);

	const int status = interpreter.run_file(file, console);
	ScenarioMetrics &metrics = run.observer.metrics;
	metrics.stop_window();

	if (status == kCommandOk && !run.booted) {
		console.error("[scenario] %s: ended without 'boot': nothing flew", file.c_str());
	}

	const bool bad = status == kCommandUsage || status == kCommandNotFound || (status == kCommandOk && !run.booted);

	RunInfo info;
	info.unmet = unmet_expectations(run.expectations, metrics);
	const bool success = !bad && status == kCommandOk && metrics.success() && info.unmet.empty() && !run.timed_out;
	info.scenario = std::filesystem::path(file).filename().string();
	info.seed = options.seed;
	info.result = bad ? "bad_scenario" : (success ? "success" : "failure");
	info.sim_time_s = hrt_absolute_time() * 1e-6;
	info.wall_time_s = (perf_counter_ns() - wall_start_ns) * 1e-9;

	// The ULog path only when it outlives the run (the private working directory goes).
	if (!log_dir.empty()) {
		info.log_file = run.observer.log_file;
	}

	info.log_error = run.observer.log_error;

	if (!info.log_error.empty()) {
		std::fprintf(stderr, "rfa scenario: %s\n", info.log_error.c_str());
	}

	const std::string json = summary_json(info, metrics);
	std::printf("%s\n", json.c_str());
	bool json_written = true;

	if (json_file.is_open()) {
		json_file << json << '\n';
		json_file.close();
		json_written = static_cast<bool>(json_file);

		if (!json_written) {
			std::fprintf(stderr, "rfa scenario: writing --json %s failed\n", json_path.c_str());
		}
	}

	shell.modules().stop_all();
	set_time_pump({});
	std::filesystem::remove_all(workdir);
	return bad || !json_written ? kBadScenario : (success ? 0 : 1);
}

}  // namespace

}  // namespace rfa::scenario

namespace rfa
{

void rfa_register_scenario(ModuleRegistry &registry)
{
	registry.add_program({"scenario", "run a SITL scenario file in lockstep and print its JSON summary",
			      scenario::scenario_main});
}

}  // namespace rfa
