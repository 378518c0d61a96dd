// SPDX-License-Identifier: MIT
#include "SocketPath.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>
#include <unistd.h>

namespace rfa
{

bool socket_path(int instance, std::string &path, std::string &error)
{
	const char *tmp = std::getenv("TMPDIR");
	const std::string directory = std::string(tmp != nullptr && tmp[0] != '\0' ? tmp : "/tmp") + "/rfa-"
				      + std::to_string(getuid());

	if (mkdir(directory.c_str(), 0700) != 0 && errno != EEXIST) {
		error = "cannot create " + directory + ": " + std::strerror(errno);
		return false;
	}

	struct stat info {};

	if (lstat(directory.c_str(), &info) != 0 || !S_ISDIR(info.st_mode) || info.st_uid != getuid()
	    || (info.st_mode & 077) != 0) {
		error = directory + " must be a directory owned by this user with mode 0700";
		return false;
	}

	path = directory + "/instance-" + std::to_string(instance) + ".sock";

	if (path.size() >= 108) {  // sizeof(sockaddr_un::sun_path)
		error = "socket path too long: " + path;
		return false;
	}

	return true;
}

std::string lock_path(const std::string &socket_path)
{
	const std::string suffix = ".sock";
	const bool has_suffix = socket_path.size() > suffix.size()
				&& socket_path.compare(socket_path.size() - suffix.size(), suffix.size(), suffix) == 0;
	return (has_suffix ? socket_path.substr(0, socket_path.size() - suffix.size()) : socket_path) + ".lock";
}

}  // namespace rfa
