// SPDX-License-Identifier: MIT
#include "ReplayCsv.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace rfa::sim
{

namespace
{

std::vector<std::string> split_words(const std::string &text)
{
	std::istringstream words(text);
	std::vector<std::string> out;
	std::string word;

	while (words >> word) {
		out.push_back(word);
	}

	return out;
}

ReplayLine error(std::string message)
{
	ReplayLine line;
	line.kind = ReplayLine::Kind::error;
	line.error = std::move(message);
	return line;
}

/// The whole field, blanks around it allowed, as a finite plain decimal. Not strtod: it takes hex,
/// "inf" and "nan", and stops at an embedded NUL as at the end.
bool parse_field(const std::string &field, double &value)
{
	const size_t first = field.find_first_not_of(" \t\r");

	if (first == std::string::npos) {
		return false;
	}

	const size_t last = field.find_last_not_of(" \t\r");
	const char *begin = field.data() + first;
	const char *end = field.data() + last + 1;
	const auto [stop, status] = std::from_chars(begin, end, value);
	return status == std::errc() && stop == end && std::isfinite(value);
}

std::string format_number(double value)
{
	char text[32];
	std::snprintf(text, sizeof(text), "%g", value);
	return text;
}

}  // namespace

ReplayLine parse_replay_line(const std::string &text)
{
	const std::string content = text.substr(0, text.find('#'));
	const std::vector<std::string> words = split_words(content);

	if (words.empty() || words[0][0] == 't') {
		return {};  // blank, comment or header
	}

	if (words[0] == "failure") {
		const FailureParse parsed = parse_failure_args(std::vector<std::string>(words.begin() + 1, words.end()));

		if (!parsed.ok) {
			return error(parsed.error);
		}

		ReplayLine line;
		line.kind = ReplayLine::Kind::failure;
		line.failure = parsed.request;
		return line;
	}

	// Split at every comma: std::getline(fields, field, ',') drops an empty last field, so
	// "0,1,2,3,4," would pass as five.
	std::vector<std::string> fields;

	for (size_t start = 0;;) {
		const size_t comma = content.find(',', start);
		fields.push_back(content.substr(start, comma == std::string::npos ? std::string::npos : comma - start));

		if (comma == std::string::npos) {
			break;
		}

		start = comma + 1;
	}

	if (fields.size() != 5) {
		return error("expected 5 columns");
	}

	ReplayLine line;
	line.kind = ReplayLine::Kind::setpoint;

	for (size_t column = 0; column < fields.size(); column++) {
		double value = 0.0;

		if (!parse_field(fields[column], value)) {
			return error("expected t,rpm0,rpm1,rpm2,rpm3 (plain decimal numbers)");
		}

		(column == 0 ? line.time_s : line.rpm[column - 1]) = value;
	}

	return line;
}

std::string check_setpoint(const ReplayLine &setpoint, std::optional<double> previous_time_s, const ReplayLimits &limits)
{
	if (setpoint.time_s < 0.0) {
		return "time " + format_number(setpoint.time_s) + " s is negative";
	}

	if (previous_time_s && setpoint.time_s <= *previous_time_s) {
		return "times must increase (" + format_number(setpoint.time_s) + " s after " + format_number(*previous_time_s) + " s)";
	}

	if (setpoint.time_s > limits.max_time_s) {
		return "time " + format_number(setpoint.time_s) + " s is beyond --max-time " + format_number(limits.max_time_s)
		       + " s (a longer replay needs a larger --max-time)";
	}

	for (size_t i = 0; i < setpoint.rpm.size(); i++) {
		if (!(setpoint.rpm[i] >= 0.0 && setpoint.rpm[i] <= limits.rpm_max)) {
			return "rpm" + std::to_string(i) + " = " + format_number(setpoint.rpm[i]) + " is outside [0, "
			       + format_number(limits.rpm_max) + "] rpm (the airframe's VEH_RPM_MAX)";
		}
	}

	return {};
}

}  // namespace rfa::sim
