// SPDX-License-Identifier: MIT
// rfa_plant_replay: the plant alone, driven by a CSV of timed rotor speed setpoints, for system
// identification and model checks. Writes the true state at 1 kHz.
//
//   rfa_plant_replay [--airframe FILE] [--no-ground] [--no-noise] [--seed N] [--max-time S] [-o OUT.csv] INPUT.csv
//
// INPUT: lines "t,rpm0,rpm1,rpm2,rpm3" (s, rpm; held until the next line; the run ends at the last
// time), an optional header line starting with "t", '#' comments, and failure lines in the
// syntax of the `failure` command ("failure motor off -i 0 -t 2.5"). Times are non-negative and
// increase, up to --max-time (default 600 s); rpm lie in [0, VEH_RPM_MAX]. Any bad line is refused
// with its line number before anything is written. INPUT and the airframe must be regular files
// (INPUT at most 96 bytes per millisecond of --max-time, streamed in two passes); OUT is a regular
// or new file, or "-" for stdout (the default). Exit 0, 2 on a bad command line or input, 1 when
// the output could not be written.
// OUTPUT: t,x,y,z,qw,qx,qy,qz,vx,vy,vz,p,q,r,w0,w1,w2,w3 (world ENU position and velocity,
// body rates, rotor speeds in rpm).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <file/RegularFile.hpp>
#include <param/param.hpp>
#include <plant/Simulation.hpp>

#include "ReplayCsv.hpp"
#include "ReplayFiles.hpp"

#include "../simulator_params.hpp"

namespace
{

struct Row {
	double time_s;
	std::array<double, 4> rpm;
};

int fail(const std::string &message)
{
	std::fprintf(stderr, "rfa_plant_replay: %s\n", message.c_str());
	return 2;
}

std::vector<std::string> split_words(const std::string &line)
{
	std::istringstream words(line);
	std::vector<std::string> out;
	std::string word;

	while (words >> word) {
		out.push_back(word);
	}

	return out;
}

/// Applies an airframe file's `param set-default NAME VALUE` (or `param set`) lines. A regular
/// file of at most kMaxShellFileBytes without NUL bytes, as the shell's scripts.
bool load_airframe(const std::string &path, std::string &error)
{
	std::string content;

	if (!rfa::read_regular_file(path, rfa::kMaxShellFileBytes, content, error)) {
		error = "cannot read airframe " + error;
		return false;
	}

	if (const size_t nul_line = rfa::nul_byte_line(content); nul_line > 0) {
		error = path + ":" + std::to_string(nul_line) + ": contains a NUL byte";
		return false;
	}

	std::istringstream file(content);
	std::string line;
	int number = 0;

	while (std::getline(file, line)) {
		number++;
		const std::vector<std::string> words = split_words(line.substr(0, line.find('#')));

		if (words.empty()) {
			continue;
		}

		if (words.size() != 4 || words[0] != "param" || (words[1] != "set-default" && words[1] != "set")) {
			error = path + ":" + std::to_string(number) + ": only 'param set-default NAME VALUE' lines are understood";
			return false;
		}

		const rfa::ParamResult result = words[1] == "set" ? rfa::param_store().set(words[2], words[3])
						: rfa::param_store().set_default(words[2], words[3]);

		if (!result.ok) {
			error = path + ":" + std::to_string(number) + ": " + result.message;
			return false;
		}
	}

	return true;
}

/// The next setpoint of the second pass; the first pass has checked every line already, so a line
/// that is missing or parses differently now means the file changed under the replay.
bool next_setpoint(rfa::sim::ReplayInput &file, Row &row, bool &changed)
{
	std::string line, error;

	while (file.next(line, error)) {
		const rfa::sim::ReplayLine parsed = rfa::sim::parse_replay_line(line);

		if (parsed.kind == rfa::sim::ReplayLine::Kind::setpoint) {
			row = Row{parsed.time_s, parsed.rpm};
			return true;
		}

		if (parsed.kind == rfa::sim::ReplayLine::Kind::error) {
			break;
		}
	}

	changed = true;
	return false;
}

/// --max-time: a finite plain decimal in (0, kLargestReplayMaxTime_s].
bool parse_max_time(const std::string &text, double &seconds)
{
	double value = 0.0;
	const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);

	if (status != std::errc() || end != text.data() + text.size() || !(value > 0.0)
	    || value > rfa::sim::kLargestReplayMaxTime_s) {
		return false;
	}

	seconds = value;
	return true;
}

}  // namespace

