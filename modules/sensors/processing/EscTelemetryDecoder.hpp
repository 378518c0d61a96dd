// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

namespace rfa::sensors
{

/// Bidirectional-DShot telemetry words -> mechanical rpm per rotor. A word with a bad CRC is
/// counted and ignored (the rotor keeps its last good speed); "stopped" (0xFFF) reads 0 rpm; an
/// ESC is online while its last good word is younger than the timeout.
class EscTelemetryDecoder
{
public:
	static constexpr int kEscCount = 4;

	EscTelemetryDecoder(uint32_t pole_count = 14, uint64_t timeout_us = 20000) { configure(pole_count, timeout_us); }
	void configure(uint32_t pole_count, uint64_t timeout_us);

	/// One word of ESC `esc` measured at `sample_us`.
	void update(int esc, uint16_t word, uint64_t sample_us);

	double rpm(int esc) const { return _rpm[esc]; }
	uint32_t error_count(int esc) const { return _errors[esc]; }
	uint64_t last_sample_us(int esc) const { return _last_good_us[esc]; }
	/// Bit i: ESC i answered with a good word within the timeout before `now_us`.
	uint8_t online_mask(uint64_t now_us) const;

private:
	uint32_t _pole_pairs{7};
	uint64_t _timeout_us{20000};
	std::array<double, kEscCount> _rpm{};
	std::array<uint32_t, kEscCount> _errors{};
	std::array<uint64_t, kEscCount> _last_good_us{};
	std::array<bool, kEscCount> _seen{};
};

}  // namespace rfa::sensors
