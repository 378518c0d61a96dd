// SPDX-License-Identifier: MIT
#pragma once

namespace rfa
{

/// `rfa [-d] [-i INSTANCE] [-w WORKDIR] [-s SCRIPT] [--realtime]`: boots the board's modules,
/// runs the startup script, serves `rfa-<command>` clients until `shutdown`.
int daemon_main(int argc, char *argv[]);

}  // namespace rfa