int main(int argc, char *argv[])
{
	std::string airframe, input, output;
	bool ground = true, noise = true;
	long seed = 1;
	double max_time_s = rfa::sim::kDefaultReplayMaxTime_s;

	for (int i = 1; i < argc; i++) {
		const std::string arg = argv[i];

		if (arg == "--airframe" && i + 1 < argc) {
			airframe = argv[++i];

		} else if (arg == "--no-ground") {
			ground = false;

		} else if (arg == "--no-noise") {
			noise = false;

		} else if (arg == "--seed" && i + 1 < argc) {
			char *end = nullptr;
			seed = std::strtol(argv[++i], &end, 10);

			if (*end != '\0' || seed < 0) {
				return fail("--seed needs a non-negative integer");
			}

		} else if (arg == "--max-time" && i + 1 < argc) {
			if (!parse_max_time(argv[++i], max_time_s)) {
				return fail("--max-time needs seconds in (0, " + std::to_string(static_cast<int>(rfa::sim::kLargestReplayMaxTime_s))
					    + "], not '" + argv[i] + "'");
			}

		} else if (arg == "-o" && i + 1 < argc) {
			output = argv[++i];

		} else if (arg == "-h" || arg == "--help") {
			std::printf("Usage: rfa_plant_replay [--airframe FILE] [--no-ground] [--no-noise] [--seed N] [--max-time S] [-o OUT.csv] INPUT.csv\n"
				    "  INPUT: t,rpm0,rpm1,rpm2,rpm3 lines and 'failure ...' lines; times >= 0, increasing, up to\n"
				    "  --max-time (default 600 s); rpm in [0, VEH_RPM_MAX]; output at 1 kHz:\n"
				    "  t,x,y,z,qw,qx,qy,qz,vx,vy,vz,p,q,r,w0,w1,w2,w3\n");
			return 0;

		} else if (!arg.empty() && arg[0] != '-' && input.empty()) {
			input = arg;

		} else {
			return fail("unknown or incomplete option '" + arg + "' (try --help)");
		}
	}

	if (input.empty()) {
		return fail("no input CSV (try --help)");
	}

	std::string error;

	if (!airframe.empty() && !load_airframe(airframe, error)) {
		return fail(error);
	}

	rfa::sim::SimulatorConfig config = rfa::sim::simulator_config_from_params();
	config.seed = static_cast<uint64_t>(seed);
	config.plant.ground = ground;
	config.imu.noise = config.odometry.noise = noise;
	config.lidar_enabled = false;

	if (!noise) {
		config.wind.gust_std_m_s = 0.0;
	}

	if (!config.plant.vehicle.valid(&error)) {
		return fail("airframe: " + error);
	}

	rfa::sim::ReplayInput file;

	if (!file.open(input, rfa::sim::max_replay_csv_bytes(max_time_s), error)) {
		return fail(error);
	}

	// First pass: every line checked before anything is written; only the count and the last time kept.
	rfa::sim::Simulation sim(config);
	const rfa::sim::ReplayLimits limits{config.plant.vehicle.rpm_max, max_time_s};
	std::optional<double> last_time_s;
	size_t setpoints = 0;
	std::string line;

	while (file.next(line, error)) {
		const std::string where = input + ":" + std::to_string(file.line_number()) + ": ";
		const rfa::sim::ReplayLine parsed = rfa::sim::parse_replay_line(line);

		if (parsed.kind == rfa::sim::ReplayLine::Kind::error) {
			return fail(where + parsed.error);
		}

		if (parsed.kind == rfa::sim::ReplayLine::Kind::failure) {
			sim.schedule_failure(parsed.failure);
			continue;
		}

		if (parsed.kind == rfa::sim::ReplayLine::Kind::skip) {
			continue;
		}

		const std::string wrong = rfa::sim::check_setpoint(parsed, last_time_s, limits);

		if (!wrong.empty()) {
			return fail(where + wrong);
		}

		last_time_s = parsed.time_s;
		setpoints++;
	}

	if (!error.empty()) {
		return fail(error);
	}

	if (setpoints == 0) {
		return fail(input + ": no setpoint lines");
	}

	rfa::sim::ReplayOutput out;

	if (!out.open(output.empty() ? "-" : output, error)) {
		return fail("cannot write " + error);
	}

	// Second pass: the setpoints streamed again, two at a time (the one held and the next).
	bool changed = false;
	Row current{}, next{};

	if (!file.rewind(error)) {
		return fail(error);
	}

	size_t streamed = next_setpoint(file, current, changed) ? 1 : 0;
	bool have_next = streamed < setpoints && next_setpoint(file, next, changed);
	sim.reset(rfa::sim::RigidBodyState{}, true);
	const char header[] = "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,p,q,r,w0,w1,w2,w3\n";
	out.write(header, sizeof(header) - 1);
	char buf[512];

	while (sim.time_s() <= *last_time_s + 1e-9 && !out.failed() && !changed) {
		while (have_next && next.time_s <= sim.time_s() + 1e-9) {
			current = next;
			streamed++;
			have_next = streamed < setpoints && next_setpoint(file, next, changed);
		}

		const auto &s = sim.plant().state();
		const int length = std::snprintf(buf, sizeof(buf), "%.3f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.7f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.1f,%.1f,%.1f,%.1f\n",
			      sim.time_s(), s.position_m.x(), s.position_m.y(), s.position_m.z(), s.attitude.w(), s.attitude.x(),
			      s.attitude.y(), s.attitude.z(), s.velocity_m_s.x(), s.velocity_m_s.y(), s.velocity_m_s.z(),
			      s.angular_velocity_rad_s.x(), s.angular_velocity_rad_s.y(), s.angular_velocity_rad_s.z(),
			      sim.plant().motor(0).speed_rpm(), sim.plant().motor(1).speed_rpm(), sim.plant().motor(2).speed_rpm(),
			      sim.plant().motor(3).speed_rpm());
		out.write(buf, static_cast<size_t>(std::clamp(length, 0, static_cast<int>(sizeof(buf) - 1))));
		sim.sensors();
		const auto &rpm = current.time_s <= sim.time_s() + 1e-9 ? current.rpm : std::array<double, 4> {};
		sim.step(rpm);
	}

	if (changed) {
		out.finish(error);
		return fail(input + ": changed while it was replayed");
	}

	// A lost output is a failed run (1), not a bad command line (2).
	if (!out.finish(error)) {
		std::fprintf(stderr, "rfa_plant_replay: %s\n", error.c_str());
		return 1;
	}

	return 0;
}
