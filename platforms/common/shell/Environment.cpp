// SPDX-License-Identifier: MIT
#include "Environment.hpp"

#include <string>

namespace rfa
{

int import_environment(ScriptInterpreter &interpreter, char **environment, bool honoured, Console &console)
{
	int imported = 0;

	for (char **entry = environment; *entry != nullptr; entry++) {
		const std::string text = *entry;
		const size_t equals = text.find('=');

		if (text.rfind("RFA_", 0) != 0 || equals == std::string::npos || equals <= 4) {
			continue;
		}

		const std::string name = text.substr(4, equals - 4);

		// What the daemon itself knows (the tree it boots from, its board, instance and working
		// directory) the environment never changes: RFA_BOARD would run another board's rc files.
		if (name == "ROMFS" || name == "BOARD" || name == "INSTANCE" || name == "WORKDIR") {
			console.print("WARN  [rfa] ignoring RFA_%s from the environment: the daemon sets %s itself\n", name.c_str(),
				      name.c_str());
			continue;
		}

		if (!honoured) {
			console.print("WARN  [rfa] ignoring RFA_%s from the environment: only the SITL board takes RFA_ variables\n",
				      printable(name).c_str());
			continue;
		}

		interpreter.set_variable(name, text.substr(equals + 1));
		imported++;
	}

	return imported;
}

}  // namespace rfa
