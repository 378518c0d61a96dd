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

	void print(const char *format, ...) __attribute__((format(printf, 2, 3)));
	void vprint(const char *format, va_list args);

	/// "ERROR [name] ...": the one format errors take, whatever the command.
	void error(const char *format, ...) __attribute__((format(printf, 2, 3)));
};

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
