// SPDX-License-Identifier: MIT
#include "ScenarioBuiltins.hpp"

#include <cstdlib>
#include <functional>
#include <string>

#include <time/TimePump.hpp>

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

int wait_until(ScenarioRun &run, const CommandArgs &args, Console &out)
{
	double timeout_s = 60.0;
	std::vector<std::string> words(args.begin() + 1, args.end());

	if (words.size() >= 2 && words[words.size() - 2] == "--timeout") {
		char *end = nullptr;
		timeout_s = std::strtod(words.back().c_str(), &end);

		if (*end != '\0' || !(timeout_s > 0)) {
			out.error("[scenario] --timeout needs seconds");
			return kCommandUsage;
		}

		words.resize(words.size() - 2);
	}

	Observer &observer = run.observer;
	std::function<bool()> condition;
	double probe = 0.0;
	bool flag = false;
	const std::optional<Comparison> comparison = words.size() == 3 ? parse_comparison(words[1]) : std::nullopt;

	if (words.size() == 1 && observer.keyword(words[0], flag)) {
		const std::string name = words[0];
		condition = [&observer, name] { bool v = false; observer.keyword(name, v); return v; };

	} else if (words.size() == 3 && observer.quantity(words[0], probe) && comparison) {
		char *end = nullptr;
		const double value = std::strtod(words[2].c_str(), &end);

		if (*end != '\0') {
			out.error("[scenario] wait_until: '%s' is not a number", words[2].c_str());
			return kCommandUsage;
		}

		const std::string name = words[0];
		const Comparison op = *comparison;
		condition = [&observer, name, op, value] { double v = 0; observer.quantity(name, v); return holds(v, op, value); };

	} else {
		out.error("[scenario] wait_until QUANTITY OP NUMBER | armed | disarmed | landed | flying | crashed [--timeout S]"
			  " (quantities: time altitude x y z speed spin error)");
		return kCommandUsage;
	}

	if (!run.booted) {
		out.error("[scenario] wait_until before boot");
		return kCommandUsage;
	}

	if (!pump_until(condition, static_cast<hrt_abstime>(timeout_s * 1e6))) {
		out.error("[scenario] wait_until timed out after %.1f s", timeout_s);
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

	if (args[1] == "start") {
		run.observer.metrics.start_window(args.size() == 3 ? args[2] : "");

	} else {
		run.observer.metrics.stop_window();
	}

	return kCommandOk;
}

int must_fail(ScriptInterpreter &interpreter, const CommandArgs &args, Console &out)
{
	if (args.size() < 2) {
		out.error("[scenario] must_fail COMMAND [ARGS...]");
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
	const std::string names = metric_names();

	if (args.size() == 4 && find_metric(args[1]) == nullptr) {
		out.error("[scenario] expect: unknown metric '%s' (metrics: %s)", args[1].c_str(), names.c_str());
		return kCommandUsage;
	}

	char *end = nullptr;
	const double value = args.size() == 4 ? std::strtod(args[3].c_str(), &end) : 0.0;
	const std::optional<Comparison> comparison = args.size() == 4 ? parse_comparison(args[2]) : std::nullopt;

	if (args.size() != 4 || !comparison || *end != '\0') {
		out.error("[scenario] expect METRIC OP NUMBER (metrics: %s)", names.c_str());
		return kCommandUsage;
	}

	run.expectations.push_back({find_metric(args[1]), *comparison, value});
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
	commands.add("must_fail", "scenario: run a command that has to be refused", [&interpreter](const CommandArgs & args,
	Console & out) {
		return must_fail(interpreter, args, out);
	});
	commands.add("expect", "scenario: a condition on a metric, checked at the end", [&run](const CommandArgs & args, Console & out) {
		return expect(run, args, out);
	});
}

}  // namespace rfa::scenario
