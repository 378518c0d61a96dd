// SPDX-License-Identifier: MIT
// `rfa scenario FILE [--seed N] [--set NAME=VALUE]... [--json OUT]`: the SITL test scripts.
//
// Boots the SITL board headless with the simulator driven by this thread (lockstep, as fast as the
// CPU allows, no other thread touching the vehicle: the same file and seed give the same run),
// runs FILE, prints a one-line JSON summary and exits 0 (success), 1 (failure) or 2 (bad scenario).
// FILE holds shell commands plus these builtins (see test/sitl/scenarios/README.md):
//   boot                         run ROMFS init.d/rcS (lines before it may set WORLD, parameters)
//   sleep SECONDS                simulation time
//   wait_until CONDITION [--timeout S]   fails the scenario on timeout
//   measure start|stop           the RMSE window
//   expect METRIC OP VALUE       checked at the end (rmse_m < 0.05, crashed == 0, ...)
//   must_fail COMMAND...         the command has to be refused (e.g. arming without odometry)
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <param/param.hpp>
#include <shell/Shell.hpp>
#include <time/TimePump.hpp>
#include <time/perf_counter.hpp>
#include <trajectory/TrajectoryMessage.hpp>
#include <uORB/Subscription.hpp>
#include <uORB/topics/logger_status.hpp>
#include <uORB/topics/rotor_failure_status.hpp>
#include <uORB/topics/simulator_status.hpp>
#include <uORB/topics/trajectory.hpp>
#include <uORB/topics/vehicle_odometry.hpp>
#include <uORB/topics/vehicle_status.hpp>

#include "../boot.hpp"
#include "ScenarioMetrics.hpp"

namespace rfa
{

namespace
{

constexpr int kBadScenario = 2;

struct Expectation {
	std::string metric;
	std::string op;
	double value;
	std::string where;
};

const char *unit_name(uint8_t unit)
{
	return unit == 2 ? "propeller" : "motor";
}

const char *type_name(uint8_t type)
{
	const char *names[] = {"ok", "off", "freewheel", "jam", "partial"};
	return type < 5 ? names[type] : "?";
}

bool compare(double a, const std::string &op, double b)
{
	if (op == "<") { return a < b; }

	if (op == "<=") { return a <= b; }

	if (op == ">") { return a > b; }

	if (op == ">=") { return a >= b; }

	if (op == "==") { return a == b; }

	if (op == "!=") { return a != b; }

	return false;
}

bool valid_op(const std::string &op)
{
	return op == "<" || op == "<=" || op == ">" || op == ">=" || op == "==" || op == "!=";
}

std::string json_escape(const std::string &text)
{
	std::string out;

	for (char c : text) {
		if (c == '"' || c == '\\') {
			out += '\\';
		}

		out += c;
	}

	return out;
}

/// Everything the scenario observes while time steps.
class Observer
{
public:
	void step()
	{
		trajectory_s message{};

		if (_trajectory_sub.update(message)) {
			_have_trajectory = trajectory::from_message(message, _trajectory) || _have_trajectory;
		}

		_vehicle_status_sub.copy(_vehicle_status);
		simulator_status_s status{};

		while (_simulator_sub.update(status)) {
			_simulator = status;

			if (status.failures_injected > _failures_seen) {
				_failures_seen = status.failures_injected;
				metrics.failure({status.last_failure_time_s, unit_name(status.last_failure_unit),
						 type_name(status.last_failure_type), status.last_failure_rotor});
			}

			if (status.contact == simulator_status_s::CONTACT_CRASHED && !metrics.crashed()) {
				metrics.crash(status.crash_reason == simulator_status_s::CRASH_OBSTACLE);
			}
		}

		logger_status_s logger{};

		if (_logger_sub.update(logger)) {
			logger.file[sizeof(logger.file) - 1] = '\0';
			log_file = logger.file;
		}

		rotor_failure_status_s detection{};

		while (_failure_sub.update(detection)) {
			for (int i = 0; i < 4; i++) {
				const bool failed = detection.state[i] == rotor_failure_status_s::STATE_MOTOR_FAILED
						    || detection.state[i] == rotor_failure_status_s::STATE_PROPELLER_FAILED;

				if (failed && (_detected_state[i] != detection.state[i])) {
					// The first report of a rotor counts for the time; a later re-typing counts for the type.
					const bool first = _detected_state[i] == rotor_failure_status_s::STATE_OK;
					_detected_state[i] = detection.state[i];
					metrics.detection({detection.detection_time_us[i] * 1e-6, i, detection.state[i], detection.detector[i]}, first);
				}
			}
		}

		vehicle_odometry_s truth{};

		while (_truth_sub.update(truth)) {
			_truth = truth;
			const Eigen::Vector3d position(truth.position_m[0], truth.position_m[1], truth.position_m[2]);
			const Eigen::Vector3d reference = _have_trajectory ? _trajectory.evaluate(truth.timestamp).position : position;
			const bool landing = _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDING
					     || _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDED;
			metrics.sample(truth.timestamp * 1e-6, position, reference, truth.angular_velocity_rad_s[2], landing);
		}
	}

