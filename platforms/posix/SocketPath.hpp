// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace rfa
{

/// Socket of daemon `instance`: $TMPDIR/rfa-<uid>/instance-<N>.sock (TMPDIR defaults to /tmp).
/// The directory is created 0700 and refused unless it is ours and private, so no other user can
/// reach a daemon. Returns false with `error` set when the directory is unsafe or cannot be made.
bool socket_path(int instance, std::string &path, std::string &error);

/// The lock file beside a socket: instance-<N>.lock for instance-<N>.sock.
std::string lock_path(const std::string &socket_path);

}  // namespace rfa
