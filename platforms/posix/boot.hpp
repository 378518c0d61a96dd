// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>
#include <string>

#include <shell/Shell.hpp>

namespace rfa
{

/// What the daemon and the scenario runner share: the shell with every command of the board and
/// the script variables (ROMFS, BOARD, INSTANCE, WORKDIR, and RFA_<NAME> from the environment).
/// Lockstep time starts at 0 unless `realtime`.
void boot_shell(Shell &shell, int instance, bool realtime);

/// The ROMFS the build installed beside the binary: <prefix>/bin/rfa -> <prefix>/etc.
std::filesystem::path romfs_root();

/// `rfa scenario FILE [--seed N] [--set NAME=VALUE]... [--json OUT]`.
int scenario_main(int argc, char *argv[]);

}  // namespace rfa
