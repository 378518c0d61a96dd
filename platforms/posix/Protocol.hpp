// SPDX-License-Identifier: MIT
#pragma once

// Daemon <-> client wire format over the instance's Unix socket.
//   request:  uint32 magic, uint32 argc, argc x (uint32 length, bytes)
//   reply:    frames of uint8 kind, uint32 length, payload; kind 'a' (empty) says the daemon took
//             the command and runs it, kind 'o' is output text, kind 'x' ends the reply with an
//             int32 exit status. A client ignores kinds it does not know.
// Integers are in host byte order: both ends are the same binary on the same machine.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rfa::protocol
{

inline constexpr uint32_t kMagic = 0x31414652;  // "RFA1"
inline constexpr uint32_t kMaxArgs = 256;
inline constexpr uint32_t kMaxArgLength = 4096;
inline constexpr uint8_t kAccepted = 'a';
inline constexpr uint8_t kOutput = 'o';
inline constexpr uint8_t kExit = 'x';

using Clock = std::chrono::steady_clock;

/// Both give up (false) at `deadline`: a peer that stalls holds the other end for a bounded time.
/// Writes never raise SIGPIPE.
bool write_all(int fd, const void *data, size_t length, Clock::time_point deadline);
bool read_all(int fd, void *data, size_t length, Clock::time_point deadline);

bool send_request(int fd, const std::vector<std::string> &args, Clock::time_point deadline);
// The daemon reads requests with RequestReader.hpp: in pieces, from many clients at once.

bool send_frame(int fd, uint8_t kind, const void *payload, uint32_t length, Clock::time_point deadline);
/// A whole reply without running a command: `text` as output, then `status`.
bool send_short_reply(int fd, std::string_view text, int32_t status, Clock::time_point deadline);

}  // namespace rfa::protocol
