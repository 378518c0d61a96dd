// SPDX-License-Identifier: MIT
#include "InstanceLock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace rfa
{

bool InstanceLock::acquire(const std::string &path, std::string &error)
{
	release();
	const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);

	if (fd < 0) {
		error = "cannot open " + path + ": " + std::strerror(errno);
		return false;
	}

	if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
		error = errno == EWOULDBLOCK ? "held by another process" : std::strerror(errno);
		close(fd);
		return false;
	}

	_fd = fd;
	return true;
}

void InstanceLock::release()
{
	if (_fd >= 0) {
		close(_fd);  // drops the flock
		_fd = -1;
	}
}

}  // namespace rfa
