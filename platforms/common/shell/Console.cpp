// SPDX-License-Identifier: MIT
#include "Console.hpp"

#include <cstdio>
#include <unistd.h>

namespace rfa
{

void Console::vprint(const char *format, va_list args)
{
	char buf[512];
	va_list copy;
	va_copy(copy, args);
	const int length = std::vsnprintf(buf, sizeof(buf), format, copy);
	va_end(copy);

	if (length < 0) {
		return;
	}

	if (static_cast<size_t>(length) < sizeof(buf)) {
		write(std::string_view(buf, length));
		return;
	}

	std::string long_text(static_cast<size_t>(length) + 1, '\0');
	std::vsnprintf(long_text.data(), long_text.size(), format, args);
	long_text.pop_back();
	write(long_text);
}

void Console::print(const char *format, ...)
{
	va_list args;
	va_start(args, format);
	vprint(format, args);
	va_end(args);
}

std::string printable(std::string_view text)
{
	std::string out;
	out.reserve(text.size());

	for (const char c : text) {
		const auto byte = static_cast<unsigned char>(c);

		if (byte >= 0x20 && byte <= 0x7e) {
			out.push_back(c);

		} else {
			char escaped[5];
			std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
			out.append(escaped, 4);
		}
	}

	return out;
}

void Console::error(const char *format, ...)
{
	StringConsole message;
	va_list args;
	va_start(args, format);
	message.vprint(format, args);
	va_end(args);
	write("ERROR " + printable(message.text()) + "\n");
}

void FdConsole::write(std::string_view text)
{
	while (!text.empty()) {
		const ssize_t written = ::write(_fd, text.data(), text.size());

		if (written <= 0) {
			return;
		}

		text.remove_prefix(static_cast<size_t>(written));
	}
}

}  // namespace rfa
