// SPDX-License-Identifier: MIT
#include "EscTelemetryDecoder.hpp"

#include <dshot/DShot.hpp>

namespace rfa::sensors
{

void EscTelemetryDecoder::configure(uint32_t pole_count, uint64_t timeout_us)
{
	_pole_pairs = pole_count / 2 > 0 ? pole_count / 2 : 1;
	_timeout_us = timeout_us;
}

void EscTelemetryDecoder::update(int esc, uint16_t word, uint64_t sample_us)
{
	if (esc < 0 || esc >= kEscCount) {
		return;
	}

	const auto telemetry = dshot::decode_telemetry(word);

	if (!telemetry) {
		_errors[esc]++;
		return;
	}

	_rpm[esc] = dshot::telemetry_rpm(*telemetry, _pole_pairs);
	_last_good_us[esc] = sample_us;
	_seen[esc] = true;
}

uint8_t EscTelemetryDecoder::online_mask(uint64_t now_us) const
{
	uint8_t mask = 0;

	for (int i = 0; i < kEscCount; i++) {
		// A difference, not last + timeout: that sum wraps for a timeout near the top of the clock.
		if (_seen[i] && (now_us <= _last_good_us[i] || now_us - _last_good_us[i] <= _timeout_us)) {
			mask |= static_cast<uint8_t>(1u << i);
		}
	}

	return mask;
}

}  // namespace rfa::sensors
