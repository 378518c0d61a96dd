// SPDX-License-Identifier: MIT
#include "DecimalNumber.hpp"

#include <charconv>
#include <cmath>

namespace rfa
{

namespace
{

bool is_digit(char c)
{
	return c >= '0' && c <= '9';
}

/// sign? (digits ('.' digits?)? | '.' digits) (('e'|'E') sign? digits)?
bool is_plain_decimal(std::string_view text)
{
	size_t i = 0;
	const size_t n = text.size();
	auto digits = [&] {
		const size_t start = i;

		while (i < n && is_digit(text[i])) {
			i++;
		}

		return i > start;
	};

	if (i < n && (text[i] == '+' || text[i] == '-')) {
		i++;
	}

	const bool integer_part = digits();
	bool fraction_part = false;

	if (i < n && text[i] == '.') {
		i++;
		fraction_part = digits();
	}

	if (!integer_part && !fraction_part) {
		return false;
	}

	if (i < n && (text[i] == 'e' || text[i] == 'E')) {
		i++;

		if (i < n && (text[i] == '+' || text[i] == '-')) {
			i++;
		}

		if (!digits()) {
			return false;
		}
	}

	return i == n;
}

}  // namespace

bool parse_decimal(std::string_view text, double &out)
{
	if (!is_plain_decimal(text)) {
		return false;
	}

	// from_chars takes no leading '+'.
	const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
	double value = 0.0;
	const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, std::chars_format::general);

	if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
		return false;
	}

	out = value;
	return true;
}

}  // namespace rfa
