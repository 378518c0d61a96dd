// SPDX-License-Identifier: MIT
#include "JsonWriter.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace rfa::scenario
{

void JsonWriter::before_value()
{
	if (_after_key) {
		_after_key = false;
		return;
	}

	if (!_first.empty()) {
		if (!_first.back()) {
			_text += ',';
		}

		_first.back() = false;
	}
}

JsonWriter &JsonWriter::begin_object()
{
	before_value();
	_text += '{';
	_first.push_back(true);
	return *this;
}

JsonWriter &JsonWriter::end_object()
{
	_text += '}';
	_first.pop_back();
	return *this;
}

JsonWriter &JsonWriter::begin_array()
{
	before_value();
	_text += '[';
	_first.push_back(true);
	return *this;
}

JsonWriter &JsonWriter::end_array()
{
	_text += ']';
	_first.pop_back();
	return *this;
}

JsonWriter &JsonWriter::key(std::string_view name)
{
	before_value();
	_text += '"';
	append_escaped(_text, name);
	_text += "\":";
	_after_key = true;
	return *this;
}

JsonWriter &JsonWriter::number(double value)
{
	if (!std::isfinite(value)) {
		return null();
	}

	before_value();
	// The shortest round-trip form of a double has at most 24 characters ("-2.2250738585072014e-308").
	constexpr size_t kMaxChars = 32;
	const size_t start = _text.size();
	_text.resize(start + kMaxChars);
	const std::to_chars_result result = std::to_chars(_text.data() + start, _text.data() + _text.size(), value);
	_text.resize(static_cast<size_t>(result.ptr - _text.data()));
	return *this;
}

JsonWriter &JsonWriter::fixed(double value, int decimals)
{
	if (!std::isfinite(value)) {
		return null();
	}

	before_value();
	// Measured first: %.Nf of a large double runs to hundreds of digits.
	const int length = std::snprintf(nullptr, 0, "%.*f", decimals, value);
	const size_t start = _text.size();
	_text.resize(start + static_cast<size_t>(length) + 1);
	std::snprintf(_text.data() + start, static_cast<size_t>(length) + 1, "%.*f", decimals, value);
	_text.resize(start + static_cast<size_t>(length));
	return *this;
}

JsonWriter &JsonWriter::integer(int64_t value)
{
	before_value();
	_text += std::to_string(value);
	return *this;
}

JsonWriter &JsonWriter::boolean(bool value)
{
	before_value();
	_text += value ? "true" : "false";
	return *this;
}

JsonWriter &JsonWriter::string(std::string_view text)
{
	before_value();
	_text += '"';
	append_escaped(_text, text);
	_text += '"';
	return *this;
}

JsonWriter &JsonWriter::null()
{
	before_value();
	_text += "null";
	return *this;
}

void JsonWriter::append_escaped(std::string &out, std::string_view text)
{
	static constexpr char kHex[] = "0123456789abcdef";

	for (const char c : text) {
		const auto byte = static_cast<unsigned char>(c);

		if (c == '"' || c == '\\') {
			out += '\\';
			out += c;

		} else if (byte < 0x20) {
			out += "\\u00";
			out += kHex[byte >> 4];
			out += kHex[byte & 0xf];

		} else {
			out += c;  // UTF-8 passes through unchanged
		}
	}
}

}  // namespace rfa::scenario
