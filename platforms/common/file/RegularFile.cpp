// SPDX-License-Identifier: MIT
#include "RegularFile.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rfa
{

bool read_regular_file(const std::string &path, size_t max_bytes, std::string &content, std::string &error)
{
	const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);

	if (fd < 0) {
		error = path + ": " + std::strerror(errno);
		return false;
	}

	struct stat info {};

	// /proc files are regular with size 0 and may never end: a real file has its size up front.
	if (fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
		error = path + ": not a regular file";
		close(fd);
		return false;
	}

	if (static_cast<unsigned long long>(info.st_size) > max_bytes) {
		error = path + ": larger than " + std::to_string(max_bytes) + " bytes";
		close(fd);
		return false;
	}

	content.clear();
	char buffer[4096];

	for (;;) {
		const ssize_t got = read(fd, buffer, sizeof(buffer));

		if (got < 0 && errno == EINTR) {
			continue;
		}

		if (got < 0) {
			error = path + ": " + std::strerror(errno);
			close(fd);
			return false;
		}

		if (got == 0) {
			break;
		}

		// More than the size fstat gave: a /proc or /sys file (size 0, content made when read), or a
		// file that grew while it was read.
		if (content.size() + static_cast<size_t>(got) > static_cast<size_t>(info.st_size)) {
			error = path + (info.st_size == 0 ? ": not a regular file (no size up front, as in /proc)" : ": changed while it was read");
			close(fd);
			return false;
		}

		content.append(buffer, static_cast<size_t>(got));
	}

	close(fd);
	return true;
}

size_t nul_byte_line(std::string_view content)
{
	const size_t nul = content.find('\0');

	if (nul == std::string_view::npos) {
		return 0;
	}

	const std::string_view before = content.substr(0, nul);
	return 1 + static_cast<size_t>(std::count(before.begin(), before.end(), '\n'));
}

}  // namespace rfa
