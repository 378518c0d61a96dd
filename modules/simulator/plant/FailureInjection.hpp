// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "QuadrotorPlant.hpp"

namespace rfa::sim
{

/// One failure to inject, in the terms of `failure <unit> <type> -i ROTOR [-d S] [-p F] [-t S]`.
struct FailureRequest {
	enum class Unit { motor = 1, propeller = 2 };
	enum class Type { ok = 0, off = 1, freewheel = 2, jam = 3, partial = 4 };

	Unit unit{Unit::motor};
	Type type{Type::off};
	int rotor{-1};
	double duration_s{0.0};     ///< jam only
	double thrust_loss{0.0};    ///< partial only, in (0, 1)
	double at_time_s{-1.0};     ///< sim time to inject at; negative: now
	static constexpr double kMaxScheduleTime_s = 1e6;  ///< latest -t, as the runner's longest --timeout

	/// Empty if the request is complete and consistent, else what is wrong.
	std::string check() const;
	std::string describe() const;
};

struct FailureParse {
	bool ok{false};
	FailureRequest request{};
	std::string error{};
};

/// Parses the words after `failure`. Rejects unknown units, types, options, missing or
/// out-of-range values; a rejected command describes the problem and injects nothing.
FailureParse parse_failure_args(const std::vector<std::string> &args);

/// Applies a checked request to the plant now.
void apply_failure(const FailureRequest &request, QuadrotorPlant &plant);

}  // namespace rfa::sim
