// SPDX-License-Identifier: MIT
// `rfa` is the daemon; the same binary called as `rfa-<command>` is a client of it, and
// `rfa NAME args...` runs the board's program NAME (e.g. `rfa scenario`) in place of the daemon.
#include <cstring>
#include <string>

#include <board_modules.hpp>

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

	if (argc > 1) {
		// Only the programs are wanted here: the commands the modules register go nowhere.
		rfa::CommandRegistry commands;
		rfa::ModuleRegistry modules(commands);
		rfa::register_board_modules(modules);

		if (const rfa::ProgramDescriptor *program = modules.find_program(argv[1])) {
			const rfa::ProgramServices services{rfa::boot_shell, rfa::romfs_root()};
			return program->main(argc - 1, argv + 1, services);
		}
	}

	return rfa::daemon_main(argc, argv);
}
