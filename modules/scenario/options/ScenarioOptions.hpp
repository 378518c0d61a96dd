// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rfa::scenario
{

inline constexpr const char *kScenarioUsage =
	"Usage: rfa scenario FILE [--seed N] [--set NAME=VALUE]... [--json OUT] [--log-dir DIR]\n";

/// The command line of `rfa scenario`, as given (paths not yet made absolute).
struct ScenarioOptions {
	std::string file;
	long seed{1};                                                  ///< becomes SIM_SEED
	std::vector<std::pair<std::string, std::string>> settings;     ///< --set NAME=VALUE, in order
	std::string json_path;                                         ///< empty: no file
	std::string log_dir;                                           ///< empty: the log goes with the private directory
};

/// Parses argv[1..argc). False on a bad command line: `error` then holds the message to print,
/// or stays empty when the usage line is the answer.
bool parse_scenario_options(int argc, const char *const *argv, ScenarioOptions &options, std::string &error);

}  // namespace rfa::scenario