	/// Value of a named quantity for wait_until; false if the name is unknown.
	bool quantity(const std::string &name, double &value) const
	{
		const vehicle_odometry_s &t = _truth;

		if (name == "time") { value = hrt_absolute_time() * 1e-6; }

		else if (name == "altitude" || name == "z") { value = t.position_m[2]; }

		else if (name == "x") { value = t.position_m[0]; }

		else if (name == "y") { value = t.position_m[1]; }

		else if (name == "speed") { value = std::hypot(t.velocity_m_s[0], t.velocity_m_s[1], t.velocity_m_s[2]); }

		else if (name == "spin") { value = std::abs(t.angular_velocity_rad_s[2]); }

		else if (name == "error") { value = metrics.current_error_m(); }

		else { return false; }

		return true;
	}

	bool keyword(const std::string &name, bool &value) const
	{
		const bool armed = _vehicle_status.arming_state == vehicle_status_s::ARMING_STATE_ARMED;

		if (name == "armed") { value = armed; }

		else if (name == "disarmed") { value = !armed; }

		else if (name == "landed") { value = _vehicle_status.flight_phase == vehicle_status_s::PHASE_LANDED; }

		else if (name == "flying") { value = _vehicle_status.flight_phase == vehicle_status_s::PHASE_FLYING; }

		else if (name == "crashed") { value = metrics.crashed(); }

		else { return false; }

		return true;
	}

