// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>

namespace rfa
{

/// Largest script or parameter file the shell reads: far above any real one, small enough that
/// a wrong path cannot make the daemon grow.
inline constexpr size_t kMaxShellFileBytes = 1 << 20;

/// Reads a whole regular file of at most `max_bytes`. A directory, FIFO, device or /proc file is
/// refused without blocking (opened O_NONBLOCK, checked with fstat on the open descriptor, so the
/// path cannot be swapped in between). False with `error` set ("PATH: not a regular file").
bool read_regular_file(const std::string &path, size_t max_bytes, std::string &content, std::string &error);

}  // namespace rfa
