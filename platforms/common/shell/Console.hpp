// SPDX-License-Identifier: MIT
#pragma once

#include <cstdarg>
#include <string>
#include <string_view>

namespace rfa
{

/// Where a shell command writes its output: the daemon's terminal, a client socket, a test string.
class Console
{
public:
	virtual ~Console() = default;

	virtual void write(std::string_view text) = 0;

	/// True once nobody reads the output any more (a client hung up): long commands (listener -n,
	/// sleep, scripts) check it between steps and stop instead of running on for no one.
	virtual bool cancelled() { return false; }

	void print(const char *format, ...) __attribute__((format(printf, 2, 3)));
	void vprint(const char *format, va_list args);

	/// "ERROR [name] ...": the one format errors take, whatever the command. Errors echo user input
	/// (names, paths, arguments), so bytes outside printable ASCII are written as \xNN: a terminal
	/// never receives an escape sequence from an error message.
	void error(const char *format, ...) __attribute__((format(printf, 2, 3)));
};

/// `text` with every byte outside printable ASCII (0x20..0x7e) written as \xNN.
std::string printable(std::string_view text);

/// Collects output in memory.
class StringConsole final : public Console
{
public:
	void write(std::string_view text) override { _text.append(text); }
	const std::string &text() const { return _text; }
	void clear() { _text.clear(); }

private:
	std::string _text;
};

/// Writes to a file descriptor (stdout, stderr).
class FdConsole final : public Console
{
public:
	explicit FdConsole(int fd) : _fd(fd) {}
	void write(std::string_view text) override;

private:
	int _fd;
};

}  // namespace rfa
