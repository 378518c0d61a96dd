// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rfa
{

/// Largest script or parameter file the shell reads: far above any real one, small enough that
/// a wrong path cannot make the daemon grow.
inline constexpr size_t kMaxShellFileBytes = 1 << 20;

/// Reads a whole regular file of at most `max_bytes`. A directory, FIFO, device or /proc file (size
/// 0, its text made when read) is refused without blocking (opened O_NONBLOCK, checked with fstat
/// on the open descriptor, so the path cannot be swapped in between). False with `error` set
/// ("PATH: not a regular file").
bool read_regular_file(const std::string &path, size_t max_bytes, std::string &content, std::string &error);

/// The 1-based line of the first NUL byte in `content`, 0 if there is none. A script or parameter
/// file is text: a NUL would cut a word (and every message quoting it) short where C strings end.
size_t nul_byte_line(std::string_view content);

}  // namespace rfa
