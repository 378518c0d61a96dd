// SPDX-License-Identifier: MIT
#include "ScenarioOptions.hpp"

#include <cstdlib>

namespace rfa::scenario
{

bool parse_scenario_options(int argc, const char *const *argv, ScenarioOptions &options, std::string &error)
{
	error.clear();

	for (int i = 1; i < argc; i++) {
		const std::string arg = argv[i];

		if (arg == "--seed" && i + 1 < argc) {
			char *end = nullptr;
			options.seed = std::strtol(argv[++i], &end, 10);

			if (*end != '\0' || options.seed < 0 || options.seed > 2147483647) {
				error = "rfa scenario: --seed needs an integer 0..2147483647\n";
				return false;
			}

		} else if (arg == "--set" && i + 1 < argc) {
			const std::string pair = argv[++i];
			const size_t equals = pair.find('=');

			if (equals == std::string::npos || equals == 0) {
				error = "rfa scenario: --set needs NAME=VALUE, not '" + pair + "'\n";
				return false;
			}

			options.settings.emplace_back(pair.substr(0, equals), pair.substr(equals + 1));

		} else if (arg == "--json" && i + 1 < argc) {
			options.json_path = argv[++i];

		} else if (arg == "--log-dir" && i + 1 < argc) {
			options.log_dir = argv[++i];

		} else if (!arg.empty() && arg[0] != '-' && options.file.empty()) {
			options.file = arg;

		} else {
			return false;
		}
	}

	return !options.file.empty();
}

}  // namespace rfa::scenario
