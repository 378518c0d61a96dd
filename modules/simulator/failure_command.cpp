// SPDX-License-Identifier: MIT
// `failure <unit> <type> -i ROTOR [-d S] [-p F] [-t S]` (PX4 syntax): checked here, sent as
// vehicle_command INJECT_FAILURE, acknowledged by the simulator.
#include <param/param.hpp>
#include <shell/CommandRegistry.hpp>
#include <shell/VehicleCommandClient.hpp>
#include <time/hrt.hpp>

#include <plant/FailureInjection.hpp>

namespace rfa::sim
{

namespace
{

int usage(Console &console, int status)
{
	console.print("Usage: failure <unit> <type> -i ROTOR [-d SECONDS] [-p FRACTION] [-t SIM_TIME]\n"
		      "  failure motor off -i 0            ESC stops and brakes rotor 0\n"
		      "  failure motor freewheel -i 3      drive lost, rotor 3 coasts down\n"
		      "  failure motor jam -i 0 -d 0.3     rotor 0 blocked for 0.3 s\n"
		      "  failure propeller off -i 2        propeller 2 gone\n"
		      "  failure propeller partial -i 1 -p 0.4   40 %% of propeller 1's thrust lost\n"
		      "  failure motor ok -i 0             repair\n"
		      "  -t SIM_TIME schedules the failure at that simulation time [s]\n"
		      "Needs SYS_FAILURE_EN = 1 (SITL only).\n");
	return status;
}

int failure_command(const CommandArgs &args, Console &console)
{
	if (args.size() < 2 || args[1] == "help" || args[1] == "-h") {
		return usage(console, args.size() < 2 ? kCommandUsage : kCommandOk);
	}

	const FailureParse parsed = parse_failure_args(CommandArgs(args.begin() + 1, args.end()));

	if (!parsed.ok) {
		console.error("[failure] %s", parsed.error.c_str());
		return kCommandUsage;
	}

	if (param_get<params::ParamId::SYS_FAILURE_EN>() == 0) {
		console.error("[failure] failure injection is disabled; enable it with 'param set SYS_FAILURE_EN 1'");
		return kCommandFailed;
	}

	const FailureRequest &r = parsed.request;
	const double now_s = hrt_absolute_time() * 1e-6;

	if (r.at_time_s >= 0.0 && r.at_time_s < now_s) {
		// A past instant would fire at once: say so rather than inject now what was meant for then.
		console.error("[failure] -t %.3f s is in the past (simulation time now %.3f s)", r.at_time_s, now_s);
		return kCommandUsage;
	}

	vehicle_command_s command{};
	command.command = vehicle_command_s::VEHICLE_CMD_INJECT_FAILURE;
	command.param1 = static_cast<float>(r.unit);
	command.param2 = static_cast<float>(r.type);
	command.param3 = static_cast<float>(r.rotor);
	command.param4 = static_cast<float>(r.duration_s);
	command.param7 = static_cast<float>(r.thrust_loss);
	command.param5 = r.at_time_s;
	vehicle_command_ack_s ack{};

	if (send_vehicle_command(command, ack)) {
		if (ack.result == vehicle_command_ack_s::RESULT_ACCEPTED) {
			console.print("failure: %s\n", r.describe().c_str());
			return kCommandOk;
		}

		console.error("[failure] the simulator refused %s", r.describe().c_str());
		return kCommandFailed;
	}

	console.error("[failure] no simulator answered within 2 s (is 'sim' running?)");
	return kCommandFailed;
}

}  // namespace

void register_failure_command(CommandRegistry &commands)
{
	commands.add("failure", "inject a rotor failure into the simulator (SITL)", failure_command);
}

}  // namespace rfa::sim
