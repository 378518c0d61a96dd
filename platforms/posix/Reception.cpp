// SPDX-License-Identifier: MIT
#include "Reception.hpp"

#include <algorithm>
#include <cerrno>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <shell/CommandRegistry.hpp>

namespace rfa
{

namespace
{

using protocol::Clock;

constexpr int kAcceptBatch = 64;
/// How long accept() sits out after the process ran out of descriptors.
constexpr std::chrono::milliseconds kAcceptPause{100};

/// A quarter of the descriptors at most: the daemon's files, logs and running commands need theirs.
size_t pending_bound()
{
	rlimit limit{};

	if (getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) {
		return Reception::kMaxPending;
	}

	return std::clamp<size_t>(limit.rlim_cur / 4, 1, Reception::kMaxPending);
}

/// One try, no wait: the reception thread never blocks on a client. A client that just connected
/// has an empty buffer, so this arrives unless the client is gone.
void refuse(int fd, const char *text, int32_t status)
{
	protocol::send_short_reply(fd, text, status, Clock::now());
	close(fd);
}

}  // namespace

Reception::Reception(int listen_fd, int wake_fd, std::chrono::milliseconds request_timeout, Deliver deliver)
	: _listen_fd(listen_fd), _wake_fd(wake_fd), _request_timeout(request_timeout), _deliver(std::move(deliver)),
	  _max_pending(pending_bound())
{
	_pending.reserve(_max_pending);
}

Reception::~Reception()
{
	for (const Pending &pending : _pending) {
		close(pending.fd);
	}
}

void Reception::run()
{
	std::vector<pollfd> fds;

	for (;;) {
		const bool accepting = Clock::now() >= _accept_paused_until;
		fds.clear();
		fds.push_back({_wake_fd, POLLIN, 0});
		fds.push_back({accepting ? _listen_fd : -1, POLLIN, 0});  // poll() skips a negative fd

		for (const Pending &pending : _pending) {
			fds.push_back({pending.fd, POLLIN, 0});
		}

		// An error (EINTR; ENOMEM) leaves every revents 0: the turn only expires the late ones.
		poll(fds.data(), fds.size(), poll_timeout_ms(Clock::now()));

		if (fds[0].revents != 0) {
			return;
		}

		// fds[i + 2] is _pending[i]. Read before expiring: a request complete at its deadline counts.
		const Clock::time_point now = Clock::now();
		size_t kept = 0;

		for (size_t i = 0; i < _pending.size(); i++) {
			bool keep = fds[i + 2].revents == 0 || read(_pending[i]);

			if (keep && now >= _pending[i].deadline) {
				refuse(_pending[i].fd, "ERROR [rfa] malformed or incomplete request\n", kCommandUsage);
				keep = false;
			}

			if (keep) {
				if (kept != i) {
					_pending[kept] = std::move(_pending[i]);
				}

				kept++;
			}
		}

		_pending.erase(_pending.begin() + static_cast<std::ptrdiff_t>(kept), _pending.end());

		if (fds[1].revents != 0) {
			accept_some();
		}
	}
}

void Reception::accept_some()
{
	for (int i = 0; i < kAcceptBatch; i++) {
		const int fd = accept4(_listen_fd, nullptr, nullptr, SOCK_CLOEXEC | SOCK_NONBLOCK);

		if (fd < 0 && (errno == EINTR || errno == ECONNABORTED)) {
			continue;
		}

		if (fd < 0 && (errno == EMFILE || errno == ENFILE)) {
			if (_pending.empty()) {
				_accept_paused_until = Clock::now() + kAcceptPause;
				return;
			}

			drop_oldest("ERROR [rfa] out of file descriptors, try again\n");
			continue;
		}

		if (fd < 0) {
			return;  // EAGAIN: the backlog is empty
		}

		if (_pending.size() >= _max_pending) {
			drop_oldest("ERROR [rfa] too many connections wait to send their request, try again\n");
		}

		_pending.push_back({fd, Clock::now() + _request_timeout, {}});

		// An honest client sends its request right after connect(): most are complete already.
		if (!read(_pending.back())) {
			_pending.pop_back();
		}
	}
}

bool Reception::read(Pending &pending)
{
	switch (pending.reader.read_from(pending.fd)) {
	case protocol::RequestReader::State::kReading:
		return true;

	case protocol::RequestReader::State::kComplete:
		_deliver(Request{pending.fd, pending.reader.take_args()});
		return false;

	case protocol::RequestReader::State::kMalformed:
		break;
	}

	refuse(pending.fd, "ERROR [rfa] malformed or incomplete request\n", kCommandUsage);
	return false;
}

void Reception::drop_oldest(const char *why)
{
	auto silent = std::find_if(_pending.begin(), _pending.end(), [](const Pending &p) { return !p.reader.started(); });
	const auto victim = silent != _pending.end() ? silent : _pending.begin();
	refuse(victim->fd, why, kCommandFailed);
	_pending.erase(victim);
}

int Reception::poll_timeout_ms(Clock::time_point now) const
{
	Clock::time_point until = Clock::time_point::max();

	if (!_pending.empty()) {
		until = _pending.front().deadline;  // the oldest: every connection gets the same timeout
	}

	if (now < _accept_paused_until) {
		until = std::min(until, _accept_paused_until);
	}

	if (until == Clock::time_point::max()) {
		return -1;
	}

	const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(until - now).count();
	return static_cast<int>(std::clamp<long long>(left_ms, 0, 60000));
}

}  // namespace rfa
