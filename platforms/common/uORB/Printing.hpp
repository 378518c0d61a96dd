// SPDX-License-Identifier: MIT
#pragma once

// Field formatting for the generated message printers (listener).

#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>

namespace uORB
{

template<typename V>
void append_value(std::string &out, V value)
{
	char buf[48];

	if constexpr (std::is_same_v<V, bool>) {
		std::snprintf(buf, sizeof(buf), "%s", value ? "true" : "false");

	} else if constexpr (std::is_floating_point_v<V>) {
		std::snprintf(buf, sizeof(buf), "%.6g", static_cast<double>(value));

	} else if constexpr (std::is_signed_v<V>) {
		std::snprintf(buf, sizeof(buf), "%" PRId64, static_cast<int64_t>(value));

	} else {
		std::snprintf(buf, sizeof(buf), "%" PRIu64, static_cast<uint64_t>(value));
	}

	out += buf;
}

template<typename V>
void print_field(std::string &out, const char *name, V value)
{
	out += "    ";
	out += name;
	out += ": ";
	append_value(out, value);
	out += '\n';
}

/// A char[N] field: printed as a string up to the first zero.
inline void print_field(std::string &out, const char *name, const char *text, size_t capacity)
{
	out += "    ";
	out += name;
	out += ": \"";
	out.append(text, strnlen(text, capacity));
	out += "\"\n";
}

template<typename V>
void print_array(std::string &out, const char *name, const V *values, size_t count)
{
	out += "    ";
	out += name;
	out += ": [";

	for (size_t i = 0; i < count; i++) {
		if (i > 0) {
			out += ", ";
		}

		append_value(out, values[i]);
	}

	out += "]\n";
}

}  // namespace uORB
