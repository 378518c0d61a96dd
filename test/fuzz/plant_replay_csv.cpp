// SPDX-License-Identifier: MIT
// The plant replay line parser on any line: a setpoint has five finite numbers written with
// exactly four commas and survives being printed and parsed again; a failure line is a
// consistent request; an error says what is wrong.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <ReplayCsv.hpp>

#include "fuzz_check.hpp"

namespace
{

using rfa::sim::ReplayLine;

void check_setpoint(const std::string &line, const ReplayLine &parsed)
{
	FUZZ_CHECK(std::isfinite(parsed.time_s));
	const std::string content = line.substr(0, line.find('#'));
	size_t commas = 0;

	for (char c : content) {
		commas += c == ',' ? 1 : 0;
	}

	FUZZ_CHECK(commas == 4);
	char text[256];
	std::snprintf(text, sizeof(text), "%.17g,%.17g,%.17g,%.17g,%.17g", parsed.time_s, parsed.rpm[0], parsed.rpm[1],
		      parsed.rpm[2], parsed.rpm[3]);
	const ReplayLine again = rfa::sim::parse_replay_line(text);
	FUZZ_CHECK(again.kind == ReplayLine::Kind::setpoint);
	FUZZ_CHECK(again.time_s == parsed.time_s && again.rpm == parsed.rpm);

	for (double rpm : parsed.rpm) {
		FUZZ_CHECK(std::isfinite(rpm));
	}
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const std::string line(reinterpret_cast<const char *>(data), size);

	if (line.find('\n') != std::string::npos) {
		return 0;  // the tool reads with std::getline: one line never holds a newline
	}

	const ReplayLine parsed = rfa::sim::parse_replay_line(line);

	switch (parsed.kind) {
	case ReplayLine::Kind::setpoint:
		check_setpoint(line, parsed);
		break;

	case ReplayLine::Kind::failure:
		FUZZ_CHECK(parsed.failure.check().empty());
		FUZZ_CHECK(parsed.failure.rotor >= 0 && parsed.failure.rotor < 4);
		break;

	case ReplayLine::Kind::error:
		FUZZ_CHECK(!parsed.error.empty());
		break;

	case ReplayLine::Kind::skip:
		break;
	}

	return 0;
}
