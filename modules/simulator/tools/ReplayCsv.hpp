// SPDX-License-Identifier: MIT
#pragma once

#include <array>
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

/// Parses one line; a setpoint has exactly five finite numbers. Whether times increase is for the
/// caller, who sees every line.
ReplayLine parse_replay_line(const std::string &line);

}  // namespace rfa::sim
