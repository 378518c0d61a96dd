// SPDX-License-Identifier: MIT
// DShot telemetry on any sequence of words. Input lines:
//   esc ESC WORD DT_US     a telemetry word (e.g. 0x1234) for ESC ESC, DT_US after the previous one
//   config POLES TIMEOUT_US
//   rpm RPM POLE_PAIRS     encode a speed and decode it back
// A word with a bad CRC is counted and changes nothing else; a good one gives a finite,
// non-negative rpm; every word survives the GCR and line codings; a speed encodes to a word
// that decodes, and only a speed slower than the slowest period reads "stopped".
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include <dshot/DShot.hpp>
#include <processing/EscTelemetryDecoder.hpp>

#include "fuzz_check.hpp"

namespace
{

void check_codings(uint16_t word)
{
	const uint32_t gcr = dshot::gcr_encode(word);
	FUZZ_CHECK(dshot::gcr_decode(gcr) == word);
	const uint32_t levels = dshot::line_encode(gcr);
	FUZZ_CHECK(dshot::line_decode(levels) == gcr);
	FUZZ_CHECK(dshot::line_decode(~levels & 0x1FFFFF) == gcr);

	for (bool bidirectional : {false, true}) {
		const auto frame = dshot::decode_frame(dshot::encode_frame(word & 0x7FF, word & 0x800, bidirectional), bidirectional);
		FUZZ_CHECK(frame && frame->value == (word & 0x7FF) && frame->telemetry_request == ((word & 0x800) != 0));
	}
}

void check_rpm(double rpm, uint32_t pole_pairs)
{
	const auto telemetry = dshot::decode_telemetry(dshot::encode_rpm(rpm, pole_pairs));
	FUZZ_CHECK(telemetry.has_value());
	const double decoded = dshot::telemetry_rpm(*telemetry, pole_pairs);
	FUZZ_CHECK(std::isfinite(decoded) && decoded >= 0);
	const double period_us = 60e6 / (rpm * pole_pairs);

	if (rpm > 0 && pole_pairs > 0 && period_us < 65000) {
		FUZZ_CHECK(!telemetry->stopped && decoded > 0);
	}

	if (!(rpm > 0) || pole_pairs == 0 || period_us > 66000) {
		FUZZ_CHECK(telemetry->stopped && decoded == 0);
	}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	std::istringstream lines(std::string(reinterpret_cast<const char *>(data), size));
	rfa::sensors::EscTelemetryDecoder decoder;
	uint64_t timeout_us = 20000;
	uint64_t now_us = 0;
	std::string line;

	while (std::getline(lines, line)) {
		std::istringstream words(line);
		std::string kind;
		words >> kind;

		if (kind == "config") {
			uint32_t poles = 0;
			// A failed extraction still writes its target (0, or the maximum on overflow): the
			// harness keeps its timeout unless the decoder was configured with the new one.
			uint64_t requested_timeout_us = 0;

			if (words >> poles >> requested_timeout_us) {
				timeout_us = requested_timeout_us;
				decoder.configure(poles, timeout_us);
			}

		} else if (kind == "rpm") {
			double rpm = 0;
			uint32_t pole_pairs = 0;

			if (words >> rpm >> pole_pairs) {
				check_rpm(rpm, pole_pairs);
			}

		} else if (kind == "esc") {
			int esc = 0;
			std::string word_text;
			uint32_t dt_us = 0;

			if (!(words >> esc >> word_text >> dt_us)) {
				continue;
			}

			const uint16_t word = static_cast<uint16_t>(std::strtoul(word_text.c_str(), nullptr, 0) & 0xFFFF);
			check_codings(word);
			now_us += dt_us;

			if (esc < 0 || esc >= rfa::sensors::EscTelemetryDecoder::kEscCount) {
				decoder.update(esc, word, now_us);
				continue;
			}

			const uint32_t errors = decoder.error_count(esc);
			const double rpm = decoder.rpm(esc);
			const bool good = dshot::decode_telemetry(word).has_value();
			decoder.update(esc, word, now_us);
			FUZZ_CHECK(decoder.error_count(esc) == errors + (good ? 0 : 1));
			FUZZ_CHECK(good || decoder.rpm(esc) == rpm || (std::isnan(rpm) && std::isnan(decoder.rpm(esc))));
			FUZZ_CHECK(std::isfinite(decoder.rpm(esc)) && decoder.rpm(esc) >= 0);

			if (good) {
				FUZZ_CHECK(decoder.last_sample_us(esc) == now_us);
				// Just answered: online whatever the timeout.
				FUZZ_CHECK(decoder.online_mask(now_us) & (1u << esc));
				FUZZ_CHECK((decoder.online_mask(now_us + timeout_us) & (1u << esc)) || now_us + timeout_us < now_us);
			}
		}
	}

	return 0;
}
