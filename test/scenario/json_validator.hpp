// SPDX-License-Identifier: MIT
#pragma once

#include <cctype>
#include <string_view>

namespace rfa::test
{

/// A strict RFC 8259 syntax check: one value, no trailing text, no raw control characters in strings.
class JsonValidator
{
public:
	static bool valid(std::string_view text)
	{
		JsonValidator v(text);
		return v.value() && (v.skip_space(), v._pos == text.size());
	}

private:
	explicit JsonValidator(std::string_view text) : _text(text) {}

	bool value()
	{
		skip_space();

		if (_pos >= _text.size()) { return false; }

		switch (_text[_pos]) {
		case '{': return object();

		case '[': return array();

		case '"': return string();

		case 't': return literal("true");

		case 'f': return literal("false");

		case 'n': return literal("null");

		default: return number();
		}
	}

	bool object()
	{
		_pos++;
		skip_space();

		if (eat('}')) { return true; }

		do {
			skip_space();

			if (!peek('"') || !string()) { return false; }

			skip_space();

			if (!eat(':') || !value()) { return false; }

			skip_space();
		} while (eat(','));

		return eat('}');
	}

	bool array()
	{
		_pos++;
		skip_space();

		if (eat(']')) { return true; }

		do {
			if (!value()) { return false; }

			skip_space();
		} while (eat(','));

		return eat(']');
	}

	bool string()
	{
		_pos++;

		while (_pos < _text.size()) {
			const auto c = static_cast<unsigned char>(_text[_pos++]);

			if (c == '"') { return true; }

			if (c < 0x20) { return false; }

			if (c == '\\') {
				if (_pos >= _text.size()) { return false; }

				const char e = _text[_pos++];

				if (e == 'u') {
					for (int i = 0; i < 4; i++) {
						if (_pos >= _text.size() || !std::isxdigit(static_cast<unsigned char>(_text[_pos++]))) { return false; }
					}

				} else if (std::string_view("\"\\/bfnrt").find(e) == std::string_view::npos) {
					return false;
				}
			}
		}

		return false;
	}

	bool number()
	{
		eat('-');

		if (eat('0')) {
			// no leading zeros

		} else if (!digits()) {
			return false;
		}

		if (eat('.') && !digits()) { return false; }

		if (eat('e') || eat('E')) {
			if (!eat('+')) { eat('-'); }

			if (!digits()) { return false; }
		}

		return true;
	}

	bool digits()
	{
		const size_t start = _pos;

		while (_pos < _text.size() && std::isdigit(static_cast<unsigned char>(_text[_pos]))) { _pos++; }

		return _pos > start;
	}

	bool literal(std::string_view word)
	{
		if (_text.substr(_pos, word.size()) != word) { return false; }

		_pos += word.size();
		return true;
	}

	bool peek(char c) const { return _pos < _text.size() && _text[_pos] == c; }

	bool eat(char c)
	{
		if (!peek(c)) { return false; }

		_pos++;
		return true;
	}

	void skip_space()
	{
		while (_pos < _text.size() && std::string_view(" \t\n\r").find(_text[_pos]) != std::string_view::npos) { _pos++; }
	}

	std::string_view _text;
	size_t _pos{0};
};

}  // namespace rfa::test
