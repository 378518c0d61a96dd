// SPDX-License-Identifier: MIT
// `rfa` is the daemon; the same binary called as `rfa-<command>` is a client of it.
#include <cstring>
#include <string>

#include "client.hpp"
#include "boot.hpp"
#include "daemon.hpp"

int main(int argc, char *argv[])
{
	const char *slash = std::strrchr(argv[0], '/');
	const std::string name = slash != nullptr ? slash + 1 : argv[0];

	if (name.rfind("rfa-", 0) == 0 && name.size() > 4) {
		return rfa::client_main(name.substr(4), argc, argv);
	}

	if (argc > 1 && std::strcmp(argv[1], "scenario") == 0) {
		return rfa::scenario_main(argc - 1, argv + 1);
	}

	return rfa::daemon_main(argc, argv);
}
