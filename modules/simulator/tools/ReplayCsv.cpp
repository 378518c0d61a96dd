// SPDX-License-Identifier: MIT
#include "ReplayCsv.hpp"

#include <cmath>
#include <cstdlib>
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
		const std::string &field = fields[column];
		char *end = nullptr;
		const double value = std::strtod(field.c_str(), &end);

		while (*end == ' ' || *end == '\t' || *end == '\r') {
			end++;
		}

		// The whole field: strtod would stop at an embedded NUL as at the end.
		if (field.empty() || end != field.c_str() + field.size() || !std::isfinite(value)) {
			return error("expected t,rpm0,rpm1,rpm2,rpm3");
		}

		(column == 0 ? line.time_s : line.rpm[column - 1]) = value;
	}

	return line;
}

}  // namespace rfa::sim
