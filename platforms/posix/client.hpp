// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace rfa
{

/// `rfa-<command> [--instance N] args...`: runs `command args...` in the daemon of instance N
/// (default 0), prints its output and returns its exit status; 1 when no daemon answers.
int client_main(const std::string &command, int argc, char *argv[]);

}  // namespace rfa
