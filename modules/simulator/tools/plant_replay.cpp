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
// with its line number before anything is written.
// OUTPUT: t,x,y,z,qw,qx,qy,qz,vx,vy,vz,p,q,r,w0,w1,w2,w3 (world ENU position and velocity,
// body rates, rotor speeds in rpm).
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <param/param.hpp>
#include <plant/Simulation.hpp>

#include "ReplayCsv.hpp"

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

/// Applies an airframe file's `param set-default NAME VALUE` (or `param set`) lines.
bool load_airframe(const std::string &path, std::string &error)
{
	std::ifstream file(path);

	if (!file) {
		error = "cannot read airframe " + path;
		return false;
	}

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

	std::ifstream file(input);

	if (!file) {
		return fail("cannot read " + input);
	}

	rfa::sim::Simulation sim(config);
	const rfa::sim::ReplayLimits limits{config.plant.vehicle.rpm_max, max_time_s};
	std::vector<Row> rows;
	std::string line;
	int number = 0;

	while (std::getline(file, line)) {
		number++;
		const std::string where = input + ":" + std::to_string(number) + ": ";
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

		const std::string wrong = rfa::sim::check_setpoint(
			parsed, rows.empty() ? std::nullopt : std::optional<double>(rows.back().time_s), limits);

		if (!wrong.empty()) {
			return fail(where + wrong);
		}

		rows.push_back(Row{parsed.time_s, parsed.rpm});
	}

	if (rows.empty()) {
		return fail(input + ": no setpoint lines");
	}

	std::ofstream out_file;
	std::ostream *out = &std::cout;

	if (!output.empty()) {
		out_file.open(output);

		if (!out_file) {
			return fail("cannot write " + output);
		}

		out = &out_file;
	}

	sim.reset(rfa::sim::RigidBodyState{}, true);
	*out << "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,p,q,r,w0,w1,w2,w3\n";
	size_t current = 0;
	char buf[512];

	while (sim.time_s() <= rows.back().time_s + 1e-9) {
		while (current + 1 < rows.size() && rows[current + 1].time_s <= sim.time_s() + 1e-9) {
			current++;
		}

		const auto &s = sim.plant().state();
		std::snprintf(buf, sizeof(buf), "%.3f,%.6f,%.6f,%.6f,%.7f,%.7f,%.7f,%.7f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.1f,%.1f,%.1f,%.1f\n",
			      sim.time_s(), s.position_m.x(), s.position_m.y(), s.position_m.z(), s.attitude.w(), s.attitude.x(),
			      s.attitude.y(), s.attitude.z(), s.velocity_m_s.x(), s.velocity_m_s.y(), s.velocity_m_s.z(),
			      s.angular_velocity_rad_s.x(), s.angular_velocity_rad_s.y(), s.angular_velocity_rad_s.z(),
			      sim.plant().motor(0).speed_rpm(), sim.plant().motor(1).speed_rpm(), sim.plant().motor(2).speed_rpm(),
			      sim.plant().motor(3).speed_rpm());
		*out << buf;
		sim.sensors();
		const auto &rpm = rows[current].time_s <= sim.time_s() + 1e-9 ? rows[current].rpm : std::array<double, 4> {};
		sim.step(rpm);
	}

	return 0;
}
