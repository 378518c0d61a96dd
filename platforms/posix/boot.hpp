// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include <shell/Shell.hpp>

namespace rfa
{

/// What the daemon and the board's programs (ProgramServices) share: the shell with every command of
/// the board and the script variables (ROMFS, BOARD, INSTANCE, WORKDIR, and RFA_<NAME> from the
/// environment, SITL only). Lockstep time starts at 0 unless `realtime`.
void boot_shell(Shell &shell, int instance, bool realtime);

/// The ROMFS the build installed beside the binary: <prefix>/bin/rfa -> <prefix>/etc.
std::filesystem::path romfs_root();

}  // namespace rfa
