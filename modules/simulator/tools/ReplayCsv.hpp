// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <optional>
#include <string>

#include <plant/FailureInjection.hpp>

namespace rfa::sim
{

/// One line of a plant replay CSV: "t,rpm0,rpm1,rpm2,rpm3" (s, rpm), a header line starting with
/// "t", a `failure ...` line, blank or a '#' comment.
struct ReplayLine {
	enum class Kind { skip, setpoint, failure, error };

	Kind kind{Kind::skip};
	double time_s{0.0};
	std::array<double, 4> rpm{};
	FailureRequest failure{};
	std::string error{};  ///< what is wrong, without the FILE:LINE prefix
};

/// Parses one line; a setpoint has exactly five finite plain decimal numbers (blanks around them
/// allowed; no hex, "inf", "nan" or embedded NUL). Ranges and the order of times are for
/// check_setpoint(), which sees every line.
ReplayLine parse_replay_line(const std::string &line);

inline constexpr double kDefaultReplayMaxTime_s = 600.0;
/// --max-time above this is a typing error: a day at 1 kHz is already ~13 GB of CSV.
inline constexpr double kLargestReplayMaxTime_s = 86400.0;

/// What a replay may ask of the plant.
struct ReplayLimits {
	double rpm_max{25000.0};                       ///< the airframe's maximum rotor speed [rpm]
	double max_time_s{kDefaultReplayMaxTime_s};    ///< the last setpoint time allowed (--max-time) [s]
};

/// A setpoint against the limits and the previous setpoint's time: empty when it is fine,
/// otherwise what is wrong (value and allowed range), without the FILE:LINE prefix.
std::string check_setpoint(const ReplayLine &setpoint, std::optional<double> previous_time_s, const ReplayLimits &limits);

}  // namespace rfa::sim