	scenario::ScenarioMetrics metrics;
	std::string log_file;

private:
	uORB::Subscription<trajectory_s> _trajectory_sub{topic::trajectory};
	uORB::Subscription<vehicle_status_s> _vehicle_status_sub{topic::vehicle_status};
	uORB::Subscription<simulator_status_s> _simulator_sub{topic::simulator_status};
	uORB::Subscription<vehicle_odometry_s> _truth_sub{topic::vehicle_odometry_groundtruth};
	uORB::Subscription<rotor_failure_status_s> _failure_sub{topic::rotor_failure_status};
	uORB::Subscription<logger_status_s> _logger_sub{topic::logger_status};
	std::array<uint8_t, 4> _detected_state{};
	trajectory::PolynomialTrajectory _trajectory{};
	bool _have_trajectory{false};
	vehicle_status_s _vehicle_status{};
	simulator_status_s _simulator{};
	vehicle_odometry_s _truth{};
	uint32_t _failures_seen{0};
};

int usage()
{
	std::fprintf(stderr, "Usage: rfa scenario FILE [--seed N] [--set NAME=VALUE]... [--json OUT] [--log-dir DIR]\n");
	return kBadScenario;
}

}  // namespace

int scenario_main(int argc, char *argv[])
{
	std::string file, json_path, log_dir;
	long seed = 1;
	std::vector<std::pair<std::string, std::string>> settings;

	for (int i = 1; i < argc; i++) {
		const std::string arg = argv[i];

		if (arg == "--seed" && i + 1 < argc) {
			char *end = nullptr;
			seed = std::strtol(argv[++i], &end, 10);

			if (*end != '\0' || seed < 0 || seed > 2147483647) {
				std::fprintf(stderr, "rfa scenario: --seed needs an integer 0..2147483647\n");
				return kBadScenario;
			}

		} else if (arg == "--set" && i + 1 < argc) {
			const std::string pair = argv[++i];
			const size_t equals = pair.find('=');

			if (equals == std::string::npos || equals == 0) {
				std::fprintf(stderr, "rfa scenario: --set needs NAME=VALUE, not '%s'\n", pair.c_str());
				return kBadScenario;
			}

			settings.emplace_back(pair.substr(0, equals), pair.substr(equals + 1));

		} else if (arg == "--json" && i + 1 < argc) {
			json_path = argv[++i];

		} else if (arg == "--log-dir" && i + 1 < argc) {
			log_dir = argv[++i];

		} else if (!arg.empty() && arg[0] != '-' && file.empty()) {
			file = arg;

		} else {
			return usage();
		}
	}

	if (file.empty()) {
		return usage();
	}

	file = std::filesystem::absolute(file).string();

	if (!std::ifstream(file)) {
		std::fprintf(stderr, "rfa scenario: cannot read %s\n", file.c_str());
		return kBadScenario;
	}

	if (!json_path.empty()) {
		json_path = std::filesystem::absolute(json_path).string();
	}

	if (!log_dir.empty()) {
		log_dir = std::filesystem::absolute(log_dir).string();  // the ULog goes there, not into the private directory
	}

	// A private working directory: nothing of an earlier run (saved parameters, logs) leaks in.
	char workdir[] = "/tmp/rfa-scenario-XXXXXX";

	if (mkdtemp(workdir) == nullptr || chdir(workdir) != 0) {
		std::fprintf(stderr, "rfa scenario: cannot make a working directory\n");
		return kBadScenario;
	}

	const uint64_t wall_start_ns = perf_counter_ns();
	Shell shell;
	boot_shell(shell, 0, false);
	FdConsole console(STDERR_FILENO);
	ScriptInterpreter &interpreter = shell.interpreter();
	interpreter.set_variable("SIM_OPTIONS", "--driven");
	interpreter.set_variable("SIM_SPEED", "0");

	if (!log_dir.empty()) {
		interpreter.set_variable("LOG_ROOT", log_dir);
	}

	ParamResult seeded = param_store().set("SIM_SEED", std::to_string(seed));

	for (const auto &[name, value] : settings) {
		const ParamResult result = param_store().set(name, value);

		if (!result.ok || !seeded.ok) {
			std::fprintf(stderr, "rfa scenario: --set %s=%s: %s\n", name.c_str(), value.c_str(), result.message.c_str());
			std::filesystem::remove_all(workdir);
			return kBadScenario;
		}
	}

	Observer observer;
	std::vector<Expectation> expectations;
	bool booted = false;
	bool timed_out = false;
	CommandRegistry &commands = shell.commands();

	commands.add("boot", "scenario: run the startup script", [&](const CommandArgs &, Console & out) {
		if (booted) {
			out.error("[scenario] boot twice");
			return kCommandUsage;
		}

		const int status = interpreter.run_file((romfs_root() / "init.d" / "rcS").string(), out);

		if (status != kCommandOk) {
			return status;
		}

		TimePump inner = current_time_pump();

		if (!inner) {
			out.error("[scenario] the startup script did not start a driven simulator (sim start --driven)");
			return kCommandFailed;
		}

		set_time_pump([inner, &observer] {
			inner();
			observer.step();
		});
		booted = true;
		return kCommandOk;
	});

	commands.add("wait_until", "scenario: step time until a condition holds", [&](const CommandArgs & args, Console & out) {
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

		std::function<bool()> condition;
		double probe = 0.0;
		bool flag = false;

		if (words.size() == 1 && observer.keyword(words[0], flag)) {
			const std::string name = words[0];
			condition = [&observer, name] { bool v = false; observer.keyword(name, v); return v; };

		} else if (words.size() == 3 && observer.quantity(words[0], probe) && valid_op(words[1])) {
			char *end = nullptr;
			const double value = std::strtod(words[2].c_str(), &end);

			if (*end != '\0') {
				out.error("[scenario] wait_until: '%s' is not a number", words[2].c_str());
				return kCommandUsage;
			}

			const std::string name = words[0], op = words[1];
			condition = [&observer, name, op, value] { double v = 0; observer.quantity(name, v); return compare(v, op, value); };

		} else {
			out.error("[scenario] wait_until QUANTITY OP NUMBER | armed | disarmed | landed | flying | crashed [--timeout S]"
				  " (quantities: time altitude x y z speed spin error)");
			return kCommandUsage;
		}

		if (!booted) {
			out.error("[scenario] wait_until before boot");
			return kCommandUsage;
		}

		if (!pump_until(condition, static_cast<hrt_abstime>(timeout_s * 1e6))) {
			out.error("[scenario] wait_until timed out after %.1f s", timeout_s);
			timed_out = true;
			return kCommandFailed;
		}

		return kCommandOk;
	});

	commands.add("measure", "scenario: start or stop the RMSE window", [&](const CommandArgs & args, Console & out) {
		if (args.size() < 2 || (args[1] == "start" && args.size() > 3) || (args[1] == "stop" && args.size() != 2)
		    || (args[1] != "start" && args[1] != "stop")) {
			out.error("[scenario] measure start [NAME] | measure stop");
			return kCommandUsage;
		}

		if (args[1] == "start") {
			observer.metrics.start_window(args.size() == 3 ? args[2] : "");

		} else {
			observer.metrics.stop_window();
		}

		return kCommandOk;
	});

	commands.add("must_fail", "scenario: run a command that has to be refused", [&](const CommandArgs & args, Console & out) {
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
	});

	static const std::vector<std::string> kMetrics = {"rmse_m", "max_error_m", "min_altitude_m", "max_spin_rad_s", "crashed",
							   "collided", "failures", "max_error_after_failure_m", "fdd_time_s", "detected_rotor",
							   "detected_state", "false_alarms"
							  };

	commands.add("expect", "scenario: a condition on a metric, checked at the end", [&](const CommandArgs & args, Console & out) {
		char *end = nullptr;
		const double value = args.size() == 4 ? std::strtod(args[3].c_str(), &end) : 0.0;

		if (args.size() != 4 || std::find(kMetrics.begin(), kMetrics.end(), args[1]) == kMetrics.end() || !valid_op(args[2])
		    || *end != '\0') {
			out.error("[scenario] expect METRIC OP NUMBER (metrics: rmse_m max_error_m min_altitude_m max_spin_rad_s"
				  " crashed collided failures max_error_after_failure_m fdd_time_s detected_rotor detected_state"
				  " false_alarms)");
			return kCommandUsage;
		}

		expectations.push_back({args[1], args[2], value, ""});
		return kCommandOk;
	});

	const int status = interpreter.run_file(file, console);
	observer.metrics.stop_window();
	const bool bad = status == kCommandUsage || status == kCommandNotFound;
	const scenario::ScenarioMetrics &m = observer.metrics;

	auto metric = [&](const std::string &name) {
		if (name == "rmse_m") { return m.rmse_m(); }

		if (name == "max_error_m") { return m.max_error_m(); }

		if (name == "min_altitude_m") { return m.min_altitude_m(); }

		if (name == "max_spin_rad_s") { return m.max_spin_rad_s(); }

		if (name == "crashed") { return m.crashed() ? 1.0 : 0.0; }

		if (name == "collided") { return m.collided() ? 1.0 : 0.0; }

		if (name == "failures") { return static_cast<double>(m.failures().size()); }

		if (name == "fdd_time_s") { return m.fdd_time_s(); }

		if (name == "detected_rotor") { return m.detections().empty() ? -1.0 : m.detections().front().rotor; }

		if (name == "detected_state") { return m.detections().empty() ? 0.0 : m.detections().front().state; }

		if (name == "false_alarms") { return static_cast<double>(m.false_alarms()); }

		return m.max_error_after_settle_m();
	};

	std::string unmet;

	for (const Expectation &e : expectations) {
		if (!compare(metric(e.metric), e.op, e.value)) {
			char text[160];
			std::snprintf(text, sizeof(text), "%s%s %s %g (is %.4g)", unmet.empty() ? "" : "; ", e.metric.c_str(), e.op.c_str(),
				      e.value, metric(e.metric));
			unmet += text;
		}
	}

	const bool success = !bad && status == kCommandOk && m.success() && unmet.empty() && !timed_out;
	const double sim_time_s = hrt_absolute_time() * 1e-6;
	const double wall_time_s = (perf_counter_ns() - wall_start_ns) * 1e-9;
	std::string failures;

	for (const scenario::FailureRecord &f : m.failures()) {
		char text[160];
		std::snprintf(text, sizeof(text), "%s{\"time_s\":%.3f,\"unit\":\"%s\",\"type\":\"%s\",\"rotor\":%d}", failures.empty() ? "" : ",",
			      f.time_s, f.unit.c_str(), f.type.c_str(), f.rotor);
		failures += text;
	}

	std::string windows;

	for (const auto &w : m.windows()) {
		char text[200];
		std::snprintf(text, sizeof(text), "%s\"%s\":{\"rmse_m\":%.4f,\"max_error_m\":%.4f}", windows.empty() ? "" : ",",
			      json_escape(w.name).c_str(), w.rmse_m, w.max_error_m);
		windows += text;
	}

	std::string fdd = "null";

	if (!m.detections().empty()) {
		const scenario::DetectionRecord &d = m.detections().front();
		const char *states[] = {"ok", "motor", "propeller", "degraded", "esc_offline"};
		const char *detectors[] = {"none", "motor_index", "propeller_observer", "takeoff", "oracle", "motor_response",
					   "fixed_time_observer"};
		char text[320];
		std::snprintf(text, sizeof(text), "{\"detection_time_s\":%.3f,\"rotor\":%d,\"type\":\"%s\",\"detector\":\"%s\"}",
			      d.time_s, d.rotor, states[std::min<int>(d.state, 4)], detectors[std::min<int>(d.detector, 6)]);
		fdd = text;
	}

	char fdd_time[32] = "null";

	if (std::isfinite(m.fdd_time_s())) {
		std::snprintf(fdd_time, sizeof(fdd_time), "%.3f", m.fdd_time_s());
	}

	// The ULog path only when it outlives the run (the private working directory goes).
	const std::string log_path = !log_dir.empty() && !observer.log_file.empty() ? "\"" + json_escape(observer.log_file) + "\"" : "null";
	char json[4096];
	std::snprintf(json, sizeof(json),
		      "{\"scenario\":\"%s\",\"seed\":%ld,\"result\":\"%s\",\"crashed\":%s,\"collided\":%s,\"min_altitude_m\":%.4f,"
		      "\"max_spin_rad_s\":%.3f,\"rmse_m\":%.4f,\"max_error_m\":%.4f,\"max_error_after_failure_m\":%.4f,"
		      "\"sim_time_s\":%.3f,\"wall_time_s\":%.3f,\"realtime_factor\":%.1f,\"failures\":[%s],\"detection\":%s,"
		      "\"fdd_time_s\":%s,\"false_alarms\":%d,\"log\":%s,\"windows\":{%s},"
		      "\"unmet\":\"%s\"}",
		      json_escape(std::filesystem::path(file).filename().string()).c_str(), seed,
		      bad ? "bad_scenario" : (success ? "success" : "failure"), m.crashed() ? "true" : "false",
		      m.collided() ? "true" : "false", std::isfinite(m.min_altitude_m()) ? m.min_altitude_m() : 0.0, m.max_spin_rad_s(),
		      m.rmse_m(), m.max_error_m(), m.max_error_after_settle_m(), sim_time_s, wall_time_s,
		      wall_time_s > 0 ? sim_time_s / wall_time_s : 0.0, failures.c_str(), fdd.c_str(), fdd_time, m.false_alarms(),
		      log_path.c_str(), windows.c_str(), json_escape(unmet).c_str());
	std::printf("%s\n", json);

	if (!json_path.empty()) {
		std::ofstream(json_path) << json << '\n';
	}

	shell.modules().stop_all();
	set_time_pump({});
	std::filesystem::remove_all(workdir);
	return bad ? kBadScenario : (success ? 0 : 1);
}

}  // namespace rfa
