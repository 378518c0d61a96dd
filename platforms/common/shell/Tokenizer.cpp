// SPDX-License-Identifier: MIT
#include "Tokenizer.hpp"

#include <cctype>

namespace rfa
{

namespace
{

bool is_name_char(char c)
{
	return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

}  // namespace

TokenizeResult tokenize(std::string_view line,
			const std::function<std::optional<std::string>(std::string_view name)> &lookup)
{
	TokenizeResult result;
	std::string word;
	bool in_word = false;
	bool quoted = false;  // a word with quotes is kept even when empty; a bare empty expansion is no word
	size_t i = 0;
	size_t finished_bytes = 0;  // of the words already finished

	auto finish_word = [&] {
		if (!word.empty() || quoted) {
			finished_bytes += word.size();
			result.words.push_back(std::move(word));
		}

		word.clear();
		in_word = false;
		quoted = false;
	};

	auto fail = [&](std::string message) {
		result.ok = false;
		result.words.clear();
		result.error = std::move(message);
		return result;
	};

	// A NUL would end the word (and every message quoting it) early wherever it becomes a C string.
	if (line.find('\0') != std::string_view::npos) {
		return fail("contains a NUL byte");
	}

	auto expand = [&](std::string & out) -> bool {
		// line[i] == '$'
		size_t start = i + 1;
		size_t end = start;
		bool braced = start < line.size() && line[start] == '{';

		if (braced) {
			start++;
			end = line.find('}', start);

			if (end == std::string_view::npos) {
				result.error = "unterminated ${";
				return false;
			}

		} else {
			while (end < line.size() && is_name_char(line[end])) {
				end++;
			}
		}

		std::string_view name = line.substr(start, end - start);
		std::optional<std::string_view> fallback;  // ${NAME:-fallback}

		if (braced && name.find(":-") != std::string_view::npos) {
			fallback = name.substr(name.find(":-") + 2);
			name = name.substr(0, name.find(":-"));
		}

		if (name.empty()) {
			result.error = "'$' without a variable name";
			return false;
		}

		std::optional<std::string> value = lookup(name);

		if (!value && fallback) {
			value = std::string(*fallback);
		}

		if (!value) {
			result.error = "undefined variable '" + std::string(name) + "'";
			return false;
		}

		if (finished_bytes + out.size() + value->size() > kMaxExpandedLineBytes) {
			result.error = "expanding '" + std::string(name) + "' makes the line longer than "
				       + std::to_string(kMaxExpandedLineBytes) + " bytes";
			return false;
		}

		out += *value;
		i = braced ? end + 1 : end;
		return true;
	};

	while (i < line.size()) {
		const char c = line[i];

		if (std::isspace(static_cast<unsigned char>(c))) {
			if (in_word) {
				finish_word();
			}

			i++;

		} else if (c == '#' && !in_word) {
			break;

		} else if (c == '\\') {
			if (i + 1 >= line.size()) {
				return fail("trailing backslash");
			}

			word += line[i + 1];
			in_word = true;
			i += 2;

		} else if (c == '\'') {
			const size_t end = line.find('\'', i + 1);

			if (end == std::string_view::npos) {
				return fail("unterminated single quote");
			}

			word.append(line.substr(i + 1, end - i - 1));
			in_word = true;
			quoted = true;
			i = end + 1;

		} else if (c == '"') {
			in_word = true;
			quoted = true;
			i++;

			for (;;) {
				if (i >= line.size()) {
					return fail("unterminated double quote");
				}

				if (line[i] == '"') {
					i++;
					break;
				}

				if (line[i] == '$') {
					if (!expand(word)) {
						return fail(result.error);
					}

				} else if (line[i] == '\\' && i + 1 < line.size()) {
					word += line[i + 1];
					i += 2;

				} else {
					word += line[i++];
				}
			}

		} else if (c == '$') {
			if (!expand(word)) {
				return fail(result.error);
			}

			in_word = true;

		} else {
			word += c;
			in_word = true;
			i++;
		}
	}

	if (in_word) {
		finish_word();
	}

	return result;
}

}  // namespace rfa
