// SPDX-License-Identifier: MIT
#include "ScenarioBuiltins.hpp"

#include <functional>
#include <string>

#include <time/TimePump.hpp>

#include <script/CommandSyntax.hpp>

namespace rfa::scenario
{

namespace
{

int boot(ScenarioRun &run, ScriptInterpreter &interpreter, const std::filesystem::path &romfs_root, Console &out)
{
	if (run.booted) {
		out.error("[scenario] boot twice");
		return kCommandUsage;
	}

	const int status = interpreter.run_file((romfs_root / "init.d" / "rcS").string(), out);

	if (status != kCommandOk) {
		return status;
	}

	TimePump inner = current_time_pump();

	if (!inner) {
		out.error("[scenario] the startup script did not start a driven simulator (sim start --driven)");
		return kCommandFailed;
	}

	Observer &observer = run.observer;
	set_time_pump([inner, &observer] {
		inner();
		observer.step();
	});
	run.booted = true;
	return kCommandOk;
}

/// Simulation time only passes once `boot` has started the driven simulator: before it, a command
/// that waits for time or measures the flight would wait forever (or for nothing), a broken scenario.
bool booted_for(const ScenarioRun &run, const std::string &command, Console &out)
{
	if (!run.booted) {
		out.error("[scenario] '%s' before 'boot': boot must come first (no simulation time passes before it)",
			  command.c_str());
	}

	return run.booted;
}

int wait_until(ScenarioRun &run, const CommandArgs &args, Console &out)
{
	WaitUntil wait;
	std::string error;

	if (!parse_wait_until(std::span(args).subspan(1), wait, error)) {
		out.error("[scenario] %s", error.c_str());
		return kCommandUsage;
	}

	if (!booted_for(run, "wait_until", out)) {
		return kCommandUsage;
	}

	Observer &observer = run.observer;
	std::function<bool()> condition;

	if (wait.comparison) {
		condition = [&observer, wait] { double v = 0; observer.quantity(wait.name, v); return holds(v, *wait.comparison, wait.value); };

	} else {
		condition = [&observer, wait] { bool v = false; observer.keyword(wait.name, v); return v; };
	}

	if (!pump_until(condition, static_cast<hrt_abstime>(wait.timeout_s * 1e6))) {
		out.error("[scenario] wait_until timed out after %.1f s", wait.timeout_s);
		run.timed_out = true;
		return kCommandFailed;
	}

	return kCommandOk;
}

int measure(ScenarioRun &run, const CommandArgs &args, Console &out)
{
	if (args.size() < 2 || (args[1] == "start" && args.size() > 3) || (args[1] == "stop" && args.size() != 2)
	    || (args[1] != "start" && args[1] != "stop")) {
		out.error("[scenario] measure start [NAME] | measure stop");
		return kCommandUsage;
	}

	if (!booted_for(run, "measure", out)) {
		return kCommandUsage;
	}

	if (args[1] == "start") {
		run.observer.metrics.start_window(args.size() == 3 ? args[2] : "");

	} else {
		run.observer.metrics.stop_window();
	}

	return kCommandOk;
}

int must_fail(ScenarioRun &run, ScriptInterpreter &interpreter, const CommandArgs &args, Console &out)
{
	if (args.size() < 2) {
		out.error("[scenario] must_fail COMMAND [ARGS...]");
		return kCommandUsage;
	}

	// Before boot every module command is refused for want of the module: that proves nothing.
	if (!booted_for(run, "must_fail", out)) {
		return kCommandUsage;
	}

	const int result = interpreter.run_words(CommandArgs(args.begin() + 1, args.end()), out);

	if (result == kCommandNotFound || result == kCommandUsage) {
		return result;  // a typo is not the refusal we want
	}

	if (result == kCommandOk) {
		out.error("[scenario] '%s' was accepted but must be refused", args[1].c_str());
		return kCommandFailed;
	}

	return kCommandOk;
}

int expect(ScenarioRun &run, const CommandArgs &args, Console &out)
{
	Expectation expectation{};
	std::string error;

	if (!parse_expect(std::span(args).subspan(1), expectation, error)) {
		out.error("[scenario] %s", error.c_str());
		return kCommandUsage;
	}

	run.expectations.push_back(expectation);
	return kCommandOk;
}

}  // namespace

void add_scenario_builtins(Shell &shell, ScenarioRun &run, const std::filesystem::path &romfs_root)
{
	CommandRegistry &commands = shell.commands();
	ScriptInterpreter &interpreter = shell.interpreter();

	commands.add("boot", "scenario: run the startup script", [&run, &interpreter, romfs_root](const CommandArgs &, Console & out) {
		return boot(run, interpreter, romfs_root, out);
	});
	commands.add("wait_until", "scenario: step time until a condition holds", [&run](const CommandArgs & args, Console & out) {
		return wait_until(run, args, out);
	});
	commands.add("measure", "scenario: start or stop the RMSE window", [&run](const CommandArgs & args, Console & out) {
		return measure(run, args, out);
	});
	commands.add("must_fail", "scenario: run a command that has to be refused", [&run, &interpreter](const CommandArgs & args,
	Console & out) {
		return must_fail(run, interpreter, args, out);
	});
	// The shell's `sleep` would wait for a clock nobody advances; after boot it is unchanged.
	if (const CommandRegistry::Command *sleep = commands.find("sleep")) {
		commands.replace("sleep", [&run, shell_sleep = sleep->function](const CommandArgs & args, Console & out) {
			return booted_for(run, "sleep", out) ? shell_sleep(args, out) : kCommandUsage;
		});
	}

	commands.add("expect", "scenario: a condition on a metric, checked at the end", [&run](const CommandArgs & args, Console & out) {
		return expect(run, args, out);
	});
}

}  // namespace rfa::scenario
