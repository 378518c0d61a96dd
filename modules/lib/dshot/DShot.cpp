// SPDX-License-Identifier: MIT
#include "DShot.hpp"

#include <algorithm>
#include <cmath>

namespace dshot
{

namespace
{

uint16_t crc4(uint16_t p)
{
	return (p ^ (p >> 4) ^ (p >> 8)) & 0xF;
}

constexpr uint8_t kGcr[16] = {0x19, 0x1B, 0x12, 0x13, 0x1D, 0x15, 0x16, 0x17, 0x1A, 0x09, 0x0A, 0x0B, 0x1E, 0x0D, 0x0E, 0x0F};

}  // namespace

uint16_t encode_frame(uint16_t value, bool telemetry_request, bool bidirectional)
{
	const uint16_t p = static_cast<uint16_t>(((value & 0x7FF) << 1) | (telemetry_request ? 1 : 0));
	const uint16_t crc = bidirectional ? (~crc4(p) & 0xF) : crc4(p);
	return static_cast<uint16_t>((p << 4) | crc);
}

std::optional<Frame> decode_frame(uint16_t frame, bool bidirectional)
{
	const uint16_t p = frame >> 4;
	const uint16_t expected = bidirectional ? (~crc4(p) & 0xF) : crc4(p);

	if ((frame & 0xF) != expected) {
		return std::nullopt;
	}

	return Frame{static_cast<uint16_t>(p >> 1), (p & 1) != 0};
}

uint16_t encode_period_us(uint32_t period_us)
{
	uint16_t value12 = kTelemetryStopped;

	if (period_us < (0x1FFu << 7)) {
		uint32_t exponent = 0;

		while ((period_us >> exponent) > 0x1FF) {
			exponent++;
		}

		value12 = static_cast<uint16_t>((exponent << 9) | (period_us >> exponent));
	}

	return static_cast<uint16_t>((value12 << 4) | (~crc4(value12) & 0xF));
}

uint16_t encode_rpm(double mechanical_rpm, uint32_t pole_pairs)
{
	const double erpm = mechanical_rpm * pole_pairs;

	if (!(erpm > 0.0)) {
		return encode_period_us(UINT32_MAX);
	}

	// At least 1 us: a period of 0 is the word for "stopped", the opposite of a very fast rotor.
	const double period = std::max(1.0, std::round(60e6 / erpm));
	return encode_period_us(period >= UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(period));
}

std::optional<Telemetry> decode_telemetry(uint16_t word)
{
	const uint16_t value12 = word >> 4;

	if ((word & 0xF) != (~crc4(value12) & 0xF)) {
		return std::nullopt;
	}

	if (value12 == kTelemetryStopped) {
		return Telemetry{value12, 0, true};
	}

	const uint32_t period = static_cast<uint32_t>(value12 & 0x1FF) << (value12 >> 9);
	return Telemetry{value12, period, period == 0};
}

double telemetry_rpm(const Telemetry &telemetry, uint32_t pole_pairs)
{
	if (telemetry.stopped || telemetry.period_us == 0 || pole_pairs == 0) {
		return 0.0;
	}

	return 60e6 / telemetry.period_us / pole_pairs;
}

uint32_t gcr_encode(uint16_t word)
{
	uint32_t gcr = 0;

	for (int nibble = 3; nibble >= 0; nibble--) {
		gcr = (gcr << 5) | kGcr[(word >> (4 * nibble)) & 0xF];
	}

	return gcr;
}

std::optional<uint16_t> gcr_decode(uint32_t gcr20)
{
	uint16_t word = 0;

	for (int group = 3; group >= 0; group--) {
		const uint8_t code = (gcr20 >> (5 * group)) & 0x1F;
		int nibble = -1;

		for (int i = 0; i < 16; i++) {
			if (kGcr[i] == code) {
				nibble = i;
			}
		}

		if (nibble < 0) {
			return std::nullopt;
		}

		word = static_cast<uint16_t>((word << 4) | nibble);
	}

	return word;
}

uint32_t line_encode(uint32_t gcr20)
{
	uint32_t levels = 0;  // start level 0 in bit 20
	uint32_t level = 0;

	for (int bit = 19; bit >= 0; bit--) {
		level ^= (gcr20 >> bit) & 1;
		levels |= level << bit;
	}

	return levels;
}

uint32_t line_decode(uint32_t levels21)
{
	return (levels21 ^ (levels21 >> 1)) & 0xFFFFF;
}

}  // namespace dshot
