// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

namespace rfa
{

class Shell;

/// What the platform lends a program of the `rfa` binary, so that a module's program reaches the
/// platform's boot code without including it.
struct ProgramServices {
	/// Registers every command of the board in `shell` and sets the script variables (ROMFS, BOARD,
	/// INSTANCE, WORKDIR, RFA_<NAME>). Lockstep time starts at 0 unless `realtime`.
	void (*boot_shell)(Shell &shell, int instance, bool realtime);
	/// The ROMFS the build installed beside the binary (init.d/rcS, airframes).
	std::filesystem::path romfs_root;
};

/// `rfa NAME args...` runs the program NAME in place of the daemon, with argv[0] = NAME.
struct ProgramDescriptor {
	const char *name;
	const char *description;
	int (*main)(int argc, char **argv, const ProgramServices &services);
};

}  // namespace rfa
