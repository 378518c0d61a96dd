// SPDX-License-Identifier: MIT
#include "FailureInjection.hpp"

#include <text/DecimalNumber.hpp>

#include <cmath>
#include <cstdlib>

namespace rfa::sim
{

namespace
{

bool parse_number(const std::string &text, double &out)
{
	return parse_decimal(text, out);
}

const char *unit_name(FailureRequest::Unit unit)
{
	return unit == FailureRequest::Unit::motor ? "motor" : "propeller";
}

const char *type_name(FailureRequest::Type type)
{
	switch (type) {
	case FailureRequest::Type::ok: return "ok";

	case FailureRequest::Type::off: return "off";

	case FailureRequest::Type::freewheel: return "freewheel";

	case FailureRequest::Type::jam: return "jam";

	case FailureRequest::Type::partial: return "partial";
	}

	return "?";
}

}  // namespace

std::string FailureRequest::check() const
{
	using T = Type;

	if (rotor < 0 || rotor > 3) {
		return "rotor index (-i) must be 0..3";
	}

	if (unit == Unit::motor && type == T::partial) {
		return "motor failures are ok, off, freewheel or jam";
	}

	if (unit == Unit::propeller && (type == T::freewheel || type == T::jam)) {
		return "propeller failures are ok, off or partial";
	}

	if (type == T::jam && !(duration_s > 0.0 && duration_s <= 60.0)) {
		return "a jam needs a duration -d in (0, 60] s";
	}

	if (type == T::partial && !(thrust_loss > 0.0 && thrust_loss < 1.0)) {
		return "a partial loss needs a fraction -p in (0, 1)";
	}

	if (std::isnan(at_time_s) || at_time_s > kMaxScheduleTime_s) {
		return "a scheduled time -t must be in [0, 1e6] s of simulation time";
	}

	return {};
}

std::string FailureRequest::describe() const
{
	std::string text = std::string(unit_name(unit)) + " " + type_name(type) + " rotor " + std::to_string(rotor);

	if (type == Type::jam) {
		text += " for " + std::to_string(duration_s) + " s";
	}

	if (type == Type::partial) {
		text += " loss " + std::to_string(thrust_loss);
	}

	if (at_time_s >= 0.0) {
		text += " at t = " + std::to_string(at_time_s) + " s";
	}

	return text;
}

FailureParse parse_failure_args(const std::vector<std::string> &args)
{
	FailureParse result;

	if (args.size() < 2) {
		result.error = "usage: failure <motor|propeller> <ok|off|freewheel|jam|partial> -i ROTOR [-d S] [-p F] [-t S]";
		return result;
	}

	FailureRequest &r = result.request;

	if (args[0] == "motor") {
		r.unit = FailureRequest::Unit::motor;

	} else if (args[0] == "propeller") {
		r.unit = FailureRequest::Unit::propeller;

	} else {
		result.error = "unknown unit '" + args[0] + "' (motor, propeller)";
		return result;
	}

	const std::pair<const char *, FailureRequest::Type> types[] = {
		{"ok", FailureRequest::Type::ok}, {"off", FailureRequest::Type::off},
		{"freewheel", FailureRequest::Type::freewheel}, {"jam", FailureRequest::Type::jam},
		{"partial", FailureRequest::Type::partial},
	};
	bool known_type = false;

	for (const auto &[name, type] : types) {
		if (args[1] == name) {
			r.type = type;
			known_type = true;
		}
	}

	if (!known_type) {
		result.error = "unknown failure type '" + args[1] + "' (ok, off, freewheel, jam, partial)";
		return result;
	}

	for (size_t i = 2; i < args.size(); i += 2) {
		double value = 0.0;

		if (i + 1 >= args.size() || !parse_number(args[i + 1], value)) {
			result.error = "option '" + args[i] + "' needs a number";
			return result;
		}

		if (args[i] == "-i" && value == std::floor(value)) {
			// Only a value an int holds is converted; any other is no rotor, which check() names.
			r.rotor = std::abs(value) <= 1e6 ? static_cast<int>(value) : -1;

		} else if (args[i] == "-d") {
			r.duration_s = value;

		} else if (args[i] == "-p") {
			r.thrust_loss = value;

		} else if (args[i] == "-t") {
			if (!(value >= 0.0 && value <= FailureRequest::kMaxScheduleTime_s)) {
				result.error = "-t " + args[i + 1] + " is outside [0, 1e6] s of simulation time";
				return result;
			}

			r.at_time_s = value;

		} else {
			result.error = "bad option '" + args[i] + " " + args[i + 1] + "'";
			return result;
		}
	}

	result.error = r.check();
	result.ok = result.error.empty();
	return result;
}

void apply_failure(const FailureRequest &request, QuadrotorPlant &plant)
{
	Motor &motor = plant.motor(request.rotor);
	using T = FailureRequest::Type;

	if (request.type == T::ok) {
		motor.repair();
		return;
	}

	if (request.unit == FailureRequest::Unit::propeller) {
		if (request.type == T::off) {
			motor.remove_propeller();

		} else {
			motor.damage_propeller(request.thrust_loss);
		}

		return;
	}

	switch (request.type) {
	case T::off: motor.fail_motor(MotorFailure::stop); break;

	case T::freewheel: motor.fail_motor(MotorFailure::freewheel); break;

	case T::jam: motor.fail_motor(MotorFailure::jam, request.duration_s); break;

	default: break;
	}
}

}  // namespace rfa::sim
