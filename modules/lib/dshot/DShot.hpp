// SPDX-License-Identifier: MIT
#pragma once

// DShot frames (FC -> ESC) and bidirectional-DShot eRPM telemetry (ESC -> FC), per
// shared/reference/dshot.md. Plain functions: the H7 driver, the simulated ESC and the sensors
// module all encode and decode the same bits.

#include <cstdint>
#include <optional>

namespace dshot
{

inline constexpr uint16_t kValueStop = 0;
inline constexpr uint16_t kValueThrottleMin = 48;
inline constexpr uint16_t kValueMax = 2047;
inline constexpr uint16_t kTelemetryStopped = 0xFFF;  ///< 12-bit value meaning "rotor stopped"

/// 16-bit frame: 11-bit value, telemetry request bit, 4-bit CRC (inverted when bidirectional).
uint16_t encode_frame(uint16_t value, bool telemetry_request, bool bidirectional);

struct Frame {
	uint16_t value;
	bool telemetry_request;
};

/// The frame's content, or nothing if the CRC does not match.
std::optional<Frame> decode_frame(uint16_t frame, bool bidirectional);

/// 16-bit telemetry word eeem mmmm mmmm cccc for an electrical period (us); periods past the
/// largest representable one (0xFFF) are reported as "stopped".
uint16_t encode_period_us(uint32_t period_us);

/// Telemetry word for a mechanical speed; 0 rpm (or below the slowest period) is "stopped", and a
/// speed above the fastest one reads as the shortest period, 1 us.
uint16_t encode_rpm(double mechanical_rpm, uint32_t pole_pairs);

struct Telemetry {
	uint16_t value12;    ///< eee m mmmm mmmm
	uint32_t period_us;  ///< m << e; 0 for "stopped"
	bool stopped;
};

/// Checks the CRC and splits the word; nothing if the CRC is wrong.
std::optional<Telemetry> decode_telemetry(uint16_t word);

/// Mechanical rpm of a decoded word: 60e6 / period / pole_pairs, 0 when stopped.
double telemetry_rpm(const Telemetry &telemetry, uint32_t pole_pairs);

/// GCR (4b -> 5b per nibble, MSB nibble first): 20 bits.
uint32_t gcr_encode(uint16_t word);
/// Nothing if any 5-bit group is not a GCR code.
std::optional<uint16_t> gcr_decode(uint32_t gcr20);

/// Line levels of a telemetry answer: a start level then transition coding (a GCR 1 toggles
/// the line): 21 bits, first level in bit 20.
uint32_t line_encode(uint32_t gcr20);
/// Inverse of line_encode; insensitive to the line's polarity.
uint32_t line_decode(uint32_t levels21);

}  // namespace dshot
