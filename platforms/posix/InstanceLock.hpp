// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace rfa
{

/// One daemon per instance: an exclusive flock on a lock file beside the socket, held for the
/// daemon's life. Taken before the socket is touched, so of two daemons started at once exactly one
/// binds it and the other never unlinks it. The kernel drops the lock when the process dies, so a
/// crashed daemon leaves nothing to clean up; the file itself stays (unlinking it would let a third
/// daemon lock a new file while the second still holds the old one).
class InstanceLock
{
public:
	InstanceLock() = default;
	~InstanceLock() { release(); }
	InstanceLock(const InstanceLock &) = delete;
	InstanceLock &operator=(const InstanceLock &) = delete;

	/// False with `error` set if another process holds it or the file cannot be opened.
	bool acquire(const std::string &path, std::string &error);
	void release();

private:
	int _fd{-1};
};

}  // namespace rfa
